#include "editor/DragChart.h"

#include "charts/ChartAxes.h"
#include "sim/DragCurve.h"
#include "util/InputError.h"

#include <QChart>
#include <QLineSeries>
#include <QTimer>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <functional>

namespace loft::ui {

DragChart::DragChart(DesignDocument* doc, QWidget* parent) : QChartView(parent), doc_(doc)
{
    setObjectName(QStringLiteral("drag_chart"));
    setRenderHint(QPainter::Antialiasing);
    connect(doc_, &DesignDocument::changed, this, &DragChart::markStale);
    connect(doc_, &DesignDocument::resetDone, this, &DragChart::markStale);
}

void DragChart::markStale()
{
    stale_ = true;
    if (!isVisible() || scheduled_)
        return;
    // One rebuild for a burst of edits (a drag of a fin point, an undo macro).
    scheduled_ = true;
    QTimer::singleShot(0, this, [this] {
        scheduled_ = false;
        if (isVisible())
            refresh();
    });
}

void DragChart::showEvent(QShowEvent* e)
{
    QChartView::showEvent(e);
    refresh();
}

QString DragChart::titleText() const
{
    return chart() ? chart()->title() : QString();
}

QStringList DragChart::seriesNames() const
{
    QStringList names;
    if (chart())
        for (const QAbstractSeries* s : chart()->series())
            names << s->name();
    return names;
}

void DragChart::refresh()
{
    if (!stale_)
        return;
    stale_ = false;
    PendingChart chart(this, tr("Zero-lift drag coefficient"));
    DragCurve off, on;
    try {
        const FlightSetup setup = makeFlightSetup(resolveDesign(doc_->design()));
        off = dragCurve(setup, kMachMax, kMachStep, false);
        if (setup.hasMotor())
            on = dragCurve(setup, kMachMax, kMachStep, true);
    } catch (const std::exception& e) {
        chart->setTitle(tr("No drag curve: %1").arg(QString::fromStdString(e.what())));
        return;
    }
    chart->setTitle(off.buildUp ? tr("Zero-lift drag coefficient (component build-up, at the launch site's air)")
                                : tr("Zero-lift drag coefficient (the design's C_D)"));
    double hi = 0;
    auto add = [&](const QString& name, const DragCurve& c, const std::function<double(const DragCurvePoint&)>& f,
                   const QPen& pen) {
        auto* s = new QLineSeries;
        s->setName(name);
        s->setPen(pen);
        for (const DragCurvePoint& p : c.points) {
            const double v = f(p);
            if (std::isfinite(v)) {
                s->append(p.mach, v);
                hi = std::max(hi, v);
            }
        }
        chart->addSeries(s);
    };
    add(tr("Total, motor off"), off, [](const DragCurvePoint& p) { return p.total; }, QPen(QColor(25, 90, 170), 2.2));
    if (!on.points.empty())
        add(tr("Total, motor burning"), on, [](const DragCurvePoint& p) { return p.total; },
            QPen(QColor(25, 90, 170), 1.6, Qt::DashLine));
    if (off.buildUp) {
        add(tr("Friction"), off, [](const DragCurvePoint& p) { return p.friction; }, QPen(QColor(46, 125, 50), 1.4));
        add(tr("Pressure"), off, [](const DragCurvePoint& p) { return p.pressure; }, QPen(QColor(230, 120, 20), 1.4));
        add(tr("Rail guides"), off, [](const DragCurvePoint& p) { return p.parasitic; }, QPen(QColor(120, 90, 50), 1.4));
        add(tr("Base"), off, [](const DragCurvePoint& p) { return p.base; }, QPen(QColor(200, 30, 30), 1.4));
    }
    auto* x = makeValueAxis(tr("Mach"), 0, kMachMax);
    auto* y = makeValueAxis(tr("C_D"), 0, hi > 0 ? 1.1 * hi : 1.0);
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    for (QAbstractSeries* s : chart->series()) {
        s->attachAxis(x);
        s->attachAxis(y);
    }
}

} // namespace loft::ui
