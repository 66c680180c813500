// loft-cli weather: the atmosphere profile a weather file gives at a site and instant, and what
// the file covers. The JSON layout is a contract (issue 13):
//   {"time_utc", "surface": {altitude_m, temperature_K, pressure_Pa, density_kgm3,
//    wind_speed_mps, wind_from_deg}, "levels": [same keys, bottom up],
//    "coverage": {"times_utc": [...], "latitude_deg": [min, max], "longitude_deg": [min, max]}}
#include "Args.h"
#include "CommandRegistry.h"
#include "Json.h"
#include "atmosphere/Atmosphere.h"
#include "atmosphere/Wind.h"
#include "util/UtcTime.h"
#include "weather/WeatherProfile.h"

#include <cmath>
#include <cstdio>
#include <ostream>

namespace loft::cli {
namespace {

const char* kHelp =
    "Usage: loft-cli weather FILE --lat DEG --lon DEG --time 2023-10-13T12:00:00Z\n"
    "                            [--elevation M] [--json|--csv]\n"
    "Prints the atmosphere profile FILE gives at a site and time, and what the file covers.\n"
    "FILE: a weather model's NetCDF file on pressure levels (ECMWF ERA5, GFS), a University of\n"
    "Wyoming sounding (TEXT:LIST, saved as text) or a sounding CSV; for the soundings the site\n"
    "and time are not needed (they were measured at one place and time).\n\n"
    "Options:\n"
    "  --lat DEG      site latitude, degrees north\n"
    "  --lon DEG      site longitude, degrees east (0..360 or -180..180)\n"
    "  --time T       launch time in UTC, ISO 8601 (2023-10-13T12:00:00Z)\n"
    "  --elevation M  site elevation above sea level for the surface values\n"
    "                 (default: the lowest level of the profile)\n"
    "  --json         print one JSON object (levels bottom up, altitude above sea level)\n"
    "  --csv          print the levels as CSV (SI units, named in the header)\n\n"
    "Exit status: 0 success, 2 bad usage or input (outside the file's grid or times).\n";

struct Row {
    double altitude_m, temperature_K, pressure_Pa, density_kgm3, windSpeed_mps, windFrom_deg;
};

void writeRow(JsonWriter& w, const Row& r)
{
    w.field("altitude_m", r.altitude_m);
    w.field("temperature_K", r.temperature_K);
    w.field("pressure_Pa", r.pressure_Pa);
    w.field("density_kgm3", r.density_kgm3);
    w.field("wind_speed_mps", r.windSpeed_mps);
    w.field("wind_from_deg", r.windFrom_deg);
}

int runWeather(const std::vector<std::string>& argv, std::ostream& out, std::ostream& err)
{
    const Args args(argv, {"lat", "lon", "time", "elevation"}, {"json", "csv", "help"});
    if (args.flag("help")) {
        out << kHelp;
        return Ok;
    }
    if (args.positional().size() != 1)
        throw UsageError("expected exactly one weather FILE");
    if (args.flag("json") && args.flag("csv"))
        throw UsageError("--json and --csv exclude each other");
    const std::string path = args.positional()[0];
    const WeatherSourceKind kind = detectWeatherSource(path);
    double lat = NAN, lon = NAN, time = NAN;
    if (kind == WeatherSourceKind::ModelGrid) {
        if (!args.has("lat") || !args.has("lon") || !args.has("time"))
            throw UsageError("a weather model file needs --lat, --lon and --time");
        lat = *args.number("lat");
        lon = *args.number("lon");
        time = parseUtcTime(*args.value("time"), "--time");
    }
    Warnings warnings;
    const WeatherProfile profile = readWeatherProfile(path, lat, lon, time, &warnings);
    for (const Warning& w : warnings)
        err << "warning: " << w.text() << "\n";
    const SoundingData& levels = profile.levels;
    const bool hasWind = !levels.windSpeed_mps.empty();

    std::vector<Row> rows;
    for (size_t i = 0; i < levels.altitude_m.size(); ++i) {
        const double t = levels.temperature_K.empty() ? NAN : levels.temperature_K[i];
        const double p = levels.pressure_Pa.empty() ? NAN : levels.pressure_Pa[i];
        rows.push_back({levels.altitude_m[i], t, p, Atmosphere::stateOf(t, p).density_kgm3,
                        hasWind ? levels.windSpeed_mps[i] : NAN, hasWind ? levels.windFrom_deg[i] : NAN});
    }
    if (args.flag("csv")) {
        out << "altitude_m,temperature_K,pressure_Pa,density_kgm3,wind_speed_mps,wind_from_deg\n";
        char line[200];
        for (const Row& r : rows) {
            std::snprintf(line, sizeof line, "%.2f,%.3f,%.2f,%.5f,%.3f,%.2f\n", r.altitude_m, r.temperature_K,
                          r.pressure_Pa, r.density_kgm3, r.windSpeed_mps, r.windFrom_deg);
            out << line;
        }
        return Ok;
    }

    // Surface: the profile (with its stated continuation) at the site elevation.
    const double elevation = args.number("elevation").value_or(levels.altitude_m.front());
    if (!(elevation >= Atmosphere::kMinAltitude_m && elevation <= 80000.0))
        throw UsageError("option --elevation: must be within -5000..80000 m");
    if (elevation < levels.altitude_m.front())
        err << "warning: " << path << ": the elevation " << elevation << " m is below the lowest level ("
            << levels.altitude_m.front() << " m); the values there are extrapolated\n";
    const AirState air = Atmosphere::fromSounding(levels).at(elevation);
    WindSample wind{NAN, NAN};
    if (hasWind)
        wind = WindModel::fromSounding(levels, elevation).meanVelocityAt(0.0);
    const Row surface{elevation, air.temperature_K, air.pressure_Pa, air.density_kgm3,
                      std::hypot(wind.east_mps, wind.north_mps), hasWind ? fromDirectionOf(wind) : NAN};

    const WeatherCoverage& c = profile.coverage;
    const bool grid = profile.kind == WeatherSourceKind::ModelGrid;
    if (args.flag("json")) {
        JsonWriter w(out);
        w.beginObject();
        if (grid)
            w.field("time_utc", formatUtcTime(time));
        else
            w.key("time_utc").null();
        w.key("surface").beginObject();
        writeRow(w, surface);
        w.endObject();
        w.objectArray("levels", rows, [&](const Row& r) { writeRow(w, r); });
        w.key("coverage").beginObject();
        std::vector<std::string> times;
        for (double t : c.times_s)
            times.push_back(formatUtcTime(t));
        w.field("times_utc", times);
        if (grid) {
            w.field("latitude_deg", std::vector<double>{c.latitudeMin_deg, c.latitudeMax_deg});
            w.field("longitude_deg", std::vector<double>{c.longitudeMin_deg, c.longitudeMax_deg});
        } else {
            w.key("latitude_deg").null();
            w.key("longitude_deg").null();
        }
        w.endObject();
        w.endObject();
        return Ok;
    }

    char line[200];
    out << "Weather file: " << path << "\n";
    if (grid) {
        std::snprintf(line, sizeof line, "Covers: latitude %.3f..%.3f deg, longitude %.3f..%.3f deg, %zu pressure levels\n",
                      c.latitudeMin_deg, c.latitudeMax_deg, c.longitudeMin_deg, c.longitudeMax_deg,
                      c.pressureLevels_Pa.size());
        out << line << "        " << c.times_s.size() << " times, " << formatUtcTime(c.times_s.front()) << " .. "
            << formatUtcTime(c.times_s.back()) << "\n";
        std::snprintf(line, sizeof line, "Profile at %.5f N, %.5f E, ", lat, lon);
        out << line << formatUtcTime(time) << "\n";
    } else {
        out << (profile.kind == WeatherSourceKind::WyomingSounding ? "University of Wyoming sounding"
                                                                     : "Sounding CSV")
            << ", " << rows.size() << " levels\n";
    }
    std::snprintf(line, sizeof line,
                  "Surface at %.1f m: %.2f K, %.2f hPa, %.4f kg/m3, wind %.2f m/s from %.0f deg\n\n",
                  surface.altitude_m, surface.temperature_K, surface.pressure_Pa / 100, surface.density_kgm3,
                  surface.windSpeed_mps, surface.windFrom_deg);
    out << line << "  Altitude (m)  Temp (K)  Pressure (hPa)  Density (kg/m3)  Wind (m/s)  From (deg)\n";
    for (const Row& r : rows) {
        std::snprintf(line, sizeof line, "  %12.1f  %8.2f  %14.2f  %15.4f  %10.2f  %10.0f\n", r.altitude_m,
                      r.temperature_K, r.pressure_Pa / 100, r.density_kgm3, r.windSpeed_mps, r.windFrom_deg);
        out << line;
    }
    return Ok;
}

} // namespace

LOFT_REGISTER_COMMAND("weather", "atmosphere profile of a weather file at a site and time", runWeather);

} // namespace loft::cli
