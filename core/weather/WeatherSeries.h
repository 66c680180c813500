#pragma once
// The day's weather at one site, read once, for every instant a flight or a Monte Carlo launch
// window can ask for: resolveDesign (sim/ResolvedDesign.h) builds it, and a flight setup takes its
// profile with at(), which opens no file.
//
// A weather model's grid (WeatherFile.h): profiles are read at the launch instant, at both ends
// of the launch window and at every time of the file inside the window. at(t) interpolates
// linearly in time between the two stored profiles around t, level by level (the file's pressure
// levels, the same in every profile): altitude and temperature, and the wind by its east and
// north components. Between two consecutive file times that is what WeatherFile::profileAt
// computes, which is linear in time in geopotential, temperature and wind (the geometric
// altitude is Z(H) of the interpolated geopotential height; that differs from the interpolated
// Z by less than dH^2 / r0, micrometres for the tens of metres an hour moves a level).
// A sounding (Wyoming TEXT:LIST or sounding CSV): one profile measured at one place and time;
// at() returns it for any instant.
// Errors (InputError, from WeatherFile.h and the sounding readers): the file's name and field;
// an end of the launch window outside the file's times has the field "time window".
// at() throws InputError (field "time") for an instant outside the instants read.
#include "weather/WeatherProfile.h"

#include <cmath>
#include <string>
#include <vector>

namespace loft {

class WeatherSeries {
public:
    // Reads `path` at a site for the instant `time_s` (unix s; NaN: none, allowed for soundings
    // only) and, when both are finite, the window [windowStart_s, windowEnd_s].
    static WeatherSeries read(const std::string& path, double latitude_deg, double longitude_deg, double time_s,
                              double windowStart_s = NAN, double windowEnd_s = NAN, Warnings* warnings = nullptr);

    WeatherSourceKind kind() const { return kind_; }
    const WeatherCoverage& coverage() const { return coverage_; }
    // The instants read, ascending (empty for a sounding).
    const std::vector<double>& times_s() const { return times_; }

    SoundingData at(double time_s) const;

private:
    std::string path_;
    WeatherSourceKind kind_ = WeatherSourceKind::SoundingCsv;
    WeatherCoverage coverage_;
    std::vector<double> times_;          // ModelGrid: the instants of profiles_
    std::vector<SoundingData> profiles_; // one for a sounding
};

} // namespace loft
