#pragma once
// One open design: the Design, its undo stack, its file and whether it has unsaved changes.
//
// Every change of the design goes through the mutators below, and only undo commands
// (ui/commands/) call them: views push commands, they never write the model (style guide habit 5).
// The mutators emit "about to"/"done" signals around structural changes so that the tree model
// can call beginInsertRows()/endInsertRows() (LabPlot's AspectTreeModel pattern), and changed()
// once per edit with the union of core ChangeFlag bits and DocumentChange bits.
//
// The resolved motor of Design::motorRef is cached here (resolving reads a file or the library),
// so that views can show stability with the motor on every edit without disk access.
#include "ComponentPath.h"
#include "ConfigurationState.h"
#include "PropertyTarget.h"
#include "model/Design.h"
#include "motor/Motor.h"

#include <QObject>
#include <QString>
#include <QStringList>
#include <QUndoStack>

#include <memory>
#include <optional>

namespace loft::ui {

class DesignDocument : public QObject {
    Q_OBJECT
public:
    explicit DesignDocument(QObject* parent = nullptr);  // a new design: one empty stage
    ~DesignDocument() override;

    const Design& design() const { return *design_; }
    Rocket& rocket() const { return *design_->rocket; }
    QUndoStack* undoStack() const { return undo_; }

    QString filePath() const { return filePath_; }
    // "Untitled", the file's name, or for an imported .ork the name it would be saved as
    // ("rocket.loft" for rocket.ork).
    QString displayName() const;
    // The .ork (or other non-native file) the design was imported from; empty for a .loft or a
    // new design.
    QString importedFrom() const { return importedFrom_; }
    // Where Save As proposes to save: the file itself, or the imported file's folder and name
    // with .loft; empty for a new design.
    QString suggestedPath() const;
    // The warnings of reading the design's file (every one, each with file, line and part);
    // replaced when another design is opened, cleared by New.
    const Warnings& fileWarnings() const { return fileWarnings_; }
    bool isModified() const { return !undo_->isClean(); }

    // Replaces the design (New/Open): clears the undo stack, marks clean.
    void resetDesign(Design d, const QString& filePath);
    // Opens a .loft/.ork via core (throws loft::InputError); warnings go to `warnings`.
    void open(const QString& path, QStringList* warnings = nullptr);
    // Saves as .loft (throws loft::InputError) and marks the stack clean. In another folder, the
    // relative paths of the files the design names are rebased, in the file and in the document
    // (files/DesignPaths.h); undo steps keep the path texts they were made with.
    void save(const QString& path);

    Component* component(const ComponentPath& path) const { return componentAt(*design_->rocket, path); }

    // --- mutators for undo commands ---
    void insertComponent(const ComponentPath& parent, int row, std::unique_ptr<Component> c);
    std::unique_ptr<Component> takeComponent(const ComponentPath& parent, int row);
    void renameComponent(const ComponentPath& path, const std::string& name);
    // Sets a value (sigma = false) or its standard deviation (sigma = true). Throws InputError
    // when the value is outside the spec's range (commands validate before pushing).
    void setProperty(const PropertyTarget& target, int index, bool sigma, double value);
    void setMotorRef(const std::string& ref);
    // A material of a part: the name (Component::materialName) and value of its density property
    // `densityIndex` (the part's "density", a parachute's "line_density"), in one change.
    void setMaterial(const ComponentPath& path, int densityIndex, const std::string& name, double density);
    // The motor reference together with the design's own motor numbers (masses, size, ...).
    void setMotor(const std::string& ref, const MotorSettings& settings);
    // The motor of a stage above the aft-most (Stage::motorRef, motorSettings; an exact curve it
    // held, Stage::motor, is replaced by `curve`, null: the reference names it). Nothing when
    // `stage` is no stage.
    void setStageMotor(const ComponentPath& stage, const std::string& ref, const MotorSettings& settings,
                       std::shared_ptr<const Motor> curve = nullptr);
    // The motor of an inner tube's own (InnerTube::motor, beside its stage's mount: the contract in
    // model/InnerParts.h), whole: reference, numbers, curve, ejection delay, plugging, ignition.
    // Nothing when `tube` is no inner tube.
    void setTubeMotor(const ComponentPath& tube, const loft::MountMotor& motor);
    void setWindLevels(const std::vector<LaunchConditions::WindLevel>& levels);
    // Replaces the simulations list and the active simulation, whose settings become the
    // design's (model/Simulations.h replaceSimulations).
    // The results of each entry are kept across this (an undo of a list edit does not bring back
    // older results): an entry of a name the current list has takes the current entry's.
    void setSimulations(const std::vector<SimulationCase>& list, int active);
    // The named motor configurations, each mount's motors in them and the configuration each
    // simulation flies (ConfigurationState.h); what the design flies changes with them.
    void setConfigurationState(const ConfigurationState& state);
    // Loft's last results of the simulation named `name` (nothing if there is none): not an edit
    // (no undo step, no flight input changes) but saved with the design, so the design counts as
    // modified until it is saved.
    void setSimulationResults(const std::string& name, const SavedFlightResults& results);
    // Replaces the outline of the free-form fin set at `path` (SI, m). Throws InputError when
    // there is no free-form fin set there or the points are invalid (FreeformFinSet::setPoints);
    // the design is then unchanged.
    void setFinPoints(const ComponentPath& path, const std::vector<std::pair<double, double>>& points);
    // Replaces the lift-curve slope table (Mach, per radian) of the fin set at `path`; empty: the
    // fins' lift_slope number applies. Throws InputError when there is no fin set there or the
    // table is invalid (FinSet::setLiftSlopeTable); the design is then unchanged.
    void setLiftSlopeTable(const ComponentPath& path, const std::vector<std::pair<double, double>>& table);

    // The file paths of tables the simulation reads (relative to the design's folder, or
    // absolute; empty = none): the CSV sounding of the launch conditions and the C_D(Mach) tables
    // of the DragTable drag model. Not checked here: a missing or bad file is reported by core
    // when a flight is set up.
    // WeatherFile: the day's weather (LaunchConditions::weatherFile), read with the launch time.
    enum TablePath { AtmosphereTable, DragTablePowerOff, DragTablePowerOn, WeatherFile };
    std::string tablePath(TablePath which) const;
    void setTablePath(TablePath which, const std::string& path);
    // The launch instant in UTC (unix seconds; NaN: none), which picks the weather file's profile.
    double launchTime() const;
    void setLaunchTime(double unixTime_s);
    // The Monte Carlo launch window (LaunchConditions::launchWindowStart_s/End_s; both NaN: none).
    void setLaunchWindow(double start_s, double end_s);

    // Groups several mutations into one changed() signal (a move is a take and an insert).
    class ChangeBatch {
    public:
        explicit ChangeBatch(DesignDocument* d, unsigned flags = 0);
        ~ChangeBatch();
        ChangeBatch(const ChangeBatch&) = delete;
        ChangeBatch& operator=(const ChangeBatch&) = delete;

    private:
        DesignDocument* d_;
    };

    // The motor of motorRef with the design's motor numbers applied (sim/MotorSetup.h), as the
    // flight flies it: nullptr when there is none or it could not be resolved (motorError() says
    // why).
    const Motor* motor() const { return motor_ ? &*motor_ : nullptr; }
    QString motorError() const { return motorError_; }
    // The motors of the stages above the aft-most (Stage::motorRef, resolveStageMotors), by stage
    // index from the top: nullptr where the stage has none, or when they could not be resolved
    // (stageMotorError() says why). Kept current across motor and stage edits.
    const Motor* stageMotor(size_t stageIndex) const;
    QString stageMotorError() const { return stageMotorError_; }

signals:
    void componentAboutToBeInserted(Component* parent, int row);
    void componentInserted(Component* parent, int row);
    void componentAboutToBeRemoved(Component* parent, int row);
    void componentRemoved(Component* parent, int row);
    void aboutToReset();
    void resetDone();
    // A component's own data changed (name or properties), for the tree's dataChanged().
    void componentChanged(loft::Component* c, unsigned flags);
    // After every edit, once: ChangeFlag | DocumentChange bits.
    void changed(unsigned flags);
    void modifiedChanged(bool modified);
    void filePathChanged(const QString& path);

private:
    enum FileInfo { ClearFileInfo, KeepFileInfo };
    void resetDesign(Design d, const QString& filePath, FileInfo info);
    void attachListener();
    void resolveMotor();
    void finishBatch();

    std::unique_ptr<Design> design_;
    QUndoStack* undo_;
    QString filePath_;
    QString importedFrom_;
    Warnings fileWarnings_;
    std::optional<Motor> motor_;
    QString motorError_;
    std::vector<std::optional<Motor>> stageMotors_;
    QString stageMotorError_;
    int batchDepth_ = 0;
    unsigned pendingFlags_ = 0;
};

} // namespace loft::ui
