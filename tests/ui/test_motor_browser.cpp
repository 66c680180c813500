// The motor library as a flyer uses it: it opens on the motors made for the mount's bore (a
// toggle lists every diameter), with the design's motor selected; two curves of one motor are
// told apart by their source; the delay is chosen from the motor's own delays; a motor wider or
// longer than the mount is flagged; the thrust axis has round ticks.
#include "MotorBrowser.h"
#include "MotorFilterProxy.h"
#include "MotorTableModel.h"
#include "ThrustCurveChart.h"
#include "UiTestSupport.h"
#include "model/Assembly.h"

#include <QChart>
#include <QCheckBox>
#include <QComboBox>
#include <QLineEdit>
#include <QValueAxis>
#include <QtTest>

#include <cmath>
#include <map>

using namespace loft;
using namespace loft::ui;

class TestMotorBrowser : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { uitest::isolateSettings(); }

    void opensOnTheMotorsThatFitWithTheCurrentOneSelected()
    {
        DesignDocument doc;
        doc.open(uitest::examplePath("l2-dual-deploy.loft"));  // 54 mm mount, AeroTech K550W
        QVERIFY(doc.motor());
        const MotorMountInfo mount = findMotorMount(doc.rocket());
        MotorBrowser b(&doc);
        QVERIFY(b.fitsMountFilter()->isChecked());
        const int fitting = b.visibleCount();
        QVERIFY(fitting > 10);
        for (int r = 0; r < fitting; ++r) {
            b.selectRow(r);
            // Made for a 54 mm bore: no wider, at most 2 mm narrower.
            const double d = b.selectedMotor()->diameter_m;
            QVERIFY2(d <= 2 * mount.innerRadius_m * 1.001 && d >= 2 * mount.innerRadius_m - 0.002,
                     qPrintable(QString::number(d)));
        }
        b.fitsMountFilter()->setChecked(false);
        QVERIFY(b.visibleCount() > 1000);
        b.fitsMountFilter()->setChecked(true);
        QCOMPARE(b.visibleCount(), fitting);

        MotorBrowser again(&doc);
        QVERIFY(again.selectedMotor());
        QCOMPARE(again.selectedMotor()->id(), doc.motor()->id());
        QCOMPARE(again.selectedMotor()->digest, doc.motor()->digest);
        QVERIFY(again.fitWarning().isEmpty());
    }

    void delaysComeFromTheMotor()
    {
        DesignDocument doc;
        doc.open(uitest::examplePath("l2-dual-deploy.loft"));
        MotorBrowser b(&doc);
        const Motor* m = b.selectedMotor();
        QVERIFY(m && !m->delays_s.empty());
        // "Keep" plus each listed delay.
        QCOMPARE(b.delayChoice()->count(), 1 + int(m->delays_s.size()));
        for (size_t i = 0; i < m->delays_s.size(); ++i)
            QCOMPARE(b.delayChoice()->itemData(int(i) + 1).toDouble(), m->delays_s[i]);
        const double pick = m->delays_s.back();
        b.delayChoice()->setCurrentIndex(b.delayChoice()->count() - 1);
        b.accept();
        QCOMPARE(doc.design().options.get(SimulationOptions::MotorDelay), pick);
        QCOMPARE(doc.design().motorRef, m->id());
    }

    void aMotorThatDoesNotFitIsFlagged()
    {
        DesignDocument doc;
        doc.open(uitest::examplePath("estes-alpha-c6.loft"));  // 18 mm mount
        MotorBrowser b(&doc);
        b.fitsMountFilter()->setChecked(false);
        b.searchField()->setText("K550");
        QVERIFY(b.visibleCount() > 0);
        b.selectRow(0);
        QVERIFY2(b.fitWarning().contains("wider than the mount tube"), qPrintable(b.fitWarning()));
        QVERIFY(b.fitWarning().contains("longer than the mount tube"));
    }

    void duplicatesAreToldApartBySource()
    {
        std::map<std::string, const Motor*> first;
        int pairs = 0;
        for (const Motor& m : MotorLibrary::bundled().motors()) {
            auto [it, inserted] = first.emplace(m.id(), &m);
            if (inserted)
                continue;
            ++pairs;
            QVERIFY2(MotorTableModel::sourceText(m) != MotorTableModel::sourceText(*it->second), m.id().c_str());
        }
        QVERIFY2(pairs > 0, "the bundled library lists some motors twice (two tests of one motor)");
    }

    void thrustAxisHasRoundTicks()
    {
        const Motor* m = MotorLibrary::bundled().find("AeroTech:K550W");
        QVERIFY(m);
        ThrustCurveChart chart;
        chart.setMotor(m);
        const auto axes = chart.chart()->axes(Qt::Vertical);
        QCOMPARE(axes.size(), 1);
        auto* y = qobject_cast<QValueAxis*>(axes.first());
        QVERIFY(y);
        QCOMPARE(y->min(), 0.0);
        // Steps of 1, 2 or 5 times a power of ten, and the top is a whole number of steps.
        const double step = y->tickInterval();
        const double mantissa = step / std::pow(10.0, std::floor(std::log10(step)));
        QVERIFY2(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 || std::abs(mantissa - 5) < 1e-9,
                 qPrintable(QString::number(step)));
        QVERIFY(std::abs(y->max() / step - std::round(y->max() / step)) < 1e-9);
        QVERIFY(y->max() >= m->maxThrust_n());
    }
};

QTEST_MAIN(TestMotorBrowser)
#include "test_motor_browser.moc"
