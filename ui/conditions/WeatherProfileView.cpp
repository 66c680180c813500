#include "conditions/WeatherProfileView.h"

#include "charts/ChartAxes.h"
#include "commands/SetLaunchTimeCommand.h"
#include "commands/SetLaunchWindowCommand.h"
#include "util/Angles.h"
#include "util/UtcTime.h"
#include "weather/WeatherSeries.h"

#include <QChart>
#include <QChartView>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLineSeries>
#include <QValueAxis>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace loft::ui {

namespace {
// The chart's altitude range: the levels up to this height above the site (a rocket's flight;
// ERA5's upper levels reach 20 km and would flatten the part that matters).
constexpr double kChartTop_m = 12000;
} // namespace

WeatherProfileView::WeatherProfileView(DesignDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc)
{
    auto* form = new QFormLayout;
    form_ = form;
    form->setContentsMargins(0, 0, 0, 0);
    time_ = new QLineEdit(this);
    time_->setPlaceholderText(QStringLiteral("2023-10-13T12:00:00Z"));
    time_->setToolTip(tr("Launch time in UTC (ISO 8601); picks the weather file's profile"));
    form->addRow(tr("Launch time (UTC)"), time_);
    windowRow_ = new QWidget(this);
    auto* windowLayout = new QHBoxLayout(windowRow_);
    windowLayout->setContentsMargins(0, 0, 0, 0);
    windowStart_ = new QLineEdit(windowRow_);
    windowStart_->setObjectName(QStringLiteral("launch_window_start"));
    windowStart_->setPlaceholderText(QStringLiteral("2023-10-13T10:00:00Z"));
    windowEnd_ = new QLineEdit(windowRow_);
    windowEnd_->setObjectName(QStringLiteral("launch_window_end"));
    windowEnd_->setPlaceholderText(QStringLiteral("2023-10-13T16:00:00Z"));
    const QString windowTip = tr("Monte Carlo draws each run's launch instant uniformly between these two "
                                 "UTC instants and flies that instant's weather; leave both empty for none");
    windowStart_->setToolTip(windowTip);
    windowEnd_->setToolTip(windowTip);
    windowLayout->addWidget(windowStart_, 1);
    windowLayout->addWidget(new QLabel(tr("to"), windowRow_));
    windowLayout->addWidget(windowEnd_, 1);
    form->addRow(tr("Monte Carlo launch window (UTC)"), windowRow_);
    warning_ = new QLabel(this);
    warning_->setObjectName(QStringLiteral("weather_warning"));
    warning_->setWordWrap(true);
    warning_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    warning_->setStyleSheet(QStringLiteral("color: #c62828;"));
    warning_->hide();
    view_ = new QChartView(this);
    view_->setRenderHint(QPainter::Antialiasing);
    view_->setMinimumHeight(320);
    view_->hide();
    auto* l = new QVBoxLayout(this);
    l->setContentsMargins(0, 0, 0, 0);
    l->addLayout(form);
    l->addWidget(warning_);
    l->addWidget(view_, 1);
    connect(time_, &QLineEdit::editingFinished, this, &WeatherProfileView::pushTime);
    connect(windowStart_, &QLineEdit::editingFinished, this, &WeatherProfileView::pushWindow);
    connect(windowEnd_, &QLineEdit::editingFinished, this, &WeatherProfileView::pushWindow);
    connect(doc_, &DesignDocument::changed, this, &WeatherProfileView::refresh);
    refresh();
}

QString WeatherProfileView::warningText() const
{
    return warning_->isHidden() ? QString() : warning_->text();
}

void WeatherProfileView::pushTime()
{
    const QString text = time_->text().trimmed();
    double t = NAN;
    if (!text.isEmpty()) {
        try {
            t = parseUtcTime(text.toStdString(), "launch time");
        } catch (const InputError& e) {
            warning_->setText(QString::fromStdString(e.what()));
            warning_->show();
            return;
        }
    }
    const double now = doc_->launchTime();
    if ((std::isnan(t) && std::isnan(now)) || t == now) {
        refresh();
        return;
    }
    doc_->undoStack()->push(new SetLaunchTimeCommand(doc_, t));
}

bool WeatherProfileView::windowShown() const
{
    return form_->isRowVisible(windowRow_);
}

void WeatherProfileView::pushWindow()
{
    double ends[2] = {NAN, NAN};
    QLineEdit* edits[2] = {windowStart_, windowEnd_};
    for (int i = 0; i < 2; ++i) {
        const QString text = edits[i]->text().trimmed();
        if (text.isEmpty())
            continue;
        try {
            ends[i] = parseUtcTime(text.toStdString(), i == 0 ? "launch window start" : "launch window end");
        } catch (const InputError& e) {
            warning_->setText(QString::fromStdString(e.what()));
            warning_->show();
            return;
        }
    }
    const double start = ends[0], end = ends[1];
    if (std::isnan(start) != std::isnan(end)) {
        // The other end may be typed next: say what is missing, change nothing yet.
        warning_->setText(tr("The Monte Carlo launch window needs both its start and its end "
                             "(ISO 8601 UTC, e.g. 2023-10-13T12:00:00Z)"));
        warning_->show();
        return;
    }
    if (end < start) {
        warning_->setText(tr("The Monte Carlo launch window's end %1 is before its start %2")
                              .arg(QString::fromStdString(formatUtcTime(end)), QString::fromStdString(formatUtcTime(start))));
        warning_->show();
        return;
    }
    const LaunchConditions& c = doc_->design().conditions;
    const auto same = [](double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; };
    if (same(start, c.launchWindowStart_s) && same(end, c.launchWindowEnd_s)) {
        shownKey_.clear();  // take back a message about a half-typed window
        refresh();
        return;
    }
    doc_->undoStack()->push(new SetLaunchWindowCommand(doc_, start, end));
}

void WeatherProfileView::refresh()
{
    const Design& d = doc_->design();
    const LaunchConditions& c = d.conditions;
    if (!time_->hasFocus())
        time_->setText(std::isnan(c.launchTime_s) ? QString() : QString::fromStdString(formatUtcTime(c.launchTime_s)));
    const auto utc = [](double t) { return std::isnan(t) ? QString() : QString::fromStdString(formatUtcTime(t)); };
    if (!windowStart_->hasFocus())
        windowStart_->setText(utc(c.launchWindowStart_s));
    if (!windowEnd_->hasFocus())
        windowEnd_->setText(utc(c.launchWindowEnd_s));
    form_->setRowVisible(windowRow_, !c.weatherFile.empty());
    const double lat = radToDeg(c.get(LaunchConditions::Latitude)), lon = radToDeg(c.get(LaunchConditions::Longitude));
    const double elevation = c.get(LaunchConditions::SiteElevation);
    const std::string path = c.weatherFile.empty() ? std::string() : d.resolvePath(c.weatherFile);
    const std::string key = path + "|" + std::to_string(lat) + "|" + std::to_string(lon) + "|" +
                            std::to_string(elevation) + "|" + std::to_string(c.launchTime_s) + "|" +
                            std::to_string(c.launchWindowStart_s) + "|" + std::to_string(c.launchWindowEnd_s);
    if (key == shownKey_)
        return;
    shownKey_ = key;
    warning_->hide();
    if (path.empty()) {
        view_->hide();
        return;
    }
    // The profile the flight flies (the same reader and rules as resolveDesign).
    SoundingData levels;
    try {
        levels = WeatherSeries::read(path, lat, lon, c.launchTime_s, c.hasLaunchWindow() ? c.launchWindowStart_s : NAN,
                                     c.hasLaunchWindow() ? c.launchWindowEnd_s : NAN)
                     .at(c.launchTime_s);
    } catch (const std::exception& e) {
        warning_->setText(QString::fromStdString(e.what()));
        warning_->show();
        view_->hide();
        return;
    }

    PendingChart chart(view_, tr("The day's weather over the site"));
    auto* temperature = new QLineSeries;
    temperature->setName(tr("Temperature (K)"));
    auto* wind = new QLineSeries;
    wind->setName(tr("Wind speed (m/s)"));
    double tLo = 1e9, tHi = -1e9, wHi = 1;
    const double top = elevation + kChartTop_m;
    double zLo = 1e9, zHi = -1e9;
    for (size_t i = 0; i < levels.altitude_m.size(); ++i) {
        const double z = levels.altitude_m[i];
        if (z > top && zHi >= top)
            break;
        zLo = std::min(zLo, z);
        zHi = std::max(zHi, z);
        if (!levels.temperature_K.empty()) {
            temperature->append(levels.temperature_K[i], z);
            tLo = std::min(tLo, levels.temperature_K[i]);
            tHi = std::max(tHi, levels.temperature_K[i]);
        }
        if (!levels.windSpeed_mps.empty()) {
            wind->append(levels.windSpeed_mps[i], z);
            wHi = std::max(wHi, levels.windSpeed_mps[i]);
        }
    }
    chart->addSeries(temperature);
    chart->addSeries(wind);
    QValueAxis* y = makeValueAxis(tr("Altitude MSL (m)"), std::min(zLo, elevation), zHi);
    QValueAxis* xt = makeValueAxis(tr("Temperature (K)"), tLo < tHi ? tLo : 200, tLo < tHi ? tHi : 300);
    QValueAxis* xw = makeValueAxis(tr("Wind speed (m/s)"), 0, wHi);
    chart->addAxis(y, Qt::AlignLeft);
    chart->addAxis(xt, Qt::AlignBottom);
    chart->addAxis(xw, Qt::AlignTop);
    temperature->attachAxis(xt);
    temperature->attachAxis(y);
    wind->attachAxis(xw);
    wind->attachAxis(y);
    chart.install();
    view_->show();
}

} // namespace loft::ui
