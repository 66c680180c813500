// Flights whose answers are known in closed form: drag-free ballistics with a constant-thrust
// motor (Tsiolkovsky with gravity), terminal descent under a parachute (opened at apogee, or at
// launch + a delay), rail exit speed from the
// work-energy theorem, and the convergence of apogee as the tolerance tightens.
#include "NearCompare.h"
#include "TestRockets.h"
#include "sim/FlightSimulator.h"

#include <QtTest>

#include <cmath>

using namespace loft;

namespace {

const FlightEvent* findEvent(const FlightResult& r, const std::string& type)
{
    for (const auto& e : r.events)
        if (e.type == type)
            return &e;
    return nullptr;
}

// Drag-free, wind-free, uniform gravity: the flight is the rocket equation plus ballistics.
FlightSetup dragFreeSetup(double T, double tb, double mp, double mMotor, double rtol)
{
    Design d = test::simpleRocket(false);
    d.conditions.props.set(LaunchConditions::RailLength, 2.0);
    d.options.props.set(SimulationOptions::Rtol, rtol);
    const Motor motor = test::constantThrustMotor(T, tb, mp, mMotor);
    FlightSetup s = makeFlightSetup(resolveDesign(d, &motor));
    s.dragModel = SimulationOptions::DragConstant;
    s.constantCd = 0;
    s.perturbation.cnaScale = 0;
    s.uniformGravity_mps2 = 9.80665;
    return s;
}

// A 2 m rail, 250 N for 2 s, a 1.2 m parachute opening at apogee; `windFrom_deg` < 0: no wind.
FlightSetup chuteSetup(double windSpeed_mps = 0, double windFrom_deg = -1)
{
    Design d = test::simpleRocket(true, 1.2);
    d.conditions.props.set(LaunchConditions::RailLength, 2.0);
    if (windFrom_deg >= 0) {
        d.conditions.props.set(LaunchConditions::WindSpeed, windSpeed_mps);
        d.conditions.props.set(LaunchConditions::WindFrom, windFrom_deg * M_PI / 180.0);
        d.conditions.props.set(LaunchConditions::Turbulence, 0.0);
    }
    const Motor motor = test::constantThrustMotor(250, 2.0, 0.15, 0.35);
    return makeFlightSetup(resolveDesign(d, &motor));
}

} // namespace

class TestFlightClosedForm : public QObject {
    Q_OBJECT
private slots:
    void dragFreeBallistics()
    {
        const double T = 400, tb = 2.0, mp = 0.3, mMotor = 0.6, g = 9.80665;
        const FlightSetup s = dragFreeSetup(T, tb, mp, mMotor, 1e-11);
        const FlightResult r = simulateFlight(s);
        QVERIFY2(r.ok(), r.failureMessage.c_str());

        // Rocket equation with constant mass flow mdot = mp / tb (propellant falls with impulse,
        // which for constant thrust is linear in time), and uniform gravity:
        //   v(t) = (T/mdot) ln(m0/m(t)) - g t
        //   z(t) = (T/mdot) [t ln m0 + (m ln m - m - m0 ln m0 + m0)/mdot] - g t^2/2
        const double m0 = s.massAt(0).mass_kg, mdot = mp / tb, mb = m0 - mp;
        const double vb = T / mdot * std::log(m0 / mb) - g * tb;
        const double zb = T / mdot * (tb * std::log(m0) + (mb * std::log(mb) - mb - m0 * std::log(m0) + m0) / mdot)
                          - 0.5 * g * tb * tb;
        const double zApogee = zb + vb * vb / (2 * g);
        const double tApogee = tb + vb / g;
        const double tGround = tApogee + std::sqrt(2 * zApogee / g);

        LOFT_COMPARE_REL(r.burnoutAltitude_m, zb, 1e-6);
        LOFT_COMPARE_REL(r.maxVelocity_mps, std::sqrt(2 * g * zApogee), 1e-6);  // at ground hit
        LOFT_COMPARE_REL(r.apogee_m, zApogee, 1e-6);
        LOFT_COMPARE_REL(r.timeToApogee_s, tApogee, 1e-6);
        LOFT_COMPARE_REL(r.flightTime_s, tGround, 1e-6);
        LOFT_COMPARE_REL(r.groundHitVelocity_mps, std::sqrt(2 * g * zApogee), 1e-6);
        QVERIFY(std::abs(r.landingEast_m) < 1e-6 && std::abs(r.landingNorth_m) < 1e-6);
        const FlightEvent* bo = findEvent(r, "burnout");
        QVERIFY(bo);
        LOFT_COMPARE_REL(bo->velocity_mps, vb, 1e-6);
    }

    void railExitSpeedFromWorkEnergy()
    {
        // On a vertical rail without drag: (T - m g) ds = d(m v^2/2) with changing mass is not
        // simple, so use a propellant-free motor (constant mass): v^2 = 2 (T/m - g) s.
        const double T = 300;
        const FlightSetup s = dragFreeSetup(T, 3.0, 0.0, 0.4, 1e-10);
        const FlightResult r = simulateFlight(s);
        QVERIFY2(r.ok(), r.failureMessage.c_str());
        const double m = s.massAt(0).mass_kg;
        const double v = std::sqrt(2 * (T / m - 9.80665) * s.railTravel_m);
        LOFT_COMPARE_REL(r.railExitVelocity_mps, v, 1e-8);
    }

    void terminalDescentRate()
    {
        // Under a parachute the descent settles at v = sqrt(2 m g / (rho C_D A)).
        const FlightSetup s = chuteSetup();
        SimulationControl c;
        c.recordSeries = true;
        const FlightResult r = simulateFlight(s, c);
        QVERIFY2(r.ok(), r.failureMessage.c_str());
        QCOMPARE(r.deployments.size(), size_t(1));
        const double m = s.massAt(100).mass_kg;
        const double rho = s.atmosphere.at(0).density_kgm3;
        const double cdA = s.recovery[0].cdArea_m2;
        const double vTerminal = std::sqrt(2 * m * 9.80665 / (rho * cdA));
        // At touchdown the rocket has been falling long enough to be at terminal speed; gravity
        // and density at the ground as in the formula (g at the ground differs by < 1e-4).
        LOFT_COMPARE_REL(r.groundHitVelocity_mps, vTerminal, 2e-3);
        LOFT_COMPARE_REL(r.deployments[0].descentRate_mps, vTerminal, 2e-3);
    }

    void launchDeploymentOpensAtItsDelay()
    {
        // A parachute set to deploy at launch + 3 s (OpenRocket's "launch" event) opens at
        // exactly 3 s of flight time, in the coast after the 2 s burn and before apogee, and
        // the descent then settles at v = sqrt(2 m g / (rho C_D A)).
        Design d = test::simpleRocket(true, 1.2);
        d.conditions.props.set(LaunchConditions::RailLength, 2.0);
        Component& chute = *d.rocket->child(0)->child(1)->child(2);
        QCOMPARE(chute.type(), ComponentType::Parachute);
        chute.setProperty(RecoveryDevice::DeployEventP, static_cast<double>(DeployEvent::Launch));
        chute.setProperty(RecoveryDevice::DeployDelay, 3.0);
        const Motor motor = test::constantThrustMotor(250, 2.0, 0.15, 0.35);
        const FlightSetup s = makeFlightSetup(resolveDesign(d, &motor));
        const FlightResult r = simulateFlight(s);
        QVERIFY2(r.ok(), r.failureMessage.c_str());
        QCOMPARE(r.deployments.size(), size_t(1));
        const FlightEvent* open = findEvent(r, "deployment");
        QVERIFY(open);
        LOFT_COMPARE_ABS(open->time_s, 3.0, 1e-9);
        QVERIFY2(r.timeToApogee_s > 3.0, qPrintable(QString::number(r.timeToApogee_s)));
        const double m = s.massAt(100).mass_kg;
        const double rho = s.atmosphere.at(0).density_kgm3;
        const double vTerminal = std::sqrt(2 * m * 9.80665 / (rho * s.recovery[0].cdArea_m2));
        qInfo("opened at %.9f s (apogee %.2f s); descent %.4f m/s, closed form %.4f m/s",
              open->time_s, r.timeToApogee_s, r.deployments[0].descentRate_mps, vTerminal);
        LOFT_COMPARE_REL(r.deployments[0].descentRate_mps, vTerminal, 0.01);
        LOFT_COMPARE_REL(r.groundHitVelocity_mps, vTerminal, 0.01);
    }

    void descentDriftsAtTheWindSpeed()
    {
        // Under a parachute the horizontal drag vanishes only when the rocket moves with the air
        // (drag is along the relative velocity): once the deployment transient has died out
        // (horizontal relaxation time m / (rho V C_D A / 2), under a second here) it drifts at the
        // wind's speed, also when that speed changes in time (a speed history: 4 m/s, then 6).
        FlightSetup s = chuteSetup(4.0, 270.0);  // blows toward east
        SimulationControl c;
        c.recordSeries = true;
        const FlightResult calm = simulateFlight(s, c);
        QVERIFY2(calm.ok(), calm.failureMessage.c_str());
        QCOMPARE(calm.deployments.size(), size_t(1));
        const double td = calm.deployments[0].time_s, tg = calm.flightTime_s;
        QVERIFY(tg - td > 30);
        const double tStep = td + 0.5 * (tg - td);
        s.wind = s.wind.withSpeedHistory({0.0, tStep, tStep + 1.0}, {1.0, 1.0, 1.5});
        const FlightResult r = simulateFlight(s, c);
        QVERIFY2(r.ok(), r.failureMessage.c_str());
        const FlightTimeSeries& ts = r.series;
        const int ti = ts.columnIndex("time"), ei = ts.columnIndex("east");
        const auto eastAt = [&](double t) {
            for (const auto& row : ts.rows)
                if (row[ti] >= t - 1e-9)
                    return row[ei];
            return std::nan("");
        };
        const auto driftSpeed = [&](double t0, double t1) { return (eastAt(t1) - eastAt(t0)) / (t1 - t0); };
        // 10 s after each change the lag is below exp(-10) of the change.
        LOFT_COMPARE_REL(driftSpeed(td + 10.0, tStep), 4.0, 1e-3);
        LOFT_COMPARE_REL(driftSpeed(tStep + 11.0, tg - 1.0), 6.0, 1e-3);
        // The history leaves the mean wind's ascent alone until it changes: same apogee.
        LOFT_COMPARE_REL(r.apogee_m, calm.apogee_m, 1e-9);
    }

    void apogeeConvergesWithTolerance()
    {
        // Apogee must change by less than 0.05 % when the tolerance is tightened 100x.
        Design d = test::simpleRocket(true);
        d.conditions.props.set(LaunchConditions::WindSpeed, 4.0);
        d.conditions.props.set(LaunchConditions::RailLength, 2.0);
        const Motor motor = test::constantThrustMotor(300, 2.5, 0.2, 0.45);
        double previous = 0;
        for (double rtol : {1e-6, 1e-8}) {
            d.options.props.set(SimulationOptions::Rtol, rtol);
            const FlightSetup s = makeFlightSetup(resolveDesign(d, &motor));
            const FlightResult r = simulateFlight(s);
            QVERIFY2(r.ok(), r.failureMessage.c_str());
            if (previous > 0)
                LOFT_COMPARE_REL(r.apogee_m, previous, 5e-4);
            previous = r.apogee_m;
        }
        // The default tolerance against 100x tighter, and against 1e-10.
        const double rtolDefault = SimulationOptions::specs()[SimulationOptions::Rtol].defaultValue;
        d.options.props.set(SimulationOptions::Rtol, rtolDefault);
        const double atDefault = simulateFlight(makeFlightSetup(resolveDesign(d, &motor))).apogee_m;
        d.options.props.set(SimulationOptions::Rtol, rtolDefault / 100);
        LOFT_COMPARE_REL(simulateFlight(makeFlightSetup(resolveDesign(d, &motor))).apogee_m, atDefault, 5e-4);
        d.options.props.set(SimulationOptions::Rtol, 1e-10);
        LOFT_COMPARE_REL(simulateFlight(makeFlightSetup(resolveDesign(d, &motor))).apogee_m, atDefault, 5e-4);
    }

    void massFallsMonotonicallyDuringBurn()
    {
        Design d = test::simpleRocket(false);
        const Motor motor = test::constantThrustMotor(300, 2.5, 0.2, 0.45);
        const FlightSetup s = makeFlightSetup(resolveDesign(d, &motor));
        double last = s.massAt(0).mass_kg;
        for (double t = 0.01; t <= 3.0; t += 0.01) {
            const double m = s.massAt(t).mass_kg;
            QVERIFY(m <= last + 1e-15);
            last = m;
        }
        LOFT_COMPARE_REL(s.massAt(0).mass_kg - s.massAt(3).mass_kg, 0.2, 1e-12);
    }

    void neverLeavesTheRail()
    {
        Design d = test::simpleRocket(false);
        const Motor weak = test::constantThrustMotor(2.0, 1.0, 0.01, 0.05);
        const FlightResult r = simulateFlight(makeFlightSetup(resolveDesign(d, &weak)));
        QCOMPARE(r.failure, FlightFailure::NeverLeftRail);
        QVERIFY(!r.failureMessage.empty());
    }

    void railGravityComponentOnly()
    {
        // seed-errata 7: on an inclined rail only g cos(theta) acts along it. With T/m = 2g on a
        // 30 degree rail, a = T/m - g cos 30, so v^2 = 2 a s.
        const double T = 300;
        FlightSetup s = dragFreeSetup(T, 3.0, 0.0, 0.4, 1e-10);
        s.railInclination_rad = M_PI / 6;
        const FlightResult r = simulateFlight(s);
        const double m = s.massAt(0).mass_kg;
        const double v = std::sqrt(2 * (T / m - 9.80665 * std::cos(M_PI / 6)) * s.railTravel_m);
        LOFT_COMPARE_REL(r.railExitVelocity_mps, v, 1e-8);
    }
};

QTEST_APPLESS_MAIN(TestFlightClosedForm)
#include "test_flight_closed_form.moc"
