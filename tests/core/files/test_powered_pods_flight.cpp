// OpenRocket's example "Pods--powered with recovery deployment.ork", Simulation 1 (Powered Pods
// with Recovery Devices), against the results OpenRocket 24.12 stored in the file:
// - its booster separates at 0.86 s while the two pods' A3-4 still burn (to 1.01 s) and is
//   unstable (-0.88 cal in OpenRocket's series): a jettisoned part that tumbles under power is
//   flown on to the ground, with a "tumble" event (OpenRocket's branch: apogee 51.4 m at 2.43 s,
//   tumble 2.67 s, the pods' two parachutes open at 5.35 s, OpenRocket's "launch" event + 5.35 s,
//   at 33.7 m, ground hit 15.96 s at 3.1 m/s);
// - its BoosterOnly simulation opens the same parachutes at launch + 5.35 s (after its 4.69 s
//   apogee): its flight time is OpenRocket's 30.133 s within 2 %;
// - the two pods at +120 and -120 deg push off the axis; OpenRocket does not model off-center
//   thrust (its maintainer in openrocket/openrocket PR #3122), and flown with every motor's
//   thrust on the axis (withAxialThrust) Loft's apogee is within 2 % of OpenRocket's 342.565 m.
// And a separated part whose flight fails is never silent: branchFailureMessages names it.
#include "NearCompare.h"
#include "files/DesignFiles.h"
#include "sim/FlightSetup.h"
#include "sim/FlightSimulator.h"

#include <QtTest>

#include <algorithm>
#include <cmath>

using namespace loft;

namespace {

const std::string kFile = std::string(LOFT_SHARED_DIR) + "/openrocket/examples/Pods--powered with recovery deployment.ork";
constexpr double kOpenRocketApogee_m = 342.565;   // stored <flightdata maxaltitude>
constexpr double kOpenRocketBoosterApogee_m = 51.354;  // its Booster data branch's optimumAltitude

FlightSetup poweredPods()
{
    return makeFlightSetup(resolveDesign(openDesign(kFile, nullptr, "Powered Pods with Recovery Devices")));
}

bool hasEvent(const FlightResult& r, const char* type)
{
    return std::any_of(r.events.begin(), r.events.end(), [&](const FlightEvent& e) { return e.type == type; });
}

} // namespace

class TestPoweredPodsFlight : public QObject {
    Q_OBJECT
private slots:
    void tumblingBoosterFliesToTheGround()
    {
        const FlightResult r = simulateFlight(poweredPods());
        QVERIFY2(r.ok(), r.failureMessage.c_str());
        QCOMPARE(r.branches.size(), size_t(1));
        const FlightResult& booster = r.branches[0];
        QCOMPARE(booster.branchName, std::string("Booster"));
        QVERIFY2(booster.ok(), booster.failureMessage.c_str());
        QVERIFY(branchFailureMessages(r).empty());
        QVERIFY(hasEvent(booster, "tumble"));
        QVERIFY(hasEvent(booster, "apogee"));
        QCOMPARE(booster.events.back().type, std::string("ground_hit"));
        LOFT_COMPARE_ABS(booster.events.back().altitude_m, 0.0, 1e-6);  // located on the dense output
        // It separated at 0.86 s at 22.5 m (OpenRocket's series) and climbs on: above that, and
        // below OpenRocket's 51.4 m, whose booster keeps its nose forward (its pitch damping on
        // the full rocket's CG position, docs/validation.md, Separated stages).
        QVERIFY2(booster.apogee_m > 25 && booster.apogee_m < kOpenRocketBoosterApogee_m,
                 qPrintable(QString::number(booster.apogee_m)));
        QVERIFY(booster.flightTime_s > booster.timeToApogee_s && booster.timeToApogee_s > 0.86);
        qInfo("booster branch: apogee %.2f m at %.2f s (OpenRocket %.2f m at 2.43 s), ground hit %.2f s",
              booster.apogee_m, booster.timeToApogee_s, kOpenRocketBoosterApogee_m, booster.flightTime_s);
    }

    void podChutesOpenAtLaunchPlusDelay()
    {
        // OpenRocket's booster branch: two recoverydevicedeployment events at 5.35 s; its time
        // is the flight's (launch at 0), not the separation's (0.86 s).
        const FlightResult r = simulateFlight(poweredPods());
        QVERIFY2(r.ok(), r.failureMessage.c_str());
        const FlightResult& booster = r.branches.at(0);
        int opened = 0;
        for (const FlightEvent& e : booster.events)
            if (e.type == "deployment") {
                LOFT_COMPARE_ABS(e.time_s, 5.35, 1e-9);
                ++opened;
            }
        QCOMPARE(opened, 2);
        QVERIFY(booster.flightTime_s > 5.35);
        // Its flight time is not OpenRocket's 15.958 s: Loft's booster climbs lower (the apogee
        // above) and so opens lower, on this test's measured run 8.2 s.
        qInfo("booster branch: ground hit %.2f s (OpenRocket 15.958 s)", booster.flightTime_s);
    }

    void boosterOnlyFlightTimeAsOpenRocket()
    {
        const FlightSetup s = makeFlightSetup(resolveDesign(openDesign(kFile, nullptr, "BoosterOnly [Turn off Sustainer]")));
        const FlightResult r = simulateFlight(s);
        QVERIFY2(r.ok(), r.failureMessage.c_str());
        constexpr double kOpenRocketFlightTime_s = 30.133;  // stored <flightdata flighttime>
        const double diff = (r.flightTime_s - kOpenRocketFlightTime_s) / kOpenRocketFlightTime_s;
        qInfo("BoosterOnly: flight time %.3f s, OpenRocket %.3f s (%+.2f %%)", r.flightTime_s,
              kOpenRocketFlightTime_s, 100 * diff);
        QVERIFY2(std::abs(diff) <= 0.02, qPrintable(QString::number(100 * diff) + " %"));
    }

    void axialThrustAsOpenRocket()
    {
        const FlightSetup own = poweredPods();
        const FlightSetup axial = withAxialThrust(own);
        // During the pods' burn the pair off the axis has a moment; on the axis none, at every
        // body of the flight, with the same thrust and mass.
        const double t = 0.5;
        QVERIFY(std::hypot(own.thrustMoment(t).y_m, own.thrustMoment(t).z_m) > 0);
        QCOMPARE(axial.thrustMoment(t).y_m, 0.0);
        QCOMPARE(axial.thrustMoment(t).z_m, 0.0);
        QCOMPARE(axial.thrust(t), own.thrust(t));
        QCOMPARE(axial.massAt(t).iyy_kgm2, own.massAt(t).iyy_kgm2);
        QVERIFY(axial.nextSeparation && axial.nextSeparation->separated);
        const FlightSetup& booster = *axial.nextSeparation->separated;
        QCOMPARE(booster.thrustMoment(0.9).y_m, 0.0);
        QCOMPARE(booster.thrustMoment(0.9).z_m, 0.0);
        QVERIFY(booster.thrust(0.9) > 0);
        const FlightSetup& ownBooster = *own.nextSeparation->separated;
        QVERIFY(std::hypot(ownBooster.thrustMoment(0.9).y_m, ownBooster.thrustMoment(0.9).z_m) > 0);

        const FlightResult r = simulateFlight(axial);
        QVERIFY2(r.ok(), r.failureMessage.c_str());
        const double diff = (r.apogee_m - kOpenRocketApogee_m) / kOpenRocketApogee_m;
        qInfo("axial thrust: apogee %.2f m, OpenRocket %.3f m (%+.2f %%); booster branch %.2f m",
              r.apogee_m, kOpenRocketApogee_m, 100 * diff, r.branches.at(0).apogee_m);
        QVERIFY2(std::abs(diff) <= 0.02, qPrintable(QString::number(100 * diff) + " %"));
    }

    void failedBranchIsNamed()
    {
        // The separated booster given 0.1 s to fly (its maximum flight time): the stack flies
        // on, and the failure is the parent result's.
        FlightSetup s = poweredPods();
        auto sep = std::make_shared<StageSeparation>(*s.nextSeparation);
        FlightSetup booster = *sep->separated;
        booster.maxTime_s = sep->time_s + 0.1;
        sep->separated = std::make_shared<const FlightSetup>(booster);
        s.nextSeparation = sep;
        const FlightResult r = simulateFlight(s);
        QVERIFY2(r.ok(), r.failureMessage.c_str());
        QCOMPARE(r.branches.at(0).failure, FlightFailure::Timeout);
        const std::vector<std::string> lines = branchFailureMessages(r);
        QCOMPARE(lines.size(), size_t(1));
        QVERIFY2(lines[0].find("'Booster'") != std::string::npos && lines[0].find("timeout") != std::string::npos,
                 lines[0].c_str());
    }
};

QTEST_APPLESS_MAIN(TestPoweredPodsFlight)
#include "test_powered_pods_flight.moc"
