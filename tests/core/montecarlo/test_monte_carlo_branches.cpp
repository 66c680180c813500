// Monte Carlo of a staged flight (resources/examples/two-stage-hpr.loft: K550W booster, J350W
// sustainer, the booster separating 0.5 s after its burnout): every separated branch gets its
// landing points and ellipses, and the separation and ignition delays are dispersed through
// their sigmas. References: the runs flown again one by one in the test (the landing means and
// covariance are recomputed here from those flights, not taken from the engine), and a design
// with nothing dispersed, whose runs are all the nominal flight.
#include "MonteCarloTestSupport.h"
#include "io/LoftFile.h"
#include "model/Rocket.h"
#include "montecarlo/DrawSetup.h"
#include "montecarlo/MonteCarlo.h"
#include "sim/FlightSimulator.h"

#include <QtTest>

#include <algorithm>
#include <cmath>

using namespace loft;
using loft::test::removeAllSigmas;
using loft::test::settings;

namespace {

Design twoStage()
{
    return readLoftFile(std::string(LOFT_RESOURCES_DIR) + "/examples/two-stage-hpr.loft");
}

Stage& stageNamed(Design& d, const std::string& name)
{
    for (size_t i = 0; i < d.rocket->childCount(); ++i)
        if (d.rocket->child(i)->name() == name)
            return static_cast<Stage&>(*d.rocket->child(i));
    qFatal("no stage %s", name.c_str());
}

double spread(const LandingSpread& s)
{
    return std::sqrt(s.covariance[0][0] + s.covariance[1][1]);
}

} // namespace

class TestMonteCarloBranches : public QObject {
    Q_OBJECT
private slots:
    // The booster's landing mean and covariance are those of the booster landings of the runs,
    // each run flown again here from its recorded draw.
    void branchLandingIsThatOfTheRuns()
    {
        const ResolvedDesign d = resolveDesign(twoStage());
        const MonteCarloResult r = runMonteCarlo(d, settings(16, 3, 2));
        QCOMPARE(r.branchNames, std::vector<std::string>{"Booster"});
        QCOMPARE(r.branches.size(), size_t(1));
        QCOMPARE(r.branches[0].name, std::string("Booster"));
        QCOMPARE(r.failures, 0L);

        const FlightSetup nominal = makeFlightSetup(d);
        const DispersionPlan plan(d.design);
        std::vector<double> east, north;
        for (const RunRecord& run : r.runs) {
            QCOMPARE(run.inputs, plan.draw(3, run.index));
            const FlightResult f = simulateFlight(setupForDraw(d, nominal, plan, run.inputs, false));
            QVERIFY(f.ok());
            QCOMPARE(f.branches.size(), size_t(1));
            QCOMPARE(f.branches[0].branchName, std::string("Booster"));
            QVERIFY(f.branches[0].ok());
            east.push_back(f.branches[0].landingEast_m);
            north.push_back(f.branches[0].landingNorth_m);
            QCOMPARE(run.branches.size(), size_t(1));
            QVERIFY(run.branches[0].landed);
        }
        const double n = static_cast<double>(east.size());
        double me = 0, mn = 0;
        for (size_t i = 0; i < east.size(); ++i) {
            me += east[i] / n;
            mn += north[i] / n;
        }
        double cee = 0, cen = 0, cnn = 0;
        for (size_t i = 0; i < east.size(); ++i) {
            cee += (east[i] - me) * (east[i] - me) / (n - 1);
            cen += (east[i] - me) * (north[i] - mn) / (n - 1);
            cnn += (north[i] - mn) * (north[i] - mn) / (n - 1);
        }
        const LandingSpread& b = r.branches[0].spread;
        QCOMPARE(b.east.count, 16L);
        QVERIFY2(std::abs(b.east.mean - me) < 1e-6, qPrintable(QString("%1 vs %2").arg(b.east.mean).arg(me)));
        QVERIFY2(std::abs(b.north.mean - mn) < 1e-6, qPrintable(QString("%1 vs %2").arg(b.north.mean).arg(mn)));
        QVERIFY(std::abs(b.covariance[0][0] - cee) <= 1e-9 * cee + 1e-9);
        QVERIFY(std::abs(b.covariance[0][1] - cen) <= 1e-9 * std::abs(cen) + 1e-9);
        QVERIFY(std::abs(b.covariance[1][1] - cnn) <= 1e-9 * cnn + 1e-9);
        QVERIFY(cee + cnn > 0);
        // Ellipses: centred on the mean; for the 1-sigma one, a^2 + b^2 = the covariance's trace.
        QCOMPARE(b.ellipses.size(), size_t(3));
        QCOMPARE(b.ellipses[0].centerEast_m, b.east.mean);
        const double a = b.ellipses[0].semiMajor_m, m = b.ellipses[0].semiMinor_m;
        QVERIFY(std::abs(a * a + m * m - (cee + cnn)) <= 1e-9 * (cee + cnn));
        // The booster comes down apart from the sustainer (it separated low and fast).
        const double apart = std::hypot(b.east.mean - r.stats.at("landing_east_m").mean,
                                        b.north.mean - r.stats.at("landing_north_m").mean);
        QVERIFY2(apart > 10, qPrintable(QString::number(apart)));
    }

    // A draw that rebuilds the staged rocket (its delays vary) flies as makeFlightSetup builds the
    // drawn design, with the full turbulence series and with a shortened one (DrawSetup.h), on
    // every branch.
    void drawnSetupIsThatOfTheDrawnDesign()
    {
        Design d = twoStage();
        removeAllSigmas(d);
        QVERIFY(d.conditions.get(LaunchConditions::Turbulence) > 0);
        stageNamed(d, "Booster").mutableProps().setSigma(Stage::SeparationDelayP, 0.3);
        stageNamed(d, "Sustainer").mutableProps().setSigma(Stage::IgnitionDelayP, 0.2);
        const ResolvedDesign rd = resolveDesign(d);
        const FlightSetup nominal = makeFlightSetup(rd);
        const DispersionPlan plan(d);
        QVERIFY(plan.changesRocketOrOptions());
        double last = 0;
        const FlightResult nominalFlight = simulateFlight(nominal);
        for (const FlightResult& b : nominalFlight.branches)
            last = std::max(last, b.flightTime_s);
        const double shortTurbulence = 1.3 * std::max(last, nominalFlight.flightTime_s) + 20;
        for (long i = 0; i < 3; ++i) {
            const std::vector<double> v = plan.draw(5, i);
            Design drawn(d);
            plan.applyToDesign(drawn, v);
            const FlightResult ref = simulateFlight(makeFlightSetup(rd.withDesign(std::move(drawn))));
            for (double turbulence : {0.0, shortTurbulence}) {
                const FlightResult f = simulateFlight(setupForDraw(rd, nominal, plan, v, true, turbulence));
                QVERIFY(f.ok());
                QCOMPARE(f.apogee_m == ref.apogee_m, true);
                QCOMPARE(f.landingEast_m == ref.landingEast_m, true);
                QCOMPARE(f.integratorSteps, ref.integratorSteps);
                QCOMPARE(f.branches.size(), ref.branches.size());
                for (size_t k = 0; k < f.branches.size(); ++k) {
                    QCOMPARE(f.branches[k].landingEast_m == ref.branches[k].landingEast_m, true);
                    QCOMPARE(f.branches[k].landingNorth_m == ref.branches[k].landingNorth_m, true);
                    QVERIFY(f.branches[k].flightTime_s + 1 < shortTurbulence);
                }
            }
        }
    }

    // A drawn burn time moves what is planned from the burnout: the booster separates 0.5 s
    // after its burnout and the sustainer lights 1 s after it (the design's rules), so with the
    // burn time scaled by k both events come at k tb + 0.5 s and k tb + 1 s, tb the K550W's
    // nominal burn time; on the reuse path (nothing but setup factors drawn) as on the full one.
    void drawnBurnTimeMovesSeparationAndIgnition()
    {
        Design d = twoStage();
        removeAllSigmas(d);
        d.dispersion.props.set(DispersionSettings::Enabled, 1);
        for (int p = DispersionSettings::ThrustScaleRel; p < DispersionSettings::Count; ++p)
            d.dispersion.props.set(p, 0);
        d.dispersion.props.set(DispersionSettings::BurnTimeScaleRel, 0.1);
        const ResolvedDesign rd = resolveDesign(d);
        const FlightSetup nominal = makeFlightSetup(rd);
        const DispersionPlan plan(d);
        QCOMPARE(plan.inputs().size(), size_t(1));
        QCOMPARE(plan.inputs()[0].key, std::string("burn_time_scale"));
        QVERIFY(!plan.changesRocketOrOptions());
        const double tb = rd.refs->motor->burnTime_s();
        bool longer = false, shorter = false;
        for (long i = 0; i < 6; ++i) {
            const std::vector<double> v = plan.draw(7, i);
            const double k = v[0];
            longer = longer || k > 1.02;
            shorter = shorter || k < 0.98;
            for (bool reuse : {true, false}) {
                const FlightResult f = simulateFlight(setupForDraw(rd, nominal, plan, v, reuse));
                QVERIFY2(f.ok(), f.failureMessage.c_str());
                const FlightEvent* sep = nullptr;
                const FlightEvent* ignition = nullptr;
                for (const FlightEvent& e : f.events) {
                    if (e.type == "separation" && !sep)
                        sep = &e;
                    if (e.type == "ignition" && e.name == "Sustainer")
                        ignition = &e;
                }
                QVERIFY(sep && ignition);
                QVERIFY2(std::abs(sep->time_s - (k * tb + 0.5)) < 1e-9,
                         qPrintable(QString("k %1: separation at %2 s, burnout %3 s").arg(k).arg(sep->time_s).arg(k * tb)));
                QVERIFY(std::abs(ignition->time_s - (k * tb + 1.0)) < 1e-9);
            }
        }
        QVERIFY(longer && shorter);  // the draws cover both directions
    }

    // With nothing dispersed every run is the nominal flight: the booster lands on one point.
    // A sigma on its separation delay alone spreads its landings, and the spread follows the
    // drawn delay; a sigma on the sustainer's ignition delay alone moves the sustainer.
    void dispersedDelaysSpreadTheLandings()
    {
        Design d = twoStage();
        removeAllSigmas(d);
        const MonteCarloResult fixed = runMonteCarlo(resolveDesign(d), settings(6, 1, 2));
        QCOMPARE(fixed.branches.size(), size_t(1));
        QCOMPARE(fixed.branches[0].spread.east.count, 6L);
        QCOMPARE(spread(fixed.branches[0].spread), 0.0);
        QCOMPARE(fixed.stats.at("landing_east_m").std, 0.0);

        Stage& booster = stageNamed(d, "Booster");
        booster.mutableProps().setSigma(Stage::SeparationDelayP, 0.3);
        const MonteCarloResult sep = runMonteCarlo(resolveDesign(d), settings(24, 1, 2));
        QCOMPARE(sep.inputs.size(), size_t(1));
        QCOMPARE(sep.inputs[0].key, std::string("Booster/separation_delay"));
        QCOMPARE(sep.inputs[0].sigma, 0.3);
        const double boosterSpread = spread(sep.branches[0].spread);
        QVERIFY2(boosterSpread > 1, qPrintable(QString::number(boosterSpread)));
        // The booster's landing follows its drawn separation delay.
        std::vector<double> delay, along;
        for (const RunRecord& run : sep.runs) {
            delay.push_back(run.inputs[0]);
            along.push_back(std::hypot(run.branches[0].east_m, run.branches[0].north_m));
        }
        const double rho = correlation(delay, along);
        qInfo("booster landing spread %.1f m (separation delay sigma 0.3 s), correlation with the delay %.2f",
              boosterSpread, rho);
        QVERIFY2(std::abs(rho) > 0.5, qPrintable(QString::number(rho)));

        booster.mutableProps().setSigma(Stage::SeparationDelayP, 0);
        stageNamed(d, "Sustainer").mutableProps().setSigma(Stage::IgnitionDelayP, 0.3);
        const MonteCarloResult ign = runMonteCarlo(resolveDesign(d), settings(12, 1, 2));
        QCOMPARE(ign.inputs[0].key, std::string("Sustainer/ignition_delay"));
        QVERIFY(ign.stats.at("apogee_m").std > 1);
        QVERIFY(ign.stats.at("landing_east_m").std > 0);
    }
};

QTEST_APPLESS_MAIN(TestMonteCarloBranches)
#include "test_monte_carlo_branches.moc"
