#pragma once
// When each stage's motor ignites, burns out and fires its ejection charge, and when each stage
// separates, as flight times, from the stages' rules (model/Rocket.h: IgnitionEvent,
// SeparationEvent, their delays). Every rule names an event of a motor or of the launch, whose
// times follow from burn times and delays alone, so the whole plan is known before the flight
// (OpenRocket reaches the same times through its event queue; staging-notes.md).
//
// An event of a stage is seen by the stage above only while they are joined: a stage that
// separated at its burnout never fires the ejection charge the stage above waits for.
#include <cstddef>
#include <limits>
#include <vector>

namespace loft {

struct StageRules {
    int ignition = 0;            // IgnitionEvent
    double ignitionDelay_s = 0;
    int separation = 0;          // SeparationEvent (ignored for the uppermost stage)
    double separationDelay_s = 0;
    bool hasMotor = false;
    double burnTime_s = 0;       // scaled as flown
    bool hasEjection = false;    // a motor with an ejection charge
    double ejectionDelay_s = 0;
};

struct StageTimes {
    static constexpr double never = std::numeric_limits<double>::infinity();
    double ignition_s = never, burnout_s = never, ejection_s = never;
    double separation_s = never;  // from the stage above; never for the uppermost
};

// `stages` fore (index 0, the uppermost) to aft; the result in the same order.
std::vector<StageTimes> planStaging(const std::vector<StageRules>& stages);

// The times of one more motor of stage `j` (a mount beside the stage's, model/InnerParts.h
// InnerTube::motor), lit by `mount`'s ignition rule (its ignition, ignitionDelay_s, hasMotor,
// burnTime_s, hasEjection, ejectionDelay_s; its separation fields are ignored): stage j's times in
// planStaging of `stages` with stage j's motor replaced by this one, so that every rule is timed
// by the one plan. Its events light and separate nothing: the plan of `stages` stays the stages'.
StageTimes mountTimes(const std::vector<StageRules>& stages, std::size_t j, const StageRules& mount);

} // namespace loft
