// readOrkFile (OrkFile.h): the whole .ork design, every motor configuration and every stored
// simulation, built from the single-configuration flights of OrkFile.cpp.
//
// How: the rocket is built once with every stage and booster set (the selected simulation's
// configuration's motors and rules in its parts: the design as built); each configuration is
// built the same way, everything in, and
//  - each of its mounts' motors (the stages above the aft-most, the pod and booster sets: the
//    same tree positions in both builds, since only stage activity changes the tree's shape)
//    becomes that mount's MountMotor;
//  - each stage's and booster set's separation rule (<separationconfiguration>) and each
//    recovery device's deployment (<deploymentconfiguration>; "never" and a plugged ejection
//    charge are DeployEvent::Never, so every build holds the same devices) that differs from
//    the as-built one becomes the part's entry for the configuration (only where it differs:
//    the as-built rules are the selected configuration's, which so needs none);
//  - the stages and booster sets it switches off are its inactive stages, by name (made unique
//    across both, as the configurations name them).
// Each simulation's own motor is readOrkFlight's for it, the first motor its aft-most flying
// stage lights (OrkFile.cpp assembleMotors); each inner tube that holds a motor of its own in
// some configuration (assignMountMotors) gets an entry for every configuration.
//
// What a configuration changes in OpenRocket beyond these is the selected simulation's in every
// case: the import's per-flight substitutes (a motor Loft carries but does not fire, as mass; a
// cluster folded into one tube).
#include "model/MotorConfigurations.h"
#include "model/PodSet.h"
#include "model/RecoveryDevice.h"
#include "model/Simulations.h"
#include "motor/MotorLibrary.h"
#include "ork/OrkFlightBuilder.h"

#include <algorithm>
#include <map>

namespace loft {

namespace {

StoredFlightResults storedResults(const OrkStoredSimulation& s)
{
    StoredFlightResults r;
    if (!s.hasFlightData)
        return r;
    r.apogee_m = s.maxAltitude_m;
    r.maxVelocity_mps = s.maxVelocity_mps;
    r.timeToApogee_s = s.timeToApogee_s;
    r.optimumDelay_s = s.optimumDelay_s;
    r.groundHitVelocity_mps = s.groundHitVelocity_mps;
    r.flightTime_s = s.flightTime_s;
    return r;
}

std::vector<Stage*> stagesOf(Rocket& r)
{
    std::vector<Stage*> out;
    for (const auto& c : r.children())
        if (c->type() == ComponentType::Stage)
            out.push_back(static_cast<Stage*>(c.get()));
    return out;
}

// The parts of `r` of the kind T (and `is`), in visiting order.
template <class T>
std::vector<T*> partsOf(Rocket& r, bool (*is)(const Component&))
{
    std::vector<T*> out;
    r.visitMutable([&](Component& c) {
        if (is(c))
            out.push_back(static_cast<T*>(&c));
    });
    return out;
}

bool isSet(const Component& c) { return isInstanceSet(c.type()); }
bool isInnerTube(const Component& c) { return c.type() == ComponentType::InnerTube; }
bool isBoosterSet(const Component& c) { return c.type() == ComponentType::BoosterSet; }
bool isRecovery(const Component& c) { return dynamic_cast<const RecoveryDevice*>(&c) != nullptr; }

std::vector<PodSet*> setsOf(Rocket& r) { return partsOf<PodSet>(r, isSet); }

// Stage and booster set names are how a configuration names the ones it switches off: made
// unique across both.
void uniqueStageNames(Rocket& r)
{
    std::vector<Component*> named;
    for (Stage* s : stagesOf(r))
        named.push_back(s);
    for (BoosterSet* b : partsOf<BoosterSet>(r, isBoosterSet))
        named.push_back(b);
    std::map<std::string, int> count;
    for (Component* s : named) {
        const std::string base = s->name();
        std::string name = base;
        for (int k = 2; count.count(name); ++k)
            name = base + " (" + std::to_string(k) + ")";
        count[name] = 1;
        s->setName(name);
    }
}

// Part `whole`'s entry for configuration `name` when the same part built for it (`config`)
// has another rule than the as-built one.
template <class Part, class Rule, class Get>
void keepIfOther(Part& whole, const Part& config, const std::string& name,
                 std::map<std::string, Rule>& entries, Get get)
{
    const Rule r = get(config, std::string());
    if (r != get(whole, std::string()))
        entries[name] = r;
}

// The selected flight's warnings about its motor reference (a .loft names the motor by it).
void warnMotorReference(const std::string& path, const OrkFlight& f, Warnings* warnings)
{
    if (!warnings || !f.motor || !f.libraryMotor)
        return;
    const std::string& ref = f.design.motorRef;
    if (f.burnCount > 1 || f.motor->designation != f.libraryMotor->designation)
        warnings->push_back({{path, 0, "motor"}, "the configuration burns " + f.motor->designation
                                                     + "; the design's motor is only " + ref});
    const Motor* resolved = MotorLibrary::bundled().find(ref);
    if (resolved && resolved != f.libraryMotor)
        warnings->push_back({{path, 0, "motor"},
                             "motor '" + ref + "' resolves to another curve of that designation than "
                             "the one OpenRocket's digest names (" + f.libraryMotor->digest.substr(0, 8) + ")"});
}

} // namespace

Design readOrkFile(const std::string& path, Warnings* warnings, const std::string& simulation)
{
    // The selected simulation's flight, read once with warnings: every problem of the file is
    // listed there; the other builds repeat them and are read silently.
    OrkFlight selected = buildOrkFlight(path, {simulation, std::nullopt, false}, warnings);
    warnMotorReference(path, selected, warnings);
    OrkFlight whole = buildOrkFlight(path, {simulation, selected.configId, true}, nullptr);
    Design d = std::move(whole.design);
    Rocket& rocket = *d.rocket;
    uniqueStageNames(rocket);
    // The design's own settings are the selected simulation's.
    d.motorRef = selected.design.motorRef;
    d.motorSettings = selected.design.motorSettings;
    d.motor = selected.motor ? std::make_shared<const Motor>(*selected.motor) : nullptr;
    d.conditions = selected.design.conditions;
    d.options = selected.design.options;

    const std::vector<Stage*> stages = stagesOf(rocket);
    const std::vector<PodSet*> sets = setsOf(rocket);
    const std::vector<BoosterSet*> boosters = partsOf<BoosterSet>(rocket, isBoosterSet);
    const std::vector<RecoveryDevice*> devices = partsOf<RecoveryDevice>(rocket, isRecovery);
    const std::vector<InnerTube*> tubes = partsOf<InnerTube>(rocket, isInnerTube);
    // Each inner tube's own motor per configuration (a mount beside the stage's: OrkFile.cpp
    // assignMountMotors), kept as entries only for the tubes that hold one in some configuration
    // (a design without keeps its bytes).
    std::vector<std::map<std::string, MountMotor>> tubeMotors(tubes.size());
    std::map<std::string, std::string> nameOfId;
    for (const OrkConfigurationEntry& e : listOrkConfigurations(path)) {
        nameOfId[e.config.id] = e.shownName;
        MotorConfiguration mc;
        mc.name = e.shownName;
        for (std::size_t i = 0; i < stages.size() && i < whole.stageNumbers.size(); ++i)
            if (!e.config.isStageActive(whole.stageNumbers[i]))
                mc.inactiveStages.push_back(stages[i]->name());
        // A switched-off booster set (OpenRocket leaves it out of the flight as readOrkFlight
        // does; configuredDesign removes it).
        for (std::size_t i = 0; i < boosters.size() && i < whole.boosterSetNumbers.size(); ++i)
            if (!e.config.isStageActive(whole.boosterSetNumbers[i]))
                mc.inactiveStages.push_back(boosters[i]->name());
        d.configurations.push_back(mc);
        OrkFlight c = buildOrkFlight(path, {simulation, e.config.id, true}, nullptr);
        Rocket& cr = *c.design.rocket;
        const std::vector<Stage*> cStages = stagesOf(cr);
        const std::vector<PodSet*> cSets = setsOf(cr);
        const std::vector<BoosterSet*> cBoosters = partsOf<BoosterSet>(cr, isBoosterSet);
        const std::vector<RecoveryDevice*> cDevices = partsOf<RecoveryDevice>(cr, isRecovery);
        const std::vector<InnerTube*> cTubes = partsOf<InnerTube>(cr, isInnerTube);
        if (cStages.size() != stages.size() || cSets.size() != sets.size() || cBoosters.size() != boosters.size()
            || cDevices.size() != devices.size() || cTubes.size() != tubes.size())
            continue;  // cannot happen: stage activity is the only thing that shapes the tree
        for (std::size_t i = 0; i < tubes.size(); ++i)
            tubeMotors[i][mc.name] = carriedMotor(*cTubes[i], {});
        // The aft-most stage's motor is each simulation's own.
        for (std::size_t i = 0; i + 1 < stages.size(); ++i)
            stages[i]->configurationMotors[mc.name] = carriedMotor(*cStages[i], {});
        for (std::size_t i = 0; i < sets.size(); ++i)
            sets[i]->configurationMotors[mc.name] = carriedMotor(*cSets[i], {});
        auto stageRule = [](const Stage& s, const std::string& n) { return separationRule(s, n); };
        auto boosterRule = [](const BoosterSet& s, const std::string& n) { return separationRule(s, n); };
        for (std::size_t i = 0; i < stages.size(); ++i)
            keepIfOther(*stages[i], *cStages[i], mc.name, stages[i]->configurationSeparations, stageRule);
        for (std::size_t i = 0; i < boosters.size(); ++i)
            keepIfOther(*boosters[i], *cBoosters[i], mc.name, boosters[i]->configurationSeparations, boosterRule);
        for (std::size_t i = 0; i < devices.size(); ++i)
            keepIfOther(*devices[i], *cDevices[i], mc.name, devices[i]->configurationDeployments, deploymentOf);
    }
    for (std::size_t i = 0; i < tubes.size(); ++i) {
        const bool any = tubes[i]->hasOwnMotor()
                         || std::any_of(tubeMotors[i].begin(), tubeMotors[i].end(),
                                        [](const auto& e) { return !e.second.empty(); });
        if (any)
            tubes[i]->configurationMotors = std::move(tubeMotors[i]);
    }
    auto configurationOf = [&](const std::string& id) {
        const auto it = nameOfId.find(id);
        return it == nameOfId.end() ? std::string() : it->second;
    };
    d.configuration = configurationOf(selected.configId);

    const std::vector<OrkStoredSimulation> stored = listOrkSimulations(path, nullptr);
    if (stored.empty())
        return d;  // no stored simulation: Design's one default entry takes the design's settings
    d.simulations.clear();
    for (const OrkStoredSimulation& s : stored) {
        const std::string number = std::to_string(s.number);
        SimulationCase c;
        if (s.number == selected.stored.number) {
            c = captureSimulation(d, s.name);
            d.activeSimulation = static_cast<int>(d.simulations.size());
        } else {
            OrkFlight f = buildOrkFlight(path, {number, std::nullopt, false}, nullptr);
            if (f.motor)
                f.design.motor = std::make_shared<const Motor>(*f.motor);
            f.design.configuration = configurationOf(f.configId);
            c = captureSimulation(f.design, s.name);
        }
        // OpenRocket lets two simulations share a name; the list's names are unique.
        for (const SimulationCase& other : d.simulations)
            if (other.name == c.name)
                c.name += " (" + number + ")";
        if (c.name.empty())
            c.name = "Simulation " + number;
        c.openRocket = storedResults(s);
        d.simulations.push_back(std::move(c));
    }
    return d;
}

} // namespace loft
