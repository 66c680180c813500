#include "editor/PropertyEditor.h"

#include "editor/FinPointsEditor.h"
#include "editor/LiftSlopeTableEditor.h"
#include "editor/StageMotorEditor.h"
#include "editor/TubeMotorEditor.h"
#include "widgets/QuantityField.h"
#include "widgets/UnitSystem.h"
#include "commands/RenameComponentCommand.h"
#include "commands/SetMaterialCommand.h"
#include "commands/SetPropertyCommand.h"
#include "model/Assembly.h"
#include "model/FinSet.h"
#include "model/InnerParts.h"
#include "model/Materials.h"
#include "model/RecoveryDevice.h"

#include <QCheckBox>
#include <QComboBox>
#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>
#include <climits>
#include <cmath>

namespace loft::ui {

QString prettyChoice(const std::string& s)
{
    QString t = QString::fromStdString(s).replace('_', ' ');
    if (!t.isEmpty())
        t[0] = t[0].toUpper();
    return t;
}

namespace {
bool hasSigma(Quantity q)
{
    return q != Quantity::Count && q != Quantity::Flag && q != Quantity::Choice;
}

// Values that only matter for one setting of another property of the same set.
struct Dependency {
    const char* key;
    const char* controller;
    double value;
};
const Dependency kEnabledWhen[] = {
    {"site_temperature", "use_site_atmosphere", 1},
    {"site_pressure", "use_site_atmosphere", 1},
    {"constant_cd", "drag_model", SimulationOptions::DragConstant},
    {"deploy_altitude", "deploy_event", static_cast<double>(DeployEvent::Altitude)},
    {"part_cd", "override_cd", 1},
    {"override_subcomponents_mass", "override_mass", 1},
    {"override_subcomponents_cg", "override_cg", 1},
    {"override_subcomponents_cd", "override_cd", 1},
};

// What a part's mass and CG fields show while not overridden: a part's own computed mass (CG from
// its fore end); for the rocket and a stage, everything in them (CG from their fore end).
MassProperties computedMassOf(const Component& c)
{
    if (c.type() == ComponentType::Rocket || c.type() == ComponentType::Stage)
        return massWithContents(c).shifted(-c.absoluteX());
    return c.computedMass();
}

QString rangeText(const PropertySpec& spec)
{
    if (spec.quantity == Quantity::Flag || spec.quantity == Quantity::Choice)
        return {};
    const UnitSystem& u = UnitSystem::instance();
    const LengthScale ls = UnitSystem::lengthScale(spec);
    return QObject::tr("Range %1%2 to %3").arg(spec.minExclusive ? QObject::tr("above ") : QString(),
                                              u.format(spec.min, spec.quantity, ls),
                                              u.format(spec.max, spec.quantity, ls));
}
} // namespace

PropertyEditor::PropertyEditor(DesignDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc)
{
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    body_ = new QWidget(this);
    grid_ = new QGridLayout(body_);
    grid_->setColumnStretch(1, 1);
    outer->addWidget(body_);
    outer->addStretch(1);
    connect(doc, &DesignDocument::changed, this, [this] { refreshValues(); });
    connect(doc, &DesignDocument::resetDone, this, [this] {
        // A new design: component targets may no longer exist.
        if (target_ && target_->kind == PropertyTarget::ComponentProps && !set())
            clearTarget();
        else
            rebuild();
    });
    connect(&UnitSystem::instance(), &UnitSystem::changed, this, [this] { rebuild(); });
}

const PropertySet* PropertyEditor::set() const
{
    return target_ ? target_->resolve(doc_->design()) : nullptr;
}

void PropertyEditor::setTarget(const PropertyTarget& target)
{
    const PropertySet* s = target.resolve(doc_->design());
    if (!s) {
        clearTarget();
        return;
    }
    // The points table is tied to its component's path.
    const bool sameForm = target_ && target_->kind == target.kind && builtFor_ == &s->specs()
                          && (!finPoints_ || target_->path == target.path)
                          && (!liftSlopes_ || target_->path == target.path)
                          && (!stageMotor_ || target_->path == target.path)
                          && (!tubeMotor_ || target_->path == target.path);
    target_ = target;
    if (sameForm)
        refreshValues();
    else
        rebuild();
}

void PropertyEditor::clearTarget()
{
    target_.reset();
    rebuild();
}

void PropertyEditor::setShowSigma(bool show)
{
    if (show == showSigma_)
        return;
    showSigma_ = show;
    rebuild();
}

void PropertyEditor::setKeys(const std::vector<std::string>& keys)
{
    keys_ = keys;
    rebuild();
}

void PropertyEditor::rebuild()
{
    // Replace the whole body widget: cheaper to reason about than patching rows.
    rows_.clear();
    nameEdit_ = nullptr;
    typeLabel_ = nullptr;
    finPoints_ = nullptr;
    liftSlopes_ = nullptr;
    stageMotor_ = nullptr;
    tubeMotor_ = nullptr;
    builtFor_ = nullptr;
    auto* old = body_;
    body_ = new QWidget(this);
    grid_ = new QGridLayout(body_);
    grid_->setColumnStretch(1, 1);
    grid_->setVerticalSpacing(3);
    static_cast<QVBoxLayout*>(layout())->insertWidget(0, body_);
    old->hide();
    old->deleteLater();

    const PropertySet* s = set();
    if (!s)
        return;
    builtFor_ = &s->specs();
    int gridRow = 0;
    if (target_->kind == PropertyTarget::ComponentProps) {
        const Component* c = doc_->component(target_->path);
        typeLabel_ = new QLabel(QStringLiteral("<b>%1</b>").arg(tr(typeLabel(c->type()))), body_);
        grid_->addWidget(typeLabel_, gridRow++, 0, 1, 4);
        grid_->addWidget(new QLabel(tr("Name"), body_), gridRow, 0);
        nameEdit_ = new QLineEdit(QString::fromStdString(c->name()), body_);
        grid_->addWidget(nameEdit_, gridRow++, 1, 1, 3);
        connect(nameEdit_, &QLineEdit::editingFinished, this, [this] {
            const Component* comp = target_ ? doc_->component(target_->path) : nullptr;
            const QString name = nameEdit_->text().trimmed();
            if (comp && !name.isEmpty() && name.toStdString() != comp->name())
                doc_->undoStack()->push(new RenameComponentCommand(doc_, target_->path, name));
            // Committed: Ctrl+Z now undoes the rename in the document, not the typing.
            if (nameEdit_)
                nameEdit_->setModified(false);
        });
    }
    materials_.clear();
    for (size_t i = 0; i < s->size(); ++i) {
        const std::string& key = s->specs()[i].key;
        if (!keys_.empty() && std::find(keys_.begin(), keys_.end(), key) == keys_.end())
            continue;
        MaterialKind kind;
        if (target_->kind == PropertyTarget::ComponentProps && materialKindOf(s->specs()[i].quantity, &kind))
            addMaterialRow(static_cast<int>(i), kind, gridRow++);
        addRow(static_cast<int>(i), gridRow);
        gridRow += 2;
    }
    // A fin set's lift slope against Mach and a free-form fin's outline are lists, not numbers:
    // their own tables below the fields.
    if (target_->kind == PropertyTarget::ComponentProps && dynamic_cast<const FinSet*>(doc_->component(target_->path))
        && (keys_.empty() || std::find(keys_.begin(), keys_.end(), "lift_slope") != keys_.end())) {
        liftSlopes_ = new LiftSlopeTableEditor(doc_, target_->path, body_);
        grid_->addWidget(liftSlopes_, gridRow++, 0, 1, 4);
    }
    if (target_->kind == PropertyTarget::ComponentProps
        && dynamic_cast<const FreeformFinSet*>(doc_->component(target_->path))) {
        finPoints_ = new FinPointsEditor(doc_, target_->path, body_);
        grid_->addWidget(finPoints_, gridRow++, 0, 1, 4);
    }
    if (target_->kind == PropertyTarget::ComponentProps && keys_.empty()
        && dynamic_cast<const Stage*>(doc_->component(target_->path))) {
        stageMotor_ = new StageMotorEditor(doc_, target_->path, body_);
        grid_->addWidget(stageMotor_, gridRow++, 0, 1, 4);
    }
    if (target_->kind == PropertyTarget::ComponentProps && keys_.empty()
        && dynamic_cast<const InnerTube*>(doc_->component(target_->path))) {
        tubeMotor_ = new TubeMotorEditor(doc_, target_->path, body_);
        grid_->addWidget(tubeMotor_, gridRow++, 0, 1, 4);
    }
    refreshValues();
}

QComboBox* PropertyEditor::materialCombo(const std::string& densityKey) const
{
    const PropertySet* s = set();
    const int index = s ? s->indexOf(densityKey) : -1;
    for (const MaterialRow& m : materials_)
        if (m.index == index)
            return m.combo;
    return nullptr;
}

void PropertyEditor::addMaterialRow(int densityIndex, MaterialKind kind, int gridRow)
{
    const bool lines = kind == MaterialKind::Line;
    grid_->addWidget(new QLabel(lines ? tr("Line material") : tr("Material"), body_), gridRow, 0);
    auto* combo = new QComboBox(body_);
    const std::string& key = set()->specs()[static_cast<size_t>(densityIndex)].key;
    combo->setObjectName(QString::fromStdString(materialKey(key)));
    combo->setToolTip(tr("A listed material sets the material's name and density; Custom keeps the "
                         "density typed below"));
    const Quantity q = set()->specs()[static_cast<size_t>(densityIndex)].quantity;
    for (const Material& m : materials(kind))
        combo->addItem(tr("%1 (%2)").arg(QString::fromUtf8(m.name), UnitSystem::instance().format(m.density, q)),
                       QString::fromUtf8(m.name));
    combo->addItem(tr("Custom"), QString());  // the last item: the part's own name and density
    connect(combo, QOverload<int>::of(&QComboBox::activated), this, [this, kind, densityIndex](int i) {
        const Component* c = target_ ? doc_->component(target_->path) : nullptr;
        if (!c)
            return;
        const auto& list = materials(kind);
        if (i < 0 || i >= static_cast<int>(list.size())) {
            refreshValues();  // Custom: the density field below is the material
            return;
        }
        const Material& m = list[static_cast<size_t>(i)];
        if (c->materialName(densityIndex) != m.name || c->prop(densityIndex) != m.density)
            doc_->undoStack()->push(new SetMaterialCommand(doc_, target_->path, densityIndex, m.name, m.density));
    });
    grid_->addWidget(combo, gridRow, 1, 1, 3);
    materials_.push_back({densityIndex, kind, combo});
}

void PropertyEditor::refreshMaterials()
{
    const Component* c = target_ ? doc_->component(target_->path) : nullptr;
    if (!c)
        return;
    for (const MaterialRow& row : materials_) {
        const double density = c->prop(row.index);
        const std::string& name = c->materialName(row.index);
        const Material* m = findMaterial(row.kind, name, &density);
        const int custom = row.combo->count() - 1;
        QSignalBlocker block(row.combo);
        row.combo->setCurrentIndex(m ? row.combo->findData(QString::fromUtf8(m->name)) : custom);
        // A material that is not listed (or a listed name with another density) keeps its name.
        row.combo->setItemText(custom, name.empty() || m ? tr("Custom")
                                                         : tr("Custom: %1").arg(QString::fromStdString(name)));
    }
}

void PropertyEditor::addRow(int index, int gridRow)
{
    const PropertySet* s = set();
    const PropertySpec& spec = s->specs()[static_cast<size_t>(index)];
    Row row;
    row.index = index;
    row.enabledBy = s->indexOf("override_" + spec.key);
    for (const Dependency& d : kEnabledWhen)
        if (spec.key == d.key && s->has(d.controller)) {
            row.enabledBy = s->indexOf(d.controller);
            row.enabledValue = d.value;
        }

    auto* label = new QLabel(QString::fromStdString(spec.label), body_);
    const QString tip = QString::fromStdString(spec.help);
    const QString range = rangeText(spec);
    label->setToolTip(tip.isEmpty() ? range : range.isEmpty() ? tip : tip + "\n" + range);
    grid_->addWidget(label, gridRow, 0);

    const DisplayUnit unit = UnitSystem::instance().unitFor(spec);
    switch (spec.quantity) {
    case Quantity::Choice: {
        auto* combo = new QComboBox(body_);
        for (const auto& c : spec.choices)
            combo->addItem(prettyChoice(c));
        connect(combo, QOverload<int>::of(&QComboBox::activated), this,
                [this, index](int i) { push(index, false, i); });
        row.editor = combo;
        break;
    }
    case Quantity::Flag: {
        auto* box = new QCheckBox(body_);
        connect(box, &QCheckBox::clicked, this, [this, index](bool on) { push(index, false, on ? 1 : 0); });
        row.editor = box;
        break;
    }
    case Quantity::Count:
        if (spec.max <= INT_MAX && spec.min >= INT_MIN) {
            auto* spin = new QSpinBox(body_);
            spin->setRange(static_cast<int>(std::ceil(spec.min)), static_cast<int>(std::floor(spec.max)));
            spin->setKeyboardTracking(false);
            spin->setAlignment(Qt::AlignRight);
            connect(spin, QOverload<int>::of(&QSpinBox::valueChanged), this,
                    [this, index](int v) { push(index, false, v); });
            row.editor = spin;
            break;
        }
        [[fallthrough]];
    default: {
        auto* field = new QuantityField(body_);
        // Every number of the dispersion settings is itself a standard deviation: a 2 K sigma
        // is 2 degC, not -271 degC.
        const bool sigmaUnits = target_->kind == PropertyTarget::Dispersion;
        field->setUnit(unit, sigmaUnits);
        field->setValidator([this, index, unit, sigmaUnits](double si) {
            const PropertySet* ps = set();
            if (!ps)
                return QString();
            // The bounds in the unit the field shows: "must be greater than 0 mm", not "0 m".
            return QString::fromStdString(ps->validate(index, si, [&unit, sigmaUnits](double bound) {
                const double shown = sigmaUnits ? unit.sigmaToDisplay(bound) : unit.toDisplay(bound);
                const QString n = QString::number(shown, 'g', 6);
                return (unit.symbol.isEmpty() ? n : n + QChar(0x00a0) + unit.symbol).toStdString();
            }));
        });
        connect(field, &QuantityField::committed, this, [this, index](double si) { push(index, false, si); });
        row.editor = field;
        break;
    }
    }
    row.editor->setToolTip(label->toolTip());
    row.editor->setObjectName(QString::fromStdString(spec.key));
    grid_->addWidget(row.editor, gridRow, 1);

    if (showSigma_ && hasSigma(spec.quantity)) {
        grid_->addWidget(new QLabel(QStringLiteral("\u00b1"), body_), gridRow, 2);
        row.sigma = new QuantityField(body_);
        row.sigma->setUnit(unit, true);
        row.sigma->setObjectName(QString::fromStdString(spec.key + "_sigma"));
        row.sigma->setToolTip(tr("Standard deviation for Monte Carlo (0 = exact)"));
        row.sigma->setValidator([](double si) {
            return si >= 0 ? QString() : tr("a standard deviation cannot be negative");
        });
        connect(row.sigma, &QuantityField::committed, this, [this, index](double si) { push(index, true, si); });
        grid_->addWidget(row.sigma, gridRow, 3);
    }

    row.error = new QLabel(body_);
    row.error->setStyleSheet(QStringLiteral("color: #c62828; font-size: small;"));
    row.error->setWordWrap(true);
    row.error->hide();
    grid_->addWidget(row.error, gridRow + 1, 1, 1, 3);
    auto showError = [err = row.error](const QString& m) {
        err->setText(m);
        err->setVisible(!m.isEmpty());
    };
    if (auto* f = qobject_cast<QuantityField*>(row.editor))
        connect(f, &QuantityField::errorChanged, row.error, showError);
    if (row.sigma)
        connect(row.sigma, &QuantityField::errorChanged, row.error, showError);
    rows_.push_back(row);
}

void PropertyEditor::push(int index, bool sigma, double value)
{
    const PropertySet* s = set();
    if (!s)
        return;
    const double current = sigma ? s->sigma(index) : s->get(index);
    if (value == current)
        return;
    if (!sigma && !s->validate(index, value).empty()) {
        refreshValues();
        return;
    }
    doc_->undoStack()->push(new SetPropertyCommand(doc_, *target_, index, sigma, value));
}

void PropertyEditor::refreshValues()
{
    const PropertySet* s = set();
    if (!s) {
        if (target_)
            clearTarget();
        return;
    }
    if (builtFor_ != &s->specs()) {
        rebuild();
        return;
    }
    if (nameEdit_ && target_->kind == PropertyTarget::ComponentProps && !nameEdit_->hasFocus())
        if (const Component* c = doc_->component(target_->path))
            nameEdit_->setText(QString::fromStdString(c->name()));
    for (const Row& r : rows_) {
        const double v = s->get(r.index);
        QSignalBlocker block(r.editor);
        if (auto* f = qobject_cast<QuantityField*>(r.editor))
            f->setValue(v);
        else if (auto* c = qobject_cast<QComboBox*>(r.editor))
            c->setCurrentIndex(static_cast<int>(v));
        else if (auto* b = qobject_cast<QCheckBox*>(r.editor))
            b->setChecked(v != 0.0);
        else if (auto* sp = qobject_cast<QSpinBox*>(r.editor))
            sp->setValue(static_cast<int>(v));
        if (r.sigma)
            r.sigma->setValue(s->sigma(r.index));
        const bool enabled = r.enabledBy < 0 || s->get(r.enabledBy) == r.enabledValue;
        r.editor->setEnabled(enabled);
        // A mass or CG that is not overridden shows what Loft computes (greyed: disabled).
        if (!enabled && target_->kind == PropertyTarget::ComponentProps)
            if (auto* f = qobject_cast<QuantityField*>(r.editor)) {
                const std::string& key = s->specs()[static_cast<size_t>(r.index)].key;
                if (key == "mass" || key == "cg")
                    if (const Component* c = doc_->component(target_->path)) {
                        const MassProperties m = computedMassOf(*c);
                        f->setValue(key == "mass" ? m.mass_kg : m.cg_m);
                    }
            }
        if (r.sigma)
            r.sigma->setEnabled(enabled);
    }
    refreshMaterials();
    // A lift-slope table replaces the fins' lift_slope number (FinSet.h).
    if (target_->kind == PropertyTarget::ComponentProps)
        if (const auto* fins = dynamic_cast<const FinSet*>(doc_->component(target_->path)))
            if (QWidget* w = editorFor("lift_slope")) {
                const bool table = !fins->liftSlopeTable().empty();
                w->setEnabled(!table);
                // The field's own tooltip (help and range) comes back with the number.
                if (!w->property("ownToolTip").isValid())
                    w->setProperty("ownToolTip", w->toolTip());
                w->setToolTip(table ? tr("Not used: the lift-slope table below sets the slope")
                                    : w->property("ownToolTip").toString());
            }
    // A stage's fields that its place in the rocket leaves unused (StageMotorEditor.h).
    if (target_->kind == PropertyTarget::ComponentProps)
        if (const auto* stage = dynamic_cast<const Stage*>(doc_->component(target_->path)))
            for (const Row& r : rows_) {
                const std::string& key = s->specs()[static_cast<size_t>(r.index)].key;
                const QString why = unusedStageField(*stage, key);
                if (!r.editor->property("ownToolTip").isValid())
                    r.editor->setProperty("ownToolTip", r.editor->toolTip());
                if (!why.isEmpty())
                    r.editor->setEnabled(false);
                r.editor->setToolTip(why.isEmpty() ? r.editor->property("ownToolTip").toString() : why);
            }
    // Wind levels replace the constant wind (Wind.h): its speed and direction then do nothing.
    if (target_->kind == PropertyTarget::Conditions) {
        const bool levels = !doc_->design().conditions.windLevels.empty();
        for (const char* key : {"wind_speed", "wind_from"})
            if (QWidget* w = editorFor(key)) {
                w->setEnabled(!levels);
                w->setToolTip(levels ? tr("Not used: the wind levels table sets the wind") : QString());
            }
    }
}

const PropertyEditor::Row* PropertyEditor::rowFor(const std::string& key) const
{
    const PropertySet* s = set();
    if (!s)
        return nullptr;
    const int i = s->indexOf(key);
    for (const Row& r : rows_)
        if (r.index == i)
            return &r;
    return nullptr;
}

QWidget* PropertyEditor::editorFor(const std::string& key) const
{
    const Row* r = rowFor(key);
    return r ? r->editor : nullptr;
}

QuantityField* PropertyEditor::sigmaFieldFor(const std::string& key) const
{
    const Row* r = rowFor(key);
    return r ? r->sigma : nullptr;
}

} // namespace loft::ui
