#pragma once
// The "Simulations" tab: the design's simulations list (Design::simulations, as OpenRocket's),
// one row each with its motor, its motor configuration (a choice: "as built" or one of the
// design's named configurations, model/MotorConfiguration.h; the Motor configurations button
// opens their editor), its status, Loft's last results and OpenRocket's stored ones
// beside them, and Run / Run all / New / Delete / Make active.
//
// The active simulation is the one the Launch conditions and Flight pages edit and fly; making
// another active (double-click, or the button) is one undo step. Runs fly snapshots of the
// simulations in a worker (QtConcurrent, habit 6); a result is "up to date" while the
// simulation's inputs (rocket, motor, conditions, options) are those it was flown with, and
// "outdated" after an edit that changes them. Results live in the design (SimulationCase::loft,
// every summary value of sim/FlightSummaryFields.h with the digest of the inputs flown), so they
// are saved in the .loft and shown again, up to date or outdated, after reopening.
#include "DesignDocument.h"

#include <QFutureWatcher>
#include <QWidget>

#include <string>
#include <vector>

class QComboBox;
class QLabel;
class QPushButton;
class QTableWidget;

namespace loft::ui {

class SimulationsPage : public QWidget {
    Q_OBJECT
public:
    explicit SimulationsPage(DesignDocument* doc, QWidget* parent = nullptr);
    ~SimulationsPage() override;

    // Columns of the table.
    enum Column { NameCol = 0, MotorCol, ConfigurationCol, StatusCol, ApogeeCol, MaxVelocityCol, TimeToApogeeCol,
                  OptimumDelayCol, GroundHitCol, ColumnCount };
    QTableWidget* table() const { return table_; }

    // Starts flying the given simulations (0-based rows); false if a run is going already.
    bool run(const std::vector<int>& rows);
    bool runSelected();
    bool runAll();
    bool isRunning() const;
    void waitForFinished();  // for tests and shutdown

    void addCopyOfSelected();
    void removeSelected();
    void activateRow(int row);
    // Renames simulation `row` as one undo step, keeping its results. False, and nothing changes,
    // for an empty name or one another simulation has: `loft-cli simulate --sim NAME` and the
    // results here find a simulation by its name.
    bool renameRow(int row, const QString& name);
    // Makes simulation `row` fly the named motor configuration (empty: the design as built) as
    // one undo step; false for a name that is none of the design's. Making the row active
    // later flies it (model/Simulations.cpp moves the configuration with the case).
    bool setRowConfiguration(int row, const QString& configuration);
    // The configuration choice of row `row` (item data: the name, empty for "as built").
    QComboBox* configurationChoice(int row) const;
    QPushButton* configurationsButton() const { return configurations_; }

    // What a row shows in its status column: "not run", "up to date", "outdated", "failed".
    QString statusText(int row) const;

    // The inputs that decide simulation `index`'s flight, as text: equal texts fly equally.
    static std::string fingerprint(const Design& d, int index);
    // The digest of fingerprint() saved with a result (SavedFlightResults::inputs): SHA-256, hex.
    static std::string inputsDigest(const Design& d, int index);

signals:
    void runFinished();

private:
    struct Job {
        std::string name;
        std::string inputs;
        Design design;
    };
    void refresh();
    void refreshConfigurationChoice(int row, const std::string& flown);
    int selectedRow() const;
    void onFinished();
    void askRenameSelected();

    DesignDocument* doc_;
    QTableWidget* table_;
    QPushButton* run_;
    QPushButton* runAll_;
    QPushButton* add_;
    QPushButton* remove_;
    QPushButton* rename_;
    QPushButton* activate_;
    QPushButton* configurations_;
    QLabel* note_;
    QFutureWatcher<std::vector<std::pair<std::string, SavedFlightResults>>> watcher_;
};

} // namespace loft::ui
