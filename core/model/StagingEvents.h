#pragma once
// The events that light a stage's motor and separate stages (OpenRocket's ignition and
// separation events), shared by the stages (model/Rocket.h) and the motor configurations
// (model/MotorConfiguration.h).

namespace loft {

// What lights a stage's motor. Automatic: at launch for the aft-most stage, at the ejection
// charge of the stage below for any other.
enum class IgnitionEvent { Automatic = 0, Launch, LowerBurnout, LowerEjection, Never };
// What separates a stage from the stage above it (each stage but the uppermost).
enum class SeparationEvent { Ejection = 0, Burnout, UpperIgnition, Launch, Never };

} // namespace loft
