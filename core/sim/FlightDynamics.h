#pragma once
// Equations of motion of the rocket in each flight phase (OpenRocket techdoc 4.2; Box, Bishop &
// Hunt 2011), as the right-hand side for the Dormand-Prince integrator.
//
// Frame: launch-site east-north-up (x east, y north, z up), origin at the foot of the rail.
// Body frame: x along the rocket's axis toward the nose. State (13 numbers): position (m),
// velocity (m/s), orientation quaternion body->world (w, x, y, z), angular momentum in the world
// frame (kg m^2/s). Every quantity that depends on time (thrust, mass, CG, inertia) is evaluated
// at the stage's own time t (seed-errata 4).
#include "sim/AltitudeTable.h"
#include "sim/FlightSetup.h"

#include <Eigen/Core>

#include <limits>
#include <vector>

namespace loft {

// Where each quantity sits in FlightState.
namespace state {
constexpr int Position = 0;          // east, north, up from the foot of the rail (m)
constexpr int East = 0, North = 1, Up = 2;
constexpr int Velocity = 3;          // world frame (m/s)
constexpr int VerticalSpeed = 5;
constexpr int Quaternion = 6;        // body -> world, w, x, y, z (unit)
constexpr int AngularMomentum = 10;  // world frame (kg m^2/s)
constexpr int Size = 13;
} // namespace state

using FlightState = Eigen::Matrix<double, state::Size, 1>;

enum class FlightPhase {
    Rail,     // 1-DOF along the rail; the rail carries the normal force
    Free,     // 6-DOF
    Descent,  // 3-DOF point mass under the deployed recovery devices
};

// Everything derived at one (t, y): what the time series shows and the summary tracks.
struct FlightDiagnostics {
    Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
    Eigen::Vector3d wind = Eigen::Vector3d::Zero();
    double airspeed_mps = 0, mach = 0, alpha_rad = 0, thrust_n = 0, mass_kg = 0, cg_m = 0,
           cp_m = 0, margin_cal = 0, cd = 0, drag_n = 0, density_kgm3 = 0, rollRate_radps = 0;
};

class FlightDynamics {
public:
    explicit FlightDynamics(const FlightSetup& setup);

    // Unit vector along the rail, pointing up it.
    const Eigen::Vector3d& railDirection() const { return rail_; }
    // The state on the pad: at rest, axis along the rail.
    FlightState initialState() const;

    FlightState derivative(FlightPhase phase, double t, const FlightState& y,
                           FlightDiagnostics* diag = nullptr) const;

    // Sum of C_D * A of the deployed recovery devices (Descent phase).
    void setDescentCdA(double cdA_m2) { descentCdA_ = cdA_m2; }
    double descentCdA() const { return descentCdA_; }

    const FlightSetup& setup() const { return s_; }

private:
    FlightState railDerivative(double t, const FlightState& y, FlightDiagnostics* d) const;
    FlightState freeDerivative(double t, const FlightState& y, FlightDiagnostics* d) const;
    FlightState descentDerivative(double t, const FlightState& y, FlightDiagnostics* d) const;
    // The moment of off-axis thrust (FlightSetup::thrustMoment, `moment`) in the world frame, R
    // the body -> world rotation; zero for motors on the axis and symmetric clusters of like
    // motors. On the rail the rail carries it.
    static Eigen::Vector3d thrustTorque(const LateralOffset& moment, const Eigen::Matrix3d& R);
    // Axial drag coefficient at Mach `mach` from the chosen drag model, given the build-up's
    // value `buildUp` at this condition and its zero-alpha part `buildUpCd0`.
    double axialCoefficient(double mach, bool burning, double buildUp, double buildUpCd0) const;
    // What depends on the time alone: setup.massAt(t), setup.thrustAndMoment(t) and the wind's
    // gust factor at t, the same values, with what does not change during the flight computed
    // once. The last time's are kept: the integrator evaluates two stages of every step at the
    // step's end (Dormand-Prince's c_6 = c_7 = 1), and the observer revisits step ends.
    struct TimeTerms {
        double t = std::numeric_limits<double>::quiet_NaN();  // NaN: none yet (NaN != any t)
        MassProperties mass;
        FlightSetup::Thrust thrust;
        double gustFactor = 1;
    };
    const TimeTerms& timeTerms(double t) const;
    MassProperties massAt(double t) const;
    FlightSetup::Thrust thrustAt(double t) const;
    double gravityAt(double altitudeMsl_m) const;
    // The air at altitude z above the rail's foot (density, speed of sound and viscosity:
    // AltitudeTable::motionAt; temperature and pressure are not filled) and the wind there with
    // the gust factor `gust` (world frame), from the flight's AltitudeTable.
    void airAndWind(double z_m, double gust, AirState& air, Eigen::Vector3d& wind) const;

    const FlightSetup& s_;
    Eigen::Vector3d rail_;
    double descentCdA_ = 0;
    MassProperties spentMass_;  // the mass once every motor is spent
    double spentTime_ = 0;      // from then on
    double thrustEnd_ = 0;      // past this no motor thrusts (spentTime_ and a margin for rounding)
    double normalGravity_ = 0;  // at the site's latitude
    double refArea_ = 0;        // setup.geometry.referenceArea_m2()
    bool buildUpDragOnly_ = true;  // no user C_D at any Mach (axialCoefficient: the build-up's)
    mutable double dampingCg_ = std::numeric_limits<double>::quiet_NaN();  // CG of dampingFactor_ (NaN: none yet)
    mutable double dampingFactor_ = 0;   // AeroModel::pitchDampingFactor(dampingCg_)
    mutable TimeTerms timeTerms_;  // of the last time asked (one flight, one thread)
    // Where each motor's curve was last read (setup.motors[i]'s), for the burn's mass and thrust:
    // per flight, never in the Motor, which a Monte Carlo's threads share (motor/Motor.h).
    mutable std::vector<MotorCurveHint> curveHints_;
    mutable FlightDiagnostics scratch_;  // freeDerivative's diagnostics when the caller wants none
    mutable AltitudeTable altitudeTable_;  // fills itself as the flight climbs (one flight, one thread)
};

} // namespace loft
