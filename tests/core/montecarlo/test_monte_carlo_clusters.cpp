// Monte Carlo keeps a cluster's motors: a three-tube cluster (model/ClusterPattern.h) of
// constant-thrust motors, with nothing dispersed, flies every run as the nominal flight (a run
// that lost the copies would fly one motor, a third of the impulse); with the default dispersions
// every run still flies.
#include "MonteCarloTestSupport.h"
#include "TestRockets.h"
#include "montecarlo/MonteCarlo.h"
#include "sim/FlightSetup.h"
#include "sim/FlightSimulator.h"

#include <QtTest>

using namespace loft;

namespace {

Design cluster3()
{
    Design d = test::simpleRocket(true);
    Component& mmt = *d.rocket->child(0)->child(1)->child(1);
    mmt.setProperty(InnerTube::ClusterCount, 3);
    return d;
}

} // namespace

class TestMonteCarloClusters : public QObject {
    Q_OBJECT
private slots:
    void undispersedRunsAreTheNominalClusterFlight()
    {
        Design d = cluster3();
        test::removeAllSigmas(d);
        const Motor motor = test::constantThrustMotor(60, 1.5, 0.05, 0.1);
        const ResolvedDesign r = resolveDesign(d, &motor);
        const FlightSetup nominal = makeFlightSetup(r);
        QCOMPARE(nominal.motors.front().copies(), 3);
        const FlightResult f = simulateFlight(nominal);
        QVERIFY2(f.ok(), f.failureMessage.c_str());
        const MonteCarloResult mc = runMonteCarlo(r, test::settings(4, 11, 2));
        QCOMPARE(mc.runs.size(), size_t(4));
        for (const RunRecord& run : mc.runs) {
            QVERIFY2(run.ok, run.failureMessage.c_str());
            QCOMPARE(run.apogee_m, f.apogee_m);
        }
    }

    void dispersedClusterRunsFly()
    {
        const Design d = cluster3();
        const Motor motor = test::constantThrustMotor(60, 1.5, 0.05, 0.1);
        const MonteCarloResult mc = runMonteCarlo(resolveDesign(d, &motor), test::settings(8, 5, 2));
        QCOMPARE(mc.runs.size(), size_t(8));
        for (const RunRecord& run : mc.runs)
            QVERIFY2(run.ok, run.failureMessage.c_str());
    }
};

QTEST_APPLESS_MAIN(TestMonteCarloClusters)
#include "test_monte_carlo_clusters.moc"
