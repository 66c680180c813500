#include "charts/ChartAxes.h"

#include "charts/ChartColours.h"

#include <QChart>
#include <QChartView>
#include <QScatterSeries>
#include <QValueAxis>

#include <cmath>

namespace loft::ui {

NiceRange niceRange(double lo, double hi, int ticks)
{
    if (!std::isfinite(lo) || !std::isfinite(hi)) {
        lo = 0;
        hi = 1;
    }
    if (hi < lo)
        std::swap(lo, hi);
    if (hi - lo < 1e-12) {
        const double pad = std::max(1.0, std::abs(hi) * 0.1);
        lo -= pad;
        hi += pad;
    }
    const double raw = (hi - lo) / std::max(1, ticks);
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    const double f = raw / mag;
    const double step = (f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10) * mag;
    // A tiny negative value (an altitude of -1e-9 m at ignition) must not add a whole step.
    const double eps = 1e-6 * step;
    return {std::floor((lo + eps) / step) * step, std::ceil((hi - eps) / step) * step, step};
}

QScatterSeries* makeLaunchSiteSeries()
{
    auto* site = new QScatterSeries;
    site->setName(QObject::tr("Launch site"));
    site->setMarkerShape(QScatterSeries::MarkerShapeRectangle);
    site->setMarkerSize(10);
    site->setColor(chartColour(ChartColour::LaunchSite));
    site->append(0, 0);
    return site;
}

QValueAxis* makeValueAxis(const QString& title, double lo, double hi, int ticks)
{
    const NiceRange r = niceRange(lo, hi, ticks);
    auto* a = new QValueAxis;
    a->setTitleText(title);
    a->setRange(r.lo, r.hi);
    a->setTickType(QValueAxis::TicksDynamic);
    a->setTickAnchor(0);
    a->setTickInterval(r.step);
    // Enough decimals for the step, no more.
    const int decimals = r.step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(r.step)));
    a->setLabelFormat(QStringLiteral("%.%1f").arg(decimals));
    return a;
}

PendingChart::PendingChart(QChartView* view, const QString& title) : view_(view), chart_(new QChart)
{
    chart_->setTitle(title);
    chart_->legend()->setAlignment(Qt::AlignBottom);
    chart_->setMargins(QMargins(6, 6, 6, 6));
}

PendingChart::~PendingChart()
{
    install();
}

void PendingChart::install()
{
    if (installed_)
        return;
    installed_ = true;
    QChart* old = view_->chart();
    view_->setChart(chart_);
    delete old;
}

} // namespace loft::ui
