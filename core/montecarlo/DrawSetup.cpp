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

// The draw's set-up factors on `s` and on every body it separates into (the stack after a
// separation, each separated part), which fly the same draw. The staging plan's times stay
// the nominal's: a burn-time draw moves a burnout, not the separation planned from it.
void applyDraw(FlightSetup& s, const SetupDispersion& f, const ResolvedDesign& nominal,
               const LaunchConditions* conditions, double turbulenceDuration_s)
{
    if (conditions)
        applyLaunchConditions(s, nominal, *conditions, turbulenceDuration_s);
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
        auto sep = std::make_shared<StageSeparation>(*s.nextSeparation);
        auto upper = std::make_shared<FlightSetup>(*sep->upper);
        auto separated = std::make_shared<FlightSetup>(*sep->separated);
        applyDraw(*upper, f, nominal, conditions, turbulenceDuration_s);
        applyDraw(*separated, f, nominal, conditions, turbulenceDuration_s);
        sep->upper = upper;
        sep->separated = separated;
        s.nextSeparation = sep;
    }
}

} // namespace

FlightSetup setupForDraw(const ResolvedDesign& nominal, const FlightSetup& nominalSetup, const DispersionPlan& plan,
                         const std::vector<double>& values, bool allowReuse, double turbulenceDuration_s)
{
    FlightSetup s;
    LaunchConditions c = nominal.design.conditions;
    const LaunchConditions* conditions = nullptr;
    if (allowReuse && !plan.changesRocketOrOptions()) {
        s = nominalSetup;
        plan.applyToConditions(c, values);
        conditions = &c;
    } else {
        Design d(nominal.design);
        plan.applyToDesign(d, values);
        s = makeFlightSetup(nominal.withDesign(std::move(d)));
    }
    applyDraw(s, plan.setupDispersion(values), nominal, conditions, turbulenceDuration_s);
    return s;
}

} // namespace loft
