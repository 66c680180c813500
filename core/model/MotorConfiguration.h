#pragma once
// Named motor configurations (OpenRocket's flight configurations): which motor each mount holds,
// how each stage and booster set separates, how each recovery device deploys, and which stages and
// booster sets fly. A design lists its configurations by name (Design::configurations); each
// mount (a stage above the aft-most, a pod or booster set, an inner tube beside its stage's mount)
// may hold, per configuration name, the motor it carries in that configuration
// (Stage::configurationMotors, PodSet::configurationMotors, InnerTube::configurationMotors); each
// stage and booster set its separation rule
// (configurationSeparations: SeparationRule, model/StagingEvents.h); each recovery device its
// deployment (RecoveryDevice::configurationDeployments: Deployment). The entries live on the
// part, so renaming a part needs nothing. A part without an entry for a configuration keeps its
// own properties (Stage::motorRef ..., separation_event ..., deploy_event ...), as in the design
// "as built". A simulation
// (SimulationCase::configuration; the active one's is Design::configuration) flies one
// configuration, or the design as built when it names none. model/MotorConfigurations.h applies
// one; docs/design-format.md ("Motor configurations") is the file form.
//
// The simulation's own motor (Design::motorRef, motorSettings, motor_delay, motor_plugged) is
// always the motor of the aft-most stage that flies: a configuration that switches off the aft
// stages makes the next one up the aft-most, and the simulation's motor burns there.
#include "model/MotorSettings.h"
#include "model/StagingEvents.h"

#include <memory>
#include <string>
#include <vector>

namespace loft {

class Motor;

// One mount's motor in one configuration.
struct MountMotor {
    std::string motorRef;                 // as Design::motorRef; empty: the mount is empty
    MotorSettings motorSettings;          // the design's numbers for it (MotorSettings.h)
    std::shared_ptr<const Motor> motor;   // exact curve (.ork digest match); not written to .loft
    double ejectionDelay_s = 0;           // burnout to ejection charge (Stage/BoosterSet motor_delay)
    bool plugged = false;                 // no ejection charge (motor_plugged)
    // What lights it (stages above the aft-most; Stage ignition_event / ignition_delay).
    IgnitionEvent ignitionEvent = IgnitionEvent::Automatic;
    double ignitionDelay_s = 0;

    bool empty() const { return motorRef.empty() && !motor; }
};

// A named configuration: its name (unique in the design, not empty) and the stages and booster
// sets that do not fly in it (by Stage or BoosterSet name; every other one flies; a switched-off
// booster set is left out with everything in it, as OpenRocket skips an inactive stage's mass
// and aerodynamics, ../shared/docs/staging-notes.md "Aerodynamics and mass of assemblies"; its
// parallel stage is a stage there). The motors and rules are in the parts.
struct MotorConfiguration {
    std::string name;
    std::vector<std::string> inactiveStages;
    bool isStageActive(const std::string& stageName) const;
};

} // namespace loft
