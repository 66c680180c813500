#include "editor/LiveFlight.h"

#include <QtConcurrent/QtConcurrentRun>

#include <memory>

namespace loft::ui {

namespace {
// Sigmas and the dispersion settings change Monte Carlo only; names change nothing flown.
constexpr unsigned kIrrelevant = ChangeSigma | ChangeDispersion | ChangeSimulationResults;
} // namespace

LiveFlight::LiveFlight(DesignDocument* doc, QObject* parent) : QObject(parent), doc_(doc)
{
    delay_.setSingleShot(true);
    delay_.setInterval(15);
    connect(&delay_, &QTimer::timeout, this, [this] {
        if (!running_ && dirty_)
            startFlight();
    });
    connect(doc, &DesignDocument::changed, this, [this](unsigned flags) {
        if (flags & ~kIrrelevant)
            request();
    });
    connect(&watcher_, &QFutureWatcher<SimulationOutcome>::finished, this, [this] {
        running_ = false;
        last_ = watcher_.result();
        ++generation_;
        // Edits arrived while it flew: fly the latest design (the outcome is still shown, marked
        // pending by isPending()).
        if (dirty_)
            startFlight();
        emit updated();
    });
    request();
}

LiveFlight::~LiveFlight()
{
    watcher_.waitForFinished();
}

void LiveFlight::request()
{
    dirty_ = true;
    // Not restarted by later edits: a long burst of edits still gets a flight every 15 ms.
    if (!running_ && !delay_.isActive())
        delay_.start();
}

void LiveFlight::startFlight()
{
    dirty_ = false;
    running_ = true;
    // Copied on the UI thread, before the user can edit again.
    auto snapshot = std::make_shared<const Design>(doc_->design());
    watcher_.setFuture(QtConcurrent::run([snapshot] {
        return runSimulation(*snapshot, nullptr, nullptr, false);
    }));
}

bool LiveFlight::isPending() const
{
    return running_ || dirty_;
}

} // namespace loft::ui
