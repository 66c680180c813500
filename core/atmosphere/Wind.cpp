#include "atmosphere/Wind.h"

#include "util/Angles.h"
#include "util/NumericCsv.h"
#include "atmosphere/PinkNoise.h"
#include "atmosphere/SoundingTable.h"

#include <algorithm>
#include <cmath>

namespace loft {

namespace {

constexpr double kMaxSpeed_mps = 200.0;
constexpr double kMaxDuration_s = 86400.0;
// Directions within one turn either way (the design's wind_from range); a larger value is a
// typing or unit mistake, and sin/cos of a huge angle are meaningless (NaN beyond ~1e308).
constexpr double kMaxDirection_deg = 360.0;

struct Level {
    double altitude_m;
    double speed_mps;
    double from_deg;
};

void checkLevel(const Level& l, const SourceLocation& speedAt, const SourceLocation& dirAt,
                const SourceLocation& altAt)
{
    if (!std::isfinite(l.altitude_m))
        throw InputError(altAt, "altitude must be a finite number");
    if (!(l.speed_mps >= 0.0 && l.speed_mps <= kMaxSpeed_mps))
        throw InputError(speedAt, "wind speed must be within 0..200 m/s");
    if (!(std::abs(l.from_deg) <= kMaxDirection_deg))
        throw InputError(dirAt, "wind direction must be within -360..360 degrees");
}

// Catmull-Rom cubic between p1 (f = 0) and p2 (f = 1): passes through the samples with a
// continuous first derivative.
double catmullRom(double p0, double p1, double p2, double p3, double f)
{
    return 0.5 * (2.0 * p1 + (p2 - p0) * f + (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * f * f +
                  (3.0 * (p1 - p2) + p3 - p0) * f * f * f);
}

} // namespace

WindSample windFromDirection(double speed_mps, double fromDirection_deg)
{
    // The air moves toward from + 180 deg: east = -v sin(from), north = -v cos(from).
    const double a = degToRad(fromDirection_deg);
    return {-speed_mps * std::sin(a), -speed_mps * std::cos(a)};
}

double fromDirectionOf(const WindSample& w)
{
    // Inverse of windFromDirection: from = atan2(-east, -north), in [0, 360).
    if (w.east_mps == 0.0 && w.north_mps == 0.0)
        return 0.0;
    const double from = radToDeg(std::atan2(-w.east_mps, -w.north_mps));
    return from < 0.0 ? from + 360.0 : from;
}

WindModel WindModel::none() { return WindModel(); }

WindModel WindModel::constant(double speed_mps, double fromDirection_deg)
{
    return table({0.0}, {speed_mps}, {fromDirection_deg});
}

WindModel WindModel::table(std::vector<double> altitude_m, std::vector<double> speed_mps,
                           std::vector<double> fromDirection_deg)
{
    if (altitude_m.size() != speed_mps.size() || altitude_m.size() != fromDirection_deg.size())
        throw InputError({"", 0, "wind table"}, "altitude, speed and direction lists differ in length");
    if (altitude_m.empty())
        throw InputError({"", 0, "wind table"}, "the wind table is empty");

    std::vector<size_t> order(altitude_m.size());
    for (size_t i = 0; i < order.size(); ++i) {
        const std::string row = "wind table row " + std::to_string(i + 1);
        checkLevel({altitude_m[i], speed_mps[i], fromDirection_deg[i]}, {"", 0, row + " speed"},
                   {"", 0, row + " direction"}, {"", 0, row + " altitude"});
        order[i] = i;
    }
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return altitude_m[a] < altitude_m[b]; });

    auto profile = std::make_shared<Profile>();
    for (size_t k = 0; k < order.size(); ++k) {
        const size_t i = order[k];
        if (k > 0 && altitude_m[i] == profile->altitude_m.back())
            throw InputError({"", 0, "wind table row " + std::to_string(i + 1) + " altitude"},
                             "altitude " + std::to_string(altitude_m[i]) + " m given twice");
        const WindSample v = windFromDirection(speed_mps[i], fromDirection_deg[i]);
        profile->altitude_m.push_back(altitude_m[i]);
        profile->east_mps.push_back(v.east_mps);
        profile->north_mps.push_back(v.north_mps);
    }
    WindModel w;
    w.profile_ = std::move(profile);
    return w;
}

WindModel WindModel::fromCsv(const std::string& path, Warnings* warnings)
{
    const NumericCsv csv = NumericCsv::read(path, CsvHeader::Optional, {"altitude_m", "speed_mps", "direction_deg"});
    int altCol = 0, speedCol = 1, dirCol = 2;
    double altScale = 1.0, speedScale = 1.0;
    if (csv.hasHeader()) {
        const SourceLocation headerAt{path, csv.headerLine(), ""};
        altCol = csv.column({"altitude_m", "altitude_agl_m", "height_m"});
        if (altCol < 0 && (altCol = csv.column({"altitude_ft", "height_ft"})) >= 0)
            altScale = 0.3048;
        speedCol = csv.column({"speed_mps", "wind_speed_mps"});
        if (speedCol < 0 && (speedCol = csv.column({"speed_kt", "wind_speed_kt"})) >= 0)
            speedScale = 1852.0 / 3600.0;
        if (speedCol < 0 && (speedCol = csv.column({"speed_kmh", "wind_speed_kmh"})) >= 0)
            speedScale = 1.0 / 3.6;
        dirCol = csv.column({"direction_deg", "wind_direction_deg", "wind_from_deg", "from_deg"});
        if (altCol < 0)
            throw InputError(headerAt, "no altitude column (altitude_m, altitude_agl_m, height_m or altitude_ft)");
        if (speedCol < 0)
            throw InputError(headerAt, "no wind speed column (speed_mps, speed_kt or speed_kmh)");
        if (dirCol < 0)
            throw InputError(headerAt, "no wind direction column (direction_deg: where the wind blows from)");
        if (warnings)
            for (size_t c = 0; c < csv.columnCount(); ++c) {
                const int ci = static_cast<int>(c);
                if (ci != altCol && ci != speedCol && ci != dirCol)
                    warnings->push_back({{path, csv.headerLine(), csv.fieldName(c)}, "unknown column ignored"});
            }
    } else if (csv.columnCount() != 3) {
        throw InputError({path, csv.rows().front().line, ""},
                         "expected 3 columns altitude_m,speed_mps,direction_deg; found " +
                             std::to_string(csv.columnCount()));
    }

    std::vector<double> alt, speed, dir;
    for (const NumericCsv::Row& row : csv.rows()) {
        const Level l{row.values[altCol] * altScale, row.values[speedCol] * speedScale, row.values[dirCol]};
        checkLevel(l, csv.at(row.line, speedCol), csv.at(row.line, dirCol), csv.at(row.line, altCol));
        for (size_t k = 0; k < alt.size(); ++k)
            if (alt[k] == l.altitude_m)
                throw InputError(csv.at(row.line, altCol), "altitude given twice");
        alt.push_back(l.altitude_m);
        speed.push_back(l.speed_mps);
        dir.push_back(l.from_deg);
    }
    if (alt.empty())
        throw InputError({path, csv.headerLine(), ""}, "the wind table has a header but no rows");
    return table(std::move(alt), std::move(speed), std::move(dir));
}

WindModel WindModel::fromSoundingCsv(const std::string& path, double siteElevation_m, Warnings* warnings)
{
    return fromSounding(readSoundingCsv(path, warnings), siteElevation_m);
}

WindModel WindModel::fromSounding(const SoundingData& data, double siteElevation_m)
{
    const std::string& path = data.path;
    if (!std::isfinite(siteElevation_m))
        throw InputError({"", 0, "site elevation"}, "must be a finite number");
    if (data.windSpeed_mps.empty())
        throw InputError({path, data.headerLine, ""},
                         "the sounding has no wind columns (wind_speed_mps and wind_direction_deg)");
    std::vector<double> agl;
    for (double z : data.altitude_m)
        agl.push_back(z - siteElevation_m);
    try {
        return table(std::move(agl), data.windSpeed_mps, data.windFrom_deg);
    } catch (const InputError& e) {
        throw e.inFile(path);  // the table's checks know only row numbers
    }
}

WindModel WindModel::withTurbulence(double intensity, uint64_t seed, double duration_s) const
{
    if (!(intensity >= 0.0 && intensity <= 1.0))
        throw InputError({"", 0, "turbulence intensity"}, "must be within 0..1 (a fraction, not percent)");
    if (!(duration_s > 0.0 && duration_s <= kMaxDuration_s))
        throw InputError({"", 0, "turbulence duration"}, "must be within 0..86400 s");
    WindModel w = *this;
    w.intensity_ = intensity;
    w.noise_.reset();
    w.history_.reset();
    if (intensity == 0.0)
        return w;
    const size_t n = static_cast<size_t>(std::ceil(duration_s / kTurbulenceStep_s)) + 1;
    auto series = std::make_shared<std::vector<double>>();
    series->reserve(std::max<size_t>(n, 2));
    PinkNoise noise(kTurbulenceAlpha, kTurbulencePoles, seed);
    for (size_t i = 0; i < std::max<size_t>(n, 2); ++i)
        series->push_back(noise.next());
    w.noise_ = std::move(series);
    return w;
}

WindModel WindModel::withSpeedHistory(std::vector<double> time_s, std::vector<double> factor) const
{
    if (time_s.size() != factor.size())
        throw InputError({"", 0, "wind speed history"}, "times and factors differ in length");
    if (time_s.empty())
        throw InputError({"", 0, "wind speed history"}, "the history is empty");
    for (size_t i = 0; i < time_s.size(); ++i) {
        const std::string at = "wind speed history sample " + std::to_string(i + 1);
        if (!std::isfinite(time_s[i]) || (i > 0 && !(time_s[i] > time_s[i - 1])))
            throw InputError({"", 0, at + " time"}, "times must be finite and strictly increasing");
        if (!(std::abs(factor[i]) <= 10.0))
            throw InputError({"", 0, at + " factor"}, "the speed factor must be within -10..10");
    }
    WindModel w = *this;
    w.intensity_ = 0;
    w.noise_.reset();
    w.history_ = std::make_shared<const SpeedHistory>(SpeedHistory{std::move(time_s), std::move(factor)});
    return w;
}

double WindModel::gustFactorAt(double time_s) const
{
    if (!history_)
        return noise_ ? 1.0 + intensity_ * turbulenceAt(time_s) : 1.0;
    if (std::isnan(time_s))
        return time_s;
    const std::vector<double>& t = history_->time_s;
    const std::vector<double>& f = history_->factor;
    if (time_s <= t.front())
        return f.front();
    if (time_s >= t.back())
        return f.back();
    const size_t hi = static_cast<size_t>(std::upper_bound(t.begin(), t.end(), time_s) - t.begin());
    const size_t lo = hi - 1;
    return f[lo] + (time_s - t[lo]) / (t[hi] - t[lo]) * (f[hi] - f[lo]);
}

double WindModel::turbulenceAt(double time_s) const
{
    if (!noise_)
        return 0.0;
    if (std::isnan(time_s))
        return time_s;
    const std::vector<double>& s = *noise_;
    const long long n = static_cast<long long>(s.size());
    // Inside the series (every flight shorter than it): no mirroring, the same four samples as
    // below without the reductions (fmod of a position below the period returns it unchanged).
    const double direct = time_s / kTurbulenceStep_s;
    if (direct >= 1.0 && direct < static_cast<double>(n - 2)) {
        const size_t i = static_cast<size_t>(direct);
        return catmullRom(s[i - 1], s[i], s[i + 1], s[i + 2], direct - static_cast<double>(i));
    }
    const long long period = 2 * (n - 1);
    // Mirror the series about both ends: continuous, and periodic with 2 (n - 1) steps, so the
    // position can be reduced before it is turned into an index (no overflow for any t).
    double u = std::fmod(time_s / kTurbulenceStep_s, static_cast<double>(period));
    if (u < 0)
        u += static_cast<double>(period);
    const long long i = static_cast<long long>(std::floor(u));
    const double f = u - static_cast<double>(i);
    auto sample = [&](long long k) {
        k %= period;
        if (k < 0)
            k += period;
        if (k > n - 1)
            k = period - k;
        return s[static_cast<size_t>(k)];
    };
    return catmullRom(sample(i - 1), sample(i), sample(i + 1), sample(i + 2), f);
}

WindSample WindModel::meanVelocityAt(double altitudeAgl_m) const
{
    if (!profile_)
        return {0.0, 0.0};
    const Profile& p = *profile_;
    if (std::isnan(altitudeAgl_m))
        return {altitudeAgl_m, altitudeAgl_m};
    const size_t n = p.altitude_m.size();
    if (n == 1 || altitudeAgl_m <= p.altitude_m.front())
        return {p.east_mps.front(), p.north_mps.front()};
    if (altitudeAgl_m >= p.altitude_m.back())
        return {p.east_mps.back(), p.north_mps.back()};
    const size_t hi = static_cast<size_t>(std::upper_bound(p.altitude_m.begin(), p.altitude_m.end(), altitudeAgl_m) -
                                          p.altitude_m.begin());
    const size_t lo = hi - 1;
    const double f = (altitudeAgl_m - p.altitude_m[lo]) / (p.altitude_m[hi] - p.altitude_m[lo]);
    return {p.east_mps[lo] + f * (p.east_mps[hi] - p.east_mps[lo]),
            p.north_mps[lo] + f * (p.north_mps[hi] - p.north_mps[lo])};
}

double WindModel::meanSpeedAt(double altitudeAgl_m) const
{
    const WindSample m = meanVelocityAt(altitudeAgl_m);
    return std::hypot(m.east_mps, m.north_mps);
}

WindSample WindModel::velocityAt(double altitudeAgl_m, double time_s) const
{
    const WindSample m = meanVelocityAt(altitudeAgl_m);
    if (!noise_ && !history_)
        return m;
    const double factor = gustFactorAt(time_s);
    return {m.east_mps * factor, m.north_mps * factor};
}

} // namespace loft
