#include "files/WeatherForOrk.h"

#include "atmosphere/Atmosphere.h"
#include "atmosphere/Wind.h"
#include "util/Angles.h"
#include "util/RelativePath.h"
#include "util/UtcTime.h"
#include "weather/WeatherSeries.h"

#include <cmath>
#include <cstdio>

namespace loft {

void weatherAsOrkConditions(LaunchConditions& c, const std::string& designPath, const std::string& what,
                            Warnings* warnings)
{
    if (c.weatherFile.empty())
        return;
    const auto warn = [&](const std::string& field, const std::string& text) {
        if (warnings)
            warnings->push_back({{designPath, 0, field}, what + ": " + text});
    };
    const double elevation = c.get(LaunchConditions::SiteElevation);
    try {
        const SoundingData levels =
            WeatherSeries::read(resolveBeside(c.weatherFile, designPath), radToDeg(c.get(LaunchConditions::Latitude)),
                                radToDeg(c.get(LaunchConditions::Longitude)), c.launchTime_s)
                .at(c.launchTime_s);
        const AirState site = Atmosphere::fromSounding(levels).at(elevation);
        std::vector<LaunchConditions::WindLevel> wind;
        if (!levels.windSpeed_mps.empty()) {
            const WindModel model = WindModel::fromSounding(levels, elevation);
            const WindSample ground = model.velocityAt(0, 0);
            wind.push_back({0, std::hypot(ground.east_mps, ground.north_mps), degToRad(fromDirectionOf(ground))});
            for (size_t i = 0; i < levels.altitude_m.size(); ++i)
                if (levels.altitude_m[i] - elevation > 0)
                    wind.push_back({levels.altitude_m[i] - elevation, levels.windSpeed_mps[i],
                                    degToRad(levels.windFrom_deg[i])});
        }
        PropertySet props = c.props;
        props.set(LaunchConditions::UseSiteAtmosphere, 1.0);
        props.set(LaunchConditions::SiteTemperature, site.temperature_K);
        props.set(LaunchConditions::SitePressure, site.pressure_Pa);
        const std::string file = c.weatherFile;
        const std::string when = std::isnan(c.launchTime_s) ? std::string("its one time")
                                                           : formatUtcTime(c.launchTime_s);
        c.props = props;
        if (!wind.empty())
            c.windLevels = wind;
        c.weatherFile.clear();
        c.launchTime_s = NAN;
        c.launchWindowStart_s = c.launchWindowEnd_s = NAN;
        char air[120];
        std::snprintf(air, sizeof air, "%.2f K and %.0f Pa", site.temperature_K, site.pressure_Pa);
        warn("weather_file", "OpenRocket has no weather file: the profile of '" + file + "' over the site at " + when
                                 + " is written as " + std::to_string(wind.size())
                                 + " wind levels and the site's temperature and pressure (" + air
                                 + ", under OpenRocket's extended standard atmosphere); the launch time and any "
                                   "Monte Carlo launch window are not written");
    } catch (const InputError& e) {
        warn("weather_file", std::string("the weather file could not be read, so its profile is not written: ") + e.what());
    }
}

} // namespace loft
