#pragma once
// Motor -> Motor configurations (also from the Simulations tab): the design's named motor
// configurations (model/MotorConfiguration.h, OpenRocket's flight configurations). On the left
// the list (add, rename, duplicate, remove; names unique and not empty); on the right, for the
// selected configuration, one row per mount: every stage (with "Flies": whether the stage flies
// in it), every pod and booster set that holds a motor mount, and, under its stage, every inner
// tube that may hold a motor of its own beside the stage's (motors/TubeMotors.h: flagged as a
// motor mount or holding one; its entries InnerTube::configurationMotors, "as built" its
// InnerTube::motor). A mount's motor in the configuration is chosen from the motor library filtered to its bore (MotorBrowser), made
// empty, or left "as built" (no entry: the mount's own motor); its ejection delay, plugging and,
// for a stage and a tube's own motor, ignition event and delay follow (a tube's whose stage does
// not fly is not editable, as that stage's); last, how each stage below the uppermost and each
// booster set separates in it (Stage / BoosterSet::configurationSeparations: event and delay) and,
// in a row of its own under its stage or set, how each recovery device deploys in it
// (RecoveryDevice::configurationDeployments: event, delay and altitude, in the same columns);
// either is "as built" (no entry) while it equals the part's own. The aft-most stage that flies
// burns the simulation's motor (Motor menu / Simulations tab), so its row says so and holds no entry.
// Every edit is one undo step (SetConfigurationsCommand); rename and remove go through core's
// renameConfiguration / removeConfiguration, which reach every mount and simulation.
#include "DesignDocument.h"

#include <QDialog>

#include <functional>
#include <optional>
#include <string>
#include <vector>

class QLabel;
class QListWidget;
class QPushButton;
class QTableWidget;

namespace loft::ui {

class MotorConfigurationsDialog : public QDialog {
    Q_OBJECT
public:
    explicit MotorConfigurationsDialog(DesignDocument* doc, QWidget* parent = nullptr);

    // Shows the one editor of `parent`'s window (made on first use, kept while the window is).
    static MotorConfigurationsDialog* showFor(DesignDocument* doc, QWidget* parent);

    // SeparationCol and SeparationDelayCol hold a stage's or booster set's separation and a
    // recovery device's deployment (event, delay); DeployAltitudeCol a recovery device's altitude.
    enum Column { MountCol = 0, FliesCol, MotorCol, DelayCol, PluggedCol, IgnitionCol, IgnitionDelayCol,
                  SeparationCol, SeparationDelayCol, DeployAltitudeCol, ColumnCount };
    QListWidget* list() const { return list_; }
    QTableWidget* mountTable() const { return table_; }
    // Why the last edit was refused (a name taken or empty, every stage switched off); empty if
    // it was not.
    QString message() const;

    // The list's edits, each one undo step; false (and nothing changes) for a name that is empty
    // or taken, or without a selection.
    bool addConfiguration(const QString& name);
    bool renameSelected(const QString& name);
    bool duplicateSelected(const QString& name);
    bool removeSelected();
    bool selectConfiguration(const QString& name);
    QString selectedConfiguration() const;

    // The rows of the table (in tree order: each stage, then the sets, inner tubes with their own
    // motor and recovery devices inside it), and the part each row is for (a tube's row: the tube).
    int rowCount() const { return static_cast<int>(rows_.size()); }
    ComponentPath rowPath(int row) const;
    int rowOf(const ComponentPath& part) const;
    // The row edits of the selected configuration, each one undo step (false when the row cannot
    // take it: the simulation's motor's row, a stage that does not fly, no mount, ...).
    bool setFlies(int row, bool flies);
    bool setMotor(int row, const std::string& motorRef);  // empty reference: the mount is empty
    bool setAsBuilt(int row);                             // no entry: the mount's own motor
    bool setDelay(int row, double delay_s);
    bool setPlugged(int row, bool plugged);
    bool setIgnition(int row, int ignitionEvent, double delay_s);  // IgnitionEvent as int
    // How the row's stage (not the uppermost) or booster set separates in the selected
    // configuration (SeparationEvent as int), one undo step; the part's own rule removes the entry.
    bool setSeparation(int row, int separationEvent, double delay_s);
    // How the row's recovery device deploys in the selected configuration (DeployEvent as int),
    // one undo step; its own deployment removes the entry. False (nothing changes) for a value
    // out of the device's own ranges, another row or a device whose stage does not fly.
    bool setDeployment(int row, int deployEvent, double altitude_m, double delay_s);

private:
    struct Row {
        ComponentPath path;
        bool stage = false;
        bool booster = false;
        bool recovery = false;  // a parachute or streamer: its deployment only
        bool tube = false;      // an inner tube's own motor (InnerTube::motor, beside its stage's)
        bool hasMount = false;
        ComponentPath mount;  // the tube the motor goes in
    };
    void refresh();
    void refreshTable();
    void fillRow(int r);
    // The event rule a row edits in the selected configuration (a separation or a deployment)
    // as its columns show it, with the part's own properties that give its choices and ranges
    // (altitudeP -1: none); none for a row without one or a part that does not fly in it.
    struct RuleView {
        int eventP, delayP, altitudeP;
        int event;
        double delay_s, altitude_m;
    };
    std::optional<RuleView> ruleView(int row) const;
    // Whether the row takes that rule: it has one of that kind, every value in the part's ranges.
    bool acceptsRule(int row, bool deployment, int event, double delay_s, double altitude_m) const;
    void fillRule(int r);
    // Whether the part and every stage and booster set holding it fly in the selected configuration.
    bool flies(const ComponentPath& path) const;
    void chooseMotor(int row);
    void askName(const QString& title, bool duplicate);
    // The state a row's edit starts from: the mount's entry, or its own motor as built.
    std::optional<loft::MountMotor> entry(int row) const;
    bool setEntry(int row, const std::optional<loft::MountMotor>& m, const QString& text);
    // setEntry of the row's entry (or its own motor) changed by `change`; `text` takes the
    // part's and the configuration's names as its last two placeholders.
    bool changeEntry(int row, const QString& text, const std::function<void(loft::MountMotor&)>& change);
    bool refuse(const QString& why);
    // The index of the aft-most stage that flies in the selected configuration (-1: none).
    int aftFlyingStage() const;
    bool rowEditable(int row) const;

    DesignDocument* doc_;
    QListWidget* list_;
    QPushButton* add_;
    QPushButton* rename_;
    QPushButton* duplicate_;
    QPushButton* remove_;
    QLabel* heading_;
    QLabel* message_;
    QTableWidget* table_;
    std::vector<Row> rows_;
};

} // namespace loft::ui
