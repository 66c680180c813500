#include "montecarlo/DrawSetup.h"

#include <algorithm>
#include <cmath>

namespace loft {

namespace {

void scaleMotor(Motor& motor, double scale)
{
    motor.totalMass_kg *= scale;
    motor.propellantMass_kg *= scale;
    for (double& m : motor.mass_kg)
        m *= scale;
    if (motor.detail) {
        // The design's motor model scales the same way: every mass, inertia and the curve
        // (grains: their density, so the burn-back keeps its geometry).
        auto d = std::make_shared<MotorDetail>(*motor.detail);
        d->dryMass_kg *= scale;
        d->propellantMass_kg *= scale;
        if (d->dryIxx_kgm2)
            *d->dryIxx_kgm2 *= scale;
        if (d->dryIyy_kgm2)
            *d->dryIyy_kgm2 *= scale;
        if (d->grains)
            d->grains->density_kgm3 *= scale;
        for (double& m : d->curveMass_kg)
            m *= scale;
        motor.detail = d;
    }
    motor.finalize();
}

// The draw's launch conditions (when given) and set-up factors on `s` and on every body it
// separates into (the stack after a separation, each separated part), which fly the same draw.
// The bodies of one flight fly in the same air: each gets the conditions without turbulence and
// then the wind of the first body, whose turbulence series (the costly part: WindModel shares
// it) it would otherwise generate again, sample for sample the same. The staging plan's times
// are those `s` was built with: a drawn burn-time scale must already be in them (setupForDraw).
void applyDraw(FlightSetup& s, const SetupDispersion& f, const ResolvedDesign& resolved,
               const LaunchConditions* conditions, double turbulenceDuration_s, const WindModel* sharedWind)
{
    if (conditions) {
        if (sharedWind) {
            LaunchConditions calm = *conditions;
            calm.props.set(LaunchConditions::Turbulence, 0);
            applyLaunchConditions(s, resolved, calm, turbulenceDuration_s);
            s.wind = *sharedWind;
        } else {
            applyLaunchConditions(s, resolved, *conditions, turbulenceDuration_s);
        }
    }
    s.perturbation.thrustScale *= f.thrustScale;
    s.perturbation.burnTimeScale *= f.burnTimeScale;
    s.perturbation.cdScale *= f.cdScale;
    s.perturbation.cnaScale *= f.cnaScale;
    s.perturbation.cpShift_m += f.cpShift_m;
    s.perturbation.chuteCdScale *= f.chuteCdScale;
    if (f.motorMassScale != 1)
        for (MountedMotor& m : s.motors)
            scaleMotor(m.motor, f.motorMassScale);
    // A heavier or lighter build of the same shape: mass and inertias scale together.
    s.dry.mass_kg *= f.rocketMassScale;
    s.dry.ixx_kgm2 *= f.rocketMassScale;
    s.dry.iyy_kgm2 *= f.rocketMassScale;
    s.dry.cg_m += f.rocketCgShift_m;
    if (s.nextSeparation) {
        const WindModel* wind = sharedWind ? sharedWind : &s.wind;
        auto sep = std::make_shared<StageSeparation>(*s.nextSeparation);
        auto upper = std::make_shared<FlightSetup>(*sep->upper);
        auto separated = std::make_shared<FlightSetup>(*sep->separated);
        applyDraw(*upper, f, resolved, conditions, turbulenceDuration_s, wind);
        applyDraw(*separated, f, resolved, conditions, turbulenceDuration_s, wind);
        sep->upper = upper;
        sep->separated = separated;
        s.nextSeparation = sep;
    }
}

} // namespace

// Whether the flight's timing follows from its motors' burn times: a motor lit after launch (at
// an event of the stage below) or a separation (planned from a burnout or an ejection).
bool timedByBurnTimes(const FlightSetup& s)
{
    if (s.nextSeparation)
        return true;
    for (const MountedMotor& m : s.motors)
        if (m.ignition_s != 0)
            return true;
    return false;
}

FlightSetup setupForDraw(const ResolvedDesign& nominal, const FlightSetup& nominalSetup, const DispersionPlan& plan,
                         const std::vector<double>& values, bool allowReuse, double turbulenceDuration_s)
{
    SetupDispersion factors = plan.setupDispersion(values);
    // A drawn burn time moves every burnout, so every ignition and separation planned from one
    // ("at burnout + delay"): such a flight is planned again (full path), the nominal's plan
    // cannot be reused.
    const bool replan = factors.burnTimeScale != 1 && timedByBurnTimes(nominalSetup);
    if (allowReuse && !plan.changesRocketOrOptions() && !replan) {
        FlightSetup s = nominalSetup;
        LaunchConditions c = nominal.design.conditions;
        plan.applyToConditions(c, values);
        applyDraw(s, factors, nominal, &c, turbulenceDuration_s, nullptr);
        return s;
    }
    // The rocket rebuilt with the draw, in calm air; the draw's conditions (and turbulence, once
    // for all bodies) are applied after, as on the reuse path: the same set-up makeFlightSetup
    // would build from the drawn design.
    Design d(nominal.design);
    plan.applyToDesign(d, values);
    const LaunchConditions c = d.conditions;
    d.conditions.props.set(LaunchConditions::Turbulence, 0);
    const ResolvedDesign drawn = nominal.withDesign(std::move(d));
    // The burn-time scale goes into the staging plan (makeFlightSetup plans with it), once.
    FlightPerturbation timing;
    timing.burnTimeScale = factors.burnTimeScale;
    FlightSetup s = makeFlightSetup(drawn, timing);
    factors.burnTimeScale = 1;
    applyDraw(s, factors, drawn, &c, turbulenceDuration_s, nullptr);
    return s;
}

} // namespace loft
