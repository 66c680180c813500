#pragma once
// UTC instants as seconds since 1970-01-01T00:00:00Z (POSIX time, no leap seconds, the same
// scale as the CF "proleptic_gregorian" / "gregorian" calendars after 1582), and the text forms
// Loft reads and writes.
#include <string>

namespace loft {

// "2023-10-13T12:00:00Z", also "2023-10-13T12:00Z", "2023-10-13 12:00:00", a "+00:00" suffix,
// fractional seconds, or a date alone (midnight). Another offset than UTC is refused (a launch
// time is given in UTC). Throws InputError with field `field` naming the text.
double parseUtcTime(const std::string& text, const std::string& field = "time");
// ISO 8601 with a Z: "2023-10-13T12:00:00Z" (seconds rounded to the nearest whole second).
std::string formatUtcTime(double unixTime_s);

// Days from 1970-01-01 to a proleptic Gregorian date (month 1..12, day 1..31).
long long daysFromCivil(long long year, unsigned month, unsigned day);

// A CF time unit, "<unit> since <date>[ <time>]" (CF conventions 1.6 section 4.4): unit seconds,
// minutes, hours or days (and their singular and short forms). Returns false when the text is
// not of that form; otherwise scale_s (seconds per unit) and epoch (unix time of the origin).
bool parseCfTimeUnits(const std::string& units, double& scale_s, double& epoch_s);

} // namespace loft
