#pragma once
// Value axes with "nice" limits and ticks: the range [lo, hi] widened to multiples of a step of
// 1, 2 or 5 times a power of ten, giving about `ticks` intervals, with ticks anchored at zero so
// that 0 is always a grid line when it is in range.
#include <QString>

class QChart;
class QChartView;
class QScatterSeries;
class QValueAxis;

namespace loft::ui {

struct NiceRange {
    double lo, hi, step;
};
NiceRange niceRange(double lo, double hi, int ticks = 5);
QValueAxis* makeValueAxis(const QString& title, double lo, double hi, int ticks = 5);
// The launch site as a black square at the origin, as the ground track and the dispersion chart
// both show it.
QScatterSeries* makeLaunchSiteSeries();

// A new chart that is filled while detached and replaces the view's chart on install() (or at
// the end of the scope): adding series and axes to a chart that is on screen re-lays it out
// after every call, which made building a flight's charts several times slower.
class PendingChart {
public:
    PendingChart(QChartView* view, const QString& title);
    ~PendingChart();
    PendingChart(const PendingChart&) = delete;
    PendingChart& operator=(const PendingChart&) = delete;
    QChart* chart() const { return chart_; }
    QChart* operator->() const { return chart_; }
    void install();

private:
    QChartView* view_;
    QChart* chart_;
    bool installed_ = false;
};

} // namespace loft::ui
