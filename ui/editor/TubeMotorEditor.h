#pragma once
// Below an inner tube's form: the motor the tube holds of its own, beside its stage's mount
// (InnerTube::motor; the contract in model/InnerParts.h, the app's reading in
// motors/TubeMotors.h). Says "Motor: I211W (ignites 2 s after launch)" or "No motor of its own",
// or why the tube cannot hold one (it is its stage's mount and burns the stage's motor; it sits in
// a pod or booster set). "Choose motor..." picks one from the motor library filtered to the tube's
// bore (MotorBrowser, choosing only), "Remove motor" empties the tube; its ignition event and
// delay (the stage's choices and ranges, as the .loft writes them) and its ejection delay and
// plugging are edited below. Every edit is one undo step (SetTubeMotorCommand). The motor in a
// named configuration is the motor configurations dialog's (MotorConfigurationsDialog).
#include "DesignDocument.h"
#include "motors/MotorBrowser.h"

#include <QWidget>

#include <functional>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace loft::ui {

class TubeMotorEditor : public QWidget {
    Q_OBJECT
public:
    TubeMotorEditor(DesignDocument* doc, const ComponentPath& tube, QWidget* parent = nullptr);

    // For tests: the label, the buttons and the edits of the motor's numbers.
    QLabel* motorLabel() const { return motor_; }
    QPushButton* chooseButton() const { return choose_; }
    QPushButton* removeButton() const { return remove_; }
    QComboBox* ignitionEvent() const { return ignition_; }
    QDoubleSpinBox* ignitionDelay() const { return ignitionDelay_; }
    QDoubleSpinBox* ejectionDelay() const { return ejectionDelay_; }
    QCheckBox* pluggedBox() const { return plugged_; }

    // The edits, each one undo step; false (no step) when the tube cannot hold a motor of its own,
    // holds none (for the numbers), or the value is already the tube's or out of its range.
    // A chosen motor starts from its own file (no numbers of the previous one) and keeps the
    // previous motor's ignition rule, and its delay unless the choice gives one.
    bool assign(const MotorBrowser::Choice& choice);
    bool removeMotor();
    bool setIgnition(int ignitionEvent, double delay_s);  // IgnitionEvent as int
    bool setEjectionDelay(double delay_s);
    bool setPlugged(bool plugged);

private:
    void refresh();
    void choose();
    // Pushes the tube's motor changed by `change` as one step named `text` (the tube's name its
    // last placeholder); false when the tube cannot take it or nothing changes.
    bool change(const QString& text, const std::function<void(loft::MountMotor&)>& edit, bool needsMotor = true);

    DesignDocument* doc_;
    ComponentPath tube_;
    QLabel* motor_;
    QPushButton* choose_;
    QPushButton* remove_;
    QComboBox* ignition_;
    QDoubleSpinBox* ignitionDelay_;
    QDoubleSpinBox* ejectionDelay_;
    QCheckBox* plugged_;
};

} // namespace loft::ui
