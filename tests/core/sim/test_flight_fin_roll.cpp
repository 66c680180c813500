// The flight's normal force of a set of two fins at the actual roll angle (OpenRocket techdoc
// eq. 3.52): FlightDynamics gives AeroModel the cross flow's direction in the body frame, so the
// flight's CP is computeStability's at that `--cross-flow` direction, and rolling the body turns
// the fins with it. The reference is computeStability (AeroBuildUp::contributions, checked by hand
// in tests/core/aero/test_fin_roll_angle.cpp), a different code path from the flight's tables.
#include "NearCompare.h"
#include "TestRockets.h"
#include "aero/Stability.h"
#include "sim/FlightDynamics.h"
#include "sim/FlightSimulator.h"

#include <Eigen/Geometry>
#include <QtTest>

#include <cmath>

using namespace loft;

namespace {
constexpr double kDeg = M_PI / 180.0;

FinSet* findFins(Component& c)
{
    if (auto* f = dynamic_cast<FinSet*>(&c))
        return f;
    for (size_t i = 0; i < c.childCount(); ++i)
        if (FinSet* f = findFins(*c.child(i)))
            return f;
    return nullptr;
}

// test::simpleRocket with two fins, the first at 90 deg (from the body's y axis towards z): the
// pair lies in the body's x-z plane, so a cross flow along y (0 deg) meets them square on.
Design twoFinRocket()
{
    Design d = test::simpleRocket(false);
    FinSet* f = findFins(*d.rocket);
    f->setProperty(FinSet::FinCount, 2);
    f->setProperty(FinSet::Rotation, 90 * kDeg);
    d.conditions.props.set(LaunchConditions::RailLength, 2.0);
    d.conditions.props.set(LaunchConditions::WindSpeed, 0.0);  // the air-relative velocity is the state's
    return d;
}

// The flight's diagnostics in free flight after burnout with the body axes turned from the
// world's by `roll` about x, at zero angular rates, flying at 100 m/s at alpha 4 deg with the
// cross flow's world direction at `beta` from world y towards z.
FlightDiagnostics flightAt(const FlightSetup& s, double roll, double beta)
{
    const FlightDynamics dyn(s);
    FlightState y = FlightState::Zero();
    const Eigen::Quaterniond q(Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
    y[state::Quaternion] = q.w();
    y[state::Quaternion + 1] = q.x();
    y[state::Quaternion + 2] = q.y();
    y[state::Quaternion + 3] = q.z();
    const double alpha = 4 * kDeg, v = 100;
    y.segment<3>(state::Velocity) = v * Eigen::Vector3d(std::cos(alpha), std::sin(alpha) * std::cos(beta),
                                                         std::sin(alpha) * std::sin(beta));
    FlightDiagnostics diag;
    dyn.derivative(FlightPhase::Free, 3.0, y, &diag);
    return diag;
}
} // namespace

class TestFlightFinRoll : public QObject {
    Q_OBJECT
private slots:
    // In the body frame the cross flow is at beta - roll: the flight's CP is computeStability's
    // there (same Mach and alpha). The table's Mach interpolation (0.005 steps) and the flight's
    // own alpha from acos leave differences far below 0.1 mm.
    void flightCpIsStabilityCpAtTheCrossFlow()
    {
        Design d = twoFinRocket();
        const Motor m = test::constantThrustMotor(300, 2, 0.2, 0.4);
        const FlightSetup s = makeFlightSetup(resolveDesign(d, &m));
        for (double roll : {0.0, 90.0, 30.0})
            for (double beta : {0.0, 90.0, 45.0, 200.0}) {
                const FlightDiagnostics g = flightAt(s, roll * kDeg, beta * kDeg);
                const StabilityReport r = computeStability(*d.rocket, nullptr, g.mach, g.alpha_rad, (beta - roll) * kDeg);
                QVERIFY2(std::abs(g.cp_m - r.cp_m) < 1e-5,
                         qPrintable(QString("roll %1 beta %2: flight %3 stability %4").arg(roll).arg(beta).arg(g.cp_m).arg(r.cp_m)));
            }
    }

    // Rolling the body by 90 deg swaps the fins' two extremes: with the cross flow along world y,
    // the unrolled body meets the pair square on (2x one fin's force, the CP furthest aft) and the
    // rolled one edge on (0x: the bodies' CP alone, which is computeStability's at 90 deg).
    void rollingTheBodyTurnsTheFins()
    {
        Design d = twoFinRocket();
        const Motor m = test::constantThrustMotor(300, 2, 0.2, 0.4);
        const FlightSetup s = makeFlightSetup(resolveDesign(d, &m));
        const FlightDiagnostics square = flightAt(s, 0.0, 0.0), edge = flightAt(s, 90 * kDeg, 0.0);
        const StabilityReport r0 = computeStability(*d.rocket, nullptr, square.mach, square.alpha_rad, 0.0);
        const StabilityReport r90 = computeStability(*d.rocket, nullptr, square.mach, square.alpha_rad, 90 * kDeg);
        QVERIFY(r0.cp_m > r90.cp_m + 0.05);  // the fins move the CP aft by several centimetres
        LOFT_COMPARE_ABS(square.cp_m, r0.cp_m, 1e-5);
        LOFT_COMPARE_ABS(edge.cp_m, r90.cp_m, 1e-5);
        // And the rolled body rolled back: at roll 90 deg a cross flow at 90 deg meets the pair square on.
        LOFT_COMPARE_ABS(flightAt(s, 90 * kDeg, 90 * kDeg).cp_m, square.cp_m, 1e-9);
    }

    // On a vertical rail a rocket with a fin pair starts as OpenRocket's does (identity
    // orientation): body x up, the fins' zero (body y) east (world x), body z north (world y).
    void startsRolledAsOpenRocket()
    {
        Design d = twoFinRocket();
        d.conditions.props.set(LaunchConditions::RailAngle, 0.0);
        const Motor m = test::constantThrustMotor(300, 2, 0.2, 0.4);
        const FlightSetup s = makeFlightSetup(resolveDesign(d, &m));
        const FlightState y = FlightDynamics(s).initialState();
        const Eigen::Quaterniond q(y[state::Quaternion], y[state::Quaternion + 1], y[state::Quaternion + 2],
                                   y[state::Quaternion + 3]);
        const Eigen::Matrix3d R = q.toRotationMatrix();
        QVERIFY((R.col(0) - Eigen::Vector3d::UnitZ()).norm() < 1e-12);
        QVERIFY((R.col(1) - Eigen::Vector3d::UnitX()).norm() < 1e-12);
        QVERIFY((R.col(2) - Eigen::Vector3d::UnitY()).norm() < 1e-12);
    }
};

QTEST_APPLESS_MAIN(TestFlightFinRoll)
#include "test_flight_fin_roll.moc"
