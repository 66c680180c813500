#include "flight/FlightLogPanel.h"

#include "calibration/FlightCalibration.h"
#include "commands/SetPropertyCommand.h"
#include "widgets/UnitSystem.h"

#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QUndoStack>
#include <QVBoxLayout>
#include <QtConcurrent>

#include <cmath>

namespace loft::ui {

struct FlightLogPanel::FitOutcome {
    bool ok = false;
    QString error;
    CalibrationResult result;
};

FlightLogPanel::FlightLogPanel(DesignDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc)
{
    title_ = new QLabel(this);
    title_->setWordWrap(true);
    table_ = new QTableWidget(0, 3, this);
    table_->setHorizontalHeaderLabels({tr("Measured"), tr("Simulated"), tr("Difference")});
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    calibrate_ = new QPushButton(tr("Calibrate to this flight"), this);
    calibrate_->setToolTip(tr("Fit the design's drag scale to the measured ascent (one undo step)"));
    calibrate_->setEnabled(false);
    status_ = new QLabel(this);
    status_->setWordWrap(true);
    auto* l = new QVBoxLayout(this);
    l->setContentsMargins(0, 0, 0, 0);
    l->addWidget(title_);
    l->addWidget(table_);
    l->addWidget(calibrate_);
    l->addWidget(status_);
    connect(calibrate_, &QPushButton::clicked, this, &FlightLogPanel::calibrate);
    connect(&watcher_, &QFutureWatcher<void>::finished, this, &FlightLogPanel::onFitFinished);
    hide();
}

FlightLogPanel::~FlightLogPanel()
{
    watcher_.waitForFinished();
}

void FlightLogPanel::load(const std::string& path)
{
    FlightLog log = readFlightLog(path);
    log_ = std::move(log);
    QStringList notes;
    for (const std::string& n : log_->notes)
        notes << QString::fromStdString(n);
    title_->setText(tr("Measured: %1").arg(QFileInfo(QString::fromStdString(path)).fileName()));
    title_->setToolTip(notes.join('\n'));
    status_->clear();
    calibrate_->setEnabled(log_->hasAltitude());
    show();
    setResult(nullptr);
    emit loaded();
}

void FlightLogPanel::setResult(const FlightResult* result)
{
    table_->setRowCount(0);
    if (!log_ || !log_->hasAltitude())
        return;
    const DisplayUnit ua = UnitSystem::instance().unit(Quantity::Length, LengthScale::Distance);
    const DisplayUnit uv = UnitSystem::instance().unit(Quantity::Speed);
    auto cell = [](double v, const DisplayUnit& u, int decimals) {
        return std::isfinite(v) ? QString::number(u.toDisplay(v), 'f', decimals) + " " + u.symbol : QString("\u2013");
    };
    const DisplayUnit seconds{"s", 1, 0, 2};
    auto addRow = [&](const QString& name, const QString& m, const QString& s, const QString& d) {
        const int r = table_->rowCount();
        table_->insertRow(r);
        table_->setVerticalHeaderItem(r, new QTableWidgetItem(name));
        table_->setItem(r, 0, new QTableWidgetItem(m));
        table_->setItem(r, 1, new QTableWidgetItem(s));
        table_->setItem(r, 2, new QTableWidgetItem(d));
    };
    if (!result || !result->ok() || result->series.rows.size() < 2) {
        const size_t a = log_->apogeeIndex();
        addRow(tr("Apogee"), cell(log_->altitude_m[a], ua, 1), QString(), QString());
        addRow(tr("Time to apogee"), cell(log_->time_s[a], seconds, 2), QString(), QString());
        return;
    }
    const FlightComparison c = compareFlight(*log_, *result);
    addRow(tr("Apogee"), cell(c.measuredApogee_m, ua, 1), cell(c.simulatedApogee_m, ua, 1),
           QString::asprintf("%+.2f %%", c.apogeeError_pct));
    addRow(tr("Time to apogee"), cell(c.measuredTimeToApogee_s, seconds, 2), cell(c.simulatedTimeToApogee_s, seconds, 2),
           cell(c.timeToApogeeError_s, seconds, 2));
    addRow(tr("Max. vertical velocity"), cell(c.measuredMaxVelocity_mps, uv, 1), cell(c.simulatedMaxVelocity_mps, uv, 1),
           cell(c.simulatedMaxVelocity_mps - c.measuredMaxVelocity_mps, uv, 1));
    addRow(tr("Ascent RMS difference"), QString(), QString(),
           cell(c.ascentRms_m, ua, 1) + QString::asprintf(" (%.2f %%)", 100 * c.ascentRms_m / c.measuredApogee_m));
    for (const DescentRateComparison& d : c.descentRates)
        addRow(tr("Descent under %1").arg(QString::fromStdString(d.device)), cell(d.measured_mps, uv, 1),
               cell(d.simulated_mps, uv, 1), cell(d.simulated_mps - d.measured_mps, uv, 1));
    table_->item(2, 0)->setToolTip(tr("From %1").arg(QString::fromStdString(c.measuredVelocitySource)));
}

bool FlightLogPanel::calibrate()
{
    if (!log_ || !log_->hasAltitude() || watcher_.isRunning())
        return false;
    calibrate_->setEnabled(false);
    status_->setText(tr("Fitting the drag scale\u2026"));
    auto out = fit_ = std::make_shared<FitOutcome>();
    // The worker fits a copy of the design and of the log; the UI thread applies the result.
    auto design = std::make_shared<const Design>(doc_->design());
    auto log = std::make_shared<const FlightLog>(*log_);
    watcher_.setFuture(QtConcurrent::run([out, design, log] {
        try {
            out->result = calibrateToLog(*design, *log, CalibrationFit::CdScale);
            out->ok = true;
        } catch (const InputError& e) {
            out->error = QString::fromStdString(e.what());
        } catch (const std::exception& e) {
            out->error = QString::fromUtf8(e.what());
        }
    }));
    return true;
}

void FlightLogPanel::onFitFinished()
{
    calibrate_->setEnabled(log_ && log_->hasAltitude());
    const FitOutcome& out = *fit_;
    if (!out.ok) {
        status_->setText(tr("Could not calibrate: %1").arg(out.error));
        emit calibrated();
        return;
    }
    const FittedFactor& f = out.result.factors.front();
    const SimulationOptions& fitted = out.result.calibrated.options;
    const int keys[] = {SimulationOptions::DragScalePowerOff, SimulationOptions::DragScalePowerOn,
                        SimulationOptions::ConstantCd};
    QUndoStack* stack = doc_->undoStack();
    stack->beginMacro(tr("Calibrate drag to %1").arg(title_->text().section(": ", 1)));
    for (int k : keys)
        if (fitted.get(static_cast<SimulationOptions::Property>(k))
            != doc_->design().options.get(static_cast<SimulationOptions::Property>(k)))
            stack->push(new SetPropertyCommand(doc_, PropertyTarget::options(), k, false,
                                               fitted.get(static_cast<SimulationOptions::Property>(k))));
    stack->endMacro();
    status_->setText(tr("C_D scale %1 (95 % interval %2 .. %3); ascent RMS %4 m \u2192 %5 m.")
                         .arg(f.value, 0, 'f', 4)
                         .arg(f.value - f.halfWidth95, 0, 'f', 4)
                         .arg(f.value + f.halfWidth95, 0, 'f', 4)
                         .arg(out.result.rmsBefore_m, 0, 'f', 1)
                         .arg(out.result.rmsAfter_m, 0, 'f', 1));
    emit calibrated();
}

} // namespace loft::ui
