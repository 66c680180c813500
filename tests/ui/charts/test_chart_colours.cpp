// The charts' one palette (charts/ChartColours.h): every branch colour and every deployment
// colour is at least kMinColourDifference (CIE76 Delta E) from every other colour of it, so a
// booster's curve is never taken for a deployment marker (the chart itself:
// tests/ui/flight/test_branch_charts.cpp). The difference is checked first against published
// CIELAB values: sRGB red is L* 53.24, a* 80.09, b* 67.20 (Lindbloom's RGB-to-Lab, sRGB D65;
// the same in Sharma's handbook tables), white against black is exactly 100.
#include "ColourDifference.h"
#include "charts/ChartColours.h"

#include <QtTest>

#include <vector>

using namespace loft::ui;

namespace {

struct Named {
    QString name;
    QColor colour;
};

std::vector<Named> everyColour()
{
    std::vector<Named> all;
    for (int r = 0; r < static_cast<int>(ChartColour::Count); ++r)
        all.push_back({QStringLiteral("role %1").arg(r), chartColour(static_cast<ChartColour>(r))});
    for (size_t k = 0; k < branchColourCount(); ++k)
        all.push_back({QStringLiteral("branch %1").arg(k), branchColour(k)});
    for (size_t k = 0; k < deploymentColourCount(); ++k)
        all.push_back({QStringLiteral("deployment %1").arg(k), deploymentColour(k)});
    return all;
}

} // namespace

class TestChartColours : public QObject {
    Q_OBJECT
private slots:
    void differenceAgainstPublishedValues()
    {
        const auto red = loft::test::cieLab(QColor(255, 0, 0));
        QVERIFY(std::abs(red[0] - 53.24) < 0.01 && std::abs(red[1] - 80.09) < 0.01 && std::abs(red[2] - 67.20) < 0.01);
        QVERIFY(std::abs(loft::test::colourDifference(Qt::white, Qt::black) - 100) < 0.01);
    }

    void branchesAndDeploymentsStandApart()
    {
        QVERIFY(branchColourCount() >= 4 && deploymentColourCount() >= 3);
        const std::vector<Named> all = everyColour();
        for (const Named& a : all) {
            if (!a.name.startsWith("branch") && !a.name.startsWith("deployment"))
                continue;
            for (const Named& b : all) {
                if (&a == &b)
                    continue;
                const double d = loft::test::colourDifference(a.colour, b.colour);
                QVERIFY2(d >= kMinColourDifference,
                         qPrintable(QStringLiteral("%1 %2 and %3 %4: Delta E %5")
                                        .arg(a.name, a.colour.name(), b.name, b.colour.name())
                                        .arg(d, 0, 'f', 1)));
            }
        }
        // They repeat after their count, the same colour for the same index in every chart.
        QCOMPARE(branchColour(branchColourCount()), branchColour(0));
        QCOMPARE(deploymentColour(deploymentColourCount() + 1), deploymentColour(1));
    }
};

QTEST_MAIN(TestChartColours)
#include "test_chart_colours.moc"
