#include "ConfigurationState.h"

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
    return nullptr;
}

const std::map<std::string, loft::MountMotor>* configurationMotorsOf(const Component* c)
{
    return configurationMotorsOf(const_cast<Component*>(c));
}

ConfigurationState ConfigurationState::of(const Design& d)
{
    ConfigurationState s;
    s.configurations = d.configurations;
    d.rocket->visit([&](const Component& c) {
        if (const auto* m = configurationMotorsOf(&c))
            s.mounts.emplace_back(pathOf(c), *m);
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
    for (size_t i = 0; i < simulations.size() && i < d.simulations.size(); ++i) {
        d.simulations[i].configuration = simulations[i];
        if (static_cast<int>(i) == d.activeSimulation)
            d.configuration = simulations[i];
    }
}

} // namespace loft::ui
