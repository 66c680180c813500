#include "DesignDocument.h"

#include "model/MotorConfigurations.h"

#include "files/DesignFiles.h"
#include "files/DesignPaths.h"
#include "model/FinSet.h"
#include "model/Simulations.h"
#include "motor/ResolveMotor.h"
#include "sim/ResolvedDesign.h"
#include "util/InputError.h"

#include <QDir>
#include <QFileInfo>

namespace loft::ui {

// Nested mutations (a move, a macro, an insert whose addChild notifies) raise changed() once,
// when the outermost batch ends, with the union of their flags.
DesignDocument::ChangeBatch::ChangeBatch(DesignDocument* d, unsigned flags) : d_(d)
{
    ++d_->batchDepth_;
    d_->pendingFlags_ |= flags;
}

DesignDocument::ChangeBatch::~ChangeBatch()
{
    if (--d_->batchDepth_ == 0)
        d_->finishBatch();
}

using Batch = DesignDocument::ChangeBatch;

DesignDocument::DesignDocument(QObject* parent)
    : QObject(parent), design_(std::make_unique<Design>()), undo_(new QUndoStack(this))
{
    attachListener();
    connect(undo_, &QUndoStack::cleanChanged, this, [this](bool clean) { emit modifiedChanged(!clean); });
}

DesignDocument::~DesignDocument()
{
    // Commands hold components and refer to this document: destroy them first.
    undo_->clear();
    design_->rocket->setListener({});
}

QString DesignDocument::displayName() const
{
    const QString p = suggestedPath();
    return p.isEmpty() ? tr("Untitled") : QFileInfo(p).fileName();
}

QString DesignDocument::suggestedPath() const
{
    if (!filePath_.isEmpty() || importedFrom_.isEmpty())
        return filePath_;
    const QFileInfo f(importedFrom_);
    return f.dir().filePath(f.completeBaseName() + ".loft");
}

void DesignDocument::attachListener()
{
    design_->rocket->setListener([this](Component& c, unsigned flags) {
        emit componentChanged(&c, flags);
        pendingFlags_ |= flags;
        if (batchDepth_ == 0)
            finishBatch();
    });
}

void DesignDocument::finishBatch()
{
    const unsigned flags = pendingFlags_;
    pendingFlags_ = 0;
    if (flags)
        emit changed(flags);
}

void DesignDocument::resetDesign(Design d, const QString& filePath)
{
    resetDesign(std::move(d), filePath, ClearFileInfo);
}

void DesignDocument::resetDesign(Design d, const QString& filePath, FileInfo info)
{
    emit aboutToReset();
    undo_->clear();
    design_->rocket->setListener({});
    design_ = std::make_unique<Design>(std::move(d));
    attachListener();
    filePath_ = filePath;
    if (info == ClearFileInfo) {
        importedFrom_.clear();
        fileWarnings_.clear();
    }
    resolveMotor();
    undo_->setClean();
    emit resetDone();
    emit filePathChanged(filePath_);
    emit modifiedChanged(false);
    emit changed(ChangeEverything);
}

void DesignDocument::open(const QString& path, QStringList* warnings)
{
    Warnings w;
    Design d = openDesign(path.toStdString(), &w);
    if (warnings)
        for (const auto& x : w)
            warnings->append(QString::fromStdString(x.text()));
    // A .ork is imported: saving must not overwrite it with .loft content.
    const bool native = path.endsWith(".loft", Qt::CaseInsensitive);
    // Set before resetDesign() announces the new design, so that its listeners see them.
    fileWarnings_ = std::move(w);
    importedFrom_ = native ? QString() : path;
    resetDesign(std::move(d), native ? path : QString(), KeepFileInfo);
}

void DesignDocument::save(const QString& path)
{
    // saveDesign writes the design's files as named from `path`'s folder (files/DesignPaths.h);
    // the document then names them so too, so that it reads them as the saved file does.
    saveDesign(*design_, path.toStdString());
    const bool moved = !design_->sourcePath.empty()
                       && QFileInfo(QString::fromStdString(design_->sourcePath)).absolutePath()
                              != QFileInfo(path).absolutePath();
    rebaseDesignPaths(*design_, path.toStdString());
    if (moved)
        emit changed(ChangeConditions | ChangeOptions | ChangeMotor);  // the path fields' text
    if (filePath_ != path) {
        filePath_ = path;
        importedFrom_.clear();
        emit filePathChanged(path);
    }
    undo_->setClean();
}

void DesignDocument::insertComponent(const ComponentPath& parentPath, int row, std::unique_ptr<Component> c)
{
    Component* parent = component(parentPath);
    if (!parent || !c)
        throw InputError({"", 0, "component"}, "no such place in the rocket");
    if (!parent->canHaveChild(c->type()))
        throw InputError({"", 0, c->name()}, std::string("a ") + typeLabel(c->type())
                                                 + " cannot be placed in a " + typeLabel(parent->type()));
    const int n = static_cast<int>(parent->childCount());
    if (row < 0 || row > n)
        row = n;
    Batch batch(this);
    emit componentAboutToBeInserted(parent, row);
    parent->addChild(std::move(c), row);
    emit componentInserted(parent, row);
    if (parent == design_->rocket.get())
        resolveMotor();  // the stages moved: their motors' indexes with them
}

std::unique_ptr<Component> DesignDocument::takeComponent(const ComponentPath& parentPath, int row)
{
    Component* parent = component(parentPath);
    if (!parent || row < 0 || static_cast<size_t>(row) >= parent->childCount())
        throw InputError({"", 0, "component"}, "no such component in the rocket");
    Batch batch(this);
    emit componentAboutToBeRemoved(parent, row);
    std::unique_ptr<Component> c = parent->takeChild(static_cast<size_t>(row));
    emit componentRemoved(parent, row);
    if (parent == design_->rocket.get())
        resolveMotor();
    return c;
}

void DesignDocument::renameComponent(const ComponentPath& path, const std::string& name)
{
    Component* c = component(path);
    if (!c)
        return;
    // The configurations name the stages and booster sets they switch off.
    if (c->type() == ComponentType::Stage || c->type() == ComponentType::BoosterSet)
        renameStage(*design_, *c, name);
    else
        c->setName(name);
}

void DesignDocument::setProperty(const PropertyTarget& target, int index, bool sigma, double value)
{
    Batch batch(this, sigma ? unsigned(ChangeSigma) : target.changeFlags());
    if (target.kind == PropertyTarget::ComponentProps) {
        Component* c = component(target.path);
        if (!c)
            throw InputError({"", 0, "component"}, "no such component in the rocket");
        if (sigma)
            c->setSigma(index, value);
        else
            c->setProperty(index, value);
        return;
    }
    PropertySet* set = const_cast<PropertySet*>(target.resolve(*design_));
    if (sigma)
        set->setSigma(index, value);
    else
        set->set(index, value);
}

void DesignDocument::setMotorRef(const std::string& ref)
{
    Batch batch(this, ChangeMotor | ChangeMass);
    design_->motorRef = ref;
    resolveMotor();
}

void DesignDocument::setMotor(const std::string& ref, const MotorSettings& settings)
{
    Batch batch(this, ChangeMotor | ChangeMass);
    design_->motorRef = ref;
    design_->motorSettings = settings;
    resolveMotor();
}

void DesignDocument::setStageMotor(const ComponentPath& path, const std::string& ref,
                                   const MotorSettings& settings, std::shared_ptr<const Motor> curve)
{
    auto* stage = dynamic_cast<Stage*>(component(path));
    if (!stage)
        return;
    Batch batch(this, ChangeMotor | ChangeMass);
    stage->motorRef = ref;
    stage->motorSettings = settings;
    stage->motor = std::move(curve);
    resolveMotor();
}

void DesignDocument::setTubeMotor(const ComponentPath& path, const loft::MountMotor& motor)
{
    auto* tube = dynamic_cast<InnerTube*>(component(path));
    if (!tube)
        return;
    Batch batch(this, ChangeMotor | ChangeMass);
    tube->motor = motor;
}

const Motor* DesignDocument::stageMotor(size_t stageIndex) const
{
    return stageIndex < stageMotors_.size() && stageMotors_[stageIndex] ? &*stageMotors_[stageIndex] : nullptr;
}

void DesignDocument::setMaterial(const ComponentPath& path, int densityIndex, const std::string& name, double density)
{
    Component* c = component(path);
    if (!c)
        return;
    Batch batch(this);
    c->setMaterialName(densityIndex, name);
    setProperty(PropertyTarget::component(path), densityIndex, false, density);
}

void DesignDocument::setSimulations(const std::vector<SimulationCase>& list, int active)
{
    Batch batch(this, ChangeConditions | ChangeOptions | ChangeMotor | ChangeMass | ChangeSimulations);
    std::vector<SimulationCase> next = list;
    for (SimulationCase& c : next)
        for (const SimulationCase& now : design_->simulations)
            if (now.name == c.name)
                c.loft = now.loft;
    replaceSimulations(*design_, std::move(next), active);
    resolveMotor();
}

void DesignDocument::setConfigurationState(const ConfigurationState& state)
{
    Batch batch(this, ChangeConfigurations | ChangeMotor | ChangeMass);
    state.applyTo(*design_);
    resolveMotor();
}

void DesignDocument::setSimulationResults(const std::string& name, const SavedFlightResults& results)
{
    for (SimulationCase& c : design_->simulations)
        if (c.name == name) {
            Batch batch(this, ChangeSimulationResults);
            c.loft = results;
            if (undo_->isClean())
                undo_->resetClean();  // unsaved results: the design is modified (no clean state)
        }
}

void DesignDocument::setWindLevels(const std::vector<LaunchConditions::WindLevel>& levels)
{
    Batch batch(this, ChangeConditions);
    design_->conditions.windLevels = levels;
}

void DesignDocument::setFinPoints(const ComponentPath& path, const std::vector<std::pair<double, double>>& points)
{
    auto* fins = dynamic_cast<FreeformFinSet*>(component(path));
    if (!fins)
        throw InputError({"", 0, "fin points"}, "no free-form fin set at this place in the rocket");
    // setPoints validates before it assigns and notifies (geometry, mass, aero), so a refused
    // list leaves the design as it was and raises no changed().
    Batch batch(this);
    fins->setPoints(points);
}

void DesignDocument::setLiftSlopeTable(const ComponentPath& path, const std::vector<std::pair<double, double>>& table)
{
    auto* fins = dynamic_cast<FinSet*>(component(path));
    if (!fins)
        throw InputError({"", 0, "lift_slope_table"}, "no fin set at this place in the rocket");
    // setLiftSlopeTable validates before it assigns and notifies (aero).
    Batch batch(this);
    fins->setLiftSlopeTable(table);
}

std::string DesignDocument::tablePath(TablePath which) const
{
    switch (which) {
    case AtmosphereTable: return design_->conditions.atmosphereTable;
    case DragTablePowerOff: return design_->options.dragTablePowerOff;
    case DragTablePowerOn: return design_->options.dragTablePowerOn;
    case WeatherFile: return design_->conditions.weatherFile;
    }
    return {};
}

double DesignDocument::launchTime() const
{
    return design_->conditions.launchTime_s;
}

void DesignDocument::setLaunchTime(double unixTime_s)
{
    Batch batch(this, ChangeConditions);
    design_->conditions.launchTime_s = unixTime_s;
}

void DesignDocument::setLaunchWindow(double start_s, double end_s)
{
    Batch batch(this, ChangeConditions);
    design_->conditions.launchWindowStart_s = start_s;
    design_->conditions.launchWindowEnd_s = end_s;
}

void DesignDocument::setTablePath(TablePath which, const std::string& path)
{
    const bool conditions = which == AtmosphereTable || which == WeatherFile;
    Batch batch(this, conditions ? unsigned(ChangeConditions) : unsigned(ChangeOptions));
    switch (which) {
    case AtmosphereTable: design_->conditions.atmosphereTable = path; break;
    case DragTablePowerOff: design_->options.dragTablePowerOff = path; break;
    case DragTablePowerOn: design_->options.dragTablePowerOn = path; break;
    case WeatherFile: design_->conditions.weatherFile = path; break;
    }
}

void DesignDocument::resolveMotor()
{
    motor_.reset();
    motorError_.clear();
    // The motor a flight of this design flies (the rules of every reference: ResolvedDesign.h).
    try {
        motor_ = resolveDesignMotor(*design_);
    } catch (const InputError& e) {
        motorError_ = QString::fromStdString(e.what());
    }
    stageMotors_.clear();
    stageMotorError_.clear();
    try {
        stageMotors_ = resolveStageMotors(*design_);
    } catch (const InputError& e) {
        stageMotorError_ = QString::fromStdString(e.what());
    }
}

} // namespace loft::ui
