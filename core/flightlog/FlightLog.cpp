#include "flightlog/FlightLog.h"

#include "util/CsvFields.h"
#include "util/LoftNumbers.h"
#include "util/PhysicalConstants.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

namespace loft {

namespace {

constexpr double kFoot_m = 0.3048;

std::string lower(const std::string& s)
{
    std::string out;
    for (char c : s)
        out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

std::vector<std::string> wordsOf(const std::string& s)
{
    std::vector<std::string> words;
    std::string w;
    for (char c : s) {
        if (std::isalnum(static_cast<unsigned char>(c))) {
            w += c;
        } else if (!w.empty()) {
            words.push_back(w);
            w.clear();
        }
    }
    if (!w.empty())
        words.push_back(w);
    return words;
}

bool hasWord(const std::vector<std::string>& words, std::initializer_list<const char*> any)
{
    for (const std::string& w : words)
        for (const char* a : any)
            if (w == a)
                return true;
    return false;
}

// A header field split into the name and the unit written in () or [] after it, both lower
// case: "Altitude (Ft-AGL)" -> "altitude", "ft-agl"; "altitude[m]" -> "altitude", "m".
struct ColumnName {
    std::string text;  // as in the file, for messages
    std::string name, unit;
    std::vector<std::string> nameWords, unitWords;
};

ColumnName splitColumnName(const std::string& field)
{
    ColumnName c;
    c.text = field;
    const std::string s = lower(field);
    const size_t open = s.find_first_of("([");
    if (open == std::string::npos) {
        c.name = s;
    } else {
        c.name = s.substr(0, open);
        const size_t close = s.find_first_of(")]", open);
        c.unit = s.substr(open + 1, close == std::string::npos ? std::string::npos : close - open - 1);
    }
    c.nameWords = wordsOf(c.name);
    c.unitWords = wordsOf(c.unit);
    std::string compact;
    for (char ch : c.unit)
        if (ch != ' ')
            compact += ch;
    c.unit = compact;
    return c;
}

bool isTimeName(const ColumnName& c)
{
    return !c.nameWords.empty()
           && (c.nameWords[0] == "time" || c.nameWords[0] == "ts" || c.nameWords[0] == "t"
               || c.nameWords[0] == "timestamp");
}

// The factor to seconds, or 0 if the unit is not a time.
double timeFactor(const ColumnName& c)
{
    if (c.unit.empty() || c.unit == "s" || c.unit == "sec" || c.unit == "seconds")
        return 1.0;
    if (c.unit == "ms")
        return 1e-3;
    return 0.0;
}

enum class Reference { Unstated, Agl, Msl };

Reference referenceOf(const ColumnName& c)
{
    const bool agl = hasWord(c.nameWords, {"agl"}) || hasWord(c.unitWords, {"agl"});
    const bool msl = hasWord(c.nameWords, {"msl", "asl"}) || hasWord(c.unitWords, {"msl", "asl"});
    if (agl == msl)
        return Reference::Unstated;
    return agl ? Reference::Agl : Reference::Msl;
}

// Factor to metres from the unit words other than the reference; 0 if not a length unit.
double lengthFactor(const ColumnName& c)
{
    double factor = 1.0;
    for (const std::string& w : c.unitWords) {
        if (w == "agl" || w == "msl" || w == "asl")
            continue;
        if (w == "m" || w == "meter" || w == "meters" || w == "metre" || w == "metres")
            factor = 1.0;
        else if (w == "ft" || w == "feet" || w == "foot")
            factor = kFoot_m;
        else
            return 0.0;
    }
    return factor;
}

double speedFactor(const ColumnName& c, double altitudeFactor)
{
    if (c.unit.empty())
        return altitudeFactor;
    if (c.unit == "m/s" || c.unit == "mps")
        return 1.0;
    if (c.unit == "ft/s" || c.unit == "fps")
        return kFoot_m;
    return 0.0;
}

double accelerationFactor(const ColumnName& c)
{
    if (c.unit.empty() || c.unit == "m/s2" || c.unit == "m/s^2" || c.unit == "m/s\xC2\xB2" || c.unit == "mps2")
        return 1.0;
    if (c.unit == "g" || c.unit == "gs" || c.unit == "g's")
        return kStandardGravity_mps2;
    return 0.0;
}

struct Column {
    int index = -1;
    double factor = 1.0;
    bool found() const { return index >= 0; }
};

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string number(double v, const char* format = "%.3g")
{
    char buf[64];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
}

struct Header {
    int line = 0;
    std::vector<ColumnName> columns;
    Column time, altitude, velocity, acceleration, latitude, longitude;
    Reference reference = Reference::Unstated;
};

Header readHeader(const std::vector<std::string>& fields, int line, const std::string& path,
                  std::vector<std::string>& notes)
{
    Header h;
    h.line = line;
    for (const std::string& f : fields)
        h.columns.push_back(splitColumnName(f));
    const size_t n = h.columns.size();
    std::vector<bool> ownClock(n, false);  // columns with a time column of their own

    // Time columns named after another column are that column's clock.
    for (size_t i = 0; i < n; ++i) {
        const ColumnName& c = h.columns[i];
        if (!isTimeName(c) || c.nameWords.size() < 2)
            continue;
        const std::vector<std::string> rest(c.nameWords.begin() + 1, c.nameWords.end());
        for (size_t j = 0; j < n; ++j)
            if (j != i && h.columns[j].nameWords == rest) {
                ownClock[i] = ownClock[j] = true;
                notes.push_back("'" + h.columns[j].text + "' has its own clock ('" + c.text
                                + "'), not the altitude's: both are left out");
            }
    }

    for (size_t i = 0; i < n; ++i) {
        const ColumnName& c = h.columns[i];
        if (ownClock[i])
            continue;
        const int idx = static_cast<int>(i);
        if (isTimeName(c)) {
            if (h.time.found())
                continue;
            const double f = timeFactor(c);
            if (f == 0.0) {
                notes.push_back("'" + c.text + "' is not taken as the time: its unit is not s or ms");
                continue;
            }
            h.time = {idx, f};
            notes.push_back("time from '" + c.text + "'"
                            + (c.unit.empty() ? std::string(", no unit given: seconds assumed")
                                              : ", in " + c.unit));
        } else if (hasWord(c.nameWords, {"altitude", "alt", "z", "height"})) {
            if (h.altitude.found())
                continue;
            const double f = lengthFactor(c);
            if (f == 0.0)
                throw InputError({path, line, c.text}, "the altitude unit '" + c.unit + "' is not m or ft");
            h.altitude = {idx, f};
            h.reference = referenceOf(c);
            notes.push_back("altitude from '" + c.text + "'"
                            + (c.unitWords.empty() || (c.unitWords.size() == 1 && referenceOf(c) != Reference::Unstated)
                                   ? std::string(", no unit given: metres assumed")
                                   : std::string(f == 1.0 ? ", in metres" : ", in feet")));
        } else if (hasWord(c.nameWords, {"velocity", "vel", "v", "speed"})) {
            if (h.velocity.found())
                continue;
            h.velocity = {idx, 0.0};  // factor set once the altitude's unit is known
        } else if (std::any_of(c.nameWords.begin(), c.nameWords.end(),
                               [](const std::string& w) { return w.rfind("accel", 0) == 0; })) {
            if (h.acceleration.found())
                continue;
            const double f = accelerationFactor(c);
            if (f == 0.0)
                throw InputError({path, line, c.text}, "the acceleration unit '" + c.unit + "' is not m/s2 or g");
            h.acceleration = {idx, f};
            notes.push_back("acceleration from '" + c.text + "'"
                            + (c.unit.empty() ? std::string(", no unit given: m/s2 assumed") : ", in " + c.unit));
        } else if (hasWord(c.nameWords, {"latitude", "lat"})) {
            if (!h.latitude.found())
                h.latitude = {idx, 1.0};
        } else if (hasWord(c.nameWords, {"longitude", "lon", "lng"})) {
            if (!h.longitude.found())
                h.longitude = {idx, 1.0};
        }
    }
    if (!h.time.found())
        throw InputError({path, line, "time"},
                         "no time column (a column named time, ts or t, in s or ms) in the header");
    if (!h.altitude.found() && !(h.latitude.found() && h.longitude.found()))
        throw InputError({path, line, "altitude"},
                         "no altitude column (named altitude, alt, z or height, in m or ft) in the header");
    if (h.velocity.found()) {
        const ColumnName& c = h.columns[static_cast<size_t>(h.velocity.index)];
        const double f = speedFactor(c, h.altitude.found() ? h.altitude.factor : 1.0);
        if (f == 0.0)
            throw InputError({path, line, c.text}, "the velocity unit '" + c.unit + "' is not m/s or ft/s");
        h.velocity.factor = f;
        notes.push_back("vertical velocity from '" + c.text + "'"
                        + (c.unit.empty() ? std::string(", no unit given: the altitude's unit per second assumed")
                                          : ", in " + c.unit));
    }
    return h;
}

bool isHeaderLine(const std::vector<std::string>& fields)
{
    for (const std::string& f : fields) {
        double v;
        if (parseLoftNumber(f, &v))
            return false;
    }
    return true;
}

struct Sample {
    int line;
    double t, z, v, a, lat, lon;
};

double fieldValue(const std::vector<std::string>& fields, const Column& c, const Header& h,
                  const std::string& path, int line)
{
    if (!c.found())
        return 0.0;
    const std::string& name = h.columns[static_cast<size_t>(c.index)].text;
    if (static_cast<size_t>(c.index) >= fields.size())
        throw InputError({path, line, name}, "the row has " + std::to_string(fields.size())
                                                 + " fields; this column is missing");
    double v = 0;
    if (!parseLoftNumber(fields[static_cast<size_t>(c.index)], &v) || !std::isfinite(v))
        throw InputError({path, line, name}, "'" + fields[static_cast<size_t>(c.index)] + "' is not a finite number");
    v *= c.factor;
    if (!std::isfinite(v))
        throw InputError({path, line, name}, "the value is out of range");
    return v;
}

} // namespace

size_t FlightLog::apogeeIndex() const
{
    return static_cast<size_t>(std::max_element(altitude_m.begin(), altitude_m.end()) - altitude_m.begin());
}

FlightLog readFlightLog(const std::string& path, const FlightLogOptions& options)
{
    FlightLog log;
    log.path = path;
    std::vector<std::string>& notes = log.notes;
    const std::string text = readCsvText(path);
    if (text.find('\0') != std::string::npos)
        throw InputError({path, 0, ""}, "the file is not text (it holds a NUL byte)");
    const std::vector<std::string> lines = splitCsvLines(text);

    Header header;
    bool haveHeader = false;
    std::vector<Sample> samples;
    int droppedTime = 0, droppedJump = 0;
    for (size_t i = 0; i < lines.size(); ++i) {
        const int lineNo = static_cast<int>(i) + 1;
        const std::string& raw = lines[i];
        const size_t first = raw.find_first_not_of(" \t\v\f");
        if (first == std::string::npos || raw[first] == '#')
            continue;
        const std::vector<std::string> fields = splitCsvFields(raw);
        if (fields.empty())
            continue;
        if (!haveHeader) {
            if (!isHeaderLine(fields))
                throw InputError({path, lineNo, ""},
                                 "a flight log needs a header line naming its columns (time, altitude, ...)");
            header = readHeader(fields, lineNo, path, notes);
            haveHeader = true;
            continue;
        }
        Sample s{lineNo,
                 fieldValue(fields, header.time, header, path, lineNo),
                 fieldValue(fields, header.altitude, header, path, lineNo),
                 fieldValue(fields, header.velocity, header, path, lineNo),
                 fieldValue(fields, header.acceleration, header, path, lineNo),
                 fieldValue(fields, header.latitude, header, path, lineNo),
                 fieldValue(fields, header.longitude, header, path, lineNo)};
        if (!samples.empty() && !(s.t > samples.back().t)) {
            ++droppedTime;
            continue;
        }
        if (header.altitude.found() && !samples.empty()
            && std::abs(s.z - samples.back().z) > kMaxPlausibleSpeed_mps * (s.t - samples.back().t)) {
            ++droppedJump;
            continue;
        }
        samples.push_back(s);
    }
    if (!haveHeader)
        throw InputError({path, 0, ""}, "the file holds no header line and no samples");
    if (droppedTime > 0)
        notes.push_back(std::to_string(droppedTime) + " rows dropped whose time was not after the previous row's");
    if (droppedJump > 0)
        notes.push_back(std::to_string(droppedJump) + " samples dropped whose altitude jumps faster than "
                        + number(kMaxPlausibleSpeed_mps, "%.0f") + " m/s from the previous one (corrupt records)");
    if (samples.size() < 2)
        throw InputError({path, 0, "time"}, "fewer than 2 samples");

    size_t liftoff = 0;
    double pad = 0;
    if (!header.altitude.found()) {
        notes.push_back("no altitude: a GNSS track; its own time zero is kept (liftoff cannot be seen in it)");
    } else {
        size_t rise = 0;
        while (rise < samples.size() && samples[rise].z < samples[0].z + kLiftoffRise_m)
            ++rise;
        if (rise == samples.size())
            throw InputError({path, 0, header.columns[static_cast<size_t>(header.altitude.index)].text},
                             "the altitude never rises " + number(kLiftoffRise_m, "%.0f")
                                 + " m above the first sample: no flight in the log");
        std::vector<double> padZ, padA;
        for (size_t i = 0; i < rise && samples[i].t < samples[rise].t - kPadWindow_s; ++i) {
            padZ.push_back(samples[i].z);
            padA.push_back(samples[i].a);
        }
        if (padZ.empty()) {
            padZ.push_back(samples[0].z);
            padA.push_back(samples[0].a);
        }
        pad = median(padZ);
        bool fromAcceleration = false;
        if (header.acceleration.found()) {
            const double padAcceleration = median(padA);
            for (size_t i = 0; i < rise; ++i)
                if (samples[i].a > padAcceleration + kStandardGravity_mps2) {
                    liftoff = i;
                    fromAcceleration = true;
                    break;
                }
        }
        if (!fromAcceleration) {
            liftoff = 0;
            for (size_t i = 0; i < rise; ++i)
                if (samples[i].z <= pad)
                    liftoff = i;
        }
        notes.push_back("liftoff (t = 0) at " + number(samples[liftoff].t, "%.3f") + " s of the file (line "
                        + std::to_string(samples[liftoff].line) + "), "
                        + (fromAcceleration ? "where the acceleration first exceeds its pad value by 1 g"
                                            : "the last sample at the pad level before the altitude rises "
                                                  + number(kLiftoffRise_m, "%.0f") + " m")
                        + "; " + std::to_string(liftoff) + " earlier samples dropped");

        Reference ref = header.reference;
        if (ref == Reference::Unstated) {
            if (std::abs(pad) > kPadOffsetLimit_m) {
                ref = Reference::Msl;
                notes.push_back("altitude reference not stated; the pad level " + number(pad, "%.1f")
                                + " m is far from 0: taken as MSL");
            } else {
                ref = Reference::Agl;
                notes.push_back("altitude reference not stated; the pad level " + number(pad, "%.2f")
                                + " m is near 0: taken as AGL");
            }
        }
        double shift = 0;
        if (ref == Reference::Msl) {
            shift = options.siteElevation_m.value_or(pad);
            notes.push_back(options.siteElevation_m ? "MSL altitude: the site elevation " + number(shift, "%.1f")
                                                          + " m subtracted"
                                                    : "MSL altitude: the pad level " + number(shift, "%.1f")
                                                          + " m subtracted (no site elevation given)");
        }
        for (Sample& s : samples)
            s.z -= shift;
    }

    log.liftoffTimeInFile_s = samples[liftoff].t;
    const double t0 = header.altitude.found() ? samples[liftoff].t : 0.0;
    for (size_t i = liftoff; i < samples.size(); ++i) {
        const Sample& s = samples[i];
        if (!std::isfinite(s.t - t0))
            throw InputError({path, s.line, "time"}, "the time from liftoff is out of range");
        log.time_s.push_back(s.t - t0);
        if (header.altitude.found())
            log.altitude_m.push_back(s.z);
        if (header.velocity.found())
            log.velocity_mps.push_back(s.v);
        if (header.acceleration.found())
            log.acceleration_mps2.push_back(s.a);
        if (header.latitude.found())
            log.latitude_deg.push_back(s.lat);
        if (header.longitude.found())
            log.longitude_deg.push_back(s.lon);
    }
    if (log.time_s.size() < 2)
        throw InputError({path, 0, "time"}, "fewer than 2 samples after liftoff");
    return log;
}

} // namespace loft
