#include "model/MotorConfigurations.h"

#include "model/PodSet.h"
#include "util/InputError.h"

#include <algorithm>

namespace loft {

bool MotorConfiguration::isStageActive(const std::string& stageName) const
{
    return std::find(inactiveStages.begin(), inactiveStages.end(), stageName) == inactiveStages.end();
}

const MotorConfiguration* findConfiguration(const Design& d, const std::string& name)
{
    if (name.empty())
        return nullptr;
    for (const MotorConfiguration& c : d.configurations)
        if (c.name == name)
            return &c;
    return nullptr;
}

namespace {

// Every mount's entries, through one function: the stages and the pod / booster sets.
template <class F>
void forEachMount(Rocket& r, F&& f)
{
    r.visitMutable([&](Component& c) {
        if (c.type() == ComponentType::Stage)
            f(static_cast<Stage&>(c).configurationMotors);
        else if (isInstanceSet(c.type()))
            f(static_cast<PodSet&>(c).configurationMotors);
    });
}

void applyToStage(Stage& s, const MountMotor& m)
{
    s.motorRef = m.motorRef;
    s.motorSettings = m.motorSettings;
    s.motor = m.motor;
    PropertySet& p = s.mutableProps();
    p.set(Stage::MotorDelayP, m.ejectionDelay_s);
    p.set(Stage::MotorPluggedP, m.plugged ? 1.0 : 0.0);
    p.set(Stage::IgnitionEventP, static_cast<double>(static_cast<int>(m.ignitionEvent)));
    p.set(Stage::IgnitionDelayP, m.ignitionDelay_s);
}

void applyToSet(PodSet& s, const MountMotor& m)
{
    s.motorRef = m.motorRef;
    s.motorSettings = m.motorSettings;
    s.motor = m.motor;
    if (s.type() == ComponentType::BoosterSet) {
        PropertySet& p = s.mutableProps();
        p.set(BoosterSet::MotorDelayP, m.ejectionDelay_s);
        p.set(BoosterSet::MotorPluggedP, m.plugged ? 1.0 : 0.0);
    }
}

// The motor a mount holds as built (Stage and PodSet name it alike).
template <class Mount>
MountMotor ownMotor(const Mount& s)
{
    MountMotor m;
    m.motorRef = s.motorRef;
    m.motorSettings = s.motorSettings;
    m.motor = s.motor;
    return m;
}

} // namespace

MountMotor carriedMotor(const Stage& s, const std::string& name)
{
    const auto it = s.configurationMotors.find(name);
    if (!name.empty() && it != s.configurationMotors.end())
        return it->second;
    MountMotor m = ownMotor(s);
    m.ejectionDelay_s = s.prop(Stage::MotorDelayP);
    m.plugged = s.prop(Stage::MotorPluggedP) != 0;
    m.ignitionEvent = s.ignitionEvent();
    m.ignitionDelay_s = s.ignitionDelay_s();
    return m;
}

MountMotor carriedMotor(const PodSet& s, const std::string& name)
{
    const auto it = s.configurationMotors.find(name);
    if (!name.empty() && it != s.configurationMotors.end())
        return it->second;
    MountMotor m = ownMotor(s);
    if (s.type() == ComponentType::BoosterSet) {
        m.ejectionDelay_s = s.prop(BoosterSet::MotorDelayP);
        m.plugged = s.prop(BoosterSet::MotorPluggedP) != 0;
    }
    return m;
}

Design configuredDesign(const Design& d)
{
    if (d.configuration.empty())
        return d;
    const MotorConfiguration* config = findConfiguration(d, d.configuration);
    if (!config)
        throw InputError({d.sourcePath, 0, "configuration"},
                         "no motor configuration named '" + d.configuration + "' in the design");
    Design out(d);
    Rocket& r = *out.rocket;
    // Switched-off stages go first, so that what remains is the rocket that flies.
    for (size_t i = r.children().size(); i-- > 0;) {
        const Component& c = *r.children()[i];
        if (c.type() == ComponentType::Stage && !config->isStageActive(c.name()))
            r.takeChild(i);
    }
    if (r.children().empty())
        throw InputError({d.sourcePath, 0, "configuration"},
                         "motor configuration '" + d.configuration + "' switches off every stage");
    const std::string& name = d.configuration;
    r.visitMutable([&](Component& c) {
        if (c.type() == ComponentType::Stage) {
            auto& s = static_cast<Stage&>(c);
            const auto it = s.configurationMotors.find(name);
            if (it != s.configurationMotors.end())
                applyToStage(s, it->second);
        } else if (isInstanceSet(c.type())) {
            auto& s = static_cast<PodSet&>(c);
            const auto it = s.configurationMotors.find(name);
            if (it != s.configurationMotors.end())
                applyToSet(s, it->second);
        }
    });
    forEachMount(r, [](std::map<std::string, MountMotor>& m) { m.clear(); });
    out.configuration.clear();
    return out;
}

bool renameConfiguration(Design& d, const std::string& from, const std::string& to)
{
    auto it = std::find_if(d.configurations.begin(), d.configurations.end(),
                           [&](const MotorConfiguration& c) { return c.name == from; });
    if (it == d.configurations.end() || to.empty() || findConfiguration(d, to))
        return false;
    it->name = to;
    forEachMount(*d.rocket, [&](std::map<std::string, MountMotor>& m) {
        auto node = m.extract(from);
        if (!node.empty()) {
            node.key() = to;
            m.insert(std::move(node));
        }
    });
    if (d.configuration == from)
        d.configuration = to;
    for (SimulationCase& c : d.simulations)
        if (c.configuration == from)
            c.configuration = to;
    return true;
}

void renameStage(Design& d, Stage& s, const std::string& name)
{
    for (MotorConfiguration& c : d.configurations)
        std::replace(c.inactiveStages.begin(), c.inactiveStages.end(), s.name(), name);
    s.setName(name);
}

bool removeConfiguration(Design& d, const std::string& name)
{
    auto it = std::find_if(d.configurations.begin(), d.configurations.end(),
                           [&](const MotorConfiguration& c) { return c.name == name; });
    if (it == d.configurations.end())
        return false;
    d.configurations.erase(it);
    forEachMount(*d.rocket, [&](std::map<std::string, MountMotor>& m) { m.erase(name); });
    if (d.configuration == name)
        d.configuration.clear();
    for (SimulationCase& c : d.simulations)
        if (c.configuration == name)
            c.configuration.clear();
    return true;
}

} // namespace loft
