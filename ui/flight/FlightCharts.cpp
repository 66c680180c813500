#include "flight/FlightCharts.h"

#include "calibration/FlightComparison.h"

#include "charts/ChartAxes.h"
#include "charts/ChartColours.h"
#include "charts/EqualAspectChartView.h"
#include "charts/ExplorableChartView.h"
#include "charts/SeriesThinning.h"
#include "widgets/UnitSystem.h"

#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLegendMarker>
#include <QLineSeries>
#include <QScatterSeries>
#include <QTabWidget>
#include <QValueAxis>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>

namespace loft::ui {

namespace {

// Display unit of a time-series column, from its SI unit string.
DisplayUnit columnUnit(const FlightTimeSeries::Column& c)
{
    const UnitSystem& u = UnitSystem::instance();
    const std::string unit = c.unit;
    const std::string key = c.key;
    if (unit == "m")
        return key == "cg" || key == "cp" ? u.unit(Quantity::Length) : u.unit(Quantity::Length, LengthScale::Distance);
    if (unit == "m/s")
        return u.unit(Quantity::Speed);
    if (unit == "m/s2") {
        DisplayUnit d = u.unit(Quantity::Speed);
        d.symbol += QString::fromUtf8("\u00b2");
        return d;
    }
    if (unit == "kg")
        return u.unit(Quantity::Mass);
    return {QString::fromUtf8(c.unit), 1, 0, 3};
}

QString axisTitle(const FlightTimeSeries::Column& c)
{
    const DisplayUnit d = columnUnit(c);
    return d.symbol.isEmpty() ? QObject::tr(c.label) : QStringLiteral("%1 (%2)").arg(QObject::tr(c.label), d.symbol);
}


QValueAxis* addAxis(QChart* chart, Qt::Alignment where, const QString& title, double lo, double hi)
{
    QValueAxis* a = makeValueAxis(title, lo, hi);
    chart->addAxis(a, where);
    return a;
}

void attach(QAbstractSeries* s, QAbstractAxis* x, QAbstractAxis* y)
{
    s->attachAxis(x);
    s->attachAxis(y);
}

struct Range {
    double lo = INFINITY, hi = -INFINITY;
    void add(double v)
    {
        if (std::isfinite(v)) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    }
    void add(const QLineSeries* s)
    {
        for (const QPointF& p : s->points())
            add(p.y());
    }
};

// The x and y ranges of a series' points and of the origin (the launch site, the ground).
std::pair<Range, Range> boundsWithOrigin(const QLineSeries* s)
{
    Range x, y;
    for (const QPointF& p : s->points()) {
        x.add(p.x());
        y.add(p.y());
    }
    x.add(0.0);
    y.add(0.0);
    return {x, y};
}

// Keeps at most `maxPoints` points: the rows are split into maxPoints / 2 runs and each run keeps
// its lowest and highest point, in time order, so that peaks (apogee, maximum acceleration) and
// the shape of the curve survive; nothing is interpolated.
QList<QPointF> decimate(const QList<QPointF>& pts, int maxPoints)
{
    if (pts.size() <= maxPoints)
        return pts;
    QList<QPointF> out;
    const qsizetype buckets = maxPoints / 2;
    out.reserve(2 * buckets + 2);
    for (qsizetype b = 0; b < buckets; ++b) {
        const qsizetype i0 = b * pts.size() / buckets, i1 = (b + 1) * pts.size() / buckets;
        qsizetype lo = i0, hi = i0;
        for (qsizetype i = i0; i < i1; ++i) {
            if (pts[i].y() < pts[lo].y())
                lo = i;
            if (pts[i].y() > pts[hi].y())
                hi = i;
        }
        out.append(pts[std::min(lo, hi)]);
        if (lo != hi)
            out.append(pts[std::max(lo, hi)]);
    }
    if (out.last() != pts.last())
        out.append(pts.last());
    return out;
}

// Each kind of event marker and its colour's role in the palette (charts/ChartColours.h); a
// deployment's is its recovery device's (deploymentColour).
struct EventStyle {
    const char* type;
    const char* label;
    std::optional<ChartColour> colour;
};
const EventStyle kEvents[] = {
    {"ignition", QT_TRANSLATE_NOOP("FlightCharts", "Ignition"), ChartColour::Ignition},
    {"burnout", QT_TRANSLATE_NOOP("FlightCharts", "Burnout"), ChartColour::Burnout},
    {"separation", QT_TRANSLATE_NOOP("FlightCharts", "Separation"), ChartColour::Separation},
    {"apogee", QT_TRANSLATE_NOOP("FlightCharts", "Apogee"), ChartColour::Apogee},
    {"deployment", QT_TRANSLATE_NOOP("FlightCharts", "Deployment"), std::nullopt},
    {"ground_hit", QT_TRANSLATE_NOOP("FlightCharts", "Ground hit"), ChartColour::GroundHit},
};

} // namespace

FlightCharts::FlightCharts(QWidget* parent) : QWidget(parent), tabs_(new QTabWidget(this))
{
    const char* names[ChartCount] = {QT_TR_NOOP("Altitude, velocity, acceleration"), QT_TR_NOOP("Ground track"),
                                     QT_TR_NOOP("Downrange"), QT_TR_NOOP("Any column")};
    for (int i = 0; i < ChartCount; ++i) {
        views_[i] = i == GroundTrack ? static_cast<QChartView*>(new EqualAspectChartView(this))
                                     : new ExplorableChartView(this);
        views_[i]->setRenderHint(QPainter::Antialiasing);
        views_[i]->setObjectName(QStringLiteral("chart%1").arg(i));
    }
    for (int i = 0; i < Custom; ++i)
        tabs_->addTab(views_[i], tr(names[i]));

    customX_ = new QComboBox(this);
    customY_ = new QComboBox(this);
    customY2_ = new QComboBox(this);
    customY2_->addItem(tr("nothing"), QString());
    for (const auto& c : FlightTimeSeries::columns()) {
        customX_->addItem(tr(c.label), QString::fromLatin1(c.key));
        customY_->addItem(tr(c.label), QString::fromLatin1(c.key));
        customY2_->addItem(tr(c.label), QString::fromLatin1(c.key));
    }
    customX_->setCurrentIndex(0);
    customY_->setCurrentIndex(std::max(0, customY_->findData(QStringLiteral("mach"))));
    auto* customPage = new QWidget(this);
    auto* cl = new QVBoxLayout(customPage);
    auto* pick = new QHBoxLayout;
    pick->addWidget(new QLabel(tr("Plot"), customPage));
    pick->addWidget(customY_);
    pick->addWidget(new QLabel(tr("against"), customPage));
    pick->addWidget(customX_);
    pick->addWidget(new QLabel(tr("right axis"), customPage));
    pick->addWidget(customY2_);
    pick->addStretch(1);
    cl->addLayout(pick);
    cl->addWidget(views_[Custom], 1);
    tabs_->addTab(customPage, tr(names[Custom]));
    auto customChanged = [this] {
        dirty_[Custom] = true;
        if (tabs_->currentIndex() == Custom)
            ensureBuilt(Custom);
    };
    connect(customX_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, customChanged);
    connect(customY_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, customChanged);
    connect(customY2_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, customChanged);
    connect(tabs_, &QTabWidget::currentChanged, this, [this](int i) {
        if (i >= 0 && i < ChartCount)
            ensureBuilt(static_cast<Chart>(i));
    });
    connect(&UnitSystem::instance(), &UnitSystem::changed, this, &FlightCharts::rebuild);

    auto* l = new QVBoxLayout(this);
    l->setContentsMargins(0, 0, 0, 0);
    l->addWidget(tabs_);
    rebuild();
}

void FlightCharts::setResult(const FlightResult* result, const FlightTimeSeries* plotSeries)
{
    hasResult_ = result != nullptr;
    result_ = FlightResult{};
    series_ = FlightTimeSeries{};
    branches_.clear();
    if (result) {
        // Copy everything but the (possibly huge) series field by field.
        FlightResult& r = result_;
        r.failure = result->failure;
        r.failureMessage = result->failureMessage;
        r.events = result->events;
        r.landingEast_m = result->landingEast_m;
        r.landingNorth_m = result->landingNorth_m;
        r.branchName = result->branchName;
        series_ = plotSeries ? *plotSeries : result->series;
        for (const FlightResult& b : result->branches)
            branches_.push_back({b.branchName, b.landingEast_m, b.landingNorth_m, thinSeries(b.series)});
    }
    rebuild();
}

void FlightCharts::setMeasured(const FlightLog* log, double timeOffset_s)
{
    measured_.reset();
    measuredVelocity_mps_.clear();
    if (log && log->hasAltitude()) {
        measured_ = *log;
        measuredVelocity_mps_ = measuredVerticalVelocity(*log);
    }
    measuredOffset_s_ = timeOffset_s;
    rebuild();
}

QChartView* FlightCharts::currentView() const
{
    const int i = tabs_->currentIndex();
    if (i < 0 || i >= ChartCount)
        return nullptr;
    ensureBuilt(static_cast<Chart>(i));
    return views_[i];
}

void FlightCharts::showChart(Chart c)
{
    tabs_->setCurrentIndex(c);
}

int FlightCharts::pointCount(Chart c, const QString& name) const
{
    ensureBuilt(c);
    for (QAbstractSeries* s : views_[c]->chart()->series())
        if (s->name() == name)
            if (auto* xy = qobject_cast<QXYSeries*>(s))
                return xy->count();
    return -1;
}

double FlightCharts::maxY(Chart c, const QString& name) const
{
    ensureBuilt(c);
    for (QAbstractSeries* s : views_[c]->chart()->series())
        if (s->name() == name)
            if (auto* xy = qobject_cast<QXYSeries*>(s)) {
                double m = -INFINITY;
                for (const QPointF& p : xy->points())
                    m = std::max(m, p.y());
                return m;
            }
    return NAN;
}

void FlightCharts::rebuild()
{
    for (bool& d : dirty_)
        d = true;
    const int current = tabs_->currentIndex();
    if (current >= 0 && current < ChartCount)
        ensureBuilt(static_cast<Chart>(current));
}

void FlightCharts::ensureBuilt(Chart c) const
{
    if (!dirty_[c])
        return;
    dirty_[c] = false;
    // Building replaces the views' charts: logically const for the caller.
    auto* self = const_cast<FlightCharts*>(this);
    switch (c) {
    case Profile: self->buildProfile(); break;
    case GroundTrack: self->buildGroundTrack(); break;
    case Downrange: self->buildDownrange(); break;
    case Custom: self->buildCustom(); break;
    case ChartCount: break;
    }
}

QString FlightCharts::branchLabel(const QString& what, const std::string& branch) const
{
    return branches_.empty() ? what : tr("%1: %2").arg(what, QString::fromStdString(branch));
}

QLineSeries* FlightCharts::columnSeries(int xCol, int yCol, const QString& name) const
{
    return columnSeries(series_, xCol, yCol, name);
}

QLineSeries* FlightCharts::columnSeries(const FlightTimeSeries& rows, int xCol, int yCol, const QString& name) const
{
    const auto& cols = FlightTimeSeries::columns();
    const DisplayUnit ux = columnUnit(cols[static_cast<size_t>(xCol)]);
    const DisplayUnit uy = columnUnit(cols[static_cast<size_t>(yCol)]);
    auto* s = new QLineSeries;
    s->setName(name);
    QList<QPointF> pts;
    pts.reserve(static_cast<qsizetype>(rows.rows.size()));
    for (const auto& row : rows.rows)
        if (static_cast<size_t>(std::max(xCol, yCol)) < row.size() && std::isfinite(row[xCol]) && std::isfinite(row[yCol]))
            pts.append(QPointF(ux.toDisplay(row[xCol]), uy.toDisplay(row[yCol])));
    s->replace(decimate(pts, FlightCharts::kMaxPoints));
    return s;
}

void FlightCharts::buildProfile()
{
    PendingChart chart(views_[Profile], tr("Flight profile"));
    const FlightTimeSeries& ts = series_;
    const int t = ts.columnIndex("time"), alt = ts.columnIndex("altitude");
    const int vz = ts.columnIndex("vertical_velocity"), az = ts.columnIndex("vertical_acceleration");
    if (!hasResult_ || ts.rows.empty() || t < 0 || alt < 0)
        return;
    const auto& cols = FlightTimeSeries::columns();
    QLineSeries* altitude = columnSeries(t, alt, branchLabel(tr("Altitude"), result_.branchName));
    QLineSeries* velocity = vz >= 0 ? columnSeries(t, vz, tr("Vertical velocity")) : nullptr;
    QLineSeries* accel = az >= 0 ? columnSeries(t, az, tr("Vertical acceleration")) : nullptr;
    altitude->setPen(QPen(chartColour(ChartColour::MainCurve), 2));
    chart->addSeries(altitude);
    // Three curves and up to six kinds of event: one legend entry a line, on the right, where
    // every name fits (below the chart they were elided to "Depl...").
    chart->legend()->setAlignment(Qt::AlignRight);
    Range left, right, time;
    left.add(altitude);
    left.add(0.0);
    time.add(0.0);
    time.add(ts.rows.back()[static_cast<size_t>(t)]);
    for (QLineSeries* s : {velocity, accel})
        if (s) {
            chart->addSeries(s);
            right.add(s);
        }
    // Every separated branch's altitude, from its separation to its landing, on the left axis.
    std::vector<QLineSeries*> branchAltitudes;
    for (size_t k = 0; k < branches_.size(); ++k) {
        const BranchPlot& b = branches_[k];
        if (b.series.rows.empty())
            continue;
        QLineSeries* s = columnSeries(b.series, t, alt, branchLabel(tr("Altitude"), b.name));
        s->setPen(QPen(branchColour(k), 2));
        chart->addSeries(s);
        left.add(s);
        time.add(b.series.rows.back()[static_cast<size_t>(t)]);
        branchAltitudes.push_back(s);
    }
    if (velocity)
        velocity->setPen(QPen(chartColour(ChartColour::Velocity), 1.6));
    if (accel)
        accel->setPen(QPen(chartColour(ChartColour::Acceleration), 1.3));
    auto* xAxis = addAxis(chart.chart(), Qt::AlignBottom, axisTitle(cols[static_cast<size_t>(t)]), time.lo, time.hi);
    auto* yLeft = addAxis(chart.chart(), Qt::AlignLeft, axisTitle(cols[static_cast<size_t>(alt)]), left.lo, left.hi);
    attach(altitude, xAxis, yLeft);
    for (QLineSeries* s : branchAltitudes)
        attach(s, xAxis, yLeft);
    QLineSeries* measuredVelocity = nullptr;
    if (measured_) {
        // The log over the flight, dashed in the curves' colours, in the same display units.
        auto* measuredAltitude = new QLineSeries;
        measuredAltitude->setName(tr("Measured altitude"));
        measuredVelocity = new QLineSeries;
        measuredVelocity->setName(tr("Measured vertical velocity"));
        const DisplayUnit ut = columnUnit(cols[static_cast<size_t>(t)]);
        const DisplayUnit uz = columnUnit(cols[static_cast<size_t>(alt)]);
        const DisplayUnit uv = vz >= 0 ? columnUnit(cols[static_cast<size_t>(vz)]) : uz;
        QList<QPointF> pz, pv;
        for (size_t i = 0; i < measured_->time_s.size(); ++i) {
            const double x = ut.toDisplay(measured_->time_s[i] + measuredOffset_s_);
            pz.append(QPointF(x, uz.toDisplay(measured_->altitude_m[i])));
            pv.append(QPointF(x, uv.toDisplay(measuredVelocity_mps_[i])));
        }
        measuredAltitude->replace(decimate(pz, FlightCharts::kMaxPoints));
        measuredVelocity->replace(decimate(pv, FlightCharts::kMaxPoints));
        measuredAltitude->setPen(QPen(chartColour(ChartColour::MainCurve), 1.6, Qt::DashLine));
        measuredVelocity->setPen(QPen(chartColour(ChartColour::Velocity), 1.3, Qt::DashLine));
        chart->addSeries(measuredAltitude);
        attach(measuredAltitude, xAxis, yLeft);
        chart->addSeries(measuredVelocity);
        left.add(measuredAltitude);
        yLeft->setRange(left.lo, left.hi);
        time.add(measured_->time_s.back() + measuredOffset_s_);
        xAxis->setRange(time.lo, time.hi);
        right.add(measuredVelocity);
    }
    if (velocity || accel) {
        const DisplayUnit sp = UnitSystem::instance().unit(Quantity::Speed);
        auto* yRight = addAxis(chart.chart(), Qt::AlignRight,
                               tr("Velocity (%1), acceleration (%2)").arg(sp.symbol, sp.symbol + QChar(0x00b2)),
                               right.lo, right.hi);
        // One grid is enough: the left axis draws it.
        yRight->setGridLineVisible(false);
        for (QLineSeries* s : {velocity, accel, measuredVelocity})
            if (s)
                attach(s, xAxis, yRight);
    }

    // Event markers: a dashed vertical line per event and a dot on the altitude curve, one
    // legend entry per kind of event, and per recovery device for deployments (drogue and main
    // each in a colour of their own).
    const DisplayUnit ua = columnUnit(cols[static_cast<size_t>(alt)]);
    for (const EventStyle& style : kEvents) {
        std::vector<std::string> groups{std::string()};
        if (std::strcmp(style.type, "deployment") == 0) {
            groups.clear();
            for (const FlightEvent& e : result_.events)
                if (e.type == style.type && std::find(groups.begin(), groups.end(), e.name) == groups.end())
                    groups.push_back(e.name);
        }
        for (size_t g = 0; g < groups.size(); ++g) {
            const bool perDevice = !groups[g].empty();
            const QColor colour = style.colour ? chartColour(*style.colour) : deploymentColour(g);
            const QString label = perDevice ? tr("%1: %2").arg(tr(style.label), QString::fromStdString(groups[g]))
                                            : tr(style.label);
            QScatterSeries* dots = nullptr;
            for (const FlightEvent& e : result_.events) {
                if (e.type != style.type || (perDevice && e.name != groups[g]))
                    continue;
                if (!dots) {
                    dots = new QScatterSeries;
                    dots->setName(label);
                    dots->setColor(colour);
                    dots->setBorderColor(Qt::white);
                    dots->setMarkerSize(10);
                }
                dots->append(e.time_s, ua.toDisplay(e.altitude_m));
                auto* line = new QLineSeries;
                line->setName(label + QStringLiteral(" line"));
                line->append(e.time_s, yLeft->min());
                line->append(e.time_s, yLeft->max());
                line->setPen(QPen(colour, 1, Qt::DashLine));
                chart->addSeries(line);
                attach(line, xAxis, yLeft);
                for (QLegendMarker* m : chart->legend()->markers(line))
                    m->setVisible(false);
            }
            if (dots) {
                chart->addSeries(dots);
                attach(dots, xAxis, yLeft);
            }
        }
    }
}

void FlightCharts::buildGroundTrack()
{
    PendingChart chart(views_[GroundTrack], tr("Ground track (from above)"));
    const FlightTimeSeries& ts = series_;
    const int e = ts.columnIndex("east"), n = ts.columnIndex("north");
    if (!hasResult_ || ts.rows.empty() || e < 0 || n < 0)
        return;
    const auto& cols = FlightTimeSeries::columns();
    QLineSeries* track = columnSeries(e, n, branchLabel(tr("Track"), result_.branchName));
    track->setPen(QPen(chartColour(ChartColour::MainCurve), 2));
    chart->addSeries(track);
    QScatterSeries* site = makeLaunchSiteSeries();
    const DisplayUnit ud = columnUnit(cols[static_cast<size_t>(e)]);
    const auto addLanding = [&](const std::string& branch, double east_m, double north_m, const QColor& colour) {
        auto* landing = new QScatterSeries;
        landing->setName(branchLabel(tr("Landing"), branch));
        landing->setColor(colour);
        landing->setMarkerSize(10);
        landing->append(ud.toDisplay(east_m), ud.toDisplay(north_m));
        chart->addSeries(landing);
    };
    chart->addSeries(site);
    addLanding(result_.branchName, result_.landingEast_m, result_.landingNorth_m, chartColour(ChartColour::Landing));
    // One scale on both axes so that the track's shape is true.
    // (QRectF::united ignores empty rectangles, so the bounds are collected by hand.)
    auto [xr, yr] = boundsWithOrigin(track);
    for (size_t k = 0; k < branches_.size(); ++k) {
        const BranchPlot& b = branches_[k];
        QLineSeries* s = columnSeries(b.series, e, n, branchLabel(tr("Track"), b.name));
        s->setPen(QPen(branchColour(k), 2));
        chart->addSeries(s);
        addLanding(b.name, b.landingEast_m, b.landingNorth_m, branchColour(k));
        const auto [bx, by] = boundsWithOrigin(s);
        for (const double v : {bx.lo, bx.hi})
            xr.add(v);
        for (const double v : {by.lo, by.hi})
            yr.add(v);
    }
    QRectF region(QPointF(xr.lo - 1, yr.lo - 1), QPointF(xr.hi + 1, yr.hi + 1));
    const double pad = 0.08 * std::max(region.width(), region.height());
    region.adjust(-pad, -pad, pad, pad);
    auto* xAxis = addAxis(chart.chart(), Qt::AlignBottom, axisTitle(cols[static_cast<size_t>(e)]), region.left(), region.right());
    auto* yAxis = addAxis(chart.chart(), Qt::AlignLeft, axisTitle(cols[static_cast<size_t>(n)]), region.top(), region.bottom());
    for (QAbstractSeries* s : chart->series())
        attach(s, xAxis, yAxis);
    chart.install();
    static_cast<EqualAspectChartView*>(views_[GroundTrack])->setBounds(xAxis, yAxis, region);
}

void FlightCharts::buildDownrange()
{
    PendingChart chart(views_[Downrange], tr("Altitude against downrange distance"));
    const FlightTimeSeries& ts = series_;
    const int d = ts.columnIndex("downrange"), alt = ts.columnIndex("altitude");
    if (!hasResult_ || ts.rows.empty() || d < 0 || alt < 0)
        return;
    const auto& cols = FlightTimeSeries::columns();
    QLineSeries* s = columnSeries(d, alt, tr("Trajectory"));
    s->setPen(QPen(chartColour(ChartColour::MainCurve), 2));
    chart->addSeries(s);
    chart->legend()->hide();
    const auto [x, y] = boundsWithOrigin(s);
    attach(s, addAxis(chart.chart(), Qt::AlignBottom, axisTitle(cols[static_cast<size_t>(d)]), x.lo, x.hi),
           addAxis(chart.chart(), Qt::AlignLeft, axisTitle(cols[static_cast<size_t>(alt)]), y.lo, y.hi));
}

void FlightCharts::buildCustom()
{
    const int xc = series_.columnIndex(customX_->currentData().toString().toStdString());
    const int yc = series_.columnIndex(customY_->currentData().toString().toStdString());
    const auto& cols = FlightTimeSeries::columns();
    PendingChart chart(views_[Custom], QString());
    if (!hasResult_ || series_.rows.empty() || xc < 0 || yc < 0)
        return;
    chart->setTitle(tr("%1 against %2").arg(tr(cols[static_cast<size_t>(yc)].label), tr(cols[static_cast<size_t>(xc)].label)));
    QLineSeries* s = columnSeries(xc, yc, tr(cols[static_cast<size_t>(yc)].label));
    s->setPen(QPen(chartColour(ChartColour::MainCurve), 2));
    chart->addSeries(s);
    Range x, y;
    for (const QPointF& p : s->points()) {
        x.add(p.x());
        y.add(p.y());
    }
    QValueAxis* xAxis = addAxis(chart.chart(), Qt::AlignBottom, axisTitle(cols[static_cast<size_t>(xc)]), x.lo, x.hi);
    attach(s, xAxis, addAxis(chart.chart(), Qt::AlignLeft, axisTitle(cols[static_cast<size_t>(yc)]), y.lo, y.hi));
    const int y2 = series_.columnIndex(customY2_->currentData().toString().toStdString());
    if (y2 < 0) {
        chart->legend()->hide();
        return;
    }
    QLineSeries* s2 = columnSeries(xc, y2, tr(cols[static_cast<size_t>(y2)].label));
    s2->setPen(QPen(chartColour(ChartColour::SecondColumn), 1.6));
    chart->addSeries(s2);
    Range r2;
    r2.add(s2);
    QValueAxis* right = addAxis(chart.chart(), Qt::AlignRight, axisTitle(cols[static_cast<size_t>(y2)]), r2.lo, r2.hi);
    right->setGridLineVisible(false);
    attach(s2, xAxis, right);
    chart->setTitle(tr("%1 and %2 against %3")
                        .arg(tr(cols[static_cast<size_t>(yc)].label), tr(cols[static_cast<size_t>(y2)].label),
                             tr(cols[static_cast<size_t>(xc)].label)));
}

} // namespace loft::ui
