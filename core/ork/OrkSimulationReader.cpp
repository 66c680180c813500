#include "ork/OrkSimulationReader.h"

#include "ork/OrkMotors.h"
#include "util/Angles.h"
#include <algorithm>
#include <cmath>
#include <sstream>

namespace loft {

namespace {


std::vector<std::string> split(const std::string& s, char sep)
{
    std::vector<std::string> out;
    std::string item;
    std::istringstream in(s);
    while (std::getline(in, item, sep))
        out.push_back(item);
    return out;
}

double numberOrNan(const std::string& s)
{
    return OrkXmlContext::parseNumber(s).value_or(NAN);
}

void collectMotors(const pugi::xml_node& e, const std::string& configId, std::vector<std::string>& out)
{
    for (const pugi::xml_node& ch : e.children()) {
        if (std::string(ch.name()) == "motormount") {
            for (const pugi::xml_node& m : ch.children("motor"))
                if (configId == m.attribute("configid").value())
                    out.push_back(OrkXmlContext::text(m, "manufacturer").value_or("") + " "
                                  + OrkXmlContext::text(m, "designation").value_or("") + "-" + orkDelayText(OrkXmlContext::text(m, "delay").value_or("none"), "none"));
        } else if (std::string(ch.name()) == "subcomponents") {
            for (const pugi::xml_node& c : ch.children())
                collectMotors(c, configId, out);
        }
    }
}

void readSeries(const pugi::xml_node& branch, OrkSeries& series)
{
    series.branch = branch.attribute("name").value();
    series.columns = split(branch.attribute("types").value(), ',');
    for (const pugi::xml_node& dp : branch.children("datapoint")) {
        std::vector<double> row;
        for (const std::string& v : split(dp.text().get(), ','))
            row.push_back(numberOrNan(v));
        row.resize(series.columns.size(), NAN);
        series.rows.push_back(std::move(row));
    }
    for (const pugi::xml_node& ev : branch.children("event"))
        series.events.push_back({ev.attribute("type").value(), numberOrNan(ev.attribute("time").value())});
}

} // namespace

int OrkSeries::column(const std::string& name) const
{
    for (std::size_t i = 0; i < columns.size(); ++i)
        if (columns[i] == name)
            return static_cast<int>(i);
    return -1;
}

double OrkSeries::eventTime(const std::string& type) const
{
    for (const Event& e : events)
        if (e.type == type)
            return e.time_s;
    return NAN;
}

double OrkSeries::at(std::size_t row, const std::string& name) const
{
    const int c = column(name);
    if (c < 0 || row >= rows.size())
        return NAN;
    return rows[row][static_cast<std::size_t>(c)];
}

OrkStoredSimulation readStoredSimulation(const OrkXmlContext& ctx, const pugi::xml_node& sim, int number,
                                         const pugi::xml_node& rocketElement)
{
    OrkStoredSimulation s;
    s.number = number;
    s.name = sim.child_value("name");
    s.status = sim.attribute("status").value();
    s.outdated = s.status == "outdated";
    const pugi::xml_node c = sim.child("conditions");
    s.configId = OrkXmlContext::text(c, "configid").value_or("");
    s.rodLength_m = ctx.number(c, "launchrodlength", NAN);
    s.rodAngle_deg = ctx.number(c, "launchrodangle", NAN);
    s.rodDirection_deg = ctx.number(c, "launchroddirection", NAN);
    s.windAverage_mps = ctx.number(c, "windaverage", NAN);
    s.windTurbulence = ctx.number(c, "windturbulence", NAN);
    s.windDirection_rad = ctx.number(c, "winddirection", NAN);
    s.launchAltitude_m = ctx.number(c, "launchaltitude", NAN);
    s.latitude_deg = ctx.number(c, "launchlatitude", NAN);
    s.longitude_deg = ctx.number(c, "launchlongitude", NAN);
    s.timeStep_s = ctx.number(c, "timestep", NAN);
    for (const pugi::xml_node& x : sim.children("extension"))
        s.extensions.push_back(x.attribute("extensionid").value());

    std::vector<std::string> motors;
    if (!s.configId.empty())
        collectMotors(rocketElement, s.configId, motors);
    for (const std::string& m : motors)
        s.motorSummary += (s.motorSummary.empty() ? "" : " + ") + m;

    const pugi::xml_node fd = sim.child("flightdata");
    if (fd) {
        s.hasFlightData = true;
        auto attr = [&](const char* name) { return ctx.attributeNumber(fd, name).value_or(NAN); };
        s.maxAltitude_m = attr("maxaltitude");
        s.maxVelocity_mps = attr("maxvelocity");
        s.maxAcceleration_mps2 = attr("maxacceleration");
        s.maxMach = attr("maxmach");
        s.timeToApogee_s = attr("timetoapogee");
        s.flightTime_s = attr("flighttime");
        s.groundHitVelocity_mps = attr("groundhitvelocity");
        s.launchRodVelocity_mps = attr("launchrodvelocity");
        s.deploymentVelocity_mps = attr("deploymentvelocity");
        s.optimumDelay_s = attr("optimumdelay");
        bool first = true;
        for (const pugi::xml_node& b : fd.children("databranch")) {
            s.branches.push_back(b.attribute("name").value());
            OrkSeries series;
            readSeries(b, series);
            double top = NAN;
            for (std::size_t i = 0; i < series.rows.size(); ++i) {
                const double z = series.at(i, "Altitude");
                if (std::isfinite(z) && !(z <= top))
                    top = z;
            }
            s.branchApogees_m.push_back(top);
            if (first)
                s.series = std::move(series);
            first = false;
        }
        if (!s.series.rows.empty()) {
            s.launchMass_kg = s.series.at(0, "Mass");
            s.launchMotorMass_kg = s.series.at(0, "Motor mass");
            s.launchCg_m = s.series.at(0, "CG location");
            s.launchCp_m = s.series.at(0, "CP location");
        }
    }
    return s;
}

void applyOrkConditions(const OrkXmlContext& ctx, const pugi::xml_node& c, Design& design)
{
    PropertySet& p = design.conditions.props;
    auto setChecked = [&](int index, double v, const char* element) {
        const std::string why = p.validate(index, v);
        if (why.empty()) {
            p.set(index, v);
            return;
        }
        const PropertySpec& spec = p.specs()[static_cast<std::size_t>(index)];
        const double clamped = std::clamp(v, spec.min, spec.max);
        ctx.warn(c.child(element), element, spec.label + " " + why + "; " + std::to_string(clamped) + " used");
        p.set(index, clamped);
    };
    auto read = [&](int index, const char* element, double scale) {
        if (const auto v = ctx.number(c, element))
            setChecked(index, *v * scale, element);
    };
    read(LaunchConditions::RailLength, "launchrodlength", 1);
    // OpenRocket's rod length is the distance the rocket moves on it (Design.h, RailExitChoice).
    p.set(LaunchConditions::RailExit, LaunchConditions::RailExitTravel);
    read(LaunchConditions::RailAngle, "launchrodangle", kRadiansPerDegree);
    read(LaunchConditions::SiteElevation, "launchaltitude", 1);
    read(LaunchConditions::Latitude, "launchlatitude", kRadiansPerDegree);
    read(LaunchConditions::Longitude, "launchlongitude", kRadiansPerDegree);

    // Before 23.09 OpenRocket stored no direction and blew the wind along one axis; its default
    // direction is pi/2 (PinkNoiseWindModel).
    const double windFrom = ctx.number(c, "winddirection", M_PI / 2);
    read(LaunchConditions::WindSpeed, "windaverage", 1);
    setChecked(LaunchConditions::WindFrom, std::remainder(windFrom, 2 * M_PI), "winddirection");
    read(LaunchConditions::Turbulence, "windturbulence", 1);

    // "Launch into the wind": the rod leans toward where the wind comes from.
    if (ctx.boolean(c, "launchintowind").value_or(false))
        setChecked(LaunchConditions::RailAzimuth, std::remainder(windFrom, 2 * M_PI), "launchintowind");
    else if (const auto d = ctx.number(c, "launchroddirection"))
        setChecked(LaunchConditions::RailAzimuth, std::remainder(*d * kRadiansPerDegree, 2 * M_PI), "launchroddirection");

    const std::string model = OrkXmlContext::text(c, "windmodeltype").value_or("Average");
    if (model == "MultiLevel" || model == "multilevel") {
        const double site = p.get(LaunchConditions::SiteElevation);
        for (const pugi::xml_node& w : c.children("wind")) {
            if (std::string(w.attribute("model").value()) != "multilevel")
                continue;
            const bool msl = std::string(w.attribute("altituderef").value()) != "agl";
            double turbulenceSum = 0;
            int turbulenceCount = 0;
            for (const pugi::xml_node& l : w.children("windlevel")) {
                const auto alt = ctx.attributeNumber(l, "altitude");
                const auto speed = ctx.attributeNumber(l, "speed");
                const auto dir = ctx.attributeNumber(l, "direction");
                if (!alt || !speed || !dir) {
                    ctx.warn(l, "windlevel", "a wind level without altitude, speed or direction is left out");
                    continue;
                }
                design.conditions.windLevels.push_back(
                    {*alt - (msl ? site : 0.0), std::max(0.0, *speed), std::remainder(*dir, 2 * M_PI)});
                const auto sd = ctx.attributeNumber(l, "standarddeviation");
                if (sd && *speed > 0) {
                    turbulenceSum += *sd / *speed;
                    ++turbulenceCount;
                }
            }
            std::sort(design.conditions.windLevels.begin(), design.conditions.windLevels.end(),
                      [](const auto& a, const auto& b) { return a.altitude_m < b.altitude_m; });
            if (turbulenceCount > 0) {
                setChecked(LaunchConditions::Turbulence, turbulenceSum / turbulenceCount, "windlevel");
                if (turbulenceCount > 1)
                    ctx.warn(w, "wind", "the wind levels' turbulence is averaged into one intensity");
            }
        }
        if (design.conditions.windLevels.empty())
            ctx.warn(c, "wind", "multi-level wind without levels; the average wind is used");
    } else if (model != "Average" && model != "average") {
        ctx.warn(c.child("windmodeltype"), "windmodeltype", "wind model '" + model + "' is not known; the average wind is used");
    }

    const pugi::xml_node atm = c.child("atmosphere");
    const std::string atmModel = atm.attribute("model").value();
    if (atmModel == "extendedisa") {
        // The extended ISA model takes the site's temperature and pressure.
        auto value = [&](const char* name) {
            if (const auto v = ctx.number(atm, name))
                return v;
            return ctx.attributeNumber(atm, name);
        };
        const auto T = value("basetemperature");
        const auto P = value("basepressure");
        if (T && P) {
            p.set(LaunchConditions::UseSiteAtmosphere, 1);
            setChecked(LaunchConditions::SiteTemperature, *T, "atmosphere");
            setChecked(LaunchConditions::SitePressure, *P, "atmosphere");
        } else {
            ctx.warn(atm, "atmosphere", "extended ISA without temperature and pressure; standard atmosphere used");
        }
    } else if (!atmModel.empty() && atmModel != "isa") {
        ctx.warn(atm, "atmosphere", "atmosphere model '" + atmModel + "' is not known; standard atmosphere used");
    }

    if (const auto t = ctx.number(c, "maxtime")) {
        PropertySet& o = design.options.props;
        const double v = std::clamp(*t, 1.0, 1e5);
        o.set(SimulationOptions::MaxTime, v);
    }
    static const char* const known[] = {
        "configid", "launchrodlength", "launchrodangle", "launchroddirection", "launchintowind",
        "windaverage", "windturbulence", "winddirection", "wind", "windmodeltype", "launchaltitude",
        "launchlatitude", "launchlongitude", "geodeticmethod", "atmosphere", "timestep", "maxtime",
        "calculator", "simulator", nullptr};
    for (const pugi::xml_node& ch : c.children()) {
        if (ch.type() != pugi::node_element)
            continue;
        bool ok = false;
        for (const char* const* k = known; *k; ++k)
            ok = ok || std::string(ch.name()) == *k;
        if (!ok)
            ctx.warn(ch, ch.name(), "launch condition <" + std::string(ch.name()) + "> is not read");
    }
}

} // namespace loft
