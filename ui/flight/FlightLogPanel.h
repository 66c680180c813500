#pragma once
// The measured flight beside the simulated one on the Flight page (File > Import flight log):
// the differences table (the numbers of `loft-cli compare`, core/calibration/FlightComparison.h)
// and "Calibrate to this flight", which fits the design's C_D scale to the log on a worker
// (calibrateToLog, on a copy of the design) and applies it as one undo step: the drag scales
// (or the constant C_D) set by SetPropertyCommands inside one macro.
#include "DesignDocument.h"
#include "flightlog/FlightLog.h"
#include "sim/FlightResult.h"

#include <QFutureWatcher>
#include <QWidget>

#include <optional>

class QLabel;
class QPushButton;
class QTableWidget;

namespace loft::ui {

class FlightLogPanel : public QWidget {
    Q_OBJECT
public:
    explicit FlightLogPanel(DesignDocument* doc, QWidget* parent = nullptr);
    ~FlightLogPanel() override;

    // Reads the log; throws InputError (the caller shows it).
    void load(const std::string& path);
    bool hasLog() const { return log_.has_value(); }
    const FlightLog* log() const { return log_ ? &*log_ : nullptr; }
    // The comparison with `result` (nullptr or a failed flight: the measured column only).
    void setResult(const FlightResult* result);
    QTableWidget* table() const { return table_; }
    QPushButton* calibrateButton() const { return calibrate_; }
    QLabel* status() const { return status_; }
    // Starts the fit; false if there is no log or a fit is running.
    bool calibrate();
    bool isCalibrating() const { return watcher_.isRunning(); }
    void waitForCalibration() { watcher_.waitForFinished(); }

signals:
    void loaded();
    // The fit was applied (or failed: status() says why).
    void calibrated();

private:
    struct FitOutcome;
    void onFitFinished();

    DesignDocument* doc_;
    std::optional<FlightLog> log_;
    QLabel* title_;
    QTableWidget* table_;
    QPushButton* calibrate_;
    QLabel* status_;
    QFutureWatcher<void> watcher_;
    std::shared_ptr<FitOutcome> fit_;
};

} // namespace loft::ui
