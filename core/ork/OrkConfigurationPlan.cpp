// The motor configurations an .ork export writes (OrkConfigurationPlan.h).
#include "ork/OrkConfigurationPlan.h"

#include "model/Assembly.h"
#include "model/MotorConfigurations.h"
#include "model/PodSet.h"
#include "motor/ResolveMotor.h"

#include <cstdio>

namespace loft {

namespace {

// OpenRocket reads configuration ids as UUIDs: numbered from 1.
std::string configurationId(std::size_t k)
{
    char buf[48];
    std::snprintf(buf, sizeof buf, "6c6f6674-0000-4000-8000-%012zu", k + 1);
    return buf;
}

const char* ignitionText(IgnitionEvent e)
{
    switch (e) {
    case IgnitionEvent::Launch: return "launch";
    case IgnitionEvent::LowerBurnout: return "burnout";
    case IgnitionEvent::LowerEjection: return "ejection";
    case IgnitionEvent::Never: return "never";
    case IgnitionEvent::Automatic: break;
    }
    return "automatic";
}

// What the plan needs to hold per configuration before mounts are filled.
struct Group {
    std::string key;                   // configuration + motor; unique per simulation as built
    std::string configuration;         // the Loft configuration (empty: as built)
    OrkSimulationMotor motor;
};

std::string motorKey(const OrkSimulationMotor& s)
{
    if (!s.motor)
        return "none";
    char buf[64];
    std::snprintf(buf, sizeof buf, "|%d|%.17g", s.plugged ? 1 : 0, s.delay_s);
    return s.motor->id() + "|" + s.motor->digest + "|" + s.motor->designation + buf;
}

} // namespace

OrkConfigurationPlan planOrkConfigurations(const Design& d, const std::vector<OrkSimulationMotor>& simulations,
                                           std::size_t active, Warnings* warnings)
{
    OrkConfigurationPlan plan;
    auto warn = [&](const std::string& message) {
        if (warnings)
            warnings->push_back({{d.sourcePath, 0, "motor"}, message});
    };
    const Rocket& rocket = *d.rocket;
    // OpenRocket's stage numbers: axial stages and booster sets, depth-first from the nose.
    std::map<const Component*, std::size_t> number;
    rocket.visit([&](const Component& c) {
        if (c.type() == ComponentType::Stage || c.type() == ComponentType::BoosterSet)
            number[&c] = plan.stageCount++;
    });

    std::vector<Group> groups;
    for (std::size_t i = 0; i < simulations.size(); ++i) {
        const OrkSimulationMotor& s = simulations[i];
        const std::string key = s.configuration.empty() ? "as built " + std::to_string(i)
                                                        : s.configuration + "\n" + motorKey(s);
        std::size_t g = 0;
        while (g < groups.size() && groups[g].key != key)
            ++g;
        if (g == groups.size())
            groups.push_back({key, s.configuration, s});
        plan.ofSimulation.push_back(g);
    }
    for (const MotorConfiguration& c : d.configurations) {
        bool flown = false;
        for (const Group& g : groups)
            flown |= g.configuration == c.name;
        if (!flown) {
            OrkSimulationMotor m = active < simulations.size() ? simulations[active] : OrkSimulationMotor{};
            m.configuration = c.name;
            groups.push_back({c.name, c.name, m});
        }
    }

    std::vector<const Stage*> stages;
    for (const auto& c : rocket.children())
        if (c->type() == ComponentType::Stage)
            stages.push_back(static_cast<const Stage*>(c.get()));
    std::vector<const PodSet*> sets;
    rocket.visit([&](const Component& c) {
        if (isInstanceSet(c.type()))
            sets.push_back(static_cast<const PodSet*>(&c));
    });
    std::map<std::string, int> nameUses;
    for (std::size_t k = 0; k < groups.size(); ++k) {
        const Group& g = groups[k];
        OrkPlannedConfiguration pc;
        pc.id = configurationId(k);
        if (!g.configuration.empty()) {
            const int n = ++nameUses[g.configuration];
            pc.name = n == 1 ? g.configuration : g.configuration + " (" + std::to_string(n) + ")";
        }
        pc.configuration = g.configuration;
        pc.stageActive.assign(plan.stageCount, true);
        const MotorConfiguration* config = findConfiguration(d, g.configuration);
        for (const PodSet* set : sets)
            if (config && set->type() == ComponentType::BoosterSet && !config->isStageActive(set->name()))
                pc.stageActive[number[set]] = false;
        std::size_t aftMost = stages.size();  // the aft-most stage that flies
        for (std::size_t i = 0; i < stages.size(); ++i) {
            const bool flies = !config || config->isStageActive(stages[i]->name());
            pc.stageActive[number[stages[i]]] = flies;
            if (flies)
                aftMost = i;
        }
        auto place = [&](const Component& holder, const Component* tube, OrkPlannedMotor m) {
            if (!tube) {
                warn("'" + holder.name() + "' has no tube to hold its motor " + m.motor.id() + "; it is left out");
                return;
            }
            m.configId = pc.id;
            plan.mounts[tube].push_back(std::move(m));
            pc.anyMotor = true;
        };
        auto carried = [&](const Component& holder, const MountMotor& mm) -> std::optional<Motor> {
            if (mm.motor)
                return *mm.motor;
            if (mm.motorRef.empty())
                return std::nullopt;
            try {
                return resolveMotorReference(mm.motorRef, d.sourcePath);
            } catch (const InputError& e) {
                warn("'" + holder.name() + "': its motor is left out: " + e.what());
                return std::nullopt;
            }
        };
        for (std::size_t i = 0; i <= aftMost && i < stages.size(); ++i) {
            const Stage& s = *stages[i];
            const Component* tube = findMotorMount(s).tube;
            if (i == aftMost) {
                if (g.motor.motor)
                    place(s, tube, {"", *g.motor.motor, g.motor.plugged ? std::nullopt : std::optional<double>(g.motor.delay_s),
                                    "automatic", 0});
                continue;
            }
            const MountMotor mm = carriedMotor(s, g.configuration);
            if (const auto motor = carried(s, mm))
                place(s, tube, {"", *motor, mm.plugged ? std::nullopt : std::optional<double>(mm.ejectionDelay_s),
                                ignitionText(mm.ignitionEvent), mm.ignitionDelay_s});
        }
        // The mounts beside each flying stage's (InnerTube::motor), each its own motor.
        for (std::size_t i = 0; i < stages.size(); ++i) {
            if (config && !config->isStageActive(stages[i]->name()))
                continue;
            visitOwnParts(*stages[i], [&](const Component& c) {
                if (c.type() != ComponentType::InnerTube)
                    return;
                const MountMotor mm = carriedMotor(static_cast<const InnerTube&>(c), g.configuration);
                if (const auto motor = carried(c, mm))
                    place(c, &c, {"", *motor, mm.plugged ? std::nullopt : std::optional<double>(mm.ejectionDelay_s),
                                  ignitionText(mm.ignitionEvent), mm.ignitionDelay_s});
            });
        }
        for (const PodSet* set : sets) {
            const MountMotor mm = carriedMotor(*set, g.configuration);
            // A pod's motor has no charge of its own in Loft; a booster's has.
            const bool booster = set->type() == ComponentType::BoosterSet;
            if (const auto motor = carried(*set, mm))
                place(*set, findMotorMount(*set).tube,
                      {"", *motor, !booster || mm.plugged ? std::nullopt : std::optional<double>(mm.ejectionDelay_s),
                       "automatic", 0});
        }
        plan.configurations.push_back(std::move(pc));
    }
    return plan;
}

} // namespace loft
