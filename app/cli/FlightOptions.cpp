#include "FlightOptions.h"

#include "util/Angles.h"
#include "files/DesignFiles.h"
#include "model/MotorConfigurations.h"
#include "util/UtcTime.h"

#include <filesystem>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ostream>

namespace loft::cli {

const std::set<std::string>& flightValueOptions()
{
    static const std::set<std::string> o{"motor", "rail-length", "rail-angle", "rail-azimuth",
                                         "wind", "site-elevation", "rtol", "sim", "config", "weather",
                                         "time"};
    return o;
}

const std::string& flightOptionsHelp()
{
    // The --rtol default is the design's tolerance; a design that sets none has the default of
    // its spec (model/Design.cpp, chosen by the convergence study in docs/performance.md).
    char rtolDefault[32];
    std::snprintf(rtolDefault, sizeof rtolDefault, "%g",
                  SimulationOptions::specs()[SimulationOptions::Rtol].defaultValue);
    static const std::string help = std::string(
           "  --motor MFR:DESIGNATION|FILE  motor from the bundled library or a thrust-curve file\n"
           "                                (the design's own motor numbers are then not applied)\n"
           "  --rail-length M               rail length\n"
           "  --rail-angle DEG              rail inclination from vertical\n"
           "  --rail-azimuth DEG            direction the rail leans toward (from north, clockwise)\n"
           "  --wind SPEED@FROM_DEG         constant wind: speed in m/s, direction it blows from\n"
           "  --site-elevation M            launch site above sea level\n"
           "  --weather FILE                fly the day's weather: a weather model's NetCDF file (ERA5,\n"
           "                                GFS) or a sounding (Wyoming TEXT:LIST, sounding CSV), at the\n"
           "                                design's latitude and longitude; replaces the design's weather\n"
           "                                file, atmosphere and wind (loft-cli weather shows the profile);\n"
           "                                none: fly without the design's weather file\n"
           "  --time T                      launch time, UTC, ISO 8601 (2023-10-13T12:00:00Z): picks the\n"
           "                                weather file's profile (default: the design's launch time)\n"
           "  --rtol X                      integrator relative tolerance (default: the design's own,\n"
           "                                ")
        + rtolDefault + " in a design that sets none)\n"
           "  --sim N|NAME                  which of the design's simulations to fly (number from 1 or\n"
           "                                name; .loft and .ork; default: the active one)\n"
           "  --config NAME                 fly that simulation with the design's motor configuration\n"
           "                                NAME (which motor each mount holds, which stages fly)\n"
           "                                instead of its own; the simulation's motor burns in the\n"
           "                                aft-most stage that flies (\"\": the design as built)\n";
    return help;
}

const std::vector<std::string>& axialThrustHelp()
{
    static const std::vector<std::string> lines{
        "fly every motor's thrust along the rocket's axis, as OpenRocket",
        "does (it does not model off-center thrust): for comparing with",
        "OpenRocket"};
    return lines;
}

namespace {
void setChecked(PropertySet& props, int index, double value, const std::string& option)
{
    const std::string why = props.validate(index, value);
    if (!why.empty())
        throw UsageError("option --" + option + ": " + props.specs()[static_cast<size_t>(index)].label
                         + " " + why);
    props.set(index, value);
}
} // namespace

Design loadDesignWithOverrides(const Args& args, std::ostream& err, size_t filesAfterDesign)
{
    if (args.positional().size() != 1 + filesAfterDesign)
        throw UsageError(filesAfterDesign == 0 ? "expected exactly one DESIGN file"
                                               : "expected DESIGN and " + std::to_string(filesAfterDesign)
                                                     + " more file(s)");
    const std::string path = args.positional()[0];
    Warnings warnings;
    Design d = openDesign(path, &warnings, args.value("sim").value_or(""));
    for (const auto& w : warnings)
        err << "warning: " << w.text() << "\n";
    if (auto v = args.value("config")) {
        if (!v->empty() && !findConfiguration(d, *v)) {
            std::string names;
            for (const MotorConfiguration& c : d.configurations)
                names += (names.empty() ? "'" : ", '") + c.name + "'";
            throw UsageError("option --config: no motor configuration named '" + *v + "' in " + path
                             + (names.empty() ? std::string(" (it has none)") : " (it has " + names + ")"));
        }
        d.configuration = *v;
    }

    constexpr double deg = kRadiansPerDegree;
    PropertySet& c = d.conditions.props;
    if (auto v = args.value("motor")) {
        d.motorRef = *v;
        // The design's motor numbers (grains, masses, reshaping) describe its own motor.
        d.motorSettings = MotorSettings{};
    }
    if (auto v = args.number("rail-length"))
        setChecked(c, LaunchConditions::RailLength, *v, "rail-length");
    if (auto v = args.number("rail-angle"))
        setChecked(c, LaunchConditions::RailAngle, *v * deg, "rail-angle");
    if (auto v = args.number("rail-azimuth"))
        setChecked(c, LaunchConditions::RailAzimuth, *v * deg, "rail-azimuth");
    if (auto v = args.number("site-elevation"))
        setChecked(c, LaunchConditions::SiteElevation, *v, "site-elevation");
    if (auto v = args.value("wind")) {
        const auto at = v->find('@');
        char* end = nullptr;
        const double speed = std::strtod(v->c_str(), &end);
        double from = 0;
        bool ok = end != v->c_str() && std::isfinite(speed);
        if (ok && at != std::string::npos) {
            const char* f = v->c_str() + at + 1;
            char* fend = nullptr;
            from = std::strtod(f, &fend);
            ok = fend != f && *fend == '\0' && std::isfinite(from);
        } else if (ok) {
            ok = *end == '\0';
        }
        if (!ok)
            throw UsageError("option --wind: expected SPEED@FROM_DEG, e.g. 5@270, got '" + *v + "'");
        setChecked(c, LaunchConditions::WindSpeed, speed, "wind");
        setChecked(c, LaunchConditions::WindFrom, from * deg, "wind");
        d.conditions.windLevels.clear();
    }
    // A weather file named on the command line is relative to the current folder, not the design's.
    if (auto v = args.value("weather"))
        d.conditions.weatherFile = *v == "none" ? std::string() : std::filesystem::absolute(*v).string();
    if (auto v = args.value("time"))
        d.conditions.launchTime_s = parseUtcTime(*v, "--time");
    if (auto v = args.number("rtol"))
        setChecked(d.options.props, SimulationOptions::Rtol, *v, "rtol");
    return d;
}

FlightSetup makeFlightSetupReporting(const Design& design, std::ostream& err)
{
    Warnings warnings;
    FlightSetup setup = makeFlightSetup(resolveDesign(design, nullptr, &warnings), {}, &warnings);
    for (const auto& w : warnings)
        err << "warning: " << w.text() << "\n";
    return setup;
}

} // namespace loft::cli
