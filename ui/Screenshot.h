#pragma once
// Headless screenshots for the README and for checking the UI without a display
// (`loft --screenshot FILE [DESIGN] [--simulate] [--montecarlo N] [--tab T] [--select PART]
// [--size WxH] [--import-motor MOTORFILE] [--flight-log LOG]`):
// opens the design, optionally runs a flight and/or a Monte Carlo analysis (waiting for them in
// a local event loop), shows the chosen tab and saves the window as an image. With importMotor,
// the image is the thrust-curve import dialog with that file loaded (docs/user-guide.md). With
// flightLog, the log is imported onto the Flight page after the flight (File > Import flight log).
#include <QSize>
#include <QString>

namespace loft::ui {

class MainWindow;

struct ScreenshotRequest {
    QString file;          // output image (.png)
    QString design;        // design to open; empty = the window as it is
    bool simulate = false;
    long monteCarloRuns = 0;
    QString tab;           // "editor", "conditions", "flight", "montecarlo"; empty picks the
                           // last thing computed (Monte Carlo, else flight, else editor)
    QString select;        // name of a component to select in the design tree (first match)
    QString importMotor;   // a motor file (.eng, .rse, CSV): shoot the import dialog instead
    QString flightLog;     // a flight log (CSV) to import onto the Flight page
    QSize size{1400, 900};
};

// Returns a process exit code: 0 on success, 2 for bad input (design, tab, motor file), 1 if the image
// could not be written. Messages go to stderr.
int takeScreenshot(MainWindow& window, const ScreenshotRequest& request);

} // namespace loft::ui
