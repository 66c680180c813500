#include "sim/FlightDynamics.h"

#include "util/AngleFromCosSin.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace loft {

namespace {
using Vec3 = Eigen::Vector3d;

Eigen::Quaterniond orientation(const FlightState& y)
{
    Eigen::Quaterniond q(y[state::Quaternion], y[state::Quaternion + 1], y[state::Quaternion + 2], y[state::Quaternion + 3]);
    q.normalize();
    return q;
}
} // namespace

FlightDynamics::FlightDynamics(const FlightSetup& setup)
    : s_(setup), curveHints_(setup.motors.size()),
      altitudeTable_(setup.atmosphere, setup.wind, setup.siteElevation_m)
{
    const double i = setup.railInclination_rad, az = setup.railAzimuth_rad;
    rail_ = Vec3(std::sin(i) * std::sin(az), std::sin(i) * std::cos(az), std::cos(i));
    // Motor::massState holds the mass state from the end of the burn on; any time past the last
    // burnout gives that state (one extra second clears the rounding of the burn-time scale).
    spentTime_ = setup.lastBurnoutTime();
    spentMass_ = setup.massAt(spentTime_ + setup.perturbation.burnTimeScale);
    normalGravity_ = normalGravity(setup.latitude_deg);
    // Motor::thrust is 0 past the curve's last point, i.e. for (t - ignition) / scale beyond the
    // burn time: past the last burnout by more than rounding (1e-9 relative) for every motor.
    thrustEnd_ = spentTime_ + 1e-9 * std::max(1.0, std::abs(spentTime_));
    refArea_ = setup.geometry.referenceArea_m2();
    // Whether the drag model is the build-up's at every Mach and motor state: userZeroLiftCd's
    // answer (a value or none) depends on the model and the tables present, not on the Mach.
    buildUpDragOnly_ = !setup.userZeroLiftCd(0.0, false) && !setup.userZeroLiftCd(0.0, true);
}

FlightSetup::Thrust FlightDynamics::thrustAt(double t) const
{
    return t > thrustEnd_ ? FlightSetup::Thrust{} : s_.thrustAndMoment(t, curveHints_.data());
}

MassProperties FlightDynamics::massAt(double t) const
{
    // Past every burnout nothing changes (the clamp in Motor::massState).
    if (t >= spentTime_)
        return spentMass_;
    return s_.massAt(t, curveHints_.data());
}

double FlightDynamics::gravityAt(double altitudeMsl_m) const
{
    // As FlightSetup::gravityAt, with the latitude's sine taken once.
    return s_.uniformGravity_mps2 > 0 ? s_.uniformGravity_mps2 : gravityAtAltitude(normalGravity_, altitudeMsl_m);
}

const FlightDynamics::TimeTerms& FlightDynamics::timeTerms(double t) const
{
    if (t != timeTerms_.t) {
        timeTerms_.t = t;
        timeTerms_.mass = massAt(t);
        timeTerms_.thrust = thrustAt(t);
        timeTerms_.gustFactor = s_.wind.gustFactorAt(t);
    }
    return timeTerms_;
}

void FlightDynamics::airAndWind(double z, double gust, AirState& air, Vec3& wind) const
{
    WindSample mean;
    altitudeTable_.motionAt(z, air, mean);  // density, speed of sound, viscosity: all that is read
    // WindModel::velocityAt's gust factor on the tabulated mean (1 exactly in a steady wind).
    wind = Vec3(mean.east_mps * gust, mean.north_mps * gust, 0.0);
}

FlightState FlightDynamics::initialState() const
{
    FlightState y = FlightState::Zero();
    Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitX(), rail_);
    // The roll on the rail matters only to sets of 1 or 2 fins (eq. 3.52 at the cross flow's
    // direction in the body frame). They start as OpenRocket's rocket does, whose orientation on a
    // vertical rod is the identity (its lateral axes along the world's x and y): the fins' zero,
    // the body y axis, along world x (east), body z along world y. FromTwoVectors alone puts body
    // y along world y, 90 deg away (their sin^2 swapped). Other rockets keep today's start, bit
    // for bit: their forces do not depend on the roll.
    if (s_.aero->hasRollDependentFins())
        q = q * Eigen::Quaterniond(Eigen::AngleAxisd(-M_PI / 2, Vec3::UnitX()));
    y[state::Quaternion] = q.w();
    y[state::Quaternion + 1] = q.x();
    y[state::Quaternion + 2] = q.y();
    y[state::Quaternion + 3] = q.z();
    return y;
}

FlightState FlightDynamics::derivative(FlightPhase phase, double t, const FlightState& y,
                                       FlightDiagnostics* d) const
{
    switch (phase) {
    case FlightPhase::Rail: return railDerivative(t, y, d);
    case FlightPhase::Free: return freeDerivative(t, y, d);
    case FlightPhase::Descent: return descentDerivative(t, y, d);
    }
    return FlightState::Zero();
}

double FlightDynamics::axialCoefficient(double mach, bool burning, double buildUp,
                                        double buildUpCd0) const
{
    if (buildUpDragOnly_)
        return buildUp * s_.perturbation.cdScale;
    const std::optional<double> cd0 = s_.userZeroLiftCd(mach, burning);
    if (!cd0)
        return buildUp * s_.perturbation.cdScale;
    // A user C_D replaces the zero-alpha drag; the build-up's growth with angle of attack
    // (techdoc 3.4.7) is kept as a ratio, unless the table is to be used as given at every angle
    // (RocketPy's way: its drag curves are C_D(Mach) only).
    const bool grow = !(s_.tableCdAsGiven && s_.dragModel == SimulationOptions::DragTable);
    const double aoaFactor = grow && buildUpCd0 > 0 ? buildUp / buildUpCd0 : 1.0;
    return *cd0 * aoaFactor * s_.perturbation.cdScale;
}

FlightState FlightDynamics::railDerivative(double t, const FlightState& y, FlightDiagnostics* d) const
{
    FlightState dy = FlightState::Zero();
    const Vec3 p = y.segment<3>(state::Position), v = y.segment<3>(state::Velocity);
    const TimeTerms& tt = timeTerms(t);
    const MassProperties& m = tt.mass;
    AirState air;
    Vec3 w;
    airAndWind(p.z(), tt.gustFactor, air, w);
    const double g = gravityAt(s_.siteElevation_m + p.z());
    const double thrust = tt.thrust.force_n;
    const Vec3 vRel = v - w;
    const double V = vRel.norm();
    const double vAlong = vRel.dot(rail_);

    FlightCondition fc;
    fc.speed_mps = V;
    fc.mach = V / air.speedOfSound_mps;
    fc.kinematicViscosity = air.kinematicViscosity();
    fc.motorBurning = thrust > 0;
    const AeroCoefficients ac = s_.aero->evaluate(fc);
    const double ca = axialCoefficient(fc.mach, fc.motorBurning, ac.ca, ac.cd0);
    // Only the axial part of the air force acts along the rail; the rail carries the rest.
    const double drag = 0.5 * air.density_kgm3 * std::abs(vAlong) * vAlong
                        * refArea_ * ca;
    // Only gravity's component along the rail acts on the rocket (seed-errata 7).
    double a = (thrust - drag) / m.mass_kg - g * rail_.z();
    const double s = p.dot(rail_), sDot = v.dot(rail_);
    if (s <= 0 && sDot <= 0 && a < 0)
        a = 0;  // still resting on the pad: the launcher holds it up
    dy.segment<3>(state::Position) = v;
    dy.segment<3>(state::Velocity) = a * rail_;
    if (d) {
        d->acceleration = a * rail_;
        d->wind = w;
        d->airspeed_mps = V;
        d->mach = fc.mach;
        d->alpha_rad = 0;
        d->thrust_n = thrust;
        d->mass_kg = m.mass_kg;
        d->cg_m = m.cg_m;
        d->cp_m = ac.cp_m + s_.perturbation.cpShift_m;
        d->margin_cal = (d->cp_m - m.cg_m) / s_.geometry.referenceLength_m();
        d->cd = ca;
        d->drag_n = drag;
        d->density_kgm3 = air.density_kgm3;
    }
    return dy;
}

Eigen::Vector3d FlightDynamics::thrustTorque(const LateralOffset& m, const Eigen::Matrix3d& R)
{
    if (m.y_m == 0 && m.z_m == 0)
        return Vec3::Zero();
    return R.col(1) * m.y_m + R.col(2) * m.z_m;
}

FlightState FlightDynamics::freeDerivative(double t, const FlightState& y, FlightDiagnostics* d) const
{
    FlightState dy;  // every component is set below
    const Vec3 p = y.segment<3>(state::Position), v = y.segment<3>(state::Velocity), L = y.segment<3>(state::AngularMomentum);
    const Eigen::Quaterniond q = orientation(y);
    const Eigen::Matrix3d R = q.toRotationMatrix();  // Eigen's is the correct 1 - 2(y^2 + z^2) form (errata 1)
    const TimeTerms& tt = timeTerms(t);
    const MassProperties& m = tt.mass;
    const double altMsl = s_.siteElevation_m + p.z();
    AirState air;
    Vec3 w;
    airAndWind(p.z(), tt.gustFactor, air, w);
    const double g = gravityAt(altMsl);
    const FlightSetup::Thrust& th = tt.thrust;
    const double thrust = th.force_n;
    const Vec3 vRel = v - w;
    const double V = vRel.norm();
    const Vec3 axis = R.col(0);  // body x in world

    // Angular velocity from angular momentum: omega = R I^-1 R^T L (errata 5), with the inertia
    // of this instant (it falls as propellant burns).
    Vec3 omegaBody = R.transpose() * L;
    omegaBody.x() /= std::max(m.ixx_kgm2, 1e-12);
    omegaBody.y() /= std::max(m.iyy_kgm2, 1e-12);
    omegaBody.z() /= std::max(m.iyy_kgm2, 1e-12);
    const Vec3 omega = R * omegaBody;
    const double rollRate = omega.dot(axis);
    const Vec3 omegaPerp = omega - rollRate * axis;

    Vec3 force = thrust * axis - m.mass_kg * g * Vec3::UnitZ();  // thrust along +x (errata: eq. 41)
    Vec3 torque = thrustTorque(th.moment, R);
    FlightDiagnostics& dg = d ? *d : scratch_;  // every field the 6-DOF sets is set below
    dg.cp_m = m.cg_m;
    if (V > 1e-3) {
        const double vAxial = axis.dot(vRel);
        const double cosA = std::clamp(vAxial / V, -1.0, 1.0);
        // The cross flow: the airspeed's part across the axis. Its share of V is sin(alpha),
        // exactly as the angle's sine and better conditioned near alpha = 0 than sin(acos(cos
        // alpha)); the angle itself, for the fins' stall limit, the axial drag factor and the
        // diagnostics (tumble check), from that sine where it is small (util/AngleFromCosSin.h).
        const Vec3 cross = vRel - vAxial * axis;
        const double crossNorm = cross.norm();
        FlightCondition fc;
        fc.sinAlpha = std::min(crossNorm / V, 1.0);
        fc.alpha_rad = angleFromCosSin(cosA, fc.sinAlpha);
        fc.speed_mps = V;
        fc.mach = V / air.speedOfSound_mps;
        fc.kinematicViscosity = air.kinematicViscosity();
        fc.motorBurning = thrust > 0;
        fc.rollRate_radps = rollRate;
        const double pitchRate = omegaPerp.norm();
        fc.pitchRate_radps = pitchRate;
        fc.cg_m = m.cg_m;  // pitch damping is about the CG (techdoc 3.2.3)
        if (m.cg_m != dampingCg_) {  // the factor depends on the CG alone: after burnout, once
            dampingCg_ = m.cg_m;
            dampingFactor_ = s_.aero->pitchDampingFactor(m.cg_m);
        }
        fc.pitchDampingFactor = dampingFactor_;
        // The cross flow's direction in the body frame (the quaternion rolls the fins with the
        // body), from the body's y axis towards z as the fins' angles are; only for rockets with
        // sets of 1 or 2 fins, whose normal force depends on it. Its sense does not count (eq. 3.52).
        if (s_.aero->hasRollDependentFins() && crossNorm > 1e-9 * V)
            fc.crossFlowAngle_rad = std::atan2(cross.dot(R.col(2)), cross.dot(R.col(1)));
        const AeroCoefficients ac = s_.aero->evaluate(fc);
        const double qA = 0.5 * air.density_kgm3 * V * V * refArea_;
        const double refLen = s_.geometry.referenceLength_m();
        const double ca = axialCoefficient(fc.mach, fc.motorBurning, ac.ca, ac.cd0);
        const double cn = ac.cn * s_.perturbation.cnaScale;
        const double cp = ac.cp_m + s_.perturbation.cpShift_m;

        // Axial force opposes the along-axis airflow.
        const Vec3 axial = -qA * ca * (cosA >= 0 ? 1.0 : -1.0) * axis;
        // Normal force along the cross-flow, with a UNIT direction: C_N already carries the
        // angle of attack (seed-errata 2).
        Vec3 normal = Vec3::Zero();
        if (crossNorm > 1e-9 * V)
            normal = -qA * cn * cross / crossNorm;
        force += axial + normal;
        // The normal force acts at the CP, a distance (cp - cg) aft of the CG along -axis.
        torque += (-(cp - m.cg_m) * axis).cross(normal);
        // Pitch/yaw damping (techdoc 3.2.3) opposes the transverse rotation.
        if (pitchRate > 1e-12)
            torque -= qA * refLen * ac.cmDamping * omegaPerp / pitchRate;
        // Roll forcing from fin cant and roll damping (techdoc 3.3).
        const double rollSign = rollRate > 0 ? 1.0 : (rollRate < 0 ? -1.0 : 0.0);
        torque += qA * refLen * (ac.clForcing - rollSign * ac.clDamping) * axis;

        dg.airspeed_mps = V;
        dg.mach = fc.mach;
        dg.alpha_rad = fc.alpha_rad;
        dg.cp_m = cp;
        dg.cd = ca;
        dg.drag_n = qA * ca;
    }
    const Vec3 acc = force / m.mass_kg;
    dy.segment<3>(state::Position) = v;
    dy.segment<3>(state::Velocity) = acc;
    // q' = 1/2 (0, omega) q with omega in the world frame; its scalar part is -1/2 omega.v
    // (seed-errata 3 and eq. 36).
    const Eigen::Quaterniond qo(0, omega.x(), omega.y(), omega.z());
    const Eigen::Quaterniond qd = qo * q;
    dy[state::Quaternion] = 0.5 * qd.w();
    dy[state::Quaternion + 1] = 0.5 * qd.x();
    dy[state::Quaternion + 2] = 0.5 * qd.y();
    dy[state::Quaternion + 3] = 0.5 * qd.z();
    dy.segment<3>(state::AngularMomentum) = torque;
    dg.acceleration = acc;
    dg.rollRate_radps = rollRate;
    dg.wind = w;
    dg.thrust_n = thrust;
    dg.mass_kg = m.mass_kg;
    dg.cg_m = m.cg_m;
    dg.margin_cal = (dg.cp_m - m.cg_m) / s_.geometry.referenceLength_m();
    dg.density_kgm3 = air.density_kgm3;
    return dy;
}

FlightState FlightDynamics::descentDerivative(double t, const FlightState& y, FlightDiagnostics* d) const
{
    FlightState dy = FlightState::Zero();
    const Vec3 p = y.segment<3>(state::Position), v = y.segment<3>(state::Velocity);
    const TimeTerms& tt = timeTerms(t);
    const MassProperties& m = tt.mass;
    const double altMsl = s_.siteElevation_m + p.z();
    AirState air;
    Vec3 w;
    airAndWind(p.z(), tt.gustFactor, air, w);
    const double g = gravityAt(altMsl);
    const Vec3 vRel = v - w;
    const double V = vRel.norm();
    // Drag of the deployed devices on the relative wind: D = 1/2 rho V^2 C_D A.
    const Vec3 drag = -0.5 * air.density_kgm3 * V * descentCdA_ * vRel;
    const Vec3 acc = drag / m.mass_kg - g * Vec3::UnitZ();
    dy.segment<3>(state::Position) = v;
    dy.segment<3>(state::Velocity) = acc;
    if (d) {
        d->acceleration = acc;
        d->wind = w;
        d->airspeed_mps = V;
        d->mach = V / air.speedOfSound_mps;
        d->mass_kg = m.mass_kg;
        d->cg_m = m.cg_m;
        d->cp_m = m.cg_m;
        d->drag_n = drag.norm();
        d->cd = s_.geometry.referenceArea_m2() > 0 ? descentCdA_ / s_.geometry.referenceArea_m2() : 0;
        d->density_kgm3 = air.density_kgm3;
    }
    return dy;
}

} // namespace loft
