#include "weather/WeatherSeries.h"

#include "atmosphere/Wind.h"
#include "util/UtcTime.h"

#include <algorithm>
#include <cmath>

namespace loft {

namespace {

// Level by level between two profiles of the same pressure levels; see the header.
SoundingData between(const SoundingData& a, const SoundingData& b, double f)
{
    SoundingData r = a;
    const auto mix = [f](double x, double y) { return x + (y - x) * f; };
    for (size_t i = 0; i < r.altitude_m.size(); ++i) {
        r.altitude_m[i] = mix(a.altitude_m[i], b.altitude_m[i]);
        if (!r.temperature_K.empty())
            r.temperature_K[i] = mix(a.temperature_K[i], b.temperature_K[i]);
        if (!r.windSpeed_mps.empty()) {
            const WindSample wa = windFromDirection(a.windSpeed_mps[i], a.windFrom_deg[i]);
            const WindSample wb = windFromDirection(b.windSpeed_mps[i], b.windFrom_deg[i]);
            const WindSample w{mix(wa.east_mps, wb.east_mps), mix(wa.north_mps, wb.north_mps)};
            r.windSpeed_mps[i] = std::hypot(w.east_mps, w.north_mps);
            r.windFrom_deg[i] = fromDirectionOf(w);
        }
    }
    return r;
}

} // namespace

WeatherSeries WeatherSeries::read(const std::string& path, double latitude_deg, double longitude_deg, double time_s,
                                  double windowStart_s, double windowEnd_s, Warnings* warnings)
{
    WeatherSeries s;
    s.path_ = path;
    s.kind_ = detectWeatherSource(path);
    if (s.kind_ != WeatherSourceKind::ModelGrid) {
        s.profiles_.push_back(readWeatherProfile(path, latitude_deg, longitude_deg, time_s, warnings).levels);
        return s;
    }
    const WeatherFile file = WeatherFile::open(path);
    s.coverage_ = file.coverage();
    if (!std::isfinite(time_s))
        throw InputError({path, 0, "time"}, "a weather model's file needs the launch time (UTC)");
    std::vector<double> times{time_s};
    if (std::isfinite(windowStart_s) && std::isfinite(windowEnd_s)) {
        times.push_back(windowStart_s);
        times.push_back(windowEnd_s);
        for (double t : s.coverage_.times_s)
            if (t > windowStart_s && t < windowEnd_s)
                times.push_back(t);
    }
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    for (double t : times) {
        // The window's ends warn like the launch instant; the file's own times never do.
        try {
            s.profiles_.push_back(file.profileAt(latitude_deg, longitude_deg, t, warnings));
        } catch (const InputError& e) {
            if (t == time_s || e.where().field != "time")
                throw;
            throw InputError({path, 0, "time window"}, "the launch window: " + e.message());
        }
        s.times_.push_back(t);
    }
    return s;
}

SoundingData WeatherSeries::at(double time_s) const
{
    if (kind_ != WeatherSourceKind::ModelGrid)
        return profiles_.front();
    const auto hi = std::lower_bound(times_.begin(), times_.end(), time_s);
    if (hi == times_.end() || !(time_s >= times_.front()))
        throw InputError({path_, 0, "time"}, (std::isfinite(time_s) ? formatUtcTime(time_s) : std::string("no time")) +
                                                 " is outside the instants read (" + formatUtcTime(times_.front()) +
                                                 " .. " + formatUtcTime(times_.back()) + ")");
    const size_t j = static_cast<size_t>(hi - times_.begin());
    if (times_[j] == time_s || j == 0)
        return profiles_[j];
    const double f = (time_s - times_[j - 1]) / (times_[j] - times_[j - 1]);
    return between(profiles_[j - 1], profiles_[j], f);
}

} // namespace loft
