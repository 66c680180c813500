#include "sim/FlightSetup.h"

#include "sim/MotorSetup.h"
#include "util/Angles.h"
#include "util/InputError.h"

#include <algorithm>
#include <cmath>

namespace loft {

double FlightSetup::thrust(double t) const
{
    if (!hasMotor)
        return 0;
    const double s = perturbation.burnTimeScale;
    return perturbation.thrustScale / s * motor.thrust(t / s);
}

MassProperties FlightSetup::massAt(double t) const
{
    MassProperties m = dry;
    if (hasMotor)
        m += motorMassAboutNose(motor, motorForeX_m, t / perturbation.burnTimeScale);
    return m;
}

double FlightSetup::gravityAt(double altitudeMsl_m) const
{
    return uniformGravity_mps2 > 0 ? uniformGravity_mps2 : gravity(altitudeMsl_m, latitude_deg);
}

double FlightSetup::burnoutTime() const
{
    return hasMotor ? motor.burnTime_s() * perturbation.burnTimeScale : 0.0;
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
    // aft guide passes the rail's top end (seed-errata 7: not when the CG has moved one length).
    s.railTravel_m = std::max(1e-3, s.railLength_m - (s.geometry.length_m - s.geometry.aftGuideX_m));
}

namespace {

FlightSetup buildSetup(const ResolvedDesign& resolved, const FlightPerturbation& perturbation, Warnings* warnings)
{
    const Design& design = resolved.design;
    const DesignReferences& refs = *resolved.refs;
    FlightSetup s;
    s.perturbation = perturbation;
    const Rocket& rocket = *design.rocket;
    s.geometry = buildGeometry(rocket);
    s.dry = dryMass(rocket);
    if (!(s.dry.mass_kg > 0))
        throw InputError({design.sourcePath, 0, "rocket mass"}, "the rocket has no mass");

    if (refs.motor) {
        s.motor = *refs.motor;
        s.hasMotor = true;
    }
    const MotorMountInfo mount = findMotorMount(rocket);
    double nozzleRadius = 0;
    if (s.hasMotor) {
        if (!mount.found)
            throw InputError({design.sourcePath, 0, "motor mount"}, "the rocket has no tube to hold the motor");
        s.motorForeX_m = motorForeX(mount, s.motor);
        nozzleRadius = 0.5 * s.motor.diameter_m;
        if (warnings)
            for (const std::string& msg : motorFitProblems(mount, s.motor.diameter_m, s.motor.length_m))
                warnings->push_back({{design.sourcePath, 0, "motor mount"}, msg});
    }
    s.aero = std::make_shared<AeroModel>(s.geometry, nozzleRadius);
    s.recovery = recoveryDevices(rocket);

    applyLaunchConditions(s, resolved, design.conditions);

    const SimulationOptions& o = design.options;
    s.rtol = o.get(SimulationOptions::Rtol);
    s.maxStep_s = o.get(SimulationOptions::MaxStep);
    s.outputInterval_s = o.get(SimulationOptions::OutputInterval);
    s.maxTime_s = o.get(SimulationOptions::MaxTime);
    s.motorDelay_s = o.get(SimulationOptions::MotorDelay);
    s.motorPlugged = o.get(SimulationOptions::MotorPlugged) != 0;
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
