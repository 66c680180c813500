#pragma once
// The events that light a stage's motor and separate stages (OpenRocket's ignition and
// separation events), shared by the stages (model/Rocket.h) and the motor configurations
// (model/MotorConfiguration.h), and a stage's or booster set's separation rule in one motor
// configuration.

namespace loft {

// What lights a stage's motor. Automatic: at launch for the aft-most stage, at the ejection
// charge of the stage below for any other.
enum class IgnitionEvent { Automatic = 0, Launch, LowerBurnout, LowerEjection, Never };
// What separates a stage from the stage above it (each stage but the uppermost).
enum class SeparationEvent { Ejection = 0, Burnout, UpperIgnition, Launch, Never };

// How a stage or booster set separates in one named configuration (Stage /
// BoosterSet::configurationSeparations): overrides its own separation_event and separation_delay.
struct SeparationRule {
    SeparationEvent event = SeparationEvent::Ejection;
    double delay_s = 0;
    bool operator==(const SeparationRule& o) const { return event == o.event && delay_s == o.delay_s; }
    bool operator!=(const SeparationRule& o) const { return !(*this == o); }
};

} // namespace loft
