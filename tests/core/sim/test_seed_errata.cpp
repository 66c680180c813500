// One test per item of ../shared/docs/seed-errata.md that concerns the flight simulation, each
// written so that BIRD's behaviour would fail it. (Aerodynamics, atmosphere, motor, model and
// Monte Carlo items are tested beside their code: tests/core/{aero,atmosphere,motor,model,montecarlo}.)
#include "NearCompare.h"
#include "TestRockets.h"
#include "model/Protuberances.h"
#include "sim/FlightDynamics.h"
#include "sim/FlightSimulator.h"

#include <Eigen/Geometry>
#include <QtTest>

#include <cmath>

using namespace loft;

namespace {
FlightSetup setupFor(Design& d, const Motor& m)
{
    d.conditions.props.set(LaunchConditions::RailLength, 2.0);
    return makeFlightSetup(resolveDesign(d, &m));
}
} // namespace

class TestSeedErrata : public QObject {
    Q_OBJECT
private slots:
    void normalForceIsLinearInAlpha()
    {
        // Item 2: BIRD multiplied C_N (already proportional to alpha) by a direction of magnitude
        // sin(alpha), so the restoring force grew as alpha^2. Doubling a small alpha must double
        // the side force (body lift adds a sin^2 term: allow a few per cent).
        Design d = test::simpleRocket(false);
        const Motor m = test::constantThrustMotor(300, 2, 0.2, 0.4);
        FlightSetup s = setupFor(d, m);
        FlightDynamics dyn(s);
        const auto sideAcceleration = [&](double alpha) {
            FlightState y = dyn.initialState();  // axis vertical
            y[3] = 100 * std::sin(alpha);
            y[5] = 100 * std::cos(alpha);
            FlightDiagnostics diag;
            const FlightState dy = dyn.derivative(FlightPhase::Free, 3.0, y, &diag);  // after burnout
            return std::abs(dy[3] * std::cos(alpha) - dy[5] * std::sin(alpha));  // across the velocity
        };
        const double a1 = sideAcceleration(1.0 * M_PI / 180), a2 = sideAcceleration(2.0 * M_PI / 180);
        QVERIFY(a1 > 0);
        const double ratio = a2 / a1;
        QVERIFY2(ratio > 1.9 && ratio < 2.15, qPrintable(QString("ratio %1 (BIRD: ~4)").arg(ratio)));
    }

    void quaternionDerivativeSign()
    {
        // Item 3 / eq. 36: q' = 1/2 (0, w) q; the scalar part is -1/2 w.v. A spin about world z
        // must turn the body x axis from east toward north (right-handed).
        Design d = test::simpleRocket(false);
        const Motor m = test::constantThrustMotor(300, 2, 0.2, 0.4);
        FlightSetup s = setupFor(d, m);
        FlightDynamics dyn(s);
        const Eigen::Quaterniond q(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()));  // a tilted body
        FlightState y = FlightState::Zero();
        y[6] = q.w(); y[7] = q.x(); y[8] = q.y(); y[9] = q.z();
        const MassProperties mp = s.massAt(3.0);
        const Eigen::Vector3d omega(0.2, -0.1, 0.5);  // world frame, rad/s
        const Eigen::Matrix3d R = q.toRotationMatrix();
        const Eigen::Matrix3d I = Eigen::Vector3d(mp.ixx_kgm2, mp.iyy_kgm2, mp.iyy_kgm2).asDiagonal();
        y.segment<3>(10) = R * I * R.transpose() * omega;  // L = R I R^T w
        const FlightState dy = dyn.derivative(FlightPhase::Free, 3.0, y);
        const Eigen::Vector3d v(q.x(), q.y(), q.z());
        LOFT_COMPARE_ABS(dy[6], -0.5 * omega.dot(v), 1e-12);
        const Eigen::Vector3d vec = 0.5 * (q.w() * omega + omega.cross(v));
        LOFT_COMPARE_ABS(dy[7], vec.x(), 1e-12);
        LOFT_COMPARE_ABS(dy[8], vec.y(), 1e-12);
        LOFT_COMPARE_ABS(dy[9], vec.z(), 1e-12);
    }

    void atmosphereAboveSeaLevel()
    {
        // Item 6: BIRD read the site elevation but evaluated the air at height above the rail.
        Design d = test::simpleRocket(false);
        d.conditions.props.set(LaunchConditions::SiteElevation, 1500);
        const Motor m = test::constantThrustMotor(300, 2, 0.2, 0.4);
        FlightSetup s = setupFor(d, m);
        FlightDynamics dyn(s);
        FlightDiagnostics diag;
        dyn.derivative(FlightPhase::Rail, 0.1, dyn.initialState(), &diag);
        // US Standard Atmosphere 1976 at 1500 m: 1.0581 kg/m^3.
        LOFT_COMPARE_REL(diag.density_kgm3, 1.0581, 2e-4);
        // And the flight goes higher than the same flight at sea level.
        Design sea = test::simpleRocket(false);
        QVERIFY(simulateFlight(s).apogee_m > simulateFlight(setupFor(sea, m)).apogee_m);
    }

    void railExitAtAftGuide()
    {
        // Item 7: the rocket leaves the rail when its aft guide clears the top, not when its CG
        // has moved one rail length. Without guides the aft end is the guide.
        Design d = test::simpleRocket(false);
        const Motor m = test::constantThrustMotor(300, 2, 0.2, 0.4);
        const FlightSetup s = setupFor(d, m);
        LOFT_COMPARE_REL(s.railTravel_m, 2.0, 1e-12);
        auto buttons = std::make_unique<RailButton>();
        buttons->setProperty(Component::AxialMethodP, double(AxialMethod::Top));
        buttons->setProperty(Component::AxialOffset, 0.2);
        buttons->setProperty(RailButton::Spacing, 0.5);
        Component& body = *d.rocket->child(0)->child(1);
        body.addChild(std::move(buttons));
        const FlightSetup s2 = setupFor(d, m);
        // Aft button at 0.3 + 0.2 + 0.5 = 1.0 m from the tip (+ its radius), rocket 1.3 m long.
        const double aftButton = 1.0 + 0.5 * 0.0113;
        LOFT_COMPARE_REL(s2.railTravel_m, 2.0 - (1.3 - aftButton), 1e-9);
        // OpenRocket's launch rod (the rule its .ork files carry): the rocket leaves once it has
        // moved the rod's length, wherever its guides sit.
        d.conditions.props.set(LaunchConditions::RailExit, LaunchConditions::RailExitTravel);
        const FlightSetup s3 = setupFor(d, m);
        LOFT_COMPARE_REL(s3.railTravel_m, 2.0, 1e-12);
        const FlightResult r3 = simulateFlight(s3);
        QVERIFY2(r3.ok(), r3.failureMessage.c_str());
        for (const FlightEvent& e : r3.events)
            if (e.type == "rail_exit")
                LOFT_COMPARE_REL(e.altitude_m, 2.0, 1e-6);  // vertical rail: the travel is the height
    }

    void windIsWhereItBlowsFrom()
    {
        // Item 16: wind is given as the meteorological direction (where it blows FROM). A wind
        // from the west (270 deg) carries a rocket under a parachute to the east.
        Design d = test::simpleRocket(true);
        d.conditions.props.set(LaunchConditions::WindSpeed, 5);
        d.conditions.props.set(LaunchConditions::WindFrom, 270 * M_PI / 180);
        const Motor m = test::constantThrustMotor(300, 2, 0.2, 0.4);
        const FlightResult r = simulateFlight(setupFor(d, m));
        QVERIFY2(r.ok(), r.failureMessage.c_str());
        QVERIFY(r.landingEast_m > 50);
        QVERIFY(std::abs(r.landingNorth_m) < 0.05 * r.landingEast_m);
    }

    void timeSeriesColumnsAreFilled()
    {
        // Item 19: BIRD wrote drag coefficient, stability margin, propellant mass as 0.
        Design d = test::simpleRocket(true);
        const Motor m = test::constantThrustMotor(300, 2, 0.2, 0.4);
        SimulationControl c;
        c.recordSeries = true;
        const FlightResult r = simulateFlight(setupFor(d, m), c);
        QVERIFY(r.series.rows.size() > 100);
        const int cd = r.series.columnIndex("cd"), margin = r.series.columnIndex("stability_margin"),
                  mass = r.series.columnIndex("mass"), thrust = r.series.columnIndex("thrust"),
                  mach = r.series.columnIndex("mach");
        const auto& powered = r.series.rows[20];  // t = 1 s, under thrust, off the rail
        QVERIFY(powered[static_cast<size_t>(cd)] > 0.1);
        QVERIFY(powered[static_cast<size_t>(margin)] > 0.5);
        QVERIFY(powered[static_cast<size_t>(thrust)] == 300);
        QVERIFY(powered[static_cast<size_t>(mach)] > 0.05);
        QVERIFY(powered[static_cast<size_t>(mass)] < r.series.rows[0][static_cast<size_t>(mass)]);
    }

    void thrustPeaksAreNotClipped()
    {
        // Item 15: BIRD resampled thrust onto a 0.01 s grid, clipping short peaks. The flight uses
        // the curve's own points: its maximum acceleration is the one of the 500 N peak at
        // t = 3 ms, on the vertical rail, a = F/m - g (drag at a few cm/s is nil). On a 0.01 s
        // grid the curve would read 0 N and then 100 N, so the flight would peak near 100 N / m.
        Motor m;
        m.manufacturer = "Test";
        m.designation = "PEAK";
        m.diameter_m = 0.029;
        m.length_m = 0.2;
        m.propellantMass_kg = 0.05;
        m.totalMass_kg = 0.1;
        m.time_s = {0, 0.003, 0.006, 1.0};
        m.thrust_n = {0, 500, 100, 100};
        m.finalize();
        Design d = test::simpleRocket(false);
        const FlightSetup s = setupFor(d, m);
        QCOMPARE(s.railInclination_rad, 0.0);
        const double peak = 500.0 / s.massAt(0.003).mass_kg - s.gravityAt(s.siteElevation_m);
        const FlightResult r = simulateFlight(s);
        LOFT_COMPARE_REL(r.maxAcceleration_mps2, peak, 1e-3);
    }
};

QTEST_APPLESS_MAIN(TestSeedErrata)
#include "test_seed_errata.moc"
