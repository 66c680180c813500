// OpenRocket's clustered inner tube imported as a cluster (model/ClusterPattern.h), not folded
// into one motor: ../shared/openrocket/examples/Clustered motors.ork holds a 4-ring of tubes of
// outer radius 9.5 mm at scale 1.1 with four A8 motors (its Simulation 1). By hand: the tubes'
// axes lie R = 2 * 0.0095 * 1.1 / (2 sin 45 deg) = 14.778 mm from the rocket's; four motors give
// four times one A8's thrust and mass, the roll inertia 4 m R^2 and the transverse 4 m R^2 / 2
// more than four motors on the axis (the fold Loft flew before), and no thrust moment. The
// design saved as .loft keeps the cluster.
#include "NearCompare.h"
#include "files/DesignFiles.h"
#include "model/InnerParts.h"
#include "sim/FlightSetup.h"
#include "sim/MotorSetup.h"

#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace loft;

class TestOrkClusters : public QObject {
    Q_OBJECT
private slots:
    void fourRingOfA8()
    {
        const std::string path = std::string(LOFT_SHARED_DIR) + "/openrocket/examples/Clustered motors.ork";
        const Design d = openDesign(path, nullptr, "1");
        const FlightSetup s = makeFlightSetup(resolveDesign(d));
        QCOMPARE(s.motors.size(), size_t(1));
        const MountedMotor& m = s.motors.front();
        QCOMPARE(m.copies(), 4);
        QVERIFY2(m.motor.designation.find("A8") != std::string::npos, m.motor.designation.c_str());
        for (double t : {0.1, 0.3, 0.6})
            LOFT_COMPARE_REL(s.thrust(t), 4 * m.motor.thrust(t), 1e-12);
        QCOMPARE(s.thrustMoment(0.3).y_m, 0.0);
        QCOMPARE(s.thrustMoment(0.3).z_m, 0.0);
        const double R = 2 * 0.0095 * 1.1 / (2 * std::sin(M_PI / 4));
        LOFT_COMPARE_REL(R, 0.014778, 1e-4);
        for (const LateralOffset& o : m.instances)
            LOFT_COMPARE_REL(std::hypot(o.y_m, o.z_m), R, 1e-12);

        const MassProperties one = motorMassAboutNose(m.motor, m.foreX_m, 0);
        MassProperties onAxis = s.dry;
        for (int k = 0; k < 4; ++k)
            onAxis += one;
        const MassProperties liftoff = s.massAt(0);
        LOFT_COMPARE_REL(liftoff.mass_kg, onAxis.mass_kg, 1e-12);
        LOFT_COMPARE_REL(liftoff.cg_m, onAxis.cg_m, 1e-12);
        const double dIxx = 4 * one.mass_kg * R * R, dIyy = dIxx / 2;
        LOFT_COMPARE_REL(liftoff.ixx_kgm2, onAxis.ixx_kgm2 + dIxx, 1e-12);
        LOFT_COMPARE_REL(liftoff.iyy_kgm2, onAxis.iyy_kgm2 + dIyy, 1e-12);
        qInfo("Clustered motors.ork, Simulation 1: one A8 %.4f kg; liftoff roll inertia %.6g -> %.6g kg m2 (+%.2f %%), "
              "transverse %.6g -> %.6g kg m2 (+%.4f %%)",
              one.mass_kg, onAxis.ixx_kgm2, liftoff.ixx_kgm2, 100 * dIxx / onAxis.ixx_kgm2, onAxis.iyy_kgm2,
              liftoff.iyy_kgm2, 100 * dIyy / onAxis.iyy_kgm2);

        // Saved as .loft and opened again: the same cluster, the same motors.
        QTemporaryDir dir;
        const std::string loft = dir.filePath("clustered.loft").toStdString();
        saveDesign(d, loft);
        const FlightSetup back = makeFlightSetup(resolveDesign(openDesign(loft)));
        QCOMPARE(back.motors.front().copies(), 4);
        LOFT_COMPARE_REL(back.massAt(0).ixx_kgm2, liftoff.ixx_kgm2, 1e-12);
        LOFT_COMPARE_REL(back.thrust(0.3), s.thrust(0.3), 1e-12);
    }
};

QTEST_APPLESS_MAIN(TestOrkClusters)
#include "test_ork_clusters.moc"
