#include "model/MotorConfigurations.h"

#include "model/InnerParts.h"
#include "model/PodSet.h"
#include "model/RecoveryDevice.h"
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

// Every part's configuration entries, through one function: f(part, entries) for the motors of
// the stages and pod / booster sets, the separation rules of the stages and booster sets, and the
// deployments of the recovery devices (each a std::map by configuration name).
template <class F>
void forEachEntries(Rocket& r, F&& f)
{
    r.visitMutable([&](Component& c) {
        if (c.type() == ComponentType::Stage) {
            auto& s = static_cast<Stage&>(c);
            f(c, s.configurationMotors);
            f(c, s.configurationSeparations);
        } else if (isInstanceSet(c.type())) {
            f(c, static_cast<PodSet&>(c).configurationMotors);
            if (c.type() == ComponentType::BoosterSet)
                f(c, static_cast<BoosterSet&>(c).configurationSeparations);
        } else if (c.type() == ComponentType::InnerTube) {
            f(c, static_cast<InnerTube&>(c).configurationMotors);
        } else if (auto* d = dynamic_cast<RecoveryDevice*>(&c)) {
            f(c, d->configurationDeployments);
        }
    });
}

// Puts one entry in place on the part that holds it (forEachEntries names the part).
void apply(Component& c, const MountMotor& m)
{
    PropertySet& p = c.mutableProps();
    if (c.type() == ComponentType::Stage) {
        auto& s = static_cast<Stage&>(c);
        s.motorRef = m.motorRef;
        s.motorSettings = m.motorSettings;
        s.motor = m.motor;
        p.set(Stage::MotorDelayP, m.ejectionDelay_s);
        p.set(Stage::MotorPluggedP, m.plugged ? 1.0 : 0.0);
        p.set(Stage::IgnitionEventP, static_cast<double>(static_cast<int>(m.ignitionEvent)));
        p.set(Stage::IgnitionDelayP, m.ignitionDelay_s);
        return;
    }
    if (c.type() == ComponentType::InnerTube) {
        static_cast<InnerTube&>(c).motor = m;
        return;
    }
    auto& s = static_cast<PodSet&>(c);
    s.motorRef = m.motorRef;
    s.motorSettings = m.motorSettings;
    s.motor = m.motor;
    if (s.type() == ComponentType::BoosterSet) {
        p.set(BoosterSet::MotorDelayP, m.ejectionDelay_s);
        p.set(BoosterSet::MotorPluggedP, m.plugged ? 1.0 : 0.0);
    }
}

void apply(Component& c, const SeparationRule& r)
{
    const bool stage = c.type() == ComponentType::Stage;
    PropertySet& p = c.mutableProps();
    p.set(stage ? int(Stage::SeparationEventP) : int(BoosterSet::SeparationEventP),
          static_cast<double>(static_cast<int>(r.event)));
    p.set(stage ? int(Stage::SeparationDelayP) : int(BoosterSet::SeparationDelayP), r.delay_s);
}

void apply(Component& c, const Deployment& d)
{
    PropertySet& p = c.mutableProps();
    p.set(RecoveryDevice::DeployEventP, static_cast<double>(static_cast<int>(d.event)));
    p.set(RecoveryDevice::DeployAltitude, d.altitude_m);
    p.set(RecoveryDevice::DeployDelay, d.delay_s);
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

// The entry of `entries` for configuration `name`, if it holds one (never for as built).
template <class T>
const T* entryFor(const std::map<std::string, T>& entries, const std::string& name)
{
    const auto it = entries.find(name);
    return name.empty() || it == entries.end() ? nullptr : &it->second;
}

// Removes every booster set the configuration switches off, with everything in it.
void removeSwitchedOffSets(Rocket& r, const MotorConfiguration& config)
{
    std::vector<Component*> off;
    r.visitMutable([&](Component& c) {
        if (c.type() == ComponentType::BoosterSet && !config.isStageActive(c.name()))
            off.push_back(&c);
    });
    // Inner ones first (visiting order is parents first), so that no pointer outlives its part.
    for (size_t i = off.size(); i-- > 0;)
        off[i]->parent()->takeChild(static_cast<size_t>(off[i]->indexInParent()));
}

} // namespace

MountMotor carriedMotor(const Stage& s, const std::string& name)
{
    if (const MountMotor* e = entryFor(s.configurationMotors, name))
        return *e;
    MountMotor m = ownMotor(s);
    m.ejectionDelay_s = s.prop(Stage::MotorDelayP);
    m.plugged = s.prop(Stage::MotorPluggedP) != 0;
    m.ignitionEvent = s.ignitionEvent();
    m.ignitionDelay_s = s.ignitionDelay_s();
    return m;
}

MountMotor carriedMotor(const PodSet& s, const std::string& name)
{
    if (const MountMotor* e = entryFor(s.configurationMotors, name))
        return *e;
    MountMotor m = ownMotor(s);
    if (s.type() == ComponentType::BoosterSet) {
        m.ejectionDelay_s = s.prop(BoosterSet::MotorDelayP);
        m.plugged = s.prop(BoosterSet::MotorPluggedP) != 0;
    }
    return m;
}

MountMotor carriedMotor(const InnerTube& t, const std::string& name)
{
    if (const MountMotor* e = entryFor(t.configurationMotors, name))
        return *e;
    return t.motor;
}

SeparationRule separationRule(const Stage& s, const std::string& name)
{
    if (const SeparationRule* e = entryFor(s.configurationSeparations, name))
        return *e;
    return {s.separationEvent(), s.separationDelay_s()};
}

SeparationRule separationRule(const BoosterSet& s, const std::string& name)
{
    if (const SeparationRule* e = entryFor(s.configurationSeparations, name))
        return *e;
    return {static_cast<SeparationEvent>(s.separationEvent()), s.separationDelay_s()};
}

Deployment deploymentOf(const RecoveryDevice& r, const std::string& name)
{
    if (const Deployment* e = entryFor(r.configurationDeployments, name))
        return *e;
    return {r.deployEvent(), r.deployAltitude_m(), r.deployDelay_s()};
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
    // Switched-off stages and booster sets go first, so that what remains is the rocket that flies.
    for (size_t i = r.children().size(); i-- > 0;) {
        const Component& c = *r.children()[i];
        if (c.type() == ComponentType::Stage && !config->isStageActive(c.name()))
            r.takeChild(i);
    }
    if (r.children().empty())
        throw InputError({d.sourcePath, 0, "configuration"},
                         "motor configuration '" + d.configuration + "' switches off every stage");
    removeSwitchedOffSets(r, *config);
    const std::string& name = d.configuration;
    forEachEntries(r, [&](Component& c, auto& entries) {
        const auto it = entries.find(name);
        if (it != entries.end())
            apply(c, it->second);
        entries.clear();
    });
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
    forEachEntries(*d.rocket, [&](Component&, auto& m) {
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

void renameStage(Design& d, Component& s, const std::string& name)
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
    forEachEntries(*d.rocket, [&](Component&, auto& m) { m.erase(name); });
    if (d.configuration == name)
        d.configuration.clear();
    for (SimulationCase& c : d.simulations)
        if (c.configuration == name)
            c.configuration.clear();
    return true;
}

} // namespace loft
