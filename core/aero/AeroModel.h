#pragma once
// Aerodynamic coefficients of a rocket at a flight condition: normal force and centre of pressure
// (Barrowman with Galejs body lift and compressible fins), drag build-up, pitch damping, roll
// forcing and damping (OpenRocket techdoc 3.2-3.4; see AeroBuildUp.h, FinAero.h,
// BodyPressureDrag.h and SkinFriction.h for the methods and their limits).
//
// Every coefficient is referenced to geometry.referenceArea_m2() and referenceLength_m(); every
// position is from the nose tip, positive aft. evaluate() accepts any input without producing NaN:
// Mach < 0 or NaN -> 0, Mach above 8 -> held at 8, alpha clamped to [0, pi], a missing speed
// (<= 0) -> mach x 340.29 m/s, a missing viscosity (<= 0) -> 1.46e-5 m^2/s, a missing CG (< 0)
// -> half the body length.
#include "aero/AeroBuildUp.h"
#include "aero/SkinFriction.h"
#include "model/Assembly.h"

#include <limits>
#include <string>
#include <vector>

namespace loft {

struct FlightCondition {
    double mach = 0;            // free-stream Mach
    double alpha_rad = 0;       // total angle of attack, 0..pi
    // sin(alpha_rad) when the caller has it without the angle's round trip (the 6-DOF flight: the
    // cross flow's share of the airspeed, |v_perp| / V); outside [0, 1] or NaN (the default):
    // evaluate takes std::sin(alpha_rad).
    double sinAlpha = std::numeric_limits<double>::quiet_NaN();
    double speed_mps = 0;       // airspeed (Reynolds number for friction, damping rates)
    double kinematicViscosity = 1.46e-5; // m^2/s
    bool motorBurning = false;  // exhaust fills the base: base area minus the nozzle area
    double rollRate_radps = 0;  // about the long axis
    // Direction of the cross flow about the axis in the fins' angle convention (from the body's
    // y axis towards z, as FinAero::rollFactor and computeStability's crossFlowAngle): sets of 1
    // or 2 fins take eq. 3.52 at it. NaN (the default): their roll average, N/2.
    double crossFlowAngle_rad = AeroBuildUp::kRollAveraged;
    double pitchRate_radps = 0; // magnitude of the transverse angular rate (pitch/yaw combined)
    double cg_m = -1;           // CG from the nose tip, for the pitch damping arms; < 0: half the length
    double pitchDampingFactor = -1; // >= 0: AeroModel::pitchDampingFactor(cg_m), from a caller that keeps
                                    // it while the CG stays put; < 0: computed by evaluate
};

struct AeroCoefficients {     // all referenced to geometry.referenceArea_m2() and referenceLength_m()
    double cn = 0;              // normal force coefficient at this alpha (linear + body lift)
    double cnAlpha = 0;         // per rad, slope at alpha -> 0 for this Mach (fins + bodies, linear)
    double cp_m = 0;            // centre of pressure from the nose tip at this condition
    double ca = 0;              // axial force coefficient (magnitude, along the axis against the
                                // along-axis airflow), incl. the AoA factor of techdoc 3.4.7
    double cd0 = 0;             // zero-alpha total drag coefficient
    double cdFriction = 0, cdPressure = 0, cdBase = 0, cdParasitic = 0; // parts of cd0
    double cmDamping = 0;       // pitch damping moment coefficient (>= 0, opposes pitchRate): M = q A_ref d cmDamping
    double clForcing = 0;       // roll forcing moment coefficient from cant: M = q A_ref d clForcing (+ = roll about +x for + cant)
    double clDamping = 0;       // roll damping moment coefficient (>= 0, opposes rollRate): M = q A_ref d clDamping
};

class AeroModel {
public:
    // Tabulation of the Mach-dependent parts: a numerical resolution (linear interpolation on a
    // 0.005 step), and a top beyond any amateur rocket's Mach (above it the last value is held).
    static constexpr double kMachStep = 0.005;
    static constexpr double kMachMax = 8.0;

    // Precomputes the component build-up and tabulates its Mach dependence (about 1 ms).
    // motorNozzleRadius_m: radius of the exhaust that fills the base while the motor burns.
    AeroModel(const RocketGeometry& g, double motorNozzleRadius_m = 0);

    // Hot path: no allocation, about 0.1 us of CPU per call.
    AeroCoefficients evaluate(const FlightCondition& c) const;
    // The pitch damping moment per (pitch rate / airspeed)^2 about a CG at cg_m (< 0: half the
    // length), techdoc eqs. 3.59-3.60: what evaluate multiplies by (omega / v)^2. It depends on
    // the CG only, which stops moving at burnout, so a flight computes it once per CG.
    double pitchDampingFactor(double cg_m) const;

    // Per body segment and fin set (computed directly, not from the tables).
    std::vector<ComponentAero> contributions(double mach, double alpha_rad) const;
    // Whether any fin set's normal force depends on the cross flow's direction (1 or 2 fins):
    // a caller computes FlightCondition::crossFlowAngle_rad only then.
    bool hasRollDependentFins() const { return hasRollDependent_; }

    const RocketGeometry& geometry() const { return geometry_; }
    const AeroBuildUp& buildUp() const { return buildUp_; }

private:
    RocketGeometry geometry_;
    AeroBuildUp buildUp_;
    double nozzleArea_ = 0;
    int rows_ = 0, stride_ = 0;
    std::vector<double> table_;  // row per Mach step: drag parts, then per fin set
    double liftCentroid_ = 0;
    bool hasRollDependent_ = false;
    struct RoughGroup {
        double area;
        friction::RoughSurface surface;
    };
    std::vector<RoughGroup> rough_;
};

} // namespace loft
