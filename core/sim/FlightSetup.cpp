#include "sim/FlightSetup.h"

#include "model/PodSet.h"
#include "sim/MotorSetup.h"
#include "sim/StagingPlan.h"
#include "util/Angles.h"
#include "util/InputError.h"

#include <algorithm>
#include <cmath>

namespace loft {

double FlightSetup::thrust(double t) const
{
    const double s = perturbation.burnTimeScale;
    double f = 0;
    for (const MountedMotor& m : motors)
        if (t >= m.ignition_s)
            f += perturbation.thrustScale / s * m.motor.thrust((t - m.ignition_s) / s);
    return f;
}

MassProperties FlightSetup::massAt(double t) const
{
    MassProperties mass = dry;
    for (const MountedMotor& m : motors)
        mass += motorMassAboutNose(m.motor, m.foreX_m,
                                   t > m.ignition_s ? (t - m.ignition_s) / perturbation.burnTimeScale : 0.0);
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
        mass += motorMassAboutNose(m.motor, m.foreX_m, 0);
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
// stages' motors and their plan. A booster set that separates (separatingBoosterSet) is one
// more "stage" after the aft-most, index stageCount: lit at launch, separating from the stage it
// is attached to by its own rule; its body is one of its instances (N identical instances fly as
// one of them: mass and forces scale alike, each has its own recovery devices).
struct StagedDesign {
    const ResolvedDesign& resolved;
    const FlightPerturbation& perturbation;
    Warnings* warnings;
    std::vector<const Motor*> motors;      // per stage (and the booster set), null: none
    std::vector<StageRules> rules;
    std::vector<StageTimes> times;
    size_t stageCount = 0;                 // the rocket's stages
    const BoosterSet* booster = nullptr;   // the separating booster set, or null
    std::vector<int> boosterPath;          // its index path from the rocket
};

// The body stages first..last fly as: the rocket's stages first..last (model's rocketOfStages),
// with the separating booster set only when `last` includes it, and for the booster set alone
// one of its instances as a stage of its own.
std::unique_ptr<Rocket> bodyOfStages(const StagedDesign& sd, const Rocket& rocket, size_t first, size_t last)
{
    if (sd.booster && first == sd.stageCount) {
        auto r = std::make_unique<Rocket>();
        auto stage = std::make_unique<Stage>();
        stage->setName(sd.booster->name());
        for (const auto& c : sd.booster->children())
            stage->addChild(c->clone());
        r->addChild(std::move(stage));
        return r;
    }
    std::unique_ptr<Rocket> r = rocketOfStages(rocket, first, std::min(last, sd.stageCount - 1));
    // The booster set hangs in the aft-most stage; the path's first index is that stage's in the
    // whole rocket, `first` less in the copy.
    if (sd.booster && last + 1 == sd.stageCount) {
        Component* parent = r->child(static_cast<size_t>(sd.boosterPath[0]) - first);
        for (size_t k = 1; k + 1 < sd.boosterPath.size(); ++k)
            parent = parent->child(static_cast<size_t>(sd.boosterPath[k]));
        parent->takeChild(static_cast<size_t>(sd.boosterPath.back()));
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

// The body of stages first..last, flying from time `from` on, with its next separation (and,
// through it, every later body).
std::shared_ptr<const FlightSetup> buildBody(const StagedDesign& sd, size_t first, size_t last, double from)
{
    const Design& design = sd.resolved.design;
    const std::unique_ptr<Rocket> body = bodyOfStages(sd, *design.rocket, first, last);
    const std::vector<const Stage*> stages = stagesOf(*body);
    const bool boosterOnly = sd.booster && first == sd.stageCount;
    const bool withBooster = sd.booster && !boosterOnly && last == sd.stageCount;
    auto s = std::make_shared<FlightSetup>();
    s->perturbation = sd.perturbation;
    s->branchName = stages.front()->name();
    s->geometry = buildGeometry(*body);
    s->dry = dryMass(*body);
    if (!(s->dry.mass_kg > 0))
        throw InputError({design.sourcePath, 0, "rocket mass"}, "the rocket has no mass");

    double nozzleRadius = 0;
    for (size_t k = stages.size(); k-- > 0;) {
        const size_t i = first + k;
        const Motor* motor = sd.motors[i];
        if (!motor)
            continue;
        const MotorMountInfo mount = findMotorMount(*stages[k]);
        if (!mount.found)
            throw InputError({design.sourcePath, 0, "motor mount"},
                             "stage '" + stages[k]->name() + "' has no tube to hold its motor");
        MountedMotor m{*motor, motorForeX(mount, *motor), sd.times[i].ignition_s, stages[k]->name()};
        if (i + 1 == first + stages.size())
            nozzleRadius = 0.5 * motor->diameter_m;
        if (sd.warnings && first == 0 && last + 1 == sd.motors.size())
            for (const std::string& msg : motorFitProblems(mount, motor->diameter_m, motor->length_m))
                sd.warnings->push_back({{design.sourcePath, 0, "motor mount"}, msg});
        s->motors.push_back(std::move(m));
    }
    if (withBooster && sd.motors[sd.stageCount]) {
        // Each instance's motor, in the instance's mount (the body's frame is the rocket's here).
        const Motor& motor = *sd.motors[sd.stageCount];
        // Its path in this body: the stages before `first` are gone.
        const Component* set = body.get();
        for (size_t k = 0; k < sd.boosterPath.size(); ++k)
            set = set->child(static_cast<size_t>(sd.boosterPath[k] - (k == 0 ? static_cast<int>(first) : 0)));
        const MotorMountInfo mount = findMotorMount(*set);
        if (!mount.found)
            throw InputError({design.sourcePath, 0, "motor mount"},
                             "booster set '" + sd.booster->name() + "' has no tube to hold its motor");
        for (int j = 0; j < sd.booster->instanceCount(); ++j)
            s->motors.push_back({motor, motorForeX(mount, motor), sd.times[sd.stageCount].ignition_s,
                                 sd.booster->name()});
    }
    s->aero = std::make_shared<AeroModel>(s->geometry, nozzleRadius);
    for (size_t k = 0; k < stages.size(); ++k) {
        const StageTimes& t = sd.times[first + k];
        for (RecoveryInfo r : recoveryDevices(*stages[k])) {
            r.ejectionTime_s = t.ejection_s;
            r.separationTime_s = t.separation_s + r.delay_s;
            if (first + k + 1 < sd.times.size())
                r.lowerSeparationTime_s = sd.times[first + k + 1].separation_s + r.delay_s;
            s->recovery.push_back(r);
        }
    }
    applyLaunchConditions(*s, sd.resolved, design.conditions);
    applyOptions(*s, sd.resolved);

    // The next separation: the earliest of the stages below the first still to come.
    size_t next = 0;
    for (size_t i = first + 1; i <= last; ++i)
        if (sd.times[i].separation_s >= from && std::isfinite(sd.times[i].separation_s)
            && (next == 0 || sd.times[i].separation_s < sd.times[next].separation_s))
            next = i;
    if (next > 0) {
        auto sep = std::make_shared<StageSeparation>();
        sep->time_s = sd.times[next].separation_s;
        sep->stage = next - first < stages.size() && !boosterOnly ? stages[next - first]->name() : sd.booster->name();
        sep->upper = buildBody(sd, first, next - 1, sep->time_s);
        sep->separated = buildBody(sd, next, last, sep->time_s);
        s->nextSeparation = sep;
    }
    return s;
}

FlightSetup buildSetup(const ResolvedDesign& resolved, const FlightPerturbation& perturbation, Warnings* warnings)
{
    const Design& design = resolved.design;
    const DesignReferences& refs = *resolved.refs;
    const std::vector<const Stage*> stages = stagesOf(*design.rocket);
    if (stages.empty())
        throw InputError({design.sourcePath, 0, "stages"}, "the rocket has no stage");
    StagedDesign sd{resolved, perturbation, warnings, {}, {}, {}, 0, nullptr, {}};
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
    sd.booster = separatingBoosterSet(*design.rocket);
    if (sd.booster) {
        for (const Component* c = sd.booster; c->parent(); c = c->parent())
            sd.boosterPath.insert(sd.boosterPath.begin(), c->indexInParent());
        const Motor* m = sd.booster->motor.get();
        sd.motors.push_back(m);
        StageRules r;
        r.ignition = static_cast<int>(IgnitionEvent::Launch);
        r.separation = sd.booster->separationEvent();
        r.separationDelay_s = sd.booster->separationDelay_s();
        r.hasMotor = m != nullptr;
        r.burnTime_s = m ? m->burnTime_s() * perturbation.burnTimeScale : 0.0;
        r.hasEjection = m && !sd.booster->motorPlugged();
        r.ejectionDelay_s = sd.booster->motorDelay_s();
        sd.rules.push_back(r);
    }
    sd.times = planStaging(sd.rules);
    if (warnings)
        for (size_t i = 1; i < stages.size(); ++i)
            if (sd.times[i].separation_s == 0.0)
                warnings->push_back({{design.sourcePath, 0, "stages"},
                                     "stage '" + stages[i]->name() + "' separates at launch, on the rail"});
    FlightSetup s = *buildBody(sd, 0, sd.rules.size() - 1, 0.0);
    return s;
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
