#include "ConfigurationState.h"

#include "model/InnerParts.h"
#include "model/PodSet.h"

namespace loft::ui {

std::map<std::string, loft::MountMotor>* configurationMotorsOf(Component* c)
{
    if (!c)
        return nullptr;
    if (c->type() == ComponentType::Stage)
        return &static_cast<Stage*>(c)->configurationMotors;
    if (isInstanceSet(c->type()))
        return &static_cast<PodSet*>(c)->configurationMotors;
    if (c->type() == ComponentType::InnerTube)
        return &static_cast<InnerTube*>(c)->configurationMotors;
    return nullptr;
}

const std::map<std::string, loft::MountMotor>* configurationMotorsOf(const Component* c)
{
    return configurationMotorsOf(const_cast<Component*>(c));
}

std::map<std::string, loft::SeparationRule>* configurationSeparationsOf(Component* c)
{
    if (c && c->type() == ComponentType::Stage)
        return &static_cast<Stage*>(c)->configurationSeparations;
    if (c && c->type() == ComponentType::BoosterSet)
        return &static_cast<BoosterSet*>(c)->configurationSeparations;
    return nullptr;
}

std::map<std::string, loft::Deployment>* configurationDeploymentsOf(Component* c)
{
    auto* r = dynamic_cast<RecoveryDevice*>(c);
    return r ? &r->configurationDeployments : nullptr;
}

ConfigurationState ConfigurationState::of(const Design& d)
{
    ConfigurationState s;
    s.configurations = d.configurations;
    d.rocket->visit([&](const Component& c) {
        auto* part = const_cast<Component*>(&c);
        if (const auto* m = configurationMotorsOf(&c))
            s.mounts.emplace_back(pathOf(c), *m);
        if (const auto* r = configurationSeparationsOf(part))
            s.separations.emplace_back(pathOf(c), *r);
        if (const auto* r = configurationDeploymentsOf(part))
            s.deployments.emplace_back(pathOf(c), *r);
    });
    for (size_t i = 0; i < d.simulations.size(); ++i)
        s.simulations.push_back(static_cast<int>(i) == d.activeSimulation ? d.configuration
                                                                           : d.simulations[i].configuration);
    return s;
}

void ConfigurationState::applyTo(Design& d) const
{
    d.configurations = configurations;
    for (const auto& [path, motors] : mounts)
        if (auto* m = configurationMotorsOf(componentAt(*d.rocket, path)))
            *m = motors;
    for (const auto& [path, rules] : separations)
        if (auto* m = configurationSeparationsOf(componentAt(*d.rocket, path)))
            *m = rules;
    for (const auto& [path, rules] : deployments)
        if (auto* m = configurationDeploymentsOf(componentAt(*d.rocket, path)))
            *m = rules;
    for (size_t i = 0; i < simulations.size() && i < d.simulations.size(); ++i) {
        d.simulations[i].configuration = simulations[i];
        if (static_cast<int>(i) == d.activeSimulation)
            d.configuration = simulations[i];
    }
}

} // namespace loft::ui
