#include "util/UtcTime.h"

#include "util/InputError.h"

#include <cctype>
#include <cmath>
#include <cstdio>

namespace loft {

long long daysFromCivil(long long y, unsigned m, unsigned d)
{
    // Count from 0000-03-01 so that the leap day ends the year; eras of 400 years (146097 days).
    // The method of H. Hinnant, "chrono-Compatible Low-Level Date Algorithms" (days_from_civil).
    y -= m <= 2 ? 1 : 0;
    const long long era = (y >= 0 ? y : y - 399) / 400;
    const long long yearOfEra = y - era * 400;
    const long long dayOfYear = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
    const long long dayOfEra = yearOfEra * 365 + yearOfEra / 4 - yearOfEra / 100 + dayOfYear;
    return era * 146097 + dayOfEra - 719468;
}

namespace {

// Reads an unsigned integer of exactly `digits` digits at text[pos].
bool digitsAt(const std::string& text, size_t& pos, int digits, int& value)
{
    value = 0;
    for (int i = 0; i < digits; ++i, ++pos) {
        if (pos >= text.size() || !std::isdigit(static_cast<unsigned char>(text[pos])))
            return false;
        value = value * 10 + (text[pos] - '0');
    }
    return true;
}

// Parses "YYYY-MM-DD[(T| )HH:MM[:SS[.fff]]]" starting at pos; leaves pos after it. The year may
// have 1 to 4 digits ("1-1-1" in some GFS files' units).
bool parseDateTime(const std::string& text, size_t& pos, double& unix_s)
{
    int year = 0, month = 0, day = 0, hour = 0, minute = 0;
    double second = 0;
    size_t start = pos;
    while (pos < text.size() && std::isdigit(static_cast<unsigned char>(text[pos])) && pos - start < 4)
        year = year * 10 + (text[pos++] - '0');
    if (pos == start || pos >= text.size() || text[pos] != '-')
        return false;
    ++pos;
    auto oneOrTwo = [&](int& v) {
        v = 0;
        const size_t s = pos;
        while (pos < text.size() && std::isdigit(static_cast<unsigned char>(text[pos])) && pos - s < 2)
            v = v * 10 + (text[pos++] - '0');
        return pos > s;
    };
    if (!oneOrTwo(month) || pos >= text.size() || text[pos] != '-')
        return false;
    ++pos;
    if (!oneOrTwo(day))
        return false;
    if (pos < text.size() && (text[pos] == 'T' || text[pos] == ' ') && pos + 1 < text.size()
        && std::isdigit(static_cast<unsigned char>(text[pos + 1]))) {
        ++pos;
        if (!oneOrTwo(hour) || pos >= text.size() || text[pos] != ':')
            return false;
        ++pos;
        if (!digitsAt(text, pos, 2, minute))
            return false;
        if (pos < text.size() && text[pos] == ':') {
            ++pos;
            int whole = 0;
            if (!oneOrTwo(whole))
                return false;
            second = whole;
            if (pos < text.size() && text[pos] == '.') {
                double scale = 0.1;
                for (++pos; pos < text.size() && std::isdigit(static_cast<unsigned char>(text[pos])); ++pos, scale /= 10)
                    second += (text[pos] - '0') * scale;
            }
        }
    }
    if (month < 1 || month > 12 || day < 1 || day > 31 || hour > 23 || minute > 59 || second >= 61)
        return false;
    unix_s = static_cast<double>(daysFromCivil(year, static_cast<unsigned>(month), static_cast<unsigned>(day))) * 86400.0
             + hour * 3600.0 + minute * 60.0 + second;
    return true;
}

} // namespace

double parseUtcTime(const std::string& text, const std::string& field)
{
    size_t pos = 0;
    double t = 0;
    const bool ok = parseDateTime(text, pos, t);
    const std::string rest = ok ? text.substr(pos) : "";
    if (!ok || !(rest.empty() || rest == "Z" || rest == "z" || rest == "+00:00" || rest == "+0000" || rest == " UTC"))
        throw InputError({"", 0, field}, "'" + text + "' is not a UTC time like 2023-10-13T12:00:00Z");
    return t;
}

std::string formatUtcTime(double unixTime_s)
{
    if (!std::isfinite(unixTime_s))
        return "invalid";
    const long long total = static_cast<long long>(std::llround(unixTime_s));
    long long days = total >= 0 ? total / 86400 : -((-total + 86399) / 86400);
    const long long secs = total - days * 86400;
    // Inverse of daysFromCivil (same reference).
    days += 719468;
    const long long era = (days >= 0 ? days : days - 146096) / 146097;
    const long long dayOfEra = days - era * 146097;
    const long long yearOfEra = (dayOfEra - dayOfEra / 1460 + dayOfEra / 36524 - dayOfEra / 146096) / 365;
    const long long dayOfYear = dayOfEra - (365 * yearOfEra + yearOfEra / 4 - yearOfEra / 100);
    const long long mp = (5 * dayOfYear + 2) / 153;
    const long long day = dayOfYear - (153 * mp + 2) / 5 + 1;
    const long long month = mp < 10 ? mp + 3 : mp - 9;
    const long long year = yearOfEra + era * 400 + (month <= 2 ? 1 : 0);
    char out[96];
    std::snprintf(out, sizeof out, "%04lld-%02lld-%02lldT%02lld:%02lld:%02lldZ", year, month, day, secs / 3600,
                  secs / 60 % 60, secs % 60);
    return out;
}

bool parseCfTimeUnits(const std::string& units, double& scale_s, double& epoch_s)
{
    const size_t since = units.find(" since ");
    if (since == std::string::npos)
        return false;
    std::string unit = units.substr(0, since);
    for (char& c : unit)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    while (!unit.empty() && unit.front() == ' ')
        unit.erase(0, 1);
    if (unit == "seconds" || unit == "second" || unit == "s" || unit == "sec" || unit == "secs")
        scale_s = 1.0;
    else if (unit == "minutes" || unit == "minute" || unit == "min" || unit == "mins")
        scale_s = 60.0;
    else if (unit == "hours" || unit == "hour" || unit == "h" || unit == "hr" || unit == "hrs")
        scale_s = 3600.0;
    else if (unit == "days" || unit == "day" || unit == "d")
        scale_s = 86400.0;
    else
        return false;
    size_t pos = since + 7;
    while (pos < units.size() && units[pos] == ' ')
        ++pos;
    if (!parseDateTime(units, pos, epoch_s))
        return false;
    // What may follow: a time zone of UTC ("Z", " UTC", " 0:00", "+00:00"); anything else is refused.
    std::string rest = units.substr(pos);
    while (!rest.empty() && rest.front() == ' ')
        rest.erase(0, 1);
    return rest.empty() || rest == "Z" || rest == "UTC" || rest == "0:00" || rest == "00:00" || rest == "+00:00";
}

} // namespace loft
