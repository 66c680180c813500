// The Simulations tab: an .ork's stored simulations listed with OpenRocket's results beside
// Loft's; Run all flies each with its own motor (Loft's numbers equal core's flight of that
// simulation, and are within the validation's 5 % of OpenRocket's stored apogee); status "up to
// date" until an edit changes what a simulation flies, "outdated" after; New / Delete / Make
// active are undo steps, and the active simulation's settings are the design's; the results are
// saved in the .loft and shown again after reopening, outdated after an edit.
// References: OpenRocket's stored results of "3D printable nose cone and fins.ork"
// (../shared/openrocket/stored-results.csv), core's simulateFlight on the same simulation.
#include "DesignDocument.h"
#include "flight/SimulationsPage.h"
#include "widgets/UnitSystem.h"
#include "UiTestSupport.h"
#include "commands/SetPropertyCommand.h"
#include "model/Simulations.h"
#include "sim/FlightSetup.h"
#include "sim/ResolvedDesign.h"
#include "sim/FlightSimulator.h"
#include "sim/FlightSummaryFields.h"

#include <QSignalSpy>
#include <QTemporaryDir>

#include <QTableWidget>
#include <QtTest>

using namespace loft;
using namespace loft::ui;

namespace {
QString orkPath()
{
    return QStringLiteral(LOFT_SHARED_DIR "/openrocket/examples/3D printable nose cone and fins.ork");
}
QString cell(const SimulationsPage& p, int row, int col)
{
    return p.table()->item(row, col)->text();
}
} // namespace

class TestSimulationsPage : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { uitest::isolateSettings(); }

    void orkListRunsEverySimulation()
    {
        DesignDocument doc;
        doc.open(orkPath());
        SimulationsPage page(&doc);
        QCOMPARE(page.table()->rowCount(), 5);
        QVERIFY(cell(page, 0, SimulationsPage::NameCol).contains("Simulation 1"));
        QVERIFY(cell(page, 2, SimulationsPage::NameCol).contains("too short delay"));
        QVERIFY(cell(page, 1, SimulationsPage::MotorCol).contains("B6"));
        QCOMPARE(page.statusText(0), QString("not run"));
        // OpenRocket's stored apogee is shown before any run (38.733 m for Simulation 1).
        QVERIFY2(cell(page, 0, SimulationsPage::ApogeeCol).contains("OpenRocket 38.7"),
                 qPrintable(cell(page, 0, SimulationsPage::ApogeeCol)));

        QSignalSpy done(&page, &SimulationsPage::runFinished);
        QVERIFY(page.runAll());
        QVERIFY(done.wait(60000));
        const double orApogee[] = {38.733, 112.011, 243.099, 271.985, 272.559};
        for (int r = 0; r < 5; ++r) {
            QCOMPARE(page.statusText(r), QString("up to date"));
            const FlightResult core = simulateFlight(makeFlightSetup(resolveDesign(simulationDesign(doc.design(), r))));
            QVERIFY(core.ok());
            QVERIFY(std::abs(core.apogee_m / orApogee[r] - 1) < 0.05);
            // The cell starts with Loft's value as the unit system formats it.
            const QString shown = cell(page, r, SimulationsPage::ApogeeCol);
            const QString expected = UnitSystem::instance().format(core.apogee_m, Quantity::Length, LengthScale::Distance);
            QVERIFY2(shown.startsWith(expected), qPrintable(shown + " / " + expected));
        }

        // An edit of the launch conditions changes the active simulation only: only it is outdated.
        doc.undoStack()->push(new SetPropertyCommand(&doc, PropertyTarget::conditions(), LaunchConditions::WindSpeed,
                                                     false, 7));
        const int active = doc.design().activeSimulation;
        for (int r = 0; r < 5; ++r)
            QCOMPARE(page.statusText(r), r == active ? QString("outdated") : QString("up to date"));
        doc.undoStack()->undo();
        QCOMPARE(page.statusText(active), QString("up to date"));
    }

    void resultsAreSavedAndShownAfterReopening()
    {
        // The shipped L2 example flown, saved, reopened: its result is there, up to date, with
        // the apogee core computes for it; an edit after reopening makes it outdated.
        QTemporaryDir dir;
        const QString path = dir.filePath("l2.loft");
        double apogee = 0;
        {
            DesignDocument doc;
            doc.open(QStringLiteral(LOFT_RESOURCES_DIR "/examples/l2-dual-deploy.loft"));
            SimulationsPage page(&doc);
            QSignalSpy done(&page, &SimulationsPage::runFinished);
            QVERIFY(page.runAll());
            QVERIFY(done.wait(60000));
            QCOMPARE(page.statusText(0), QString("up to date"));
            QVERIFY(doc.isModified());  // results not yet saved
            const FlightResult core = simulateFlight(makeFlightSetup(resolveDesign(simulationDesign(doc.design(), 0))));
            QVERIFY(core.ok());
            apogee = core.apogee_m;
            QCOMPARE(doc.design().simulations[0].loft.value("apogee_m"), apogee);
            doc.save(path);
        }
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray text = f.readAll();
        QVERIFY(text.contains("<loft status=\"flown\" inputs=\""));
        QVERIFY(text.contains(" apogee_m=\""));

        DesignDocument doc;
        doc.open(path);
        QVERIFY(!doc.isModified());
        SimulationsPage page(&doc);
        QCOMPARE(page.statusText(0), QString("up to date"));
        const SavedFlightResults& saved = doc.design().simulations[0].loft;
        QVERIFY(std::abs(saved.value("apogee_m") / apogee - 1) < 1e-14);  // 15 digits in the file
        for (const FlightSummaryField& field : flightSummaryFields())
            if (std::string(field.key) != "recommended_delay_s")
                QVERIFY2(!std::isnan(saved.value(field.key)), field.key);
        const QString expected = UnitSystem::instance().format(apogee, Quantity::Length, LengthScale::Distance);
        QVERIFY(cell(page, 0, SimulationsPage::ApogeeCol).startsWith(expected));

        doc.undoStack()->push(new SetPropertyCommand(&doc, PropertyTarget::conditions(), LaunchConditions::WindSpeed,
                                                     false, 9));
        QCOMPARE(page.statusText(0), QString("outdated"));
        QVERIFY(cell(page, 0, SimulationsPage::ApogeeCol).startsWith(expected));  // still shown
        doc.undoStack()->undo();
        QCOMPARE(page.statusText(0), QString("up to date"));
    }

    void activateAddDeleteAreUndoSteps()
    {
        DesignDocument doc;
        doc.open(orkPath());
        SimulationsPage page(&doc);
        QCOMPARE(doc.design().activeSimulation, 0);
        const std::string firstMotor = doc.motor() ? doc.motor()->designation : std::string();
        page.activateRow(3);
        QCOMPARE(doc.design().activeSimulation, 3);
        QVERIFY(doc.motor());
        QVERIFY2(doc.motor()->designation.find("C6") != std::string::npos, doc.motor()->designation.c_str());
        QVERIFY(cell(page, 3, SimulationsPage::NameCol).startsWith(QString::fromUtf8("\u25cf")));
        doc.undoStack()->undo();
        QCOMPARE(doc.design().activeSimulation, 0);
        QCOMPARE(doc.motor() ? doc.motor()->designation : std::string(), firstMotor);

        // An edit of the active one, then a copy: the copy has the edited wind.
        doc.undoStack()->push(new SetPropertyCommand(&doc, PropertyTarget::conditions(), LaunchConditions::WindSpeed,
                                                     false, 7));
        page.table()->selectRow(0);
        page.addCopyOfSelected();
        QCOMPARE(page.table()->rowCount(), 6);
        const SimulationCase& copy = doc.design().simulations[5];
        QCOMPARE(copy.name, std::string("Simulation 1 (2)"));
        QCOMPARE(copy.conditions.get(LaunchConditions::WindSpeed), 7.0);
        QVERIFY(!copy.openRocket.any());
        page.table()->selectRow(5);
        page.removeSelected();
        QCOMPARE(page.table()->rowCount(), 5);
        doc.undoStack()->undo();
        QCOMPARE(page.table()->rowCount(), 6);
        doc.undoStack()->undo();
        QCOMPARE(page.table()->rowCount(), 5);
    }

    void renameKeepsNamesUniqueAndIsAnUndoStep()
    {
        DesignDocument doc;
        doc.open(orkPath());
        SimulationsPage page(&doc);
        const std::string second = doc.design().simulations[1].name;
        QVERIFY(!page.renameRow(0, "   "));                                  // empty
        QVERIFY(!page.renameRow(0, QString::fromStdString(second)));         // taken
        QCOMPARE(doc.undoStack()->count(), 0);
        QVERIFY(page.renameRow(0, "  Calm day "));
        QCOMPARE(doc.design().simulations[0].name, std::string("Calm day"));
        QVERIFY(cell(page, 0, SimulationsPage::NameCol).contains("Calm day"));
        QCOMPARE(findSimulation(doc.design(), "Calm day"), 0);
        doc.undoStack()->undo();
        QVERIFY(doc.design().simulations[0].name != "Calm day");
    }
};

QTEST_MAIN(TestSimulationsPage)
#include "test_simulations_page.moc"
