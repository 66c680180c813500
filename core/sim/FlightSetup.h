#pragma once
// An immutable snapshot of everything one flight needs, built once from a Design and a motor.
// The integrator's right-hand side reads only this (never the component tree), so a flight can
// run in a worker thread while the user edits, and Monte Carlo can build one per draw cheaply.
#include "aero/AeroModel.h"
#include "atmosphere/Atmosphere.h"
#include "aero/DragTable.h"
#include "atmosphere/Wind.h"
#include "model/Assembly.h"
#include "model/Design.h"
#include "motor/Motor.h"
#include "sim/ResolvedDesign.h"

#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace loft {

// Multipliers and offsets Monte Carlo applies to one draw; the identity by default.
struct FlightPerturbation {
    double thrustScale = 1;    // thrust multiplied, impulse scales with it
    double burnTimeScale = 1;  // time axis of the thrust curve stretched, impulse kept
    double cdScale = 1;
    double cnaScale = 1;
    double cpShift_m = 0;      // added to the CP (positive aft)
    double chuteCdScale = 1;
};

// One motor of the body a FlightSetup flies, in its stage's mount: one copy on the axis, or one
// copy at each of `instances` (a cluster's tubes, a booster set's instances), all lit together.
struct MountedMotor {
    Motor motor;
    double foreX_m = 0;            // fore end of the motor from the body's nose tip
    // Flight time of its ignition (the staging plan's, burn-time scale applied); infinite: it
    // never ignites in this flight and is carried at its loaded mass.
    double ignition_s = 0;
    std::string stage;             // the stage it belongs to
    // Where each copy sits across the axis; empty: one copy on the axis. Set with setInstances.
    std::vector<LateralOffset> instances;
    // offsetSum(instances): the lever of the copies' equal thrusts, exactly zero for a pattern
    // symmetric about the axis; zero for every motor of a flight flown with its thrust on the
    // axis (withAxialThrust), whose copies keep their places for mass and inertia.
    LateralOffset lever;
    bool fires() const { return std::isfinite(ignition_s) && motor.totalImpulse_ns() > 0; }
    int copies() const { return instances.empty() ? 1 : static_cast<int>(instances.size()); }
    void setInstances(std::vector<LateralOffset> at)
    {
        instances = std::move(at);
        lever = offsetSum(instances);
    }
};

struct FlightSetup;

// The next separation of a body's stages: at time_s the stage `stage` and everything below it
// (`separated`) leave the stack, and `upper` flies on. Both are complete set-ups of their own
// (geometry, mass, aerodynamics, motors, recovery devices) in their own frame (x from their own
// fore end); each may hold its own next separation.
struct StageSeparation {
    double time_s = 0;
    std::string stage;
    std::shared_ptr<const FlightSetup> upper, separated;
};

struct FlightSetup {
    // The branch this set-up flies: the uppermost stage's name for the stack that leaves the
    // pad (the main branch), the separated stage's for one that separated.
    std::string branchName;
    RocketGeometry geometry;
    std::shared_ptr<const AeroModel> aero;
    MassProperties dry;            // about the nose tip
    // The motors of this body's stages, aft-most stage first; empty: none.
    std::vector<MountedMotor> motors;
    std::shared_ptr<const StageSeparation> nextSeparation;  // null: none
    std::vector<RecoveryInfo> recovery;
    Atmosphere atmosphere = Atmosphere::standard();
    WindModel wind = WindModel::none();
    double siteElevation_m = 0;
    double latitude_deg = 45;
    double railLength_m = 1.5;
    double railInclination_rad = 0;
    double railAzimuth_rad = 0;
    double railTravel_m = 1.5;     // distance the rocket moves before its aft guide clears the rail
    // Set by makeFlightSetup from the design (SimulationOptions::Rtol, whose default is stated
    // once, in model/Design.cpp); this initial value only serves setups built by hand in tests.
    double rtol = 1e-6;
    double maxStep_s = 0.1;
    double outputInterval_s = 0.05;
    double maxTime_s = 3600;
    int dragModel = SimulationOptions::DragBuildUp;
    double constantCd = 0.5;
    std::optional<DragTable> dragPowerOff, dragPowerOn;
    double dragScalePowerOff = 1, dragScalePowerOn = 1;  // the tables' multipliers
    bool tableCdAsGiven = false;   // true: a table's C_D at every angle of attack (no growth)
    FlightPerturbation perturbation;
    // > 0: a uniform gravity field of this strength instead of g(altitude, latitude). Used to
    // check the integrator against closed-form ballistics; designs never set it.
    double uniformGravity_mps2 = 0;

    double gravityAt(double altitudeMsl_m) const;

    bool hasMotor() const { return !motors.empty(); }
    // The motor that lifts the rocket off: the aft-most stage's (the design's motor); an empty
    // motor if there is none.
    const Motor& liftoffMotor() const;
    // Every motor at its loaded mass (before any ignition), about the nose tip.
    MassProperties loadedMotorMass() const;
    // Thrust at time t including the perturbation, N (every burning motor, every copy).
    double thrust(double t) const { return thrustAndMoment(t).force_n; }
    // The moment of the thrust about the body's axis line at time t, body frame (N m): each
    // motor's copies push along +x at their offsets (y, z), so r x F = (0, z F, -y F) summed; the
    // axial part of the lever is parallel to the thrust and adds nothing, so the moment is the
    // same about any point of the axis (the CG). Exactly zero for symmetric clusters and booster
    // sets of like motors (MountedMotor::lever), so those fly as they did on the axis.
    LateralOffset thrustMoment(double t) const { return thrustAndMoment(t).moment; }
    // Both of the above from one pass over the motors, each motor's curve read once (what the
    // 6-DOF right-hand side takes at every evaluation).
    struct Thrust {
        double force_n = 0;
        LateralOffset moment;
    };
    // `hints`, in this and massAt: null, or one MotorCurveHint per motor (hints[i] for
    // motors[i]) that the caller keeps for one flight (FlightDynamics): the same bits, each
    // curve searched from where the last time was found (motor/Motor.h).
    Thrust thrustAndMoment(double t, MotorCurveHint* hints = nullptr) const;
    // The thrust of one copy of motor m at time t, N: the curve at the motor's own time
    // (t - ignition) / burnTimeScale, times thrustScale / burnTimeScale (the impulse scales with
    // thrustScale only); 0 before its ignition. The one statement of the per-copy formula.
    double copyThrust(const MountedMotor& m, double t, MotorCurveHint* hint = nullptr) const;
    // Whole-body mass properties at time t (dry + motors), CG from the nose tip.
    MassProperties massAt(double t, MotorCurveHint* hints = nullptr) const;
    // Flight time of motor i's burnout (ignition + burn time, scaled); infinite if it never fires.
    double burnoutTime(size_t i) const;
    // The last burnout of the motors that fire (0 if none): from then on mass and thrust are
    // constant.
    double lastBurnoutTime() const;
    // The zero-lift C_D the user set instead of the build-up (the constant or the power-off /
    // power-on table at this Mach times the table's scale, before the perturbation's drag
    // scale); nullopt for the build-up.
    std::optional<double> userZeroLiftCd(double mach, bool motorBurning) const;
};

// Builds the snapshot from a design and its references (resolveDesign) with `perturbation`;
// opens no file. A rocket of several stages gets its staging plan (core/sim/StagingPlan.h): each
// stage's ignition and separation times, and the set-ups of the stack after each separation and
// of each separated part (FlightSetup::nextSeparation); every booster set of every stage
// (model/PodSet.h: separatingBoosterSets) is one more such part, its motors lit at launch,
// leaving the stage that holds it by its own rule, its branch one of its instances. Throws InputError for anything the user must fix (bad geometry, no motor mount,
// a drag model or atmosphere table the references do not hold). Motor-fit warnings go to
// `warnings`.
FlightSetup makeFlightSetup(const ResolvedDesign& design, const FlightPerturbation& perturbation = {},
                            Warnings* warnings = nullptr);

// `s` and every set-up it separates into (nextSeparation's upper and separated parts, to any
// depth), each changed by `change`; the separated set-ups are shared and immutable, so each one
// is copied.
FlightSetup withEveryBody(FlightSetup s, const std::function<void(FlightSetup&)>& change);

// `s` with every motor's thrust along the rocket's axis, in every body it flies as: each motor's
// lever is zero, so thrustMoment is zero at every time, while each copy's mass, CG and inertia
// stay at its place and the thrust is unchanged. OpenRocket's model (it does not model
// off-center thrust: its maintainer in openrocket/openrocket PR #3122), for comparing with it
// (`loft-cli simulate --axial-thrust`, `ork-compare --axial-thrust`). Applied once to the built
// set-up: the flight's per-step code does not know about it.
FlightSetup withAxialThrust(FlightSetup s);

// Sets the site, atmosphere, wind and rail of `s` from launch conditions `c` (those of `design`
// or a Monte Carlo draw of them); s.geometry must already be built. An atmosphere table and a
// weather file are the ones in design.refs; the weather file's profile is the one at
// c.launchTime_s (a Monte Carlo draw's own instant), and wins over the table and the site
// values, its wind over the wind levels and the constant wind (ResolvedDesign.h). The turbulence series covers turbulenceDuration_s (0:
// kTurbulenceDuration_s, or the maximum flight time if shorter); it is generated sample by
// sample from its seed, so a shorter series is a prefix of a longer one, and beyond its end it
// continues mirrored. Throws InputError.
//
// kTurbulenceDuration_s: ten minutes, longer than any flight but a long drift under a main chute
// (a choice, not a measurement; a longer flight meets the series mirrored).
constexpr double kTurbulenceDuration_s = 600;
void applyLaunchConditions(FlightSetup& s, const ResolvedDesign& design, const LaunchConditions& c,
                           double turbulenceDuration_s = 0);

} // namespace loft
