// loft: the Loft desktop app.
//   loft [DESIGN]                          open a design (.loft, .ork)
//   loft --screenshot FILE [DESIGN] [--simulate] [--montecarlo N] [--tab T] [--select PART]
//        [--size WxH]
//                                          render the window to FILE and exit (works with
//                                          QT_QPA_PLATFORM=offscreen; see ui/Screenshot.h)
#include "MainWindow.h"
#include "Screenshot.h"

#include <QApplication>
#include <QCommandLineParser>

#include <iostream>

int main(int argc, char** argv)
{
    QApplication app(argc, argv);
    QApplication::setOrganizationName("Loft");
    QApplication::setApplicationName("Loft");
    QApplication::setApplicationVersion(LOFT_VERSION);
    QApplication::setDesktopFileName("org.loft.Loft");

    QCommandLineParser parser;
    parser.setApplicationDescription("Design high-power model rockets and predict their flight.");
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument("design", "Design file to open (.loft or .ork).", "[DESIGN]");
    const QCommandLineOption shot("screenshot", "Render the main window to FILE and exit.", "FILE");
    const QCommandLineOption simulate("simulate", "With --screenshot: run the flight simulation first.");
    const QCommandLineOption monteCarlo("montecarlo", "With --screenshot: run N Monte Carlo flights first.", "N");
    const QCommandLineOption tab("tab", "With --screenshot: the tab to show (editor, drag, conditions, flight, montecarlo).", "TAB");
    const QCommandLineOption select("select", "With --screenshot: select the part named NAME in the design tree.", "NAME");
    const QCommandLineOption size("size", "With --screenshot: window size (default 1400x900).", "WxH");
    parser.addOptions({shot, simulate, monteCarlo, tab, select, size});
    parser.process(app);

    loft::ui::MainWindow window;
    const QStringList args = parser.positionalArguments();
    if (args.size() > 1) {
        std::cerr << "loft: at most one design file\n";
        return 2;
    }
    if (parser.isSet(shot)) {
        loft::ui::ScreenshotRequest r;
        r.file = parser.value(shot);
        r.design = args.value(0);
        r.simulate = parser.isSet(simulate);
        r.tab = parser.value(tab);
        r.select = parser.value(select);
        if (parser.isSet(monteCarlo)) {
            bool ok = false;
            r.monteCarloRuns = parser.value(monteCarlo).toLong(&ok);
            if (!ok || r.monteCarloRuns < 1) {
                std::cerr << "loft: --montecarlo needs a positive number of runs\n";
                return 2;
            }
        }
        if (parser.isSet(size)) {
            const QStringList wh = parser.value(size).split('x');
            const int w = wh.value(0).toInt(), h = wh.value(1).toInt();
            if (wh.size() != 2 || w < 320 || h < 240) {
                std::cerr << "loft: --size must be WIDTHxHEIGHT, at least 320x240\n";
                return 2;
            }
            r.size = QSize(w, h);
        }
        return loft::ui::takeScreenshot(window, r);
    }
    window.show();
    // A design a crash left unsaved comes first (ui/Autosave.h); declined, the file given opens.
    if (!window.offerRecovery() && !args.isEmpty())
        window.openFile(args.first());
    return app.exec();
}
