// Clusters and off-axis motors (model/ClusterPattern.h, sim/FlightSetup.h MountedMotor), against
// hand calculations written out next to each check:
// - a ring of N tubes of outer radius r at spacing s diameters lies on a circle of radius
//   R = 2 r s / (2 sin(pi / N)); a row's tubes are 2 r s apart;
// - N motors: N times the thrust and the mass; roll inertia N (I_own + m R^2), transverse
//   N (I_own + m R^2 / 2) about the axis (parallel-axis theorem, Steiner);
// - the thrust moment of motors pushing along +x at (y, z): r x F = (0, z F, -y F);
// - a flight whose stronger motor sits on the body's +y side yaws its nose toward -y (north is
//   the body's +y on a vertical rail), and a like pair flies straight up.
#include "NearCompare.h"
#include "TestRockets.h"
#include "model/ClusterPattern.h"
#include "sim/FlightSetup.h"
#include "sim/FlightSimulator.h"
#include "sim/MotorSetup.h"

#include <QtTest>

#include <cmath>

using namespace loft;

namespace {

// The simple rocket (38 mm-ish mount: outer radius 15.5 mm) with its mount a cluster.
Design clustered(int count, double scale)
{
    Design d = test::simpleRocket(true);
    Component& mmt = *d.rocket->child(0)->child(1)->child(1);
    mmt.setProperty(InnerTube::ClusterCount, count);
    mmt.setProperty(InnerTube::ClusterScale, scale);
    d.conditions.props.set(LaunchConditions::WindSpeed, 0);
    d.conditions.props.set(LaunchConditions::Turbulence, 0);
    d.conditions.props.set(LaunchConditions::RailAngle, 0);
    return d;
}

FlightSetup setupOf(const Design& d, const Motor& m)
{
    return makeFlightSetup(resolveDesign(d, &m));
}

// The simple rocket with two motors side by side: `a` at y = +offset, `b` at y = -offset.
FlightSetup pairOnY(const Motor& a, const Motor& b, double offset_m)
{
    FlightSetup s = setupOf(clustered(1, 1.0), a);
    MountedMotor ma = s.motors.front(), mb = ma;
    mb.motor = b;
    ma.setInstances({{offset_m, 0}});
    mb.setInstances({{-offset_m, 0}});
    s.motors = {ma, mb};
    return s;
}

} // namespace

class TestClusterMotors : public QObject {
    Q_OBJECT
private slots:
    void ringAndRowPositions()
    {
        // 4-ring, r = 14.5 mm, scale 1.1: spacing 31.9 mm, R = 31.9 / (2 sin 45 deg) = 22.5567 mm.
        const auto ring = clusterOffsets(4, ClusterArrangement::Ring, 0.0145, 1.1, 0);
        QCOMPARE(ring.size(), size_t(4));
        LOFT_COMPARE_ABS(ring[0].y_m, 0.0225567, 1e-7);
        LOFT_COMPARE_ABS(ring[0].z_m, 0.0, 1e-15);
        LOFT_COMPARE_ABS(ring[1].z_m, 0.0225567, 1e-7);
        // Neighbours touch at scale 1: 3-ring of r = 10 mm, R = 20 / (2 sin 60 deg) = 11.547 mm,
        // so neighbours are sqrt(3) R = 20 mm apart.
        const auto tri = clusterOffsets(3, ClusterArrangement::Ring, 0.010, 1.0, 0.48);
        LOFT_COMPARE_ABS(std::hypot(tri[0].y_m - tri[1].y_m, tri[0].z_m - tri[1].z_m), 0.020, 1e-12);
        // 3-row, r = 10 mm, scale 2: -40, 0, +40 mm along y.
        const auto row = clusterOffsets(3, ClusterArrangement::Row, 0.010, 2.0, 0);
        LOFT_COMPARE_ABS(row[0].y_m, -0.040, 1e-15);
        LOFT_COMPARE_ABS(row[1].y_m, 0.0, 1e-15);
        LOFT_COMPARE_ABS(row[2].y_m, 0.040, 1e-15);
        QCOMPARE(clusterOffsets(1, ClusterArrangement::Ring, 0.010, 1.0, 0.3).size(), size_t(1));
        QCOMPARE(clusterOffsets(1, ClusterArrangement::Ring, 0.010, 1.0, 0.3)[0].y_m, 0.0);
    }

    void symmetricPatternsHaveExactlyNoLever()
    {
        // Airstart timing.ork's 3-ring at scale 2.5 turned 27.5 deg, and rings of 2..8 and rows.
        for (int n = 2; n <= 8; ++n)
            for (auto a : {ClusterArrangement::Ring, ClusterArrangement::Row}) {
                const LateralOffset s = offsetSum(clusterOffsets(n, a, 0.0145, 2.5, 27.5 * M_PI / 180));
                QCOMPARE(s.y_m, 0.0);
                QCOMPARE(s.z_m, 0.0);
            }
        // Not symmetric: two copies on +y at 10 and 30 mm: the sum is 40 mm.
        const LateralOffset s = offsetSum({{0.010, 0}, {0.030, 0}});
        LOFT_COMPARE_ABS(s.y_m, 0.040, 1e-15);
    }

    void clusterThrustMassAndInertiaAgainstNMotors()
    {
        // 100 N for 2 s, 0.1 kg propellant of 0.2 kg.
        const Motor motor = test::constantThrustMotor(100, 2, 0.1, 0.2);
        const FlightSetup one = setupOf(clustered(1, 1.0), motor);
        const FlightSetup four = setupOf(clustered(4, 1.2), motor);
        QCOMPARE(one.thrust(1.0), 100.0);
        QCOMPARE(four.thrust(1.0), 400.0);
        QCOMPARE(four.thrustMoment(1.0).y_m, 0.0);
        QCOMPARE(four.thrustMoment(1.0).z_m, 0.0);
        // R = 2 * 0.0155 * 1.2 / (2 sin 45 deg) = 0.0263044 m; m R^2 = 0.2 * 6.91921e-4 =
        // 1.38384e-4 kg m^2 per motor at t = 0.
        const double R = 2 * 0.0155 * 1.2 / (2 * std::sin(M_PI / 4));
        LOFT_COMPARE_REL(R, 0.0263044, 1e-5);
        for (double t : {0.0, 1.0, 3.0}) {
            const MassProperties own = motorMassAboutNose(motor, four.motors.front().foreX_m, t);
            MassProperties onAxis = four.dry;  // the hand sum: dry + four motors on the axis ...
            for (int k = 0; k < 4; ++k)
                onAxis += own;
            const MassProperties got = four.massAt(t);
            LOFT_COMPARE_REL(got.mass_kg, one.massAt(t).mass_kg + 3 * own.mass_kg, 1e-12);
            LOFT_COMPARE_REL(got.cg_m, onAxis.cg_m, 1e-12);
            // ... plus each motor's Steiner term about the axis.
            LOFT_COMPARE_REL(got.ixx_kgm2, onAxis.ixx_kgm2 + 4 * own.mass_kg * R * R, 1e-12);
            LOFT_COMPARE_REL(got.iyy_kgm2, onAxis.iyy_kgm2 + 4 * own.mass_kg * R * R / 2, 1e-12);
        }
        // Loaded (t = 0): the roll inertia grows by 4 * 1.38384e-4 = 5.53537e-4 kg m^2 over four
        // motors on the axis.
        const MassProperties own0 = motorMassAboutNose(motor, four.motors.front().foreX_m, 0);
        LOFT_COMPARE_REL(four.loadedMotorMass().ixx_kgm2 - 4 * own0.ixx_kgm2, 5.53537e-4, 1e-5);
    }

    void unlikePairMomentByHand()
    {
        // A: 100 N for 2 s at y = +50 mm; B: 60 N for 1 s at y = -50 mm.
        FlightSetup s = pairOnY(test::constantThrustMotor(100, 2, 0.1, 0.2), test::constantThrustMotor(60, 1, 0.05, 0.15), 0.05);
        // t = 0.5: M_z = -(0.05 * 100 + (-0.05) * 60) = -2 N m; M_y = 0.
        QCOMPARE(s.thrustMoment(0.5).y_m, 0.0);
        LOFT_COMPARE_ABS(s.thrustMoment(0.5).z_m, -2.0, 1e-12);
        // t = 1.5, B burnt out: M_z = -0.05 * 100 = -5 N m.
        LOFT_COMPARE_ABS(s.thrustMoment(1.5).z_m, -5.0, 1e-12);
        // The one pass the 6-DOF right-hand side takes gives both: 100 + 60 = 160 N with -2 N m
        // at t = 0.5, 100 N with -5 N m at t = 1.5; and, thrust scaled by 1.1 and the time axis
        // by 2 (thrust / 2, the impulse kept times 1.1), at t = 1.0 (each motor's own time 0.5):
        // 1.1 * 160 / 2 = 88 N and 1.1 * -2 / 2 = -1.1 N m.
        const FlightSetup::Thrust both = s.thrustAndMoment(0.5), late = s.thrustAndMoment(1.5);
        LOFT_COMPARE_ABS(both.force_n, 160.0, 1e-12);
        LOFT_COMPARE_ABS(both.moment.z_m, -2.0, 1e-12);
        LOFT_COMPARE_ABS(late.force_n, 100.0, 1e-12);
        LOFT_COMPARE_ABS(late.moment.z_m, -5.0, 1e-12);
        FlightSetup scaled = s;
        scaled.perturbation.thrustScale = 1.1;
        scaled.perturbation.burnTimeScale = 2;
        LOFT_COMPARE_ABS(scaled.thrustAndMoment(1.0).force_n, 88.0, 1e-12);
        LOFT_COMPARE_ABS(scaled.thrustAndMoment(1.0).moment.z_m, -1.1, 1e-12);
        LOFT_COMPARE_ABS(scaled.thrust(1.0), 88.0, 1e-12);
        // A on z = +50 mm instead: M_y = z F = +5 N m at t = 1.5.
        s.motors.front().setInstances({{0, 0.05}});
        LOFT_COMPARE_ABS(s.thrustMoment(1.5).y_m, 5.0, 1e-12);
        QCOMPARE(s.thrustMoment(3.0).z_m, 0.0);
    }

    void axialThrustHasNoMoment()
    {
        // The unlike pair above with every thrust on the axis (OpenRocket's model,
        // withAxialThrust): no moment at any time, the same thrust, mass and inertia (the copies
        // stay at +-50 mm: the transverse inertia keeps their Steiner terms).
        const FlightSetup s = pairOnY(test::constantThrustMotor(100, 2, 0.1, 0.2), test::constantThrustMotor(60, 1, 0.05, 0.15), 0.05);
        const FlightSetup axial = withAxialThrust(s);
        LOFT_COMPARE_ABS(s.thrustMoment(0.5).z_m, -2.0, 1e-12);  // as unlikePairMomentByHand
        for (double t : {0.0, 0.5, 1.5, 3.0}) {
            QCOMPARE(axial.thrustMoment(t).y_m, 0.0);
            QCOMPARE(axial.thrustMoment(t).z_m, 0.0);
            QCOMPARE(axial.thrust(t), s.thrust(t));
            QCOMPARE(axial.massAt(t).iyy_kgm2, s.massAt(t).iyy_kgm2);
            QCOMPARE(axial.massAt(t).cg_m, s.massAt(t).cg_m);
        }
        // The unlike pair below, which lands south, flies straight up with its thrust on the axis.
        const FlightSetup south = pairOnY(test::constantThrustMotor(150, 2, 0.1, 0.2), test::constantThrustMotor(100, 1, 0.1, 0.2), 0.02);
        QVERIFY(simulateFlight(south).landingNorth_m < -1.0);
        const FlightResult r = simulateFlight(withAxialThrust(south));
        QVERIFY2(r.ok(), r.failureMessage.c_str());
        QCOMPARE(r.landingNorth_m, 0.0);
        QCOMPARE(r.landingEast_m, 0.0);
    }

    void unlikePairYawsAwayFromTheStrongerMotor()
    {
        // Vertical rail, no wind: on the pad the body's +y axis points north. The pair A (at +y,
        // 150 N for 2 s) and B (at -y, 100 N for 1 s) turns the nose toward -y: the rocket flies
        // and lands south of the pad. A like pair (both 150 N for 2 s) flies straight up.
        auto fly = [](double thrustB, double burnB) {
            return simulateFlight(pairOnY(test::constantThrustMotor(150, 2, 0.1, 0.2),
                                          test::constantThrustMotor(thrustB, burnB, 0.1, 0.2), 0.02));
        };
        const FlightResult unlike = fly(100, 1);
        const FlightResult like = fly(150, 2);
        QVERIFY2(unlike.ok() && like.ok(), (unlike.failureMessage + like.failureMessage).c_str());
        QVERIFY2(unlike.landingNorth_m < -1.0, qPrintable(QString::number(unlike.landingNorth_m)));
        // The moment lies in the north-up plane, so the flight does: east is 0 but for rounding,
        // which the flight amplifies (where from was not traced). Measured: 4e-5 m with sin(alpha)
        // as sin(acos(cos alpha)), 3e-3 m with it from the cross flow (issue 16, fifth round), of
        // 296 m north; a moment about a wrong axis sends it metres east.
        QVERIFY2(std::abs(unlike.landingEast_m) < 1e-4 * std::abs(unlike.landingNorth_m),
                 qPrintable(QString::number(unlike.landingEast_m)));
        QCOMPARE(like.landingNorth_m, 0.0);
        QCOMPARE(like.landingEast_m, 0.0);
        QVERIFY(like.apogee_m > 100);
        qInfo("unlike pair: apogee %.1f m, lands %.1f m north; like pair: apogee %.1f m, lands %.3g m north",
              unlike.apogee_m, unlike.landingNorth_m, like.apogee_m, like.landingNorth_m);
    }
};

QTEST_APPLESS_MAIN(TestClusterMotors)
#include "test_cluster_motors.moc"
