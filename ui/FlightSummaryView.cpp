#include "FlightSummaryView.h"

#include "UnitSystem.h"

#include <QFormLayout>
#include <QLabel>

namespace loft::ui {

FlightSummaryView::FlightSummaryView(QWidget* parent) : QWidget(parent), form_(new QFormLayout(this))
{
    add("status", tr("Result"));
    add("apogee", tr("Apogee"));
    add("time_to_apogee", tr("Time to apogee"));
    add("max_velocity", tr("Max. velocity"));
    add("max_mach", tr("Max. Mach"));
    add("max_acceleration", tr("Max. acceleration"));
    add("rail_exit_velocity", tr("Rail exit velocity"));
    add("stability_rail_exit", tr("Stability at rail exit"));
    add("min_stability", tr("Min. stability (powered)"));
    add("burnout", tr("Burnout"));
    add("optimum_delay", tr("Optimum ejection delay"));
    add("deployments", tr("Deployments"));
    add("ground_hit_velocity", tr("Ground hit velocity"));
    add("landing", tr("Landing (east, north)"));
    add("drift", tr("Drift"));
    add("flight_time", tr("Flight time"));
    setResult(nullptr);
}

void FlightSummaryView::add(const QString& key, const QString& label)
{
    auto* l = new QLabel(this);
    l->setTextInteractionFlags(Qt::TextSelectableByMouse);
    l->setWordWrap(true);
    form_->addRow(label, l);
    fields_.append({key, l});
}

QString FlightSummaryView::text(const QString& key) const
{
    for (const auto& f : fields_)
        if (f.first == key)
            return f.second->text();
    return {};
}

QString FlightSummaryView::formatValue(const QString& key, double si)
{
    const UnitSystem& u = UnitSystem::instance();
    if (key == "apogee" || key == "drift" || key == "altitude")
        return u.format(si, Quantity::Length, LengthScale::Distance);
    if (key == "max_velocity" || key == "rail_exit_velocity" || key == "ground_hit_velocity")
        return u.format(si, Quantity::Speed);
    if (key == "max_acceleration") {
        const DisplayUnit s = u.unit(Quantity::Speed);
        // In g as well: standard gravity 9.80665 m/s^2 (CGPM 1901).
        return QStringLiteral("%1\u00a0%2 (%3\u00a0g)")
            .arg(QString::number(s.toDisplay(si), 'f', 1), s.symbol + QChar(0x00b2), QString::number(si / 9.80665, 'f', 1));
    }
    if (key == "max_mach")
        return QString::number(si, 'f', 3);
    if (key == "stability_rail_exit" || key == "min_stability")
        return QObject::tr("%1\u00a0cal").arg(si, 0, 'f', 2);
    if (key == "time_to_apogee" || key == "flight_time")
        return u.format(si, Quantity::Time);
    return QString::number(si);
}

void FlightSummaryView::setResult(const FlightResult* r, double elapsed_s, const std::vector<double>& delays_s)
{
    auto set = [this](const QString& key, const QString& v) {
        for (auto& f : fields_)
            if (f.first == key)
                f.second->setText(v);
    };
    if (!r) {
        for (auto& f : fields_)
            f.second->setText(QStringLiteral("\u2014"));
        set("status", tr("Not simulated yet"));
        return;
    }
    const QString took = elapsed_s > 0 ? tr(" (computed in %1 ms)").arg(elapsed_s * 1000, 0, 'f', 0) : QString();
    set("status", r->ok() ? tr("Flight completed") + took
                          : tr("Failed: %1").arg(QString::fromStdString(r->failureMessage.empty() ? failureKey(r->failure)
                                                                                                  : r->failureMessage)));
    if (!r->ok()) {
        // A failed flight has no apogee or landing to report: its zeros would read as results.
        for (auto& f : fields_)
            if (f.first != "status")
                f.second->setText(QStringLiteral("\u2014"));
        return;
    }
    set("apogee", formatValue("apogee", r->apogee_m));
    set("time_to_apogee", formatValue("time_to_apogee", r->timeToApogee_s));
    set("max_velocity", formatValue("max_velocity", r->maxVelocity_mps));
    set("max_mach", formatValue("max_mach", r->maxMach));
    set("max_acceleration", formatValue("max_acceleration", r->maxAcceleration_mps2));
    set("rail_exit_velocity", formatValue("rail_exit_velocity", r->railExitVelocity_mps));
    set("stability_rail_exit", formatValue("stability_rail_exit", r->stabilityRailExit_cal));
    set("min_stability", formatValue("min_stability", r->minStabilityPowered_cal));
    set("burnout", tr("%1 at %2").arg(formatValue("time_to_apogee", r->burnoutTime_s),
                                      formatValue("altitude", r->burnoutAltitude_m)));
    QString delay = formatValue("time_to_apogee", r->optimumDelay_s());
    if (const auto pick = chooseEjectionDelay(delays_s, r->optimumDelay_s())) {
        QStringList listed;
        for (double d : delays_s)
            listed << QString::number(d);
        const double early = r->optimumDelay_s() - *pick;
        delay += tr("\nof the motor's %1\u00a0s: %2\u00a0s, %3")
                     .arg(listed.join(", "))
                     .arg(*pick)
                     .arg(early >= 0 ? tr("%1 before apogee").arg(formatValue("time_to_apogee", early))
                                     : tr("%1 after apogee").arg(formatValue("time_to_apogee", -early)));
    }
    set("optimum_delay", delay);
    QStringList deps;
    for (const auto& d : r->deployments)
        deps << tr("%1: %2 at %3, descent %4")
                    .arg(QString::fromStdString(d.name), formatValue("time_to_apogee", d.time_s),
                         formatValue("altitude", d.altitude_m), formatValue("max_velocity", d.descentRate_mps));
    set("deployments", deps.isEmpty() ? tr("none") : deps.join('\n'));
    set("ground_hit_velocity", formatValue("ground_hit_velocity", r->groundHitVelocity_mps));
    set("landing", tr("%1 E, %2 N").arg(formatValue("drift", r->landingEast_m), formatValue("drift", r->landingNorth_m)));
    set("drift", formatValue("drift", r->drift_m));
    set("flight_time", formatValue("flight_time", r->flightTime_s));
}

} // namespace loft::ui
