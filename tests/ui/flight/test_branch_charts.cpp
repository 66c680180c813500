// The charts of a staged flight (resources/examples/two-stage-hpr.loft: the booster separates
// and flies to the ground on its own): the flight profile and the ground track draw every
// branch, named in the legend, with the ignition and separation marked; the dispersion chart
// draws every branch's landings (one point per run in which it landed) and its three ellipses.
// The references are the core results the charts are given: a branch missing, or drawn from
// another branch's rows, fails the counts. A branch's curve differs in colour from every event
// marker and curve beside it (CIE76 Delta E, tests/support/ColourDifference.h).
#include "ColourDifference.h"
#include "UiTestSupport.h"
#include "charts/ChartColours.h"
#include "charts/EqualAspectChartView.h"
#include "flight/FlightCharts.h"
#include "io/LoftFile.h"
#include "montecarlo/MonteCarloCharts.h"
#include "sim/FlightSimulator.h"

#include <QChart>
#include <QLegendMarker>
#include <QLineSeries>
#include <QScatterSeries>
#include <QXYSeries>
#include <QtTest>

using namespace loft;
using namespace loft::ui;

namespace {

Design twoStage()
{
    return readLoftFile(uitest::examplePath("two-stage-hpr.loft").toStdString());
}

int countNamed(QChartView* v, const QString& name)
{
    int n = 0;
    for (QAbstractSeries* s : v->chart()->series())
        n += s->name() == name;
    return n;
}

// The points of the one series named `name` (-1 if there is none or more than one).
int pointsOf(QChartView* v, const QString& name)
{
    QXYSeries* found = nullptr;
    for (QAbstractSeries* s : v->chart()->series())
        if (s->name() == name) {
            if (found)
                return -1;
            found = qobject_cast<QXYSeries*>(s);
        }
    return found ? static_cast<int>(found->count()) : -1;
}

bool inLegend(QChartView* v, const QString& name)
{
    for (QAbstractSeries* s : v->chart()->series())
        if (s->name() == name)
            for (QLegendMarker* m : v->chart()->legend()->markers(s))
                if (m->isVisible())
                    return true;
    return false;
}

} // namespace

class TestBranchCharts : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { uitest::isolateSettings(); }

    void flightChartsShowEveryBranch()
    {
        SimulationControl control;
        control.recordSeries = true;
        const FlightResult f = simulateFlight(makeFlightSetup(resolveDesign(twoStage())), control);
        QVERIFY(f.ok());
        QCOMPARE(f.branchName, std::string("Sustainer"));
        QCOMPARE(f.branches.size(), size_t(1));
        QCOMPARE(f.branches[0].branchName, std::string("Booster"));
        QVERIFY(f.branches[0].series.rows.size() > 10);

        FlightCharts charts;
        charts.resize(1200, 800);
        charts.setResult(&f);
        QVERIFY(charts.pointCount(FlightCharts::Profile, "Altitude: Sustainer") > 10);
        QVERIFY(charts.pointCount(FlightCharts::Profile, "Altitude: Booster") > 10);
        QCOMPARE(charts.pointCount(FlightCharts::Profile, "Altitude"), -1);
        // The booster's curve is its own: it peaks at its own apogee, below the sustainer's.
        const double unit = charts.maxY(FlightCharts::Profile, "Altitude: Sustainer") / f.apogee_m;
        QVERIFY(std::abs(charts.maxY(FlightCharts::Profile, "Altitude: Booster") / unit - f.branches[0].apogee_m) < 1.0);
        QVERIFY(charts.maxY(FlightCharts::Profile, "Altitude: Booster") < charts.maxY(FlightCharts::Profile, "Altitude: Sustainer"));
        QVERIFY(inLegend(charts.view(FlightCharts::Profile), "Altitude: Booster"));
        // Ignition of the sustainer and the separation of the booster are marked.
        QCOMPARE(charts.pointCount(FlightCharts::Profile, "Ignition"), 1);
        QCOMPARE(charts.pointCount(FlightCharts::Profile, "Separation"), 1);
        QVERIFY(inLegend(charts.view(FlightCharts::Profile), "Separation"));

        charts.showChart(FlightCharts::GroundTrack);
        QVERIFY(charts.pointCount(FlightCharts::GroundTrack, "Track: Sustainer") > 10);
        QVERIFY(charts.pointCount(FlightCharts::GroundTrack, "Track: Booster") > 10);
        QCOMPARE(charts.pointCount(FlightCharts::GroundTrack, "Landing: Sustainer"), 1);
        QCOMPARE(charts.pointCount(FlightCharts::GroundTrack, "Landing: Booster"), 1);
        QVERIFY(inLegend(charts.view(FlightCharts::GroundTrack), "Track: Booster"));
    }

    void aBranchIsNotTakenForAMarker()
    {
        // The booster's curve against every event marker of the profile (the sustainer's
        // drogue and main deployments among them; the booster's was the drogue's purple) and
        // against the sustainer's curves: apart by the palette's least difference
        // (charts/ChartColours.h), in CIE76 Delta E.
        SimulationControl control;
        control.recordSeries = true;
        const FlightResult f = simulateFlight(makeFlightSetup(resolveDesign(twoStage())), control);
        QVERIFY(f.ok());
        FlightCharts charts;
        charts.resize(1200, 800);
        charts.setResult(&f);
        QColor booster;
        std::vector<std::pair<QString, QColor>> others;
        int deployments = 0;
        for (QAbstractSeries* s : charts.view(FlightCharts::Profile)->chart()->series()) {
            if (s->name() == "Altitude: Booster")
                booster = static_cast<QXYSeries*>(s)->pen().color();
            else if (auto* dots = qobject_cast<QScatterSeries*>(s))
                others.emplace_back(s->name(), dots->color());
            else if (auto* line = qobject_cast<QLineSeries*>(s); line && !s->name().endsWith(" line"))
                others.emplace_back(s->name(), line->pen().color());
            deployments += s->name().startsWith("Deployment: ") && qobject_cast<QScatterSeries*>(s);
        }
        QVERIFY(booster.isValid());
        QVERIFY2(deployments >= 2, "the sustainer's drogue and main");
        QVERIFY(others.size() >= 6);
        for (const auto& [name, colour] : others) {
            const double d = test::colourDifference(booster, colour);
            QVERIFY2(d >= kMinColourDifference, qPrintable(QString("the booster (%1) and %2 (%3): Delta E %4")
                                                               .arg(booster.name(), name, colour.name())
                                                               .arg(d, 0, 'f', 1)));
        }
    }

    void dispersionChartShowsEveryBranch()
    {
        MonteCarloSettings s;
        s.runs = 12;
        s.seed = 2;
        s.threads = 2;
        const MonteCarloResult r = runMonteCarlo(resolveDesign(twoStage()), s);
        QCOMPARE(r.branches.size(), size_t(1));
        EqualAspectChartView view;
        view.resize(900, 700);
        showDispersion(&view, &r);
        QCOMPARE(pointsOf(&view, "Landings"), 12);
        QCOMPARE(pointsOf(&view, "Landings: Booster"), static_cast<int>(r.branches[0].spread.east.count));
        QCOMPARE(r.branches[0].spread.east.count, 12L);
        int boosterEllipses = 0;
        for (QAbstractSeries* series : view.chart()->series())
            boosterEllipses += series->name().startsWith("Booster: ");
        QCOMPARE(boosterEllipses, 3);
        QVERIFY(inLegend(&view, "Landings: Booster"));
        QCOMPARE(countNamed(&view, "Launch site"), 1);
    }
};

QTEST_MAIN(TestBranchCharts)
#include "test_branch_charts.moc"
