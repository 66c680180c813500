#pragma once
// Which OpenRocket motor configurations an .ork export writes and which motor each mount holds
// in each (OrkWriter.cpp). Not part of the ork domain's API.
//
// OpenRocket keeps every motor, the aft-most stage's too, in the configuration; Loft keeps the
// aft-most flying stage's in each simulation (model/MotorConfiguration.h). So the export writes
//  - one configuration per Loft configuration and simulation motor flown with it (the
//    simulations that fly configuration X on the same motor share one, named X; another motor
//    with X gives "X (2)"), and one for each configuration no simulation flies (with the active
//    simulation's motor); a simulation of the design as built gets one of its own, unnamed (as
//    before configurations existed);
//  - in each, the aft-most flying stage's mount holds that simulation motor, every stage above
//    and every pod / booster set the motor it carries in the configuration (carriedMotor), with
//    its delay ("none" when plugged) and, for a stage, its ignition event and delay; every
//    inner tube of a flying stage its own motor (InnerTube::motor) with its ignition; the stages
//    and booster sets the configuration switches off are inactive. (Each part's separation and
//    deployment in it, where they differ from the part's own, OrkWriter.cpp writes from
//    `configuration`.)
// OpenRocket numbers stages (axial and booster sets) depth-first from the nose.
#include "model/Design.h"
#include "motor/Motor.h"
#include "util/InputError.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace loft {

// One Loft simulation as the export flies it: the configuration it names and its own motor
// (null: none), with its ejection charge.
struct OrkSimulationMotor {
    std::string configuration;
    const Motor* motor = nullptr;
    bool plugged = false;
    double delay_s = 0;
};

struct OrkPlannedMotor {
    std::string configId;
    Motor motor;
    std::optional<double> delay_s;     // nullopt: plugged ("none")
    std::string ignitionEvent = "automatic";
    double ignitionDelay_s = 0;
};

struct OrkPlannedConfiguration {
    std::string id;
    std::string name;                  // empty: no <name> (OpenRocket names it by its motors)
    std::string configuration;         // the Loft configuration it flies (empty: as built)
    std::vector<bool> stageActive;     // by OpenRocket stage number (axial and booster sets)
    bool anyMotor = false;
};

struct OrkConfigurationPlan {
    std::vector<OrkPlannedConfiguration> configurations;
    std::vector<std::size_t> ofSimulation;  // each simulation's configuration (index)
    std::map<const Component*, std::vector<OrkPlannedMotor>> mounts;  // by mount tube
    std::size_t stageCount = 0;        // OpenRocket stages (axial and booster sets)
};

// `simulations` in the design's list order (one entry for a design without a list); motor
// references that do not resolve are warned about and left out.
OrkConfigurationPlan planOrkConfigurations(const Design& d, const std::vector<OrkSimulationMotor>& simulations,
                                           std::size_t active, Warnings* warnings);

} // namespace loft
