// File > Import flight log on the Flight page: the log is drawn over the profile chart, the
// differences table shows core's comparison (the same numbers as compareFlight on the same
// flight), and "Calibrate to this flight" applies the fitted drag scale as one undo step that
// undoes to the design as it was. A bad log is reported, not thrown through the window.
#include "DesignDocument.h"
#include "MainWindow.h"
#include "UiTestSupport.h"
#include "calibration/FlightCalibration.h"
#include "flight/FlightCharts.h"
#include "flight/FlightLogPanel.h"
#include "flight/FlightPage.h"
#include "flight/SimulationRunner.h"
#include "io/LoftFile.h"

#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <fstream>

using namespace loft;
using namespace loft::ui;

namespace {
const std::string kDesign = std::string(LOFT_SOURCE_DIR) + "/tests/validation/flights/bella_lui.loft";
const std::string kLog = std::string(LOFT_SHARED_DIR) + "/validation-inputs/flight-logs/bella_lui.csv";
} // namespace

class TestFlightLogOverlay : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { uitest::isolateSettings(); }

    void overlayTableAndCalibration()
    {
        DesignDocument doc;
        doc.open(QString::fromStdString(kDesign));
        FlightPage page(&doc);
        page.resize(1400, 900);
        page.show();
        QSignalSpy done(page.runner(), &SimulationRunner::finished);
        QVERIFY(page.run());
        QVERIFY(done.wait(60000));
        page.importFlightLog(kLog);

        const FlightLog log = readFlightLog(kLog);
        page.charts()->showChart(FlightCharts::Profile);
        QVERIFY(page.charts()->pointCount(FlightCharts::Profile, "Measured altitude") > 100);
        QVERIFY(page.charts()->pointCount(FlightCharts::Profile, "Measured vertical velocity") > 100);
        // Apogee as the log has it (metric display units by default).
        QCOMPARE(page.charts()->maxY(FlightCharts::Profile, "Measured altitude"), 458.971);

        // The table shows core's comparison of the page's flight.
        const FlightComparison c = compareFlight(log, page.runner()->last().result);
        QTableWidget* t = page.flightLog()->table();
        QCOMPARE(t->rowCount(), 4 + static_cast<int>(c.descentRates.size()));
        QCOMPARE(t->item(0, 0)->text(), QString::number(c.measuredApogee_m, 'f', 1) + " m");
        QCOMPARE(t->item(0, 1)->text(), QString::number(c.simulatedApogee_m, 'f', 1) + " m");
        QCOMPARE(t->item(0, 2)->text(), QString::asprintf("%+.2f %%", c.apogeeError_pct));

        // Calibrate: one undo step setting both drag scales to core's fit.
        const CalibrationResult fit = calibrateToLog(doc.design(), log, CalibrationFit::CdScale);
        const QByteArray before = uitest::designText(doc.design());
        const int steps = doc.undoStack()->count();
        QSignalSpy calibrated(page.flightLog(), &FlightLogPanel::calibrated);
        QVERIFY(page.flightLog()->calibrate());
        QVERIFY(calibrated.wait(60000));
        QCOMPARE(doc.undoStack()->count(), steps + 1);
        QCOMPARE(doc.design().options.get(SimulationOptions::DragScalePowerOff), fit.factors[0].value);
        QCOMPARE(doc.design().options.get(SimulationOptions::DragScalePowerOn), fit.factors[0].value);
        QVERIFY(page.flightLog()->status()->text().contains("C_D scale"));
        doc.undoStack()->undo();
        QCOMPARE(uitest::designText(doc.design()), before);
        doc.undoStack()->redo();
        QCOMPARE(doc.design().options.get(SimulationOptions::DragScalePowerOff), fit.factors[0].value);
    }

    void badLogIsReported()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("bad.csv");
        std::ofstream(path.toStdString()) << "time,altitude\n0,0\n0.1,abc\n";
        MainWindow w;
        w.setRecordsRecentFiles(false);
        QVERIFY(!w.importFlightLog(path));
        QVERIFY(!w.flightPage()->flightLog()->hasLog());
        QVERIFY(w.importFlightLog(QString::fromStdString(kLog)));
        QVERIFY(w.flightPage()->flightLog()->hasLog());
    }
};

QTEST_MAIN(TestFlightLogOverlay)
#include "test_flight_log_overlay.moc"
