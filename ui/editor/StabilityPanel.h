#pragma once
// Mass, CG, CP, CN-alpha and static margin (and each part's CN-alpha and CP) (calibers and % of length) of the design at a Mach
// number chosen with a slider (0 to 2, default 0.3); for a staged rocket, the same for each stack
// it flies as (the full stack, then the stack above each separation). The margin turns red below 1 caliber and
// orange above the user's upper threshold (QSettings "stability/upperWarning", default 3 cal):
// under-stable rockets are dangerous, over-stable ones weathercock into the wind.
// With a LiveFlight attached, the predicted apogee, maximum velocity, rail-exit velocity and
// optimum ejection delay of the edited design follow every edit below the margin ("—" while the
// design cannot fly, e.g. without a motor). With several simulations in the design's list, a
// "Configuration" choice above the numbers shows them for one simulation's motor configuration
// (LiveAnalysis::setConfiguration: its motor in the aft-most mount), without changing the design
// or the active simulation; it starts at, and is marked, the active one. With named motor
// configurations (model/MotorConfiguration.h), a "Configuration" choice ("as built" and every
// named one; LiveAnalysis::setNamedConfiguration) shows the numbers of configuredDesign of it:
// its stages that fly, each mount's motor in it. It starts at, and marks, the one the chosen
// simulation flies; choosing a simulation goes back to that simulation's configuration.
#include "editor/LiveAnalysis.h"

#include <QWidget>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSlider;
class QTableWidget;

namespace loft::ui {

class LiveFlight;

class StabilityPanel : public QWidget {
    Q_OBJECT
public:
    explicit StabilityPanel(LiveAnalysis* analysis, QWidget* parent = nullptr);

    QString marginText() const;
    QString massText() const;  // the full stack's mass, as shown
    QSlider* machSlider() const { return machSlider_; }
    double upperThreshold() const;
    void setUpperThreshold(double cal);
    // "ok", "low" or "high": which warning the margin shows.
    QString marginState() const { return state_; }
    // Each part's CN-alpha and CP (the build-up behind the totals).
    QTableWidget* componentTable() const { return parts_; }
    // A staged rocket's stacks (LiveAnalysis stacks: the full stack, then each upper stack after
    // each separation): stack, mass, CG, CP, margin; hidden for one stage.
    QTableWidget* stackTable() const { return stacks_; }
    // The motor configuration choice: one item per simulation of the design's list (item data:
    // its index); hidden for a design of one simulation.
    QComboBox* configurationBox() const { return configuration_; }
    // The named motor configuration choice: "as built" (item data "") and each of the design's
    // configurations (item data: its name); hidden for a design without any.
    QComboBox* namedConfigurationBox() const { return named_; }
    // "Apogee and speeds: the active simulation's flight", shown while the numbers above are for
    // another simulation or configuration than the one the live flight flies.
    QLabel* flightNote() const { return flightNote_; }
    QString stackText(int row, int column) const;
    void setLiveFlight(LiveFlight* live);
    // The live prediction's shown text: "apogee", "max_velocity", "rail_exit_velocity",
    // "optimum_delay" (as FlightSummaryView formats them).
    QString flightText(const QString& key) const;

private:
    void refresh();
    void refreshFlight();
    void refreshStacks();
    void refreshConfigurations();

    LiveAnalysis* analysis_;
    QLabel* mass_;
    QLabel* cg_;
    QLabel* cp_;
    QLabel* cna_;
    QLabel* margin_;
    QLabel* marginPercent_;
    QLabel* motor_;
    QComboBox* configuration_;
    QLabel* configurationLabel_;
    QComboBox* named_;
    QLabel* namedLabel_;
    QLabel* flightNote_;
    QLabel* machLabel_;
    QSlider* machSlider_;
    QDoubleSpinBox* upper_;
    QTableWidget* parts_;
    QTableWidget* stacks_;
    QString state_;
    LiveFlight* live_ = nullptr;
    QList<QPair<QString, QLabel*>> flight_;
};

} // namespace loft::ui
