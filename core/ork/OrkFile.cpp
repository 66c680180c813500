#include "ork/OrkFile.h"

#include "model/Assembly.h"
#include "model/BodyTube.h"
#include "model/InnerParts.h"
#include "model/PodSet.h"
#include "motor/MotorLibrary.h"
#include "ork/OrkContainer.h"
#include "ork/OrkFlightBuilder.h"
#include "ork/OrkMotors.h"
#include "ork/OrkRocketReader.h"
#include "ork/OrkSimulationReader.h"
#include "ork/OrkXmlContext.h"

#include <pugixml.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <memory>
#include <set>
#include <sstream>

namespace loft {

namespace {

struct Document {
    OrkXmlText text;
    pugi::xml_document doc;
    std::unique_ptr<OrkXmlContext> ctx;
    pugi::xml_node root, rocket;
    std::string version, creator;
};

// Format versions this reader knows: 1.0 (OpenRocket 1.0) to 1.11 (OpenRocket 24.12 reads 1.11).
bool parseVersion(const std::string& v, int* major, int* minor)
{
    char dot = 0;
    std::istringstream in(v);
    return (in >> *major >> dot >> *minor) && dot == '.';
}

bool knownVersion(const std::string& v, bool* newer)
{
    int major = 0, minor = 0;
    if (!parseVersion(v, &major, &minor))
        return false;
    *newer = major > 1 || (major == 1 && minor > 11);
    return major == 1 && minor >= 0;
}

void load(const std::string& path, Warnings* warnings, Document& d)
{
    d.text = readOrkContainer(path);
    d.ctx = std::make_unique<OrkXmlContext>(d.text.xml, path, warnings);
    const pugi::xml_parse_result r =
        d.doc.load_buffer(d.text.xml.data(), d.text.xml.size(), pugi::parse_default, pugi::encoding_utf8);
    if (!r)
        throw InputError({path, d.ctx->lineOfOffset(r.offset), "XML"},
                         std::string("not well-formed XML (") + r.description() + ")");
    d.root = d.doc.child("openrocket");
    if (!d.root)
        throw InputError({path, 0, "XML"}, std::string("not an OpenRocket design: the root element is <")
                                               + d.doc.document_element().name() + ">, not <openrocket>");
    d.version = d.root.attribute("version").value();
    d.creator = d.root.attribute("creator").value();
    bool newer = false;
    if (!knownVersion(d.version, &newer))
        d.ctx->warn(d.root, "version", "unknown format version '" + d.version + "'; read as 1.11");
    else if (newer)
        d.ctx->warn(d.root, "version", "format version " + d.version + " is newer than 1.11; elements Loft does not know are listed below");
    d.rocket = d.root.child("rocket");
    if (!d.rocket)
        d.ctx->fail(d.root, "rocket", "the file holds no <rocket>");
}

std::vector<pugi::xml_node> simulationNodes(const Document& d)
{
    std::vector<pugi::xml_node> out;
    for (const pugi::xml_node& s : d.root.child("simulations").children("simulation"))
        out.push_back(s);
    return out;
}

bool allDigits(const std::string& s)
{
    return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

std::string lower(std::string s)
{
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

// Index of the simulation `which` names (1-based number or name), -1 for "none stored".
int selectSimulation(const Document& d, const std::vector<pugi::xml_node>& sims, const std::string& which)
{
    if (which.empty())
        return sims.empty() ? -1 : 0;
    std::string names;
    for (std::size_t i = 0; i < sims.size(); ++i)
        names += (i ? ", " : "") + std::to_string(i + 1) + " '" + sims[i].child_value("name") + "'";
    if (allDigits(which)) {
        const long n = std::strtol(which.c_str(), nullptr, 10);
        if (n >= 1 && n <= static_cast<long>(sims.size()))
            return static_cast<int>(n - 1);
    } else {
        for (std::size_t i = 0; i < sims.size(); ++i)
            if (which == sims[i].child_value("name"))
                return static_cast<int>(i);
        for (std::size_t i = 0; i < sims.size(); ++i)
            if (lower(which) == lower(sims[i].child_value("name")))
                return static_cast<int>(i);
    }
    throw InputError({d.ctx->fileName(), 0, "simulation"},
                     "no stored simulation '" + which + "'"
                         + (sims.empty() ? std::string("; the file stores none") : "; it has " + names));
}

// OpenRocket's ignition event of a stage's motor as Loft's; an unknown one is Automatic, with a
// warning naming the stage.
IgnitionEvent orkIgnitionEvent(const OrkXmlContext& ctx, const OrkMountedMotor& m, const std::string& stageName)
{
    static const std::pair<const char*, IgnitionEvent> events[] = {
        {"automatic", IgnitionEvent::Automatic}, {"launch", IgnitionEvent::Launch},
        {"burnout", IgnitionEvent::LowerBurnout}, {"ejection", IgnitionEvent::LowerEjection},
        {"never", IgnitionEvent::Never}};
    for (const auto& [name, value] : events)
        if (m.ignitionEvent == name)
            return value;
    ctx.warn({}, "motor", "ignition at '" + m.ignitionEvent + "' is not supported; Loft lights the motor of stage '"
                              + stageName + "' automatically");
    return IgnitionEvent::Automatic;
}

// A motor of an inner tube of its own (model/InnerParts.h InnerTube::motor): the library curve,
// the file's ejection charge, and the given ignition rule.
MountMotor orkMountMotor(const OrkMountedMotor& m, const Motor& motor, IgnitionEvent event, double ignitionDelay_s)
{
    MountMotor mm;
    mm.motor = std::make_shared<const Motor>(motor);
    mm.motorRef = orkMotorReference(motor);
    mm.plugged = !m.ref.delay_s;
    mm.ejectionDelay_s = m.ref.delay_s ? std::clamp(*m.ref.delay_s, 0.0, 100.0) : 0.0;
    mm.ignitionEvent = event;
    mm.ignitionDelay_s = std::clamp(ignitionDelay_s, 0.0, 1000.0);
    return mm;
}

// An upper stage's motor as that stage's own (Stage::motor), with its ignition rule and ejection
// delay; a cluster's N motors fly one in each tube (sim/FlightSetup.h: MountedMotor::instances).
// A second motor of the stage, in an inner tube of its own beside the stage's mount, becomes
// that tube's own motor with its own ignition rule (before, it replaced the first one).
// False if no Loft stage holds the mount, the mount is inside a pod or booster set, or the stage
// has its motor and this one cannot be its tube's.
bool assignStageMotor(const OrkXmlContext& ctx, const OrkMountedMotor& m, const Motor& motor)
{
    Stage* stage = stageOf(m.mount);
    if (!stage || instanceMultiplier(*m.mount) > 1)
        return false;
    const IgnitionEvent e = orkIgnitionEvent(ctx, m, stage->name());
    if (stage->motor) {
        if (m.mount->type() != ComponentType::InnerTube || findMotorMount(*stage).tube == m.mount)
            return false;
        auto& tube = static_cast<InnerTube&>(*m.mount);
        if (tube.hasOwnMotor())
            return false;
        tube.motor = orkMountMotor(m, motor, e, m.ignitionDelay_s);
        return true;
    }
    stage->motor = std::make_shared<const Motor>(motor);
    stage->motorRef = orkMotorReference(motor);
    PropertySet& p = stage->mutableProps();
    p.set(Stage::IgnitionEventP, static_cast<int>(e));
    p.set(Stage::IgnitionDelayP, std::clamp(m.ignitionDelay_s, 0.0, 1000.0));
    p.set(Stage::MotorPluggedP, m.ref.delay_s ? 0.0 : 1.0);
    p.set(Stage::MotorDelayP, m.ref.delay_s ? std::clamp(*m.ref.delay_s, 0.0, 100.0) : 0.0);
    m.mount->mutableProps().set("motor_mount", 1);
    return true;
}

// A motor in a booster set goes to the set, lit at launch with the stage it is attached to
// (OpenRocket lights a booster's "automatic" motor at launch): one motor per instance, no delay.
// A cluster in the set's mount flies one motor per tube. False when the set cannot fly it (a
// second motor, another ignition).
bool assignBoosterMotor(const OrkMountedMotor& m, const Motor& motor, BoosterSet& set)
{
    if (set.motor || instanceMultiplier(*m.mount) != set.instanceCount()
        || (m.ignitionEvent != "automatic" && m.ignitionEvent != "launch") || m.ignitionDelay_s != 0)
        return false;
    set.motor = std::make_shared<const Motor>(motor);
    set.motorRef = orkMotorReference(motor);
    PropertySet& p = set.mutableProps();
    p.set(BoosterSet::MotorPluggedP, m.ref.delay_s ? 0.0 : 1.0);
    p.set(BoosterSet::MotorDelayP, m.ref.delay_s ? std::clamp(*m.ref.delay_s, 0.0, 100.0) : 0.0);
    m.mount->mutableProps().set("motor_mount", 1);
    return true;
}

// The pod set whose instances hold `c` directly (the innermost set around it, if a pod set and
// the only one), or null.
PodSet* enclosingPodSet(Component& c)
{
    Component* p = c.parent();
    while (p && !isInstanceSet(p->type()))
        p = p->parent();
    if (!p || p->type() != ComponentType::PodSet)
        return nullptr;
    auto* set = static_cast<PodSet*>(p);
    return instanceMultiplier(c) == set->instanceCount() ? set : nullptr;
}

// A motor lit at launch in a pod set of the bottom stage goes to the set, one per instance in
// its mount (model/PodSet.h), so a .loft keeps it; false when the set already holds one.
bool assignPodMotor(const OrkMountedMotor& m, const Motor& motor, PodSet& set)
{
    if (set.hasMotor() || m.ignitionDelay_s != 0)
        return false;
    set.motor = std::make_shared<const Motor>(motor);
    set.motorRef = orkMotorReference(motor);
    m.mount->mutableProps().set("motor_mount", 1);
    return true;
}

// Each motor of the bottom stage that burns in an inner tube of its own beside the first-lit
// motor's mount becomes that tube's own motor (model/InnerParts.h InnerTube::motor: its library
// curve, the cluster's copies one per tube, its ignition at launch with its delay, its ejection
// charge), taken out of `burns` / `used`; what is left (motors in pods, a second motor in the
// primary's own mount) is still folded into the primary.
void assignMountMotors(std::vector<OrkBurn>& burns, std::vector<const OrkMountedMotor*>& used,
                       std::set<const Component*>& unfolded)
{
    if (burns.size() < 2)
        return;
    std::size_t primary = 0;
    for (std::size_t i = 1; i < burns.size(); ++i)
        if (burns[i].ignition_s < burns[primary].ignition_s)
            primary = i;
    const Component* primaryMount = used[primary]->mount;
    std::vector<OrkBurn> keptBurns;
    std::vector<const OrkMountedMotor*> keptUsed;
    for (std::size_t i = 0; i < burns.size(); ++i) {
        const OrkMountedMotor& m = *used[i];
        const bool own = i != primary && m.mount != primaryMount && m.mount->type() == ComponentType::InnerTube
                         && instanceMultiplier(*m.mount) == 1;
        if (!own) {
            keptBurns.push_back(burns[i]);
            keptUsed.push_back(used[i]);
            continue;
        }
        static_cast<InnerTube&>(*m.mount).motor = orkMountMotor(
            m, *burns[i].motor, m.ignitionEvent == "launch" ? IgnitionEvent::Launch : IgnitionEvent::Automatic,
            burns[i].ignition_s);
        unfolded.insert(m.mount);  // a cluster keeps its tubes: one copy in each
    }
    burns = std::move(keptBurns);
    used = std::move(keptUsed);
}

// The motors that burn from launch in the bottom stage: the first lit is the design's motor,
// each other one in a tube of its own that tube's (assignMountMotors), the rest folded into the
// design's motor; each upper stage's motor goes to its stage, each booster set's to its set.
void assembleMotors(const OrkXmlContext& ctx, OrkRocket& rocket, OrkFlight& f)
{
    const MotorLibrary& lib = MotorLibrary::bundled();
    const int bottom = rocket.activeStageNumbers.empty() ? 0 : rocket.activeStageNumbers.back();
    std::vector<OrkBurn> burns;
    std::vector<const OrkMountedMotor*> used;
    std::set<const Component*> unfolded;  // cluster mounts whose motors fly one per tube
    for (const OrkMountedMotor& m : rocket.motors) {
        const std::string what = m.ref.manufacturer + " " + m.ref.designation + "-" + orkDelayText(m.ref.delay_s, "none");
        if (m.standIn || !m.mount) {
            f.notModelled.push_back("motor " + what + " in a pod or booster set is not fired");
            ctx.warn({}, "motor", "motor " + what + " sits in a part kept as mass only: it is not fired");
            continue;
        }
        const OrkMotorMatch match = matchOrkMotor(m.ref, lib);
        if (!match.motor) {
            f.notModelled.push_back("motor " + what + " is not in the motor library");
            ctx.warn({}, "motor", match.note);
            continue;
        }
        if (!match.note.empty())
            ctx.warn({}, "motor", what + ": " + match.note);
        if (BoosterSet* set = enclosingBoosterSet(*m.mount)) {
            if (assignBoosterMotor(m, *match.motor, *set)) {
                unfolded.insert(m.mount);
                continue;
            }
            addUnfiredMotorMass(*m.mount, *match.motor, m.clusterCount);
            f.notModelled.push_back("motor " + what + " in booster set '" + set->name() + "' is not fired");
            ctx.warn({}, "motor", "motor " + what + " in booster set '" + set->name()
                                      + "' is carried but not fired (only one motor per booster, lit at launch, is flown)");
            continue;
        }
        // "launch" lights a motor at launch in any stage, "automatic" only in the bottom stage
        // (above it "automatic" waits for the stage below, which needs staging).
        const bool atLaunch = m.ignitionEvent == "launch" || (m.ignitionEvent == "automatic" && m.stageNumber == bottom);
        if (m.stageNumber != bottom && assignStageMotor(ctx, m, *match.motor)) {
            unfolded.insert(m.mount);
            continue;
        }
        if (!atLaunch) {
            addUnfiredMotorMass(*m.mount, *match.motor, m.clusterCount);  // once per pod instance
            // "burnout" and "ejection" are of the stage below, and the bottom stage has none:
            // OpenRocket never lights such a motor and carries it (03.Three-stage.ork stores one
            // ignition at launch, the stage above's, and its bottom stage never separates).
            const bool noStageBelow = m.stageNumber == bottom && (m.ignitionEvent == "burnout" || m.ignitionEvent == "ejection");
            if (noStageBelow)
                ctx.warn({}, "motor", "motor " + what + " of the bottom stage ignites at the " + m.ignitionEvent
                                          + " of the stage below, and there is none: it is carried but not fired, as OpenRocket does");
            if (m.ignitionEvent == "never" || noStageBelow)
                continue;
            f.notModelled.push_back("motor " + what + " ignites at '" + m.ignitionEvent + "'");
            ctx.warn({}, "motor", "motor " + what + " of stage " + std::to_string(m.stageNumber) + " ignites at '"
                                      + m.ignitionEvent + "', which Loft cannot light there: it is carried but not fired");
            continue;
        }
        if (PodSet* pods = enclosingPodSet(*m.mount); pods && m.stageNumber == bottom && assignPodMotor(m, *match.motor, *pods)) {
            unfolded.insert(m.mount);
            continue;
        }
        if (m.ref.diameter_m > 0 && std::abs(match.motor->diameter_m - m.ref.diameter_m) > 1.5e-3)
            ctx.warn({}, "motor", what + ": the library curve is " + std::to_string(match.motor->diameter_m * 1000)
                                      + " mm wide, the file says " + std::to_string(m.ref.diameter_m * 1000) + " mm");
        OrkBurn b;
        b.motor = match.motor;
        b.count = std::max(1, m.clusterCount) * instanceMultiplier(*m.mount);  // every pod's motor
        b.ignition_s = std::max(0.0, m.ignitionDelay_s);
        const Component& mount = *m.mount;
        b.foreX_m = mount.absoluteX() + mount.length() + mount.props().get("motor_overhang") - match.motor->length_m;
        burns.push_back(b);
        used.push_back(&m);
    }
    assignMountMotors(burns, used, unfolded);
    // A cluster alone in the bottom stage flies as its N motors, one in each tube; with other
    // motors (or in pods) it is folded into the one combined motor on the axis, its tube a single
    // one for the flight. Every other cluster's motor is not flown from its tubes.
    const bool ownCluster = burns.size() == 1 && used.front()->clusterCount > 1
                            && instanceMultiplier(*used.front()->mount) == 1;
    if (ownCluster)
        burns.front().count = 1;
    if (ownCluster)
        unfolded.insert(used.front()->mount);
    for (const OrkMountedMotor& m : rocket.motors)
        if (m.mount && m.clusterCount > 1 && !unfolded.count(m.mount))
            m.mount->mutableProps().set("cluster_count", 1);
    if (burns.empty())
        return;
    // The first motor lit is the primary one (ties: tree order): it holds the motor's place in
    // the design, and its ejection delay is the design's.
    std::vector<std::size_t> order(burns.size());
    for (std::size_t i = 0; i < order.size(); ++i)
        order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return burns[a].ignition_s < burns[b].ignition_s; });
    std::vector<OrkBurn> sorted;
    for (std::size_t i : order)
        sorted.push_back(burns[i]);
    const OrkMountedMotor& primary = *used[order.front()];
    try {
        f.motor = combineBurns(sorted);
    } catch (const InputError& e) {
        f.notModelled.push_back("the configuration's motors could not be combined: " + e.message());
        ctx.warn({}, "motor", e.message());
        return;
    }
    f.libraryMotor = sorted.front().motor;
    // One motor lit at launch is its library curve, which OpenRocket's digest names (an export
    // writes it, so the curve comes back; a fold of several has no digest).
    if (sorted.size() == 1 && sorted.front().count == 1 && sorted.front().ignition_s == 0)
        f.motor->digest = sorted.front().motor->digest;
    f.burnCount = 0;
    for (const OrkBurn& b : sorted)
        f.burnCount += b.count;
    if (ownCluster)
        f.burnCount = used.front()->clusterCount;
    primary.mount->mutableProps().set("motor_mount", 1);
    f.design.motorRef = orkMotorReference(*sorted.front().motor);
    // Ejection charge: the first motor (in lighting order) that has one; all plugged: none.
    bool plugged = true;
    for (std::size_t i : order)
        if (used[i]->ref.delay_s) {
            f.design.options.props.set(SimulationOptions::MotorDelay, std::clamp(*used[i]->ref.delay_s, 0.0, 100.0));
            plugged = false;
            break;
        }
    f.design.options.props.set(SimulationOptions::MotorPlugged, plugged ? 1.0 : 0.0);
    if (sorted.size() > 1 || sorted.front().ignition_s > 0)
        ctx.warn({}, "motor", "the configuration burns " + f.motor->designation + ": flown as one combined motor");
}

} // namespace

OrkFlight buildOrkFlight(const std::string& path, const OrkFlightRequest& request, Warnings* warnings)
{
    const std::string& simulation = request.simulation;
    Document d;
    load(path, warnings, d);
    const OrkXmlContext& ctx = *d.ctx;
    OrkFlight f;
    f.formatVersion = d.version;
    f.creator = d.creator;
    f.container = d.text.container;

    const auto sims = simulationNodes(d);
    const int index = selectSimulation(d, sims, simulation);
    pugi::xml_node sim;
    std::string configId;
    if (index >= 0) {
        sim = sims[static_cast<std::size_t>(index)];
        f.stored = readStoredSimulation(ctx, sim, index + 1, d.rocket);
        configId = f.stored.configId;
        if (configId.empty())
            ctx.warn(sim, "configid", "the simulation names no motor configuration: it flies without motors");
    }
    if (request.configId)
        configId = *request.configId;
    OrkConfiguration config = index >= 0 && configId.empty() ? OrkConfiguration{}
                                                              : readOrkConfiguration(d.rocket, configId);
    if (request.allStages)
        config.stageActive.clear();
    f.configId = config.id;
    OrkRocket rocket = readOrkRocket(ctx, d.rocket, config);
    f.design.rocket = std::move(rocket.rocket);
    f.design.sourcePath = path;
    f.activeStages = static_cast<int>(rocket.activeStageNumbers.size());
    f.stageNumbers = rocket.activeStageNumbers;
    f.design.rocket->visit([&](const Component& c) {
        if (c.type() == ComponentType::BoosterSet) {
            const auto it = rocket.boosterSetNumbers.find(&c);
            f.boosterSetNumbers.push_back(it == rocket.boosterSetNumbers.end() ? -1 : it->second);
        }
    });
    f.notModelled = rocket.notModelled;
    const std::vector<const BoosterSet*> separating = separatingBoosterSets(*f.design.rocket);
    f.design.rocket->visit([&](const Component& c) {
        if (c.type() == ComponentType::BoosterSet
            && std::find(separating.begin(), separating.end(), &c) == separating.end()) {
            f.notModelled.push_back("booster set '" + c.name() + "' is flown attached (a booster set inside a pod or booster set does not separate)");
            ctx.warn({}, c.name(), "this booster set does not separate in Loft's flight: it sits inside a pod or booster set");
        }
    });
    if (sim) {
        applyOrkConditions(ctx, sim.child("conditions"), f.design);
        for (const std::string& x : f.stored.extensions) {
            f.notModelled.push_back("simulation extension " + x);
            ctx.warn(sim, "extension", "simulation extension '" + x + "' is not run by Loft");
        }
    }
    assembleMotors(ctx, rocket, f);
    limitToFieldRanges(ctx, *f.design.rocket, rocket.sourceLines);
    if (!f.motor && !config.id.empty()) {
        bool stageMotor = false;  // an upper stage's own motor, lit at launch or later
        for (const auto& c : f.design.rocket->children())
            stageMotor |= c->type() == ComponentType::Stage && static_cast<const Stage&>(*c).motor != nullptr;
        f.design.rocket->visit([&](const Component& c) {
            stageMotor |= isInstanceSet(c.type()) && static_cast<const PodSet&>(c).hasMotor();
        });
        ctx.warn(d.rocket, "motor", stageMotor ? "the bottom stage of the flown configuration lights no motor: "
                                                 "only the upper stages', pods' or boosters' own motors fire"
                                               : "the flown configuration holds no motor Loft can fire");
    }
    return f;
}

OrkFlight readOrkFlight(const std::string& path, const std::string& simulation, Warnings* warnings)
{
    return buildOrkFlight(path, OrkFlightRequest{simulation, std::nullopt, false}, warnings);
}

std::vector<OrkConfigurationEntry> listOrkConfigurations(const std::string& path)
{
    Document d;
    load(path, nullptr, d);
    return readOrkConfigurations(d.rocket, d.root.child("simulations"));
}

std::vector<OrkStoredSimulation> listOrkSimulations(const std::string& path, Warnings* warnings)
{
    Document d;
    load(path, warnings, d);
    std::vector<OrkStoredSimulation> out;
    int n = 0;
    for (const pugi::xml_node& s : simulationNodes(d))
        out.push_back(readStoredSimulation(*d.ctx, s, ++n, d.rocket));
    return out;
}

} // namespace loft
