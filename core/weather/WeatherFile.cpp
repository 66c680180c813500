#include "weather/WeatherFile.h"

#include "atmosphere/IsaProfile.h"
#include "atmosphere/Wind.h"
#include "weather/NetcdfFile.h"
#include "util/UtcTime.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

namespace loft {

namespace {

// Names of the coordinates and variables in the files Loft has met (ERA5 old and new CDS,
// cfgrib, NOMADS GFS); the CF standard_name is the fallback for any other producer.
NetcdfFile::Variable timeVariable(const NetcdfFile& f)
{
    return f.require({"valid_time", "time", "Time"}, "time", "time");
}
NetcdfFile::Variable levelVariable(const NetcdfFile& f)
{
    return f.require({"pressure_level", "level", "isobaricInhPa", "lev", "plev"}, "air_pressure", "pressure level");
}
NetcdfFile::Variable latitudeVariable(const NetcdfFile& f)
{
    return f.require({"latitude", "lat"}, "latitude", "latitude");
}
NetcdfFile::Variable longitudeVariable(const NetcdfFile& f)
{
    return f.require({"longitude", "lon"}, "longitude", "longitude");
}

std::string number(double v)
{
    std::ostringstream s;
    s.precision(10);
    s << v;
    return s.str();
}

// Where x falls in a strictly monotonic coordinate (ascending or descending): the two indices
// around it and the fraction from the first to the second. False when x is outside.
struct Bracket {
    size_t lo = 0, hi = 0;
    double fraction = 0;
};
bool bracket(const std::vector<double>& c, double x, Bracket& b)
{
    if (c.empty())
        return false;
    if (c.size() == 1) {
        b = {0, 0, 0.0};
        return x == c[0];
    }
    const bool ascending = c.back() > c.front();
    const double first = ascending ? c.front() : c.back();
    const double last = ascending ? c.back() : c.front();
    if (!(x >= first && x <= last))
        return false;
    for (size_t i = 0; i + 1 < c.size(); ++i) {
        const double a = c[i], z = c[i + 1];
        if ((x >= std::min(a, z)) && (x <= std::max(a, z))) {
            b = {i, i + 1, (x - a) / (z - a)};
            return true;
        }
    }
    return false;
}

void requireMonotonic(const NetcdfFile& f, const NetcdfFile::Variable& v, const std::vector<double>& c)
{
    if (c.empty())
        throw InputError({f.path(), 0, v.name}, "the coordinate is empty");
    const bool up = c.size() > 1 && c[1] > c[0];
    for (size_t i = 0; i + 1 < c.size(); ++i)
        if (!(up ? c[i + 1] > c[i] : c[i + 1] < c[i]))
            throw InputError({f.path(), 0, v.name}, "the coordinate is not strictly increasing or decreasing");
}

// The dimension of a coordinate variable (checked one-dimensional by readAll in open()).
int dimensionOf(const NetcdfFile& f, const NetcdfFile::Variable& v)
{
    if (v.dims.size() != 1)
        throw InputError({f.path(), 0, v.name}, "a coordinate variable must have one dimension");
    return v.dims[0];
}

double levelScaleToPa(const NetcdfFile& f, const NetcdfFile::Variable& v)
{
    std::string u = f.textAttribute(v, "units");
    for (char& c : u)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (u == "hpa" || u == "millibars" || u == "millibar" || u == "mbar" || u == "mb")
        return 100.0;
    if (u == "pa")
        return 1.0;
    throw InputError({f.path(), 0, v.name}, "unknown pressure unit '" + u + "' (hPa, millibars or Pa)");
}

// One field's values around the site: time x level x lat x lon, each count 1 or 2 (levels: all).
struct Slab {
    std::vector<double> values;
    size_t nt = 0, nl = 0, ny = 0, nx = 0;
    double at(size_t t, size_t l, size_t y, size_t x) const { return values[((t * nl + l) * ny + y) * nx + x]; }
};

struct Axes {
    int time = -1, level = -1, lat = -1, lon = -1; // dimension ids
    Bracket t, y, x;
    size_t levels = 0;
};

Slab readSlab(const NetcdfFile& f, const NetcdfFile::Variable& v, const Axes& a)
{
    std::vector<size_t> start, count;
    // The roles of the variable's dimensions in its own order; the slab is re-indexed below.
    std::vector<int> role;
    for (size_t i = 0; i < v.dims.size(); ++i) {
        const int d = v.dims[i];
        if (d == a.time) {
            start.push_back(a.t.lo); count.push_back(a.t.hi - a.t.lo + 1); role.push_back(0);
        } else if (d == a.level) {
            start.push_back(0); count.push_back(a.levels); role.push_back(1);
        } else if (d == a.lat) {
            start.push_back(a.y.lo); count.push_back(a.y.hi - a.y.lo + 1); role.push_back(2);
        } else if (d == a.lon) {
            start.push_back(a.x.lo); count.push_back(a.x.hi - a.x.lo + 1); role.push_back(3);
        } else if (v.dimLengths[i] == 1) {
            start.push_back(0); count.push_back(1); role.push_back(-1); // e.g. an ensemble member of one
        } else {
            throw InputError({f.path(), 0, v.name}, "has a dimension other than time, pressure level, latitude "
                                                    "and longitude (an ensemble? pick one member first)");
        }
    }
    for (int r = 0; r < 4; ++r)
        if (std::find(role.begin(), role.end(), r) == role.end())
            throw InputError({f.path(), 0, v.name}, "must vary with time, pressure level, latitude and longitude");
    const std::vector<double> raw = f.read(v, start, count);
    Slab s;
    s.nt = a.t.hi - a.t.lo + 1;
    s.nl = a.levels;
    s.ny = a.y.hi - a.y.lo + 1;
    s.nx = a.x.hi - a.x.lo + 1;
    s.values.resize(raw.size());
    // Strides of the raw (file-ordered) slab, then copy into time/level/lat/lon order.
    std::vector<size_t> stride(count.size(), 1);
    for (size_t i = count.size(); i-- > 1;)
        stride[i - 1] = stride[i] * count[i];
    size_t roleStride[4] = {0, 0, 0, 0};
    for (size_t i = 0; i < role.size(); ++i)
        if (role[i] >= 0)
            roleStride[role[i]] = stride[i];
    for (size_t t = 0; t < s.nt; ++t)
        for (size_t l = 0; l < s.nl; ++l)
            for (size_t y = 0; y < s.ny; ++y)
                for (size_t x = 0; x < s.nx; ++x)
                    s.values[((t * s.nl + l) * s.ny + y) * s.nx + x] =
                        raw[t * roleStride[0] + l * roleStride[1] + y * roleStride[2] + x * roleStride[3]];
    return s;
}

// Bilinear in latitude/longitude, then linear in time, at one level. Slab index 0 of each axis
// is the bracket's lo, the last its hi (the same point when the coordinate has one value).
double interpolate(const Slab& s, const Axes& a, size_t level)
{
    const size_t y1 = s.ny - 1, x1 = s.nx - 1;
    const double fy = a.y.fraction, fx = a.x.fraction;
    auto atTime = [&](size_t t) {
        const double lo = s.at(t, level, 0, 0) * (1 - fx) + s.at(t, level, 0, x1) * fx;
        const double hi = s.at(t, level, y1, 0) * (1 - fx) + s.at(t, level, y1, x1) * fx;
        return lo * (1 - fy) + hi * fy;
    };
    const double f = a.t.fraction;
    return s.nt == 1 ? atTime(0) : atTime(0) * (1 - f) + atTime(1) * f;
}

} // namespace

WeatherFile WeatherFile::open(const std::string& path)
{
    const NetcdfFile f(path);
    WeatherFile w;
    w.path_ = path;
    const auto tv = timeVariable(f), lv = levelVariable(f), yv = latitudeVariable(f), xv = longitudeVariable(f);
    double scale = 0, epoch = 0;
    const std::string units = f.textAttribute(tv, "units");
    if (!parseCfTimeUnits(units, scale, epoch))
        throw InputError({path, 0, tv.name}, "time units '" + units + "' are not '<seconds|minutes|hours|days> "
                                                                      "since <date>' in UTC");
    for (double t : f.readAll(tv))
        w.time_.push_back(epoch + t * scale);
    w.lat_ = f.readAll(yv);
    w.lon_ = f.readAll(xv);
    const double toPa = levelScaleToPa(f, lv);
    for (double p : f.readAll(lv))
        w.coverage_.pressureLevels_Pa.push_back(p * toPa);
    requireMonotonic(f, tv, w.time_);
    requireMonotonic(f, yv, w.lat_);
    requireMonotonic(f, xv, w.lon_);
    requireMonotonic(f, lv, w.coverage_.pressureLevels_Pa);
    for (double p : w.coverage_.pressureLevels_Pa)
        if (!(p > 0 && p < 2.0e5))
            throw InputError({path, 0, lv.name}, "pressure level " + number(p) + " Pa is outside 0..2000 hPa");
    for (double y : w.lat_)
        if (!(y >= -90 && y <= 90))
            throw InputError({path, 0, yv.name}, "latitude " + number(y) + " is outside -90..90 degrees");
    for (double x : w.lon_)
        if (!(x >= -180 && x <= 360))
            throw InputError({path, 0, xv.name}, "longitude " + number(x) + " is outside -180..360 degrees");
    if (w.coverage_.pressureLevels_Pa.size() < 2)
        throw InputError({path, 0, lv.name}, "a profile needs at least two pressure levels");
    w.coverage_.times_s = w.time_;
    std::sort(w.coverage_.times_s.begin(), w.coverage_.times_s.end());
    const auto [ylo, yhi] = std::minmax_element(w.lat_.begin(), w.lat_.end());
    const auto [xlo, xhi] = std::minmax_element(w.lon_.begin(), w.lon_.end());
    w.coverage_.latitudeMin_deg = *ylo;
    w.coverage_.latitudeMax_deg = *yhi;
    w.coverage_.longitudeMin_deg = *xlo;
    w.coverage_.longitudeMax_deg = *xhi;
    return w;
}

SoundingData WeatherFile::profileAt(double latitude_deg, double longitude_deg, double time_s, Warnings* warnings) const
{
    if (!(latitude_deg >= -90 && latitude_deg <= 90))
        throw InputError({path_, 0, "latitude"}, "site latitude " + number(latitude_deg) + " is outside -90..90 degrees");
    if (!std::isfinite(longitude_deg))
        throw InputError({path_, 0, "longitude"}, "site longitude must be a finite number");
    if (!std::isfinite(time_s))
        throw InputError({path_, 0, "time"}, "the launch time must be a finite instant");
    // The file's longitude convention: 0..360 when any grid longitude exceeds 180.
    double lon = std::fmod(longitude_deg, 360.0);
    if (coverage_.longitudeMax_deg > 180.0) {
        if (lon < 0)
            lon += 360.0;
    } else if (lon > 180.0) {
        lon -= 360.0;
    } else if (lon < -180.0) {
        lon += 360.0;
    }

    Axes a;
    const auto range = [](double lo, double hi) { return number(lo) + " .. " + number(hi); };
    if (!bracket(lat_, latitude_deg, a.y))
        throw InputError({path_, 0, "latitude"}, "the site's latitude " + number(latitude_deg) +
                                                     " is outside the file's grid (" +
                                                     range(coverage_.latitudeMin_deg, coverage_.latitudeMax_deg) + ")");
    if (!bracket(lon_, lon, a.x))
        throw InputError({path_, 0, "longitude"}, "the site's longitude " + number(longitude_deg) +
                                                      " is outside the file's grid (" +
                                                      range(coverage_.longitudeMin_deg, coverage_.longitudeMax_deg) + ")");
    if (!bracket(time_, time_s, a.t))
        throw InputError({path_, 0, "time"}, formatUtcTime(time_s) + " is outside the file's times (" +
                                                 formatUtcTime(coverage_.times_s.front()) + " .. " +
                                                 formatUtcTime(coverage_.times_s.back()) + ")");
    const double gap = std::min(std::fabs(time_s - time_[a.t.lo]), std::fabs(time_s - time_[a.t.hi]));
    if (warnings && gap > kTimeGapWarning_s)
        warnings->push_back({{path_, 0, "time"}, formatUtcTime(time_s) + " is " + number(std::round(gap / 360.0) / 10.0) +
                                                     " h from the nearest time in the file; the profile is "
                                                     "interpolated across that gap"});

    const NetcdfFile f(path_);
    const auto tv = timeVariable(f), lv = levelVariable(f), yv = latitudeVariable(f), xv = longitudeVariable(f);
    a.time = dimensionOf(f, tv);
    a.level = dimensionOf(f, lv);
    a.lat = dimensionOf(f, yv);
    a.lon = dimensionOf(f, xv);
    a.levels = coverage_.pressureLevels_Pa.size();

    // Geopotential (m2/s2), or geopotential height (gpm) in GFS-style files.
    NetcdfFile::Variable zv = f.find({"z", "Z"}, "geopotential");
    double toGeopotentialHeight = 1.0 / isa::kStandardGravity;
    if (zv.id < 0) {
        zv = f.require({"gh", "hgtprs", "HGT", "hgt"}, "geopotential_height", "geopotential");
        toGeopotentialHeight = 1.0;
    }
    const auto tempv = f.require({"t", "T", "tmpprs", "TMP", "air"}, "air_temperature", "temperature");
    const auto uv = f.require({"u", "U", "ugrdprs", "UGRD", "uwnd"}, "eastward_wind", "eastward wind");
    const auto vv = f.require({"v", "V", "vgrdprs", "VGRD", "vwnd"}, "northward_wind", "northward wind");
    const Slab z = readSlab(f, zv, a), t = readSlab(f, tempv, a), u = readSlab(f, uv, a), v = readSlab(f, vv, a);

    struct Level {
        double z, t, p, speed, from;
    };
    std::vector<Level> levels;
    for (size_t k = 0; k < a.levels; ++k) {
        const double h = interpolate(z, a, k) * toGeopotentialHeight;
        const double zk = isa::geometricFromGeopotential(h);
        const double tk = interpolate(t, a, k);
        const double east = interpolate(u, a, k), north = interpolate(v, a, k);
        const double p = coverage_.pressureLevels_Pa[k];
        if (!(zk >= -5000.0 && zk <= 1.0e6))
            throw InputError({path_, 0, zv.name}, "the altitude of the " + number(p / 100) + " hPa level, " +
                                                      number(zk) + " m, is outside -5 km .. 1000 km");
        if (!(tk >= 100.0 && tk <= 400.0))
            throw InputError({path_, 0, tempv.name}, "temperature " + number(tk) + " K at " + number(p / 100) +
                                                         " hPa is outside 100..400 K");
        const double speed = std::hypot(east, north);
        if (!(speed <= 200.0))
            throw InputError({path_, 0, uv.name}, "wind speed " + number(speed) + " m/s at " + number(p / 100) +
                                                      " hPa is outside 0..200 m/s");
        levels.push_back({zk, tk, p, speed, fromDirectionOf({east, north})});
    }
    std::sort(levels.begin(), levels.end(), [](const Level& l, const Level& r) { return l.z < r.z; });
    SoundingData data;
    data.path = path_;
    for (size_t i = 0; i < levels.size(); ++i) {
        if (i > 0 && !(levels[i].z > levels[i - 1].z && levels[i].p < levels[i - 1].p))
            throw InputError({path_, 0, zv.name}, "the geopotential does not increase as the pressure falls (at " +
                                                      number(levels[i].p / 100) + " hPa)");
        data.line.push_back(0);
        data.altitude_m.push_back(levels[i].z);
        data.temperature_K.push_back(levels[i].t);
        data.pressure_Pa.push_back(levels[i].p);
        data.windSpeed_mps.push_back(levels[i].speed);
        data.windFrom_deg.push_back(levels[i].from);
    }
    return data;
}

} // namespace loft
