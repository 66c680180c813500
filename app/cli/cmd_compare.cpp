// loft-cli compare: a design's simulated flight beside a measured flight log (issue 13 §2).
// JSON keys are a contract: measured_apogee_m, simulated_apogee_m, apogee_error_pct,
// time_to_apogee_error_s, ascent_rms_m, descent_rates[{device, measured_mps, simulated_mps}]
// (more keys allowed). The numbers come from core/calibration/FlightComparison.h.
#include "Args.h"
#include "CommandRegistry.h"
#include "FlightOptions.h"
#include "Json.h"
#include "calibration/FlightCalibration.h"
#include "calibration/FlightComparison.h"
#include "flightlog/FlightLog.h"

#include <cstdio>
#include <ostream>

namespace loft::cli {
namespace {

const std::string& help()
{
    static const std::string h =
        "Usage: loft-cli compare DESIGN LOG [--json] [flight options]\n"
        "Flies DESIGN and compares it with the flight log LOG (an altimeter's CSV: time and altitude\n"
        "columns found from the header, s or ms, m or ft, AGL or MSL; t = 0 at liftoff): apogee, time to\n"
        "apogee, maximum vertical velocity (the log's velocity column, or the smoothed derivative of its\n"
        "altitude), RMS altitude difference over the ascent, descent rate under each recovery device.\n"
        "What the log reader assumed is listed as notes.\n\n"
        "Options:\n"
        "  --json                        print one JSON object\n"
        + flightOptionsHelp()
        + "\nExit status: 0 success, 1 the flight could not be simulated, 2 bad usage or input.\n";
    return h;
}

void writeComparisonJson(JsonWriter& w, const FlightComparison& c)
{
    w.field("measured_apogee_m", c.measuredApogee_m);
    w.field("simulated_apogee_m", c.simulatedApogee_m);
    w.field("apogee_error_pct", c.apogeeError_pct);
    w.field("measured_time_to_apogee_s", c.measuredTimeToApogee_s);
    w.field("simulated_time_to_apogee_s", c.simulatedTimeToApogee_s);
    w.field("time_to_apogee_error_s", c.timeToApogeeError_s);
    w.field("measured_max_velocity_mps", c.measuredMaxVelocity_mps);
    w.field("simulated_max_velocity_mps", c.simulatedMaxVelocity_mps);
    w.field("measured_velocity_source", c.measuredVelocitySource);
    w.field("ascent_rms_m", c.ascentRms_m);
    w.field("ascent_rms_pct_of_apogee", 100 * c.ascentRms_m / c.measuredApogee_m);
    w.field("ascent_samples", c.ascentSamples);
    w.objectArray("descent_rates", c.descentRates, [&](const DescentRateComparison& d) {
        w.field("device", d.device);
        w.field("measured_mps", d.measured_mps);
        w.field("simulated_mps", d.simulated_mps);
    });
}

int runCompare(const std::vector<std::string>& argv, std::ostream& out, std::ostream& err)
{
    std::set<std::string> values = flightValueOptions();
    const Args args(argv, values, {"json", "help"});
    if (args.flag("help")) {
        out << help();
        return Ok;
    }
    const Design design = loadDesignWithOverrides(args, err, 1);
    const FlightLog log = readFlightLog(args.positional()[1]);
    const FlightResult result = flyForComparison(design);
    if (!result.ok()) {
        err << "error: the flight could not be simulated: " << result.failureMessage << "\n";
        return FlightFailed;
    }
    const FlightComparison c = compareFlight(log, result);
    std::vector<std::string> notes = log.notes;
    notes.insert(notes.end(), c.notes.begin(), c.notes.end());

    if (args.flag("json")) {
        JsonWriter w(out);
        w.beginObject();
        writeComparisonJson(w, c);
        w.field("notes", notes);
        w.endObject();
        out << "\n";
        return Ok;
    }
    char line[200];
    out << "Design: " << args.positional()[0] << "\nLog:    " << log.path << "\n\n";
    out << "                          measured   simulated  difference\n";
    std::snprintf(line, sizeof line, "  Apogee (m)            %10.1f  %10.1f  %+9.2f %%\n", c.measuredApogee_m,
                  c.simulatedApogee_m, c.apogeeError_pct);
    out << line;
    std::snprintf(line, sizeof line, "  Time to apogee (s)    %10.2f  %10.2f  %+9.2f s\n", c.measuredTimeToApogee_s,
                  c.simulatedTimeToApogee_s, c.timeToApogeeError_s);
    out << line;
    std::snprintf(line, sizeof line, "  Max. velocity (m/s)   %10.1f  %10.1f  %+9.1f m/s\n", c.measuredMaxVelocity_mps,
                  c.simulatedMaxVelocity_mps, c.simulatedMaxVelocity_mps - c.measuredMaxVelocity_mps);
    out << line;
    for (const DescentRateComparison& d : c.descentRates) {
        std::snprintf(line, sizeof line, "  Descent, %-12.12s %10.1f  %10.1f  (m/s)\n", d.device.c_str(), d.measured_mps,
                      d.simulated_mps);
        out << line;
    }
    std::snprintf(line, sizeof line, "\n  Ascent RMS altitude difference: %.1f m (%.2f %% of the measured apogee, %d samples)\n",
                  c.ascentRms_m, 100 * c.ascentRms_m / c.measuredApogee_m, c.ascentSamples);
    out << line << "  Measured velocity: " << c.measuredVelocitySource << "\n\nNotes:\n";
    for (const std::string& n : notes)
        out << "  - " << n << "\n";
    return Ok;
}

} // namespace

LOFT_REGISTER_COMMAND("compare", "a design's flight beside a measured flight log", runCompare);

} // namespace loft::cli
