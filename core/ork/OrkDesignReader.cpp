// readOrkFile (OrkFile.h): the whole .ork design, every motor configuration and every stored
// simulation, built from the single-configuration flights of OrkFile.cpp.
//
// How: the rocket is built once with every stage (the selected simulation's configuration's
// motors in its mounts); each configuration is built the same way, all stages in, and each of
// its mounts' motors (the stages above the aft-most, the pod and booster sets: the same tree
// positions in both builds, since only stage activity changes the tree's shape) becomes that
// mount's MountMotor. Each simulation's own motor is readOrkFlight's for it, the motors its
// aft-most flying stage lights at launch folded into one (OrkFile.cpp assembleMotors).
//
// What a configuration changes in OpenRocket beyond motors and stage activity is the selected
// simulation's in every case (model/MotorConfiguration.h holds no more): a stage's or booster
// set's separation rule (<separationconfiguration>), a recovery device's deployment
// (<deploymentconfiguration>), a switched-off booster set (its parts fly, its motor is empty),
// and the import's per-flight substitutes (a motor Loft carries but does not fire, as mass; a
// recovery device that never deploys because every motor is plugged, as mass; a cluster folded
// into one tube).
#include "model/MotorConfigurations.h"
#include "model/PodSet.h"
#include "model/RecoveryDevice.h"
#include "model/Simulations.h"
#include "motor/MotorLibrary.h"
#include "ork/OrkFlightBuilder.h"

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

std::vector<PodSet*> setsOf(Rocket& r)
{
    std::vector<PodSet*> out;
    r.visitMutable([&](Component& c) {
        if (isInstanceSet(c.type()))
            out.push_back(static_cast<PodSet*>(&c));
    });
    return out;
}

// Stage names are how a configuration names the stages it switches off: made unique.
void uniqueStageNames(Rocket& r)
{
    std::map<std::string, int> count;
    for (Stage* s : stagesOf(r)) {
        const std::string base = s->name();
        std::string name = base;
        for (int k = 2; count.count(name); ++k)
            name = base + " (" + std::to_string(k) + ")";
        count[name] = 1;
        s->setName(name);
    }
}

// What a configuration changes in OpenRocket that a design holds once per part (the separation
// rules of stages and booster sets, the recovery devices' deployment, and a device kept as mass
// because every motor is plugged), as "stage 'Booster' separates otherwise" texts: `whole` is
// the design's tree, `config` the same tree built for that configuration.
std::vector<std::string> rulesItChanges(const Rocket& whole, const Rocket& config)
{
    struct Rule {
        std::string what;
        std::vector<double> values;
    };
    auto rules = [](const Rocket& r) {
        std::vector<Rule> out;
        r.visit([&](const Component& c) {
            if (c.type() == ComponentType::Stage)
                out.push_back({"stage '" + c.name() + "' separates", {c.prop(Stage::SeparationEventP),
                                                                        c.prop(Stage::SeparationDelayP)}});
            else if (c.type() == ComponentType::BoosterSet)
                out.push_back({"booster set '" + c.name() + "' separates",
                               {c.prop(BoosterSet::SeparationEventP), c.prop(BoosterSet::SeparationDelayP)}});
            else if (c.type() == ComponentType::Parachute || c.type() == ComponentType::Streamer)
                out.push_back({"'" + c.name() + "' deploys", {c.prop(RecoveryDevice::DeployEventP),
                                                              c.prop(RecoveryDevice::DeployDelay),
                                                              c.prop(RecoveryDevice::DeployAltitude)}});
        });
        return out;
    };
    const std::vector<Rule> a = rules(whole), b = rules(config);
    if (a.size() != b.size())
        return {"its recovery devices deploy otherwise (every motor plugged: they never deploy)"};
    std::vector<std::string> out;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].values != b[i].values)
            out.push_back(a[i].what + " otherwise");
    return out;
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
    std::map<std::string, std::string> nameOfId;
    for (const OrkConfigurationEntry& e : listOrkConfigurations(path)) {
        nameOfId[e.config.id] = e.shownName;
        MotorConfiguration mc;
        mc.name = e.shownName;
        for (std::size_t i = 0; i < stages.size() && i < whole.stageNumbers.size(); ++i)
            if (!e.config.isStageActive(whole.stageNumbers[i]))
                mc.inactiveStages.push_back(stages[i]->name());
        d.configurations.push_back(mc);
        OrkFlight c = buildOrkFlight(path, {simulation, e.config.id, true}, nullptr);
        const std::vector<Stage*> cStages = stagesOf(*c.design.rocket);
        const std::vector<PodSet*> cSets = setsOf(*c.design.rocket);
        if (cStages.size() != stages.size() || cSets.size() != sets.size())
            continue;  // cannot happen: stage activity is the only thing that shapes the tree
        if (warnings && e.config.id != selected.configId) {
            std::string changes;
            for (const std::string& x : rulesItChanges(rocket, *c.design.rocket))
                changes += (changes.empty() ? "" : "; ") + x;
            if (!changes.empty())
                warnings->push_back({{path, 0, "configuration"},
                                     "in motor configuration '" + mc.name + "' OpenRocket's " + changes
                                         + ": a Loft design holds one rule per part, and its simulations fly "
                                           "the rules of the selected simulation's configuration"});
        }
        // The aft-most stage's motor is each simulation's own.
        for (std::size_t i = 0; i + 1 < stages.size(); ++i)
            stages[i]->configurationMotors[mc.name] = carriedMotor(*cStages[i], {});
        for (std::size_t i = 0; i < sets.size(); ++i)
            sets[i]->configurationMotors[mc.name] = carriedMotor(*cSets[i], {});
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
