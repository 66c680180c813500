#include "sim/FlightSetup.h"

#include "model/InnerParts.h"
#include "model/PodSet.h"
#include "sim/MotorSetup.h"
#include "sim/StagingPlan.h"
#include "util/Angles.h"
#include "util/InputError.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace loft {

double FlightSetup::copyThrust(const MountedMotor& m, double t, MotorCurveHint* hint) const
{
    if (!(t >= m.ignition_s))
        return 0.0;
    const double s = perturbation.burnTimeScale;
    const double tm = (t - m.ignition_s) / s;
    return perturbation.thrustScale / s * (hint ? m.motor.thrust(tm, *hint) : m.motor.thrust(tm));
}

FlightSetup::Thrust FlightSetup::thrustAndMoment(double t, MotorCurveHint* hints) const
{
    Thrust out;
    for (size_t i = 0; i < motors.size(); ++i) {
        const MountedMotor& m = motors[i];
        if (!(t >= m.ignition_s))
            continue;
        const double f = copyThrust(m, t, hints ? &hints[i] : nullptr);
        out.force_n += m.copies() * f;
        // (y, z) components of the body-frame moment of the copies' equal thrusts at their lever
        out.moment.y_m += m.lever.z_m * f;
        out.moment.z_m -= m.lever.y_m * f;
    }
    return out;
}

MassProperties FlightSetup::massAt(double t, MotorCurveHint* hints) const
{
    MassProperties mass = dry;
    for (size_t i = 0; i < motors.size(); ++i) {
        const MountedMotor& m = motors[i];
        mass += copiesAt(motorMassAboutNose(m.motor, m.foreX_m,
                                            t > m.ignition_s ? (t - m.ignition_s) / perturbation.burnTimeScale : 0.0,
                                            hints ? &hints[i] : nullptr),
                         m.instances);
    }
    return mass;
}

double FlightSetup::gravityAt(double altitudeMsl_m) const
{
    return uniformGravity_mps2 > 0 ? uniformGravity_mps2 : gravity(altitudeMsl_m, latitude_deg);
}

const Motor& FlightSetup::liftoffMotor() const
{
    static const Motor none;
    return motors.empty() ? none : motors.front().motor;
}

MassProperties FlightSetup::loadedMotorMass() const
{
    MassProperties mass;
    for (const MountedMotor& m : motors)
        mass += copiesAt(motorMassAboutNose(m.motor, m.foreX_m, 0), m.instances);
    return mass;
}

double FlightSetup::burnoutTime(size_t i) const
{
    const MountedMotor& m = motors[i];
    return m.ignition_s + m.motor.burnTime_s() * perturbation.burnTimeScale;
}

double FlightSetup::lastBurnoutTime() const
{
    double last = 0;
    for (size_t i = 0; i < motors.size(); ++i)
        if (std::isfinite(motors[i].ignition_s))
            last = std::max(last, burnoutTime(i));
    return last;
}

std::optional<double> FlightSetup::userZeroLiftCd(double mach, bool motorBurning) const
{
    switch (dragModel) {
    case SimulationOptions::DragConstant: return constantCd;
    case SimulationOptions::DragTable:
        if (motorBurning && dragPowerOn)
            return dragPowerOn->at(mach) * dragScalePowerOn;
        if (dragPowerOff)
            return dragPowerOff->at(mach) * dragScalePowerOff;
        return std::nullopt;
    default: return std::nullopt;
    }
}

FlightSetup withEveryBody(FlightSetup s, const std::function<void(FlightSetup&)>& change)
{
    change(s);
    if (s.nextSeparation) {
        auto sep = std::make_shared<StageSeparation>(*s.nextSeparation);
        if (sep->upper)
            sep->upper = std::make_shared<const FlightSetup>(withEveryBody(*sep->upper, change));
        if (sep->separated)
            sep->separated = std::make_shared<const FlightSetup>(withEveryBody(*sep->separated, change));
        s.nextSeparation = std::move(sep);
    }
    return s;
}

FlightSetup withAxialThrust(FlightSetup s)
{
    return withEveryBody(std::move(s), [](FlightSetup& body) {
        for (MountedMotor& m : body.motors)
            m.lever = {};
    });
}

void applyLaunchConditions(FlightSetup& s, const ResolvedDesign& resolved, const LaunchConditions& c,
                           double turbulenceDuration_s)
{
    const Design& design = resolved.design;
    s.siteElevation_m = c.get(LaunchConditions::SiteElevation);
    s.latitude_deg = radToDeg(c.get(LaunchConditions::Latitude));
    // The day's weather: the profile at this flight's launch instant (precomputed, no file).
    std::optional<SoundingData> weather;
    if (!c.weatherFile.empty()) {
        if (!resolved.refs->weather)
            throw InputError({design.sourcePath, 0, "weather_file"},
                             "the weather file '" + c.weatherFile + "' was not read (resolveDesign)");
        try {
            weather = resolved.refs->weather->at(c.launchTime_s);
        } catch (const InputError& e) {
            throw InputError({design.sourcePath, 0, "launch_time_utc"}, e.what());
        }
    }
    if (weather) {
        s.atmosphere = Atmosphere::fromSounding(*weather);
    } else if (!c.atmosphereTable.empty()) {
        if (!resolved.refs->atmosphereTable)
            throw InputError({design.sourcePath, 0, "atmosphere table"},
                             "the atmosphere table '" + c.atmosphereTable + "' was not read (resolveDesign)");
        s.atmosphere = *resolved.refs->atmosphereTable;
    } else if (c.get(LaunchConditions::UseSiteAtmosphere) != 0.0) {
        s.atmosphere = Atmosphere::withSiteConditions(s.siteElevation_m,
                                                      c.get(LaunchConditions::SiteTemperature),
                                                      c.get(LaunchConditions::SitePressure));
    } else {
        s.atmosphere = Atmosphere::withSiteConditions(s.siteElevation_m, NAN, NAN);
    }

    if (weather && !weather->windSpeed_mps.empty()) {
        s.wind = WindModel::fromSounding(*weather, s.siteElevation_m);
    } else if (!c.windLevels.empty()) {
        std::vector<double> alt, speed, from;
        for (const auto& l : c.windLevels) {
            alt.push_back(l.altitude_m);
            speed.push_back(l.speed_mps);
            from.push_back(radToDeg(l.from_rad));
        }
        s.wind = WindModel::table(alt, speed, from);
    } else {
        s.wind = WindModel::constant(c.get(LaunchConditions::WindSpeed),
                                     radToDeg(c.get(LaunchConditions::WindFrom)));
    }
    const double turbulence = c.get(LaunchConditions::Turbulence);
    if (turbulence > 0)
        s.wind = s.wind.withTurbulence(turbulence,
                                       static_cast<uint64_t>(c.get(LaunchConditions::TurbulenceSeed)),
                                       turbulenceDuration_s > 0
                                           ? turbulenceDuration_s
                                           : std::min(kTurbulenceDuration_s,
                                                      design.options.get(SimulationOptions::MaxTime)));

    s.railLength_m = c.get(LaunchConditions::RailLength);
    s.railInclination_rad = c.get(LaunchConditions::RailAngle);
    s.railAzimuth_rad = c.get(LaunchConditions::RailAzimuth);
    // The rocket starts with its aft end at the foot of the rail; it leaves the rail when its
    // aft guide passes the rail's top end (seed-errata 7: not when the CG has moved one length),
    // or, under OpenRocket's rule for its launch rod, once it has moved the rail's length.
    const bool travelRule = c.get(LaunchConditions::RailExit) == LaunchConditions::RailExitTravel;
    s.railTravel_m = std::max(1e-3, travelRule ? s.railLength_m
                                               : s.railLength_m - (s.geometry.length_m - s.geometry.aftGuideX_m));
}

namespace {

// The stages of `rocket`, fore to aft.
std::vector<const Stage*> stagesOf(const Rocket& rocket)
{
    std::vector<const Stage*> out;
    for (const auto& c : rocket.children())
        if (c->type() == ComponentType::Stage)
            out.push_back(static_cast<const Stage*>(c.get()));
    return out;
}

// What every body of one flight shares: the design, its references, the perturbation, the
// stages' motors and their plan. Each separating booster set (separatingBoosterSets) is one more
// "stage" after the aft-most, index stageCount + b: lit at launch, separating from the stage
// that holds it by its own rule; its body is one of its instances (N identical instances fly as
// one of them: mass and forces scale alike, each has its own recovery devices).
struct StagedDesign {
    const ResolvedDesign& resolved;
    const FlightPerturbation& perturbation;
    Warnings* warnings;
    std::vector<const Motor*> motors;      // per stage, then per booster set; null: none
    std::vector<StageRules> rules;         // the stages' (planStaging's input)
    std::vector<StageTimes> times;         // per stage, then per booster set
    size_t stageCount = 0;                 // the rocket's stages
    struct Booster {
        const BoosterSet* set;
        size_t stage;                      // the stage that holds it
        std::vector<int> path;             // its index path from the rocket (DesignReferences::setMotor)
    };
    std::vector<Booster> boosters;
    // The own motor of each mount beside its stage's (InnerTube::motor), by the tube's index
    // path from the rocket: the motor and its ignition (mountTimes of its stage's plan).
    struct TubeMotor {
        const Motor* motor;
        double ignition_s;
    };
    std::map<std::vector<int>, TubeMotor> tubeMotors;
};

// One body a flight flies: the rocket's stages first..last with those of their booster sets
// that are still attached (attached[b], for the sets of those stages), or one booster set's
// instance alone (boosterOnly >= 0).
struct BodySpec {
    size_t first = 0, last = 0;
    std::vector<bool> attached;
    int boosterOnly = -1;
};

// The index path in the whole rocket of each pod and booster set, and of each inner tube with a
// motor of its own, of a copy of stages first.. (rocketOfStages keeps the order of every level:
// only the stage index is `first` less).
using RocketPaths = std::map<const Component*, std::vector<int>>;
void recordSetPaths(const Component& c, size_t first, RocketPaths& out)
{
    if (isInstanceSet(c.type())
        || (c.type() == ComponentType::InnerTube && static_cast<const InnerTube&>(c).hasOwnMotor())) {
        std::vector<int> path = indexPathOf(c);
        path[0] += static_cast<int>(first);
        out[&c] = std::move(path);
    }
    for (const auto& child : c.children())
        recordSetPaths(*child, first, out);
}

// The body of `spec` (model's rocketOfStages, without the booster sets that have left), and in
// `sets` the attached booster sets in it with their index in sd.boosters; in `paths` the rocket's
// index paths of the pod and booster sets it holds.
std::unique_ptr<Rocket> bodyOf(const StagedDesign& sd, const Rocket& rocket, const BodySpec& spec,
                               std::vector<std::pair<size_t, const Component*>>* sets, RocketPaths* paths)
{
    if (spec.boosterOnly >= 0) {
        const BoosterSet& set = *sd.boosters[static_cast<size_t>(spec.boosterOnly)].set;
        auto r = std::make_unique<Rocket>();
        auto stage = std::make_unique<Stage>();
        stage->setName(set.name());
        for (const auto& c : set.children())
            stage->addChild(c->clone());
        r->addChild(std::move(stage));
        return r;
    }
    std::unique_ptr<Rocket> r = rocketOfStages(rocket, spec.first, spec.last);
    recordSetPaths(*r, spec.first, *paths);
    // The copy holds the booster sets of stages first..last, in sd.boosters' order; the copy is
    // this function's own, so the ones that have left are taken out of it.
    const std::vector<const BoosterSet*> inCopy = separatingBoosterSets(*r);
    size_t k = 0;
    for (size_t b = 0; b < sd.boosters.size(); ++b) {
        if (sd.boosters[b].stage < spec.first || sd.boosters[b].stage > spec.last)
            continue;
        const BoosterSet* set = inCopy[k++];
        if (spec.attached[b])
            sets->push_back({b, set});
        else {
            // Its own sets go with it (their paths too: the copy's components are freed).
            RocketPaths gone;
            recordSetPaths(*set, 0, gone);
            for (const auto& [c, path] : gone)
                paths->erase(c);
            const_cast<Component*>(set->parent())->takeChild(static_cast<size_t>(set->indexInParent()));
        }
    }
    return r;
}

void applyOptions(FlightSetup& s, const ResolvedDesign& resolved)
{
    const Design& design = resolved.design;
    const DesignReferences& refs = *resolved.refs;
    const SimulationOptions& o = design.options;
    s.rtol = o.get(SimulationOptions::Rtol);
    s.maxStep_s = o.get(SimulationOptions::MaxStep);
    s.outputInterval_s = o.get(SimulationOptions::OutputInterval);
    s.maxTime_s = o.get(SimulationOptions::MaxTime);
    s.dragModel = static_cast<int>(o.get(SimulationOptions::DragModel));
    s.constantCd = o.get(SimulationOptions::ConstantCd);
    if (s.dragModel == SimulationOptions::DragTable) {
        if (!refs.dragPowerOff)
            throw InputError({design.sourcePath, 0, "drag table"},
                             "the power-off C_D(Mach) table was not read (resolveDesign)");
        s.dragPowerOff = refs.dragPowerOff;
        s.dragPowerOn = refs.dragPowerOn;
        s.dragScalePowerOff = o.get(SimulationOptions::DragScalePowerOff);
        s.dragScalePowerOn = o.get(SimulationOptions::DragScalePowerOn);
        s.tableCdAsGiven = o.get(SimulationOptions::DragTableAoa) == SimulationOptions::TableAoaAsGiven;
    }
}

// A pod or booster set's motor in the set's mount (setMotorMount: one copy per instance and
// cluster tube, each at its place across the axis), so a symmetric set of like motors pushes on
// the axis.
MountedMotor setMotor(const PodSet& set, const MotorMountInfo& setMount, const Motor& motor, double ignition_s)
{
    MountedMotor m{motor, motorForeX(setMount, motor), ignition_s, set.name(), {}, {}};
    m.setInstances(setMount.instances);
    return m;
}

// The motors of the pod sets (and booster sets that fly attached: they never separate) among the
// own parts of the body's stages, each lit with its stage (index `indexOf(k)` in sd.times).
template <class IndexOf>
void addPodMotors(const StagedDesign& sd, const std::vector<const Stage*>& stages, const RocketPaths& paths,
                  IndexOf indexOf, FlightSetup& s)
{
    for (size_t k = 0; k < stages.size(); ++k)
        visitOwnParts(*stages[k], [&](const Component& c) {
            if (!isInstanceSet(c.type()))
                return;
            const auto at = paths.find(&c);
            if (at == paths.end())
                return;
            if (std::any_of(sd.boosters.begin(), sd.boosters.end(),
                            [&](const StagedDesign::Booster& b) { return b.path == at->second; }))
                return;  // a separating booster set: its motor is the body's set motor
            const Motor* motor = sd.resolved.refs->setMotor(at->second);
            if (!motor)
                return;
            const auto& set = static_cast<const PodSet&>(c);
            const MotorMountInfo mount = setMotorMount(set);
            if (!mount.found)
                throw InputError({sd.resolved.design.sourcePath, 0, "motor mount"},
                                 "'" + c.name() + "' has no tube to hold its motor");
            s.motors.push_back(setMotor(set, mount, *motor, sd.times[indexOf(k)].ignition_s));
        });
}

// The own motors of the mounts beside each stage's (InnerTube::motor) among the own parts of the
// body's stages, each in its tube (one copy per cluster tube), lit at its planned time; events
// name the tube.
void addTubeMotors(const StagedDesign& sd, const std::vector<const Stage*>& stages, const RocketPaths& paths,
                   bool whole, FlightSetup& s)
{
    const Design& design = sd.resolved.design;
    for (const Stage* stage : stages)
        visitOwnParts(*stage, [&](const Component& c) {
            const auto at = paths.find(&c);
            if (c.type() != ComponentType::InnerTube || at == paths.end())
                return;
            const auto it = sd.tubeMotors.find(at->second);
            if (it == sd.tubeMotors.end())
                return;
            const Motor& motor = *it->second.motor;
            const MotorMountInfo mount = mountInfo(c);
            MountedMotor m{motor, motorForeX(mount, motor), it->second.ignition_s, c.name(), {}, {}};
            m.setInstances(mount.instances);
            if (sd.warnings && whole)
                for (const std::string& msg : motorFitProblems(mount, motor.diameter_m, motor.length_m))
                    sd.warnings->push_back({{design.sourcePath, 0, "motor mount"}, msg});
            s.motors.push_back(std::move(m));
        });
}

// Times the own motor of every mount beside a stage's (InnerTube::motor) into sd.tubeMotors, by
// its stage's plan (mountTimes); a motor in the stage's own mount or inside a pod or booster set
// is an InputError (model/InnerParts.h states the contract).
void planTubeMotors(const std::vector<const Stage*>& stages, StagedDesign& sd)
{
    const Design& design = sd.resolved.design;
    const DesignReferences& refs = *sd.resolved.refs;
    std::vector<const Component*> placed;
    for (size_t i = 0; i < stages.size(); ++i) {
        const MotorMountInfo stageMount = findMotorMount(*stages[i]);
        visitOwnParts(*stages[i], [&](const Component& c) {
            if (c.type() != ComponentType::InnerTube || !static_cast<const InnerTube&>(c).hasOwnMotor())
                return;
            placed.push_back(&c);
            if (stageMount.tube == &c)
                throw InputError({design.sourcePath, 0, c.name() + "/motor"},
                                 "'" + c.name() + "' is the motor mount of stage '" + stages[i]->name()
                                     + "', whose motor is the stage's: give this motor to the stage, or to another mount");
            const MountMotor& own = static_cast<const InnerTube&>(c).motor;
            std::vector<int> path = indexPathOf(c);
            const Motor* motor = refs.tubeMotor(path);
            if (!motor)
                return;
            StageRules r;
            r.ignition = static_cast<int>(own.ignitionEvent);
            r.ignitionDelay_s = own.ignitionDelay_s;
            r.hasMotor = true;
            r.burnTime_s = motor->burnTime_s() * sd.perturbation.burnTimeScale;
            r.hasEjection = !own.plugged;
            r.ejectionDelay_s = own.ejectionDelay_s;
            sd.tubeMotors[std::move(path)] = {motor, mountTimes(sd.rules, i, r).ignition_s};
        });
    }
    design.rocket->visit([&](const Component& c) {
        if (c.type() == ComponentType::InnerTube && static_cast<const InnerTube&>(c).hasOwnMotor()
            && std::find(placed.begin(), placed.end(), &c) == placed.end())
            throw InputError({design.sourcePath, 0, c.name() + "/motor"},
                             "'" + c.name() + "' sits in a pod or booster set: only a mount among a stage's own parts "
                             "holds a motor of its own (the set's motor is the set's)");
    });
}

// The separation time of what OpenRocket counts as the stage below stage i (its stage order
// puts a stage's booster sets right after it): stage i's first booster set, else stage i + 1;
// never for the aft-most stage without booster sets and for a booster set.
double lowerSeparationTime(const StagedDesign& sd, size_t i)
{
    if (i >= sd.stageCount)
        return StageTimes::never;
    for (size_t b = 0; b < sd.boosters.size(); ++b)
        if (sd.boosters[b].stage == i)
            return sd.times[sd.stageCount + b].separation_s;
    return i + 1 < sd.stageCount ? sd.times[i + 1].separation_s : StageTimes::never;
}

// The body of `spec`, flying from time `from` on, with its next separation (and, through it,
// every later body). `whole`: the body that leaves the pad (motor-fit warnings once).
std::shared_ptr<const FlightSetup> buildBody(const StagedDesign& sd, const BodySpec& spec, double from, bool whole)
{
    const Design& design = sd.resolved.design;
    std::vector<std::pair<size_t, const Component*>> sets;
    RocketPaths paths;
    const std::unique_ptr<Rocket> body = bodyOf(sd, *design.rocket, spec, &sets, &paths);
    const std::vector<const Stage*> stages = stagesOf(*body);
    const bool boosterOnly = spec.boosterOnly >= 0;
    // Index in sd.motors / sd.times of the body's stage k.
    const auto indexOf = [&](size_t k) {
        return boosterOnly ? sd.stageCount + static_cast<size_t>(spec.boosterOnly) : spec.first + k;
    };
    auto s = std::make_shared<FlightSetup>();
    s->perturbation = sd.perturbation;
    s->branchName = stages.front()->name();
    s->geometry = buildGeometry(*body);
    s->dry = dryMass(*body);
    if (!(s->dry.mass_kg > 0))
        throw InputError({design.sourcePath, 0, "rocket mass"}, "the rocket has no mass");

    double nozzleRadius = 0;
    for (size_t k = stages.size(); k-- > 0;) {
        const size_t i = indexOf(k);
        const Motor* motor = sd.motors[i];
        if (!motor)
            continue;
        const MotorMountInfo mount = findMotorMount(*stages[k]);
        if (!mount.found)
            throw InputError({design.sourcePath, 0, "motor mount"},
                             "stage '" + stages[k]->name() + "' has no tube to hold its motor");
        MountedMotor m{*motor, motorForeX(mount, *motor), sd.times[i].ignition_s, stages[k]->name(), {}, {}};
        m.setInstances(mount.instances);
        if (k + 1 == stages.size())
            nozzleRadius = 0.5 * motor->diameter_m;
        if (sd.warnings && whole)
            for (const std::string& msg : motorFitProblems(mount, motor->diameter_m, motor->length_m))
                sd.warnings->push_back({{design.sourcePath, 0, "motor mount"}, msg});
        s->motors.push_back(std::move(m));
    }
    if (!boosterOnly)
        addTubeMotors(sd, stages, paths, whole, *s);
    for (const auto& [b, set] : sets) {
        // Each instance's motor, in the instance's mount (the body's frame is the rocket's here).
        const Motor* motor = sd.motors[sd.stageCount + b];
        if (!motor)
            continue;
        const BoosterSet& booster = *sd.boosters[b].set;
        const MotorMountInfo mount = setMotorMount(static_cast<const PodSet&>(*set));
        if (!mount.found)
            throw InputError({design.sourcePath, 0, "motor mount"},
                             "booster set '" + booster.name() + "' has no tube to hold its motor");
        s->motors.push_back(setMotor(booster, mount, *motor, sd.times[sd.stageCount + b].ignition_s));
    }
    if (!boosterOnly)
        addPodMotors(sd, stages, paths, indexOf, *s);
    s->aero = std::make_shared<AeroModel>(s->geometry, nozzleRadius);
    for (size_t k = 0; k < stages.size(); ++k) {
        const size_t i = indexOf(k);
        const StageTimes& t = sd.times[i];
        for (RecoveryInfo r : recoveryDevices(*stages[k])) {
            r.ejectionTime_s = t.ejection_s;
            r.separationTime_s = t.separation_s + r.delay_s;
            r.lowerSeparationTime_s = lowerSeparationTime(sd, i) + r.delay_s;
            s->recovery.push_back(r);
        }
    }
    applyLaunchConditions(*s, sd.resolved, design.conditions);
    applyOptions(*s, sd.resolved);
    if (boosterOnly)
        return s;

    // The next separation: the earliest still to come of the stages below the first and of the
    // attached booster sets (a stage before a booster set at the same instant).
    double at = StageTimes::never;
    size_t nextStage = 0;
    int nextBooster = -1;
    const auto candidate = [&](double t) { return t >= from && std::isfinite(t) && t < at; };
    for (size_t i = spec.first + 1; i <= spec.last; ++i)
        if (candidate(sd.times[i].separation_s)) {
            at = sd.times[i].separation_s;
            nextStage = i;
        }
    for (const auto& [b, set] : sets)
        if (candidate(sd.times[sd.stageCount + b].separation_s)) {
            at = sd.times[sd.stageCount + b].separation_s;
            nextStage = 0;
            nextBooster = static_cast<int>(b);
        }
    if (nextStage == 0 && nextBooster < 0)
        return s;
    auto sep = std::make_shared<StageSeparation>();
    sep->time_s = at;
    BodySpec upper = spec, separated = spec;
    if (nextBooster >= 0) {
        sep->stage = sd.boosters[static_cast<size_t>(nextBooster)].set->name();
        upper.attached[static_cast<size_t>(nextBooster)] = false;
        separated.boosterOnly = nextBooster;
    } else {
        sep->stage = stages[nextStage - spec.first]->name();
        upper.last = nextStage - 1;
        separated.first = nextStage;
    }
    sep->upper = buildBody(sd, upper, at, false);
    sep->separated = buildBody(sd, separated, at, false);
    s->nextSeparation = sep;
    return s;
}

FlightSetup buildSetup(const ResolvedDesign& resolved, const FlightPerturbation& perturbation, Warnings* warnings)
{
    const Design& design = resolved.design;
    const DesignReferences& refs = *resolved.refs;
    const std::vector<const Stage*> stages = stagesOf(*design.rocket);
    if (stages.empty())
        throw InputError({design.sourcePath, 0, "stages"}, "the rocket has no stage");
    StagedDesign sd{resolved, perturbation, warnings, {}, {}, {}, 0, {}, {}};
    const SimulationOptions& o = design.options;
    for (size_t i = 0; i < stages.size(); ++i) {
        const bool bottom = i + 1 == stages.size();
        const Motor* m = nullptr;
        if (bottom)
            m = refs.motor ? &*refs.motor : nullptr;
        else if (i < refs.stageMotors.size() && refs.stageMotors[i])
            m = &*refs.stageMotors[i];
        sd.motors.push_back(m);
        const Stage& st = *stages[i];
        StageRules r;
        r.ignition = bottom ? static_cast<int>(IgnitionEvent::Launch) : static_cast<int>(st.ignitionEvent());
        r.ignitionDelay_s = bottom ? 0.0 : st.ignitionDelay_s();
        r.separation = static_cast<int>(st.separationEvent());
        r.separationDelay_s = st.separationDelay_s();
        r.hasMotor = m != nullptr;
        r.burnTime_s = m ? m->burnTime_s() * perturbation.burnTimeScale : 0.0;
        const bool plugged = bottom ? o.get(SimulationOptions::MotorPlugged) != 0
                                    : st.prop(Stage::MotorPluggedP) != 0;
        r.hasEjection = m && !plugged;
        r.ejectionDelay_s = bottom ? o.get(SimulationOptions::MotorDelay) : st.prop(Stage::MotorDelayP);
        sd.rules.push_back(r);
    }
    sd.stageCount = stages.size();
    sd.times = planStaging(sd.rules);
    planTubeMotors(stages, sd);
    // Each booster set: lit at launch, separating by its own rule from the stage holding it
    // ("upper ignition": that stage's ignition, the stage above it in OpenRocket's order).
    for (const BoosterSet* set : separatingBoosterSets(*design.rocket)) {
        const Component* c = set;
        while (c->parent() && c->parent()->parent())
            c = c->parent();
        const size_t stage = static_cast<size_t>(std::find(stages.begin(), stages.end(), c) - stages.begin());
        std::vector<int> path = indexPathOf(*set);
        const Motor* m = refs.setMotor(path);
        sd.boosters.push_back({set, stage, std::move(path)});
        sd.motors.push_back(m);
        StageTimes t;
        if (m) {
            t.ignition_s = 0;
            t.burnout_s = m->burnTime_s() * perturbation.burnTimeScale;
            if (!set->motorPlugged())
                t.ejection_s = t.burnout_s + set->motorDelay_s();
        }
        double event = StageTimes::never;
        switch (static_cast<SeparationEvent>(set->separationEvent())) {
        case SeparationEvent::Ejection: event = t.ejection_s; break;
        case SeparationEvent::Burnout: event = t.burnout_s; break;
        case SeparationEvent::UpperIgnition: event = sd.times[stage].ignition_s; break;
        case SeparationEvent::Launch: event = 0.0; break;
        case SeparationEvent::Never: break;
        }
        t.separation_s = event + set->separationDelay_s();
        sd.times.push_back(t);
    }
    if (warnings)
        for (size_t i = 1; i < stages.size(); ++i)
            if (sd.times[i].separation_s == 0.0)
                warnings->push_back({{design.sourcePath, 0, "stages"},
                                     "stage '" + stages[i]->name() + "' separates at launch, on the rail"});
    BodySpec whole;
    whole.last = stages.size() - 1;
    whole.attached.assign(sd.boosters.size(), true);
    return *buildBody(sd, whole, 0.0, true);
}
} // namespace

FlightSetup makeFlightSetup(const ResolvedDesign& design, const FlightPerturbation& perturbation, Warnings* warnings)
{
    // Checks deep in core see only values (the geometry has no body, a wind level is out of
    // range); they came from the design file, so the error names it.
    try {
        return buildSetup(design, perturbation, warnings);
    } catch (const InputError& e) {
        throw e.inFile(design.design.sourcePath);
    }
}

} // namespace loft
