#include "conditions/WeatherProfileView.h"

#include "charts/ChartAxes.h"
#include "commands/SetLaunchTimeCommand.h"
#include "util/Angles.h"
#include "util/UtcTime.h"
#include "weather/WeatherSeries.h"

#include <QChart>
#include <QChartView>
#include <QFormLayout>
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
    form->setContentsMargins(0, 0, 0, 0);
    time_ = new QLineEdit(this);
    time_->setPlaceholderText(QStringLiteral("2023-10-13T12:00:00Z"));
    time_->setToolTip(tr("Launch time in UTC (ISO 8601); picks the weather file's profile"));
    form->addRow(tr("Launch time (UTC)"), time_);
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

void WeatherProfileView::refresh()
{
    const Design& d = doc_->design();
    const LaunchConditions& c = d.conditions;
    if (!time_->hasFocus())
        time_->setText(std::isnan(c.launchTime_s) ? QString() : QString::fromStdString(formatUtcTime(c.launchTime_s)));
    const double lat = radToDeg(c.get(LaunchConditions::Latitude)), lon = radToDeg(c.get(LaunchConditions::Longitude));
    const double elevation = c.get(LaunchConditions::SiteElevation);
    const std::string path = c.weatherFile.empty() ? std::string() : d.resolvePath(c.weatherFile);
    const std::string key = path + "|" + std::to_string(lat) + "|" + std::to_string(lon) + "|" +
                            std::to_string(elevation) + "|" + std::to_string(c.launchTime_s);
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
        levels = WeatherSeries::read(path, lat, lon, c.launchTime_s).at(c.launchTime_s);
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
