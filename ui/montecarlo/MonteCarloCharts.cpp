#include "montecarlo/MonteCarloCharts.h"

#include "util/Angles.h"
#include "charts/ChartAxes.h"
#include "charts/ChartColours.h"
#include "charts/EqualAspectChartView.h"
#include "widgets/UnitSystem.h"

#include <QAreaSeries>
#include <QChart>
#include <QChartView>
#include <QHeaderView>
#include <QLineSeries>
#include <QScatterSeries>
#include <QTableWidget>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

namespace loft::ui {

namespace {

DisplayUnit unitOf(const std::string& siUnit)
{
    const UnitSystem& u = UnitSystem::instance();
    if (siUnit == "m")
        return u.unit(Quantity::Length, LengthScale::Distance);
    if (siUnit == "m/s")
        return u.unit(Quantity::Speed);
    return {QString::fromStdString(siUnit), 1, 0, 3};
}
} // namespace

void showDispersion(QChartView* view, const MonteCarloResult* r)
{
    PendingChart chart(view, QObject::tr("Landing dispersion (from above)"));
    if (!r)
        return;
    const DisplayUnit d = unitOf("m");
    auto* points = new QScatterSeries;
    points->setName(QObject::tr("Landings"));
    points->setMarkerSize(5);
    QColor landings = chartColour(ChartColour::MainCurve);
    landings.setAlpha(150);
    points->setColor(landings);
    points->setBorderColor(Qt::transparent);
    double xlo = 0, xhi = 0, ylo = 0, yhi = 0;
    auto extend = [&](double x, double y) {
        xlo = std::min(xlo, x);
        xhi = std::max(xhi, x);
        ylo = std::min(ylo, y);
        yhi = std::max(yhi, y);
    };
    QList<QPointF> pts;
    for (const RunRecord& run : r->runs)
        if (run.ok) {
            const QPointF p(d.toDisplay(run.landingEast_m), d.toDisplay(run.landingNorth_m));
            pts.append(p);
            extend(p.x(), p.y());
        }
    points->replace(pts);
    chart->addSeries(points);

    // Bearing theta clockwise from north: the major axis points along (sin theta, cos theta)
    // in (east, north), the minor axis along (cos theta, -sin theta).
    const auto addEllipse = [&](const LandingEllipse& e, const QString& name, const QPen& pen) {
        auto* s = new QLineSeries;
        s->setName(name);
        s->setPen(pen);
        const double th = degToRad(e.angle_deg);
        const double ax = std::sin(th), ay = std::cos(th), bx = std::cos(th), by = -std::sin(th);
        QList<QPointF> ring;
        for (int i = 0; i <= 120; ++i) {
            const double t = 2 * M_PI * i / 120;
            const double u = e.semiMajor_m * std::cos(t), v = e.semiMinor_m * std::sin(t);
            const QPointF p(d.toDisplay(e.centerEast_m + u * ax + v * bx), d.toDisplay(e.centerNorth_m + u * ay + v * by));
            ring.append(p);
            extend(p.x(), p.y());
        }
        s->replace(ring);
        chart->addSeries(s);
    };
    const auto sigmaLabel = [](const LandingEllipse& e) {
        return QObject::tr("%1\u03c3 (%2 %)").arg(e.sigma, 0, 'g', 2).arg(e.probability * 100, 0, 'f', 1);
    };
    const QColor ellipseColors[] = {chartColour(ChartColour::EllipseInner), chartColour(ChartColour::EllipseMiddle),
                                    chartColour(ChartColour::EllipseOuter)};
    int k = 0;
    for (const LandingEllipse& e : r->ellipses)
        addEllipse(e, sigmaLabel(e), QPen(ellipseColors[std::min(k++, 2)], 1.8));

    // A staged flight's legend names every branch: on the right, where the names fit.
    if (!r->branches.empty())
        chart->legend()->setAlignment(Qt::AlignRight);
    // Every separated branch in a colour of its own: its landings, and its ellipses drawn solid,
    // dashed and dotted for 1, 2 and 3 sigma.
    const Qt::PenStyle ellipseStyles[] = {Qt::SolidLine, Qt::DashLine, Qt::DotLine};
    for (size_t b = 0; b < r->branches.size(); ++b) {
        const QString name = QString::fromStdString(r->branches[b].name);
        const QColor colour = branchColour(b);
        auto* landed = new QScatterSeries;
        landed->setName(QObject::tr("Landings: %1").arg(name));
        landed->setMarkerSize(5);
        QColor fill = colour;
        fill.setAlpha(150);
        landed->setColor(fill);
        landed->setBorderColor(Qt::transparent);
        QList<QPointF> bp;
        for (const RunRecord& run : r->runs)
            if (run.ok && b < run.branches.size() && run.branches[b].landed) {
                const QPointF p(d.toDisplay(run.branches[b].east_m), d.toDisplay(run.branches[b].north_m));
                bp.append(p);
                extend(p.x(), p.y());
            }
        landed->replace(bp);
        chart->addSeries(landed);
        int j = 0;
        for (const LandingEllipse& e : r->branches[b].spread.ellipses)
            addEllipse(e, QObject::tr("%1: %2").arg(name, sigmaLabel(e)),
                       QPen(QBrush(colour), 1.8, ellipseStyles[std::min(j++, 2)]));
    }
    chart->addSeries(makeLaunchSiteSeries());

    const double pad = 0.08 * std::max({xhi - xlo, yhi - ylo, 1.0});
    const QRectF region(QPointF(xlo - pad, ylo - pad), QPointF(xhi + pad, yhi + pad));
    auto* x = makeValueAxis(QObject::tr("East (%1)").arg(d.symbol), region.left(), region.right());
    auto* y = makeValueAxis(QObject::tr("North (%1)").arg(d.symbol), region.top(), region.bottom());
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    for (QAbstractSeries* s : chart->series()) {
        s->attachAxis(x);
        s->attachAxis(y);
    }
    chart.install();
    if (auto* eq = qobject_cast<EqualAspectChartView*>(view))
        eq->setBounds(x, y, region);
}

void showApogeeHistogram(QChartView* view, const MonteCarloResult* r)
{
    PendingChart chart(view, QObject::tr("Apogee"));
    chart->legend()->hide();
    if (!r || r->apogeeHistogram.counts.empty())
        return;
    const Histogram& h = r->apogeeHistogram;
    const DisplayUnit d = unitOf("m");
    // Bars as a stepped outline filled down to zero (a numeric axis, unlike QBarSeries).
    auto* upper = new QLineSeries;
    auto* lower = new QLineSeries;
    long maxCount = 0;
    for (size_t i = 0; i < h.counts.size(); ++i) {
        const double a = d.toDisplay(h.edges[i]), b = d.toDisplay(h.edges[i + 1]);
        const double c = static_cast<double>(h.counts[i]);
        upper->append(a, c);
        upper->append(b, c);
        lower->append(a, 0);
        lower->append(b, 0);
        maxCount = std::max(maxCount, h.counts[i]);
    }
    auto* area = new QAreaSeries(upper, lower);
    // An area series does not own its boundary lines (Qt docs), and they are not in the chart.
    upper->setParent(area);
    lower->setParent(area);
    area->setName(QObject::tr("Runs"));
    area->setColor(QColor(25, 90, 170, 170));
    area->setBorderColor(QColor(20, 60, 120));
    chart->addSeries(area);
    auto* x = makeValueAxis(QObject::tr("Apogee (%1)").arg(d.symbol), d.toDisplay(h.edges.front()), d.toDisplay(h.edges.back()));
    auto* y = makeValueAxis(QObject::tr("Runs"), 0, std::max<long>(1, maxCount) * 1.05);
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    area->attachAxis(x);
    area->attachAxis(y);
}

void showStatistics(QTableWidget* table, const MonteCarloResult* r)
{
    const QStringList header{QObject::tr("Output"), QObject::tr("Mean"), QObject::tr("Std. dev."),
                             QObject::tr("Min"), QObject::tr("5 %"), QObject::tr("Median"),
                             QObject::tr("95 %"), QObject::tr("Max"), QObject::tr("Unit")};
    table->clear();
    table->setColumnCount(header.size());
    table->setHorizontalHeaderLabels(header);
    table->verticalHeader()->hide();
    table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table->setRowCount(0);
    if (!r)
        return;
    const auto& outputs = monteCarloOutputs();
    table->setRowCount(static_cast<int>(outputs.size()));
    int row = 0;
    for (const MonteCarloOutput& o : outputs) {
        const auto it = r->stats.find(o.statKey);
        const Statistic s = it != r->stats.end() ? it->second : Statistic{};
        const DisplayUnit d = unitOf(o.unit);
        auto num = [&](double v, bool spread) {
            auto* item = new QTableWidgetItem(QString::number(spread ? d.sigmaToDisplay(v) : d.toDisplay(v), 'f',
                                                              std::max(2, d.decimals)));
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            return item;
        };
        table->setItem(row, 0, new QTableWidgetItem(QObject::tr(o.label)));
        table->setItem(row, 1, num(s.mean, false));
        table->setItem(row, 2, num(s.std, true));
        table->setItem(row, 3, num(s.min, false));
        table->setItem(row, 4, num(s.p5, false));
        table->setItem(row, 5, num(s.p50, false));
        table->setItem(row, 6, num(s.p95, false));
        table->setItem(row, 7, num(s.max, false));
        table->setItem(row, 8, new QTableWidgetItem(d.symbol));
        ++row;
    }
    table->resizeColumnsToContents();
    table->horizontalHeader()->setStretchLastSection(true);
}

} // namespace loft::ui
