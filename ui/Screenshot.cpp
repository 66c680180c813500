#include "Screenshot.h"

#include "editor/DesignEditorPage.h"
#include "flight/FlightPage.h"
#include "editor/LiveFlight.h"
#include "MainWindow.h"
#include "montecarlo/MonteCarloPanel.h"
#include "motors/MotorImportDialog.h"
#include "flight/SimulationsPage.h"
#include "commands/SetPropertyCommand.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QImage>
#include <QPixmap>
#include <QTabWidget>
#include <QTreeView>

#include <iostream>

namespace loft::ui {

namespace {
void settle()
{
    // Layouts, chart geometry and pending repaints all go through the event loop.
    for (int i = 0; i < 5; ++i)
        QApplication::processEvents(QEventLoop::AllEvents, 50);
}

// The live prediction shown beside the margin: wait for the opened design's flight (a few ms).
void waitForLiveFlight(LiveFlight* live)
{
    QElapsedTimer t;
    t.start();
    while (live->isPending() && t.elapsed() < 10000)
        QApplication::processEvents(QEventLoop::AllEvents | QEventLoop::WaitForMoreEvents, 50);
}
} // namespace

int takeScreenshot(MainWindow& w, const ScreenshotRequest& r)
{
    w.resize(r.size);
    w.show();
    settle();
    // A screenshot is not the user opening a file: File > Open Recent stays as it was.
    w.setRecordsRecentFiles(false);
    if (!r.design.isEmpty() && !w.openFile(r.design))
        return 2;
    w.editorPage()->treeView()->expandAll();
    if (!r.select.isEmpty()) {
        ComponentPath found;
        bool ok = false;
        w.document()->rocket().visit([&](const Component& c) {
            if (!ok && QString::fromStdString(c.name()) == r.select) {
                found = pathOf(c);
                ok = true;
            }
        });
        if (!ok) {
            std::cerr << "loft: no component named '" << r.select.toStdString() << "'\n";
            return 2;
        }
        w.editorPage()->select(found);
    }

    MainWindow::Tab tab = MainWindow::EditorTab;
    if (r.simulate) {
        QEventLoop loop;
        QObject::connect(w.flightPage()->runner(), &SimulationRunner::finished, &loop, &QEventLoop::quit);
        if (w.flightPage()->run())
            loop.exec();
        const SimulationOutcome& o = w.flightPage()->runner()->last();
        if (!o.ran)
            std::cerr << "loft: simulation failed: " << o.error.toStdString() << "\n";
        tab = MainWindow::FlightTab;
    }
    if (!r.flightLog.isEmpty()) {
        if (!w.importFlightLog(r.flightLog))
            return 2;
        tab = MainWindow::FlightTab;
    }
    if (r.monteCarloRuns > 0) {
        // The run count shown in the settings is the one run ("200 runs" beside "Runs 200"),
        // without marking the design modified.
        DesignDocument* doc = w.document();
        const int runs = DispersionSettings::Runs;
        if (doc->design().dispersion.get(DispersionSettings::Runs) != double(r.monteCarloRuns)) {
            const bool clean = !doc->isModified();
            doc->undoStack()->push(new SetPropertyCommand(doc, PropertyTarget::dispersion(), runs, false,
                                                          double(r.monteCarloRuns)));
            if (clean)
                doc->undoStack()->setClean();
        }
        QEventLoop loop;
        QObject::connect(w.monteCarloPanel()->runner(), &MonteCarloRunner::finished, &loop, &QEventLoop::quit);
        if (w.monteCarloPanel()->run())
            loop.exec();
        const MonteCarloOutcome& o = w.monteCarloPanel()->runner()->last();
        if (!o.ran)
            std::cerr << "loft: Monte Carlo failed: " << o.error.toStdString() << "\n";
        tab = MainWindow::MonteCarloTab;
    }
    if (!r.tab.isEmpty()) {
        if (r.tab == "editor" || r.tab == "design")
            tab = MainWindow::EditorTab;
        else if (r.tab == "drag") {
            tab = MainWindow::EditorTab;
            w.editorPage()->bottomTabs()->setCurrentIndex(1);
        }
        else if (r.tab == "conditions")
            tab = MainWindow::ConditionsTab;
        else if (r.tab == "flight")
            tab = MainWindow::FlightTab;
        else if (r.tab == "simulations") {
            // The list with every simulation flown (its results beside OpenRocket's), without
            // marking the design modified (the results would be saved with it).
            tab = MainWindow::SimulationsTab;
            const bool clean = !w.document()->isModified();
            if (w.simulationsPage()->runAll())
                w.simulationsPage()->waitForFinished();
            if (clean)
                w.document()->undoStack()->setClean();
        }
        else if (r.tab == "montecarlo")
            tab = MainWindow::MonteCarloTab;
        else {
            std::cerr << "loft: --tab must be editor, drag, conditions, flight, simulations or montecarlo\n";
            return 2;
        }
    }
    w.showTab(tab);
    waitForLiveFlight(w.editorPage()->liveFlight());
    settle();
    QImage image;
    if (!r.importMotor.isEmpty()) {
        MotorImportDialog dialog(w.document(), &w);
        if (!dialog.loadFile(r.importMotor)) {
            std::cerr << "loft: could not read the motor file " << r.importMotor.toStdString() << "\n";
            return 2;
        }
        dialog.show();
        settle();
        image = dialog.grab().toImage();
    } else {
        image = w.grab().toImage();
    }
    if (!image.save(r.file)) {
        std::cerr << "loft: could not write " << r.file.toStdString() << "\n";
        return 1;
    }
    return 0;
}

} // namespace loft::ui
