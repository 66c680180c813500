#pragma once
// The app's reading of which inner tubes may hold a motor of their own (InnerTube::motor, the
// contract in model/InnerParts.h: a tube among a stage's own parts that is not that stage's motor
// mount, findMotorMount; not inside a pod or booster set), and how such a motor is named and when
// it lights. One home for both: the motor configurations dialog lists these tubes
// (motors/MotorConfigurationsDialog.h) and the part editor's motor section says why a tube cannot
// hold one (editor/TubeMotorEditor.h).
#include "model/InnerParts.h"
#include "model/MotorConfiguration.h"
#include "model/Rocket.h"

#include <QString>

#include <optional>
#include <string>

namespace loft::ui {

// Why `tube` cannot hold a motor of its own: it is its stage's motor mount (it burns the stage's
// motor), it sits in a pod or booster set (the set's motor is the set's), or it is in no stage;
// empty when it can.
QString whyNoOwnMotor(const InnerTube& tube);

// Whether the motor configurations dialog gives `tube` a row: it can hold a motor of its own and
// is flagged as a motor mount, or it holds one already (as built or in any configuration).
bool offersOwnMotor(const InnerTube& tube);

// A mount's motor as a row or label names it: the curve's designation for an exact curve without
// reference (an .ork's), the library id (without the "@source" that picks one of its curves),
// or a motor file's name; "empty" for none.
QString mountMotorText(const loft::MountMotor& m);

// When `m` lights in a stage, by its ignition rule (IgnitionEvent: Automatic is launch in the
// aft-most stage, the ejection of the stage below above it): "ignites at launch", "ignites 2 s
// after launch", "ignites 1 s after the burnout of the stage below", "never ignites".
QString ignitionText(const loft::MountMotor& m, bool aftMostStage);

// The tube's motor `now` with another one chosen from the library: its reference, no numbers
// (they described the previous motor) and no exact curve; the choice's ejection delay and
// plugging where it gives them; the ignition rule kept. One home for the part editor's Choose
// (editor/TubeMotorEditor.h) and the motor browser used on such a tube (motors/MotorBrowser.h).
loft::MountMotor withChosenMotor(loft::MountMotor now, const std::string& motorRef, std::optional<double> delay_s,
                                 std::optional<bool> plugged);

// Whether `c`'s stage is the rocket's aft-most (the one that lights at launch).
bool inAftMostStage(const Component& c);

} // namespace loft::ui
