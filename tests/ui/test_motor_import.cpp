// Thrust-curve import: an .eng file with a hand-computable curve shows the right summary and
// preview, is assigned to the chosen mount as one undo step; multi-motor files pick one motor;
// parse errors name the line. The motor browser filters the bundled library.
#include "DesignDocument.h"
#include "MotorBrowser.h"
#include "MotorImportDialog.h"
#include "MotorSummaryView.h"
#include "ThrustCurveChart.h"
#include "UiTestSupport.h"
#include "model/BodyTube.h"

#include <QComboBox>
#include <QFile>
#include <QLineEdit>
#include <QTemporaryDir>
#include <QCheckBox>
#include <QtTest>

using namespace loft;
using namespace loft::ui;

namespace {
// A triangle: 0 N at 0 s (inserted by the reader), 100 N at 0.5 s, 0 N at 1 s.
// Total impulse = area of the triangle = 1/2 * 1 s * 100 N = 50 N*s -> class F (40 < I <= 80,
// NFPA 1125 / techdoc table 2.1); average thrust = 50 N*s / 1 s = 50 N; maximum 100 N.
const char* kTriangle =
    "; test motor with a hand-computed curve\n"
    "T50 29 100 5-7 0.05 0.1 TestCo\n"
    "0.5 100\n"
    "1.0 0\n";

// A second motor in the same file: a rectangle-ish curve of 20 N for 2 s.
const char* kSecond =
    "U20 24 70 0 0.02 0.05 TestCo\n"
    "0.01 20\n"
    "2.0 20\n"
    "2.01 0\n";

QString writeFile(const QTemporaryDir& dir, const QString& name, const QByteArray& text)
{
    const QString p = dir.filePath(name);
    QFile f(p);
    if (!f.open(QIODevice::WriteOnly))
        return {};
    f.write(text);
    return p;
}
} // namespace

class TestMotorImport : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { uitest::isolateSettings(); }

    void importAssignsMotor()
    {
        QTemporaryDir dir;
        const QString path = writeFile(dir, "triangle.eng", kTriangle);
        DesignDocument doc;
        doc.resetDesign(uitest::finlessRocket(), QString());
        MotorImportDialog dialog(&doc);
        QVERIFY(dialog.loadFile(path));
        QCOMPARE(dialog.motorCount(), 1);
        QVERIFY(dialog.errorText().isEmpty());
        QCOMPARE(dialog.chart()->pointCount(), 3);
        QCOMPARE(dialog.summary()->text("total_impulse"), QString("50.0 N\u00b7s"));
        QCOMPARE(dialog.summary()->text("average_thrust"), QString("50.0 N"));
        QCOMPARE(dialog.summary()->text("max_thrust"), QString("100.0 N"));
        QCOMPARE(dialog.summary()->text("burn_time"), QString("1.000 s"));
        QCOMPARE(dialog.summary()->text("class"), QString("T50  (F class)"));
        // Masses come from UnitSystem::format: number and unit joined by a non-breaking space.
        QCOMPARE(dialog.summary()->text("propellant_mass"), QString("50.0\u00a0g"));
        QCOMPARE(dialog.summary()->text("total_mass"), QString("100.0\u00a0g"));
        QCOMPARE(dialog.motorRef(), path.toStdString());

        QCOMPARE(dialog.mountCombo()->count(), 1);  // the body tube
        dialog.accept();
        QCOMPARE(doc.design().motorRef, path.toStdString());
        QVERIFY(doc.motor());
        QCOMPARE(QString::fromStdString(doc.motor()->designation), QString("T50"));
        QVERIFY(doc.rocket().child(0)->child(1)->prop(BodyTube::MotorMount) != 0);
        QCOMPARE(doc.undoStack()->count(), 1);
        doc.undoStack()->undo();
        QVERIFY(doc.design().motorRef.empty());
        QVERIFY(!doc.motor());
        QVERIFY(doc.rocket().child(0)->child(1)->prop(BodyTube::MotorMount) == 0);
    }

    void multiMotorFilePicksOne()
    {
        QTemporaryDir dir;
        const QString path = writeFile(dir, "two.eng", QByteArray(kTriangle) + kSecond);
        DesignDocument doc;
        doc.resetDesign(uitest::finlessRocket(), QString());
        MotorImportDialog dialog(&doc);
        QVERIFY(dialog.loadFile(path));
        QCOMPARE(dialog.motorCount(), 2);
        dialog.selectMotor(1);
        QCOMPARE(QString::fromStdString(dialog.selectedMotor()->designation), QString("U20"));
        QCOMPARE(dialog.motorRef(), (path + "#U20").toStdString());
        dialog.accept();
        QVERIFY(doc.motor());
        QCOMPARE(QString::fromStdString(doc.motor()->designation), QString("U20"));
    }

    void parseErrorNamesTheLine()
    {
        QTemporaryDir dir;
        const QString path = writeFile(dir, "broken.eng",
                                       "T50 29 100 5 0.05 0.1 TestCo\n"
                                       "0.5 100\n"
                                       "0.7 abc\n"
                                       "1.0 0\n");
        DesignDocument doc;
        MotorImportDialog dialog(&doc);
        QVERIFY(!dialog.loadFile(path));
        QCOMPARE(dialog.motorCount(), 0);
        QVERIFY2(dialog.errorText().contains("broken.eng:3"), qPrintable(dialog.errorText()));
    }

    void browserFiltersTheLibrary()
    {
        DesignDocument doc;
        doc.resetDesign(uitest::finlessRocket(), QString());
        MotorBrowser browser(&doc);
        browser.fitsMountFilter()->setChecked(false);  // every diameter (the default fits the mount)
        const int all = browser.visibleCount();
        QVERIFY2(all > 1000, "the bundled library holds about 1400 motors");
        browser.classFilter()->setCurrentIndex(browser.classFilter()->findData(QString("K")));
        const int classK = browser.visibleCount();
        QVERIFY(classK > 0 && classK < all);
        for (int r = 0; r < classK; ++r) {
            browser.selectRow(r);
            QCOMPARE(QString::fromStdString(browser.selectedMotor()->impulseClass()), QString("K"));
        }
        browser.diameterFilter()->setCurrentIndex(browser.diameterFilter()->findData(54));
        QVERIFY(browser.visibleCount() <= classK);
        browser.classFilter()->setCurrentIndex(0);
        browser.diameterFilter()->setCurrentIndex(0);
        browser.searchField()->setText("K550");
        QVERIFY(browser.visibleCount() > 0);
        for (int r = 0; r < browser.visibleCount(); ++r) {
            browser.selectRow(r);
            const Motor* m = browser.selectedMotor();
            QVERIFY(QString::fromStdString(m->designation + m->commonName).contains("K550"));
        }
        browser.selectRow(0);
        const std::string id = browser.selectedMotor()->id();
        browser.accept();
        QCOMPARE(doc.design().motorRef, id);
        QVERIFY(doc.motor());
    }
};

QTEST_MAIN(TestMotorImport)
#include "test_motor_import.moc"
