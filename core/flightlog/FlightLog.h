#pragma once
// A measured flight: what an altimeter or GPS recorded, read from the CSV file a team exported
// (docs/flight-logs.md lists the logs this was built on and what each needed).
//
// readFlightLog finds the columns from the header line, converts to SI, puts t = 0 at liftoff and
// drops what came before, and lists every assumption it made in FlightLog::notes. A column is
// recognised by a word of its name (words split at anything not a letter or digit), its unit
// written in () or [] after the name:
//  - time: a column whose first word is "time", "ts", "t" or "timestamp", in s or ms (none: s).
//    A time column whose unit is not a time ("time(not s)") is not the time. A time column
//    named after another column ("Time-Axial Accel") is that column's own clock: both are
//    left out, since their samples do not line up with the altitude's.
//  - altitude: "altitude", "alt", "z" or "height", in m or ft (none: m); AGL or MSL from the
//    name or unit. MSL is turned into AGL with FlightLogOptions::siteElevation_m, else
//    with the pad level (below). Neither stated: AGL, unless the pad level is more than
//    kPadOffsetLimit_m from 0, then MSL.
//  - optional: vertical velocity ("velocity", "vel", "v", "speed": m/s, ft/s; none: the altitude's
//    unit per second), acceleration (a word starting "accel": m/s^2 or g; none: m/s^2),
//    latitude and longitude (degrees). A log with latitude and longitude and no altitude is a
//    GNSS track: it keeps its own time zero (liftoff cannot be seen in it).
//  - other columns (flags, event text, voltages) are not read.
//  - rows: a row whose time is not after the previous row's is dropped, as is a sample whose
//    altitude jumps from the previous kept sample faster than kMaxPlausibleSpeed_mps (a corrupt
//    record: Juno III's last two rows); both are counted in the notes.
//  - the rise: the first sample kLiftoffRise_m above the first sample. Pad level: the median
//    altitude of the samples more than kPadWindow_s before the rise, or the first sample's if the
//    log starts later than that.
//  - liftoff (t = 0): with an acceleration column, the first sample whose acceleration exceeds its
//    pad value (median over the same samples) by g0, before the altitude rise; else the last
//    sample before the rise whose altitude is at or below the pad level.
// Bad input (no time or altitude column, a field that is not a finite number, fewer than 2
// samples after liftoff, a file that is not text) throws InputError naming file, line and field.
// Every number of a returned log is finite.
#include "util/InputError.h"

#include <optional>
#include <string>
#include <vector>

namespace loft {

struct FlightLogOptions {
    // Site elevation above sea level, for a log whose altitude is MSL; empty: the pad level.
    std::optional<double> siteElevation_m;
};

struct FlightLog {
    std::string path;
    // One entry per kept sample, time from liftoff (s, increasing), altitude above the pad (m).
    std::vector<double> time_s;
    std::vector<double> altitude_m;         // empty for a GNSS track
    std::vector<double> velocity_mps;       // vertical, up positive; empty when the log has none
    std::vector<double> acceleration_mps2;  // empty when the log has none
    std::vector<double> latitude_deg, longitude_deg;  // empty when the log has none
    double liftoffTimeInFile_s = 0;         // the file's time of the liftoff sample
    std::vector<std::string> notes;         // what was assumed, in the order it was decided

    bool hasAltitude() const { return !altitude_m.empty(); }
    bool hasVelocity() const { return !velocity_mps.empty(); }
    // Index of the highest sample (the first of equal ones); requires hasAltitude().
    size_t apogeeIndex() const;
};

// The rise above the first sample that marks the flight: well beyond a barometric altimeter's
// noise (about 1 m) and the pressure transient at ignition (Juno III's log dips 8.5 m).
constexpr double kLiftoffRise_m = 10.0;
// No rocket that leaves its rail safely takes longer to climb kLiftoffRise_m: at a net 2 g
// (thrust-to-weight 3, below the 5 commonly asked for) 10 m take 1.01 s.
constexpr double kPadWindow_s = 1.0;
// Pad level this far from 0 in a log that states no reference: an MSL log (a barometric AGL
// altimeter zeroes itself on the pad to within its noise).
constexpr double kPadOffsetLimit_m = 10.0;
// Faster than any amateur rocket has flown (about Mach 9 at sea level): a jump between two
// samples implying more is a corrupt record, not flight.
constexpr double kMaxPlausibleSpeed_mps = 3000.0;

FlightLog readFlightLog(const std::string& path, const FlightLogOptions& options = {});

} // namespace loft
