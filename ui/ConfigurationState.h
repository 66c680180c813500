#pragma once
// Every fact about a design's named motor configurations (model/MotorConfiguration.h) in one
// value, so that one undo command (commands/SetConfigurationsCommand.h) can take any edit of them
// back: the list (names and the stages each switches off), every mount's per-configuration
// motors (stages, pod / booster sets and inner tubes, by path), every part's per-configuration separation and
// deployment, and the configuration each simulation flies.
// An edit is made on a copy of the design with core's functions (renameConfiguration,
// removeConfiguration, ...) and its state captured from that copy: core stays the one home of
// what a rename or a removal reaches.
#include "ComponentPath.h"
#include "model/Design.h"
#include "model/RecoveryDevice.h"

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace loft::ui {

struct ConfigurationState {
    std::vector<MotorConfiguration> configurations;
    // Each stage's, pod/booster set's and inner tube's Stage/PodSet/InnerTube::configurationMotors,
    // by path.
    std::vector<std::pair<ComponentPath, std::map<std::string, loft::MountMotor>>> mounts;
    // Each stage's and booster set's separation rules and each recovery device's deployments
    // per configuration (configurationSeparations, configurationDeployments), by path.
    std::vector<std::pair<ComponentPath, std::map<std::string, loft::SeparationRule>>> separations;
    std::vector<std::pair<ComponentPath, std::map<std::string, loft::Deployment>>> deployments;
    // The configuration each simulation flies, by list index (the active one's is
    // Design::configuration, its list entry's copy is not read: Design.h).
    std::vector<std::string> simulations;

    static ConfigurationState of(const Design& d);
    // Writes it into `d`, whose tree and simulations list are the ones it was captured from
    // (the undo stack's order guarantees it); paths that no longer name a mount are skipped.
    void applyTo(Design& d) const;
};

// The per-configuration motors of a mount (a Stage, a pod/booster set, or an inner tube: its own
// motor beside its stage's, model/InnerParts.h); null for any other part.
std::map<std::string, loft::MountMotor>* configurationMotorsOf(Component* c);
const std::map<std::string, loft::MountMotor>* configurationMotorsOf(const Component* c);
// The per-configuration separation rules of a Stage or booster set; null for any other part.
std::map<std::string, loft::SeparationRule>* configurationSeparationsOf(Component* c);
// The per-configuration deployments of a recovery device; null for any other part.
std::map<std::string, loft::Deployment>* configurationDeploymentsOf(Component* c);

} // namespace loft::ui
