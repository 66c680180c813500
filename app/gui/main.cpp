// loft: the Loft desktop app.
//   loft [DESIGN]                          open a design (.loft, .ork)
//   loft --screenshot FILE [DESIGN] [--simulate] [--montecarlo N] [--tab T] [--select PART]
//        [--size WxH] [--import-motor MOTORFILE] [--flight-log LOG]
//                                          render the window to FILE and exit (works with
//                                          QT_QPA_PLATFORM=offscreen; see ui/Screenshot.h)
//   loft --help | --version                print and exit, with or without a display
#include "MainWindow.h"
#include "Screenshot.h"

#include <QApplication>
#include <QCommandLineParser>

#include <iostream>
#include <string>

namespace {

// The whole command line, declared once for the real run and for --help / --version.
struct CommandLine {
    QCommandLineParser parser;
    const QCommandLineOption shot{"screenshot", "Render the main window to FILE and exit.", "FILE"};
    const QCommandLineOption simulate{"simulate", "With --screenshot: run the flight simulation first."};
    const QCommandLineOption monteCarlo{"montecarlo", "With --screenshot: run N Monte Carlo flights first.", "N"};
    const QCommandLineOption tab{"tab", "With --screenshot: the tab to show (editor, drag, conditions, flight, simulations, montecarlo).",
                                 "TAB"};
    const QCommandLineOption select{"select", "With --screenshot: select the part named NAME in the design tree.", "NAME"};
    const QCommandLineOption size{"size", "With --screenshot: window size (default 1400x900).", "WxH"};
    const QCommandLineOption importMotor{"import-motor",
                                         "With --screenshot: render the thrust-curve import dialog with FILE "
                                         "(.eng, .rse or CSV) loaded instead of the window.",
                                         "FILE"};
    const QCommandLineOption flightLog{"flight-log",
                                       "With --screenshot: import the flight log LOG (CSV) onto the Flight page.", "LOG"};

    CommandLine()
    {
        parser.setApplicationDescription("Design high-power model rockets and predict their flight.\n"
                                         "Exit status: 0 success, 1 the screenshot file could not be "
                                         "written, 2 bad command line or design.");
        parser.addHelpOption();
        parser.addVersionOption();
        parser.addPositionalArgument("design", "Design file to open (.loft or .ork).", "[DESIGN]");
        parser.addOptions({shot, simulate, monteCarlo, tab, select, size, importMotor, flightLog});
    }
};

// --help and --version answer without a display (man page generation, scripts, a terminal over
// ssh): QApplication aborts there before the parser runs, so they get a QCoreApplication.
bool asksOnlyForText(int argc, char** argv)
{
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--help" || a == "-h" || a == "--help-all" || a == "--version" || a == "-v")
            return true;
    }
    return false;
}

void describeApplication()
{
    QCoreApplication::setOrganizationName("Loft");
    QCoreApplication::setApplicationName("Loft");
    QCoreApplication::setApplicationVersion(LOFT_VERSION);
}

} // namespace

int main(int argc, char** argv)
{
    if (asksOnlyForText(argc, argv)) {
        QCoreApplication textOnly(argc, argv);
        describeApplication();
        CommandLine cl;
        cl.parser.process(textOnly); // prints the help or the version and exits
        return 0;
    }
    QApplication app(argc, argv);
    describeApplication();
    QApplication::setDesktopFileName("org.loft.Loft");

    CommandLine cl;
    cl.parser.process(app);

    loft::ui::MainWindow window;
    const QStringList args = cl.parser.positionalArguments();
    if (args.size() > 1) {
        std::cerr << "loft: at most one design file\n";
        return 2;
    }
    if (cl.parser.isSet(cl.shot)) {
        loft::ui::ScreenshotRequest r;
        r.file = cl.parser.value(cl.shot);
        r.design = args.value(0);
        r.simulate = cl.parser.isSet(cl.simulate);
        r.tab = cl.parser.value(cl.tab);
        r.select = cl.parser.value(cl.select);
        r.importMotor = cl.parser.value(cl.importMotor);
        r.flightLog = cl.parser.value(cl.flightLog);
        if (cl.parser.isSet(cl.monteCarlo)) {
            bool ok = false;
            r.monteCarloRuns = cl.parser.value(cl.monteCarlo).toLong(&ok);
            if (!ok || r.monteCarloRuns < 1) {
                std::cerr << "loft: --montecarlo needs a positive number of runs\n";
                return 2;
            }
        }
        if (cl.parser.isSet(cl.size)) {
            const QStringList wh = cl.parser.value(cl.size).split('x');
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
