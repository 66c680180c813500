// loft-cli calibrate: the drag and/or thrust factors that fit a design's simulated ascent to a
// flight log (core/calibration/FlightCalibration.h), each with its 95 % interval, the residual,
// and the calibrated design written with --out.
#include "Args.h"
#include "CommandRegistry.h"
#include "FlightOptions.h"
#include "Json.h"
#include "calibration/FlightCalibration.h"
#include "files/DesignFiles.h"
#include "flightlog/FlightLog.h"

#include <cstdio>
#include <ostream>

namespace loft::cli {
namespace {

const std::string& help()
{
    static const std::string h =
        "Usage: loft-cli calibrate DESIGN LOG [--fit cd_scale|thrust_scale|both] [--out FILE] [--json]\n"
        "                          [flight options]\n"
        "Fits DESIGN's simulated ascent to the altitude of the flight log LOG (least squares,\n"
        "Levenberg-Marquardt) and prints each fitted factor with its 95 % interval and the RMS residual.\n"
        "cd_scale multiplies the design's drag scales (C_D(Mach) table) or its constant C_D;\n"
        "thrust_scale multiplies the motor's thrust multiplier.\n\n"
        "Options:\n"
        "  --fit WHAT                    cd_scale (default), thrust_scale or both\n"
        "  --out FILE                    write the calibrated design (.loft); the files the design names\n"
        "                                by relative paths are named from FILE's folder\n"
        "  --json                        print one JSON object\n"
        + flightOptionsHelp()
        + "\nExit status: 0 success, 1 the flight could not be simulated, 2 bad usage or input.\n";
    return h;
}

CalibrationFit parseFit(const std::string& s)
{
    if (s == "cd_scale")
        return CalibrationFit::CdScale;
    if (s == "thrust_scale")
        return CalibrationFit::ThrustScale;
    if (s == "both")
        return CalibrationFit::Both;
    throw UsageError("option --fit: expected cd_scale, thrust_scale or both, not '" + s + "'");
}

int runCalibrate(const std::vector<std::string>& argv, std::ostream& out, std::ostream& err)
{
    std::set<std::string> values = flightValueOptions();
    values.insert({"fit", "out"});
    const Args args(argv, values, {"json", "help"});
    if (args.flag("help")) {
        out << help();
        return Ok;
    }
    const CalibrationFit fit = parseFit(args.value("fit").value_or("cd_scale"));
    const Design design = loadDesignWithOverrides(args, err, 1);
    const FlightLog log = readFlightLog(args.positional()[1]);
    if (!flyForComparison(design).ok()) {
        err << "error: the design's flight could not be simulated\n";
        return FlightFailed;
    }
    const CalibrationResult r = calibrateToLog(design, log, fit);
    if (const auto path = args.value("out"))
        saveDesign(r.calibrated, *path);  // its relative paths rebased to FILE's folder
    const double apogee = log.altitude_m[log.apogeeIndex()];
    if (args.flag("json")) {
        JsonWriter w(out);
        w.beginObject();
        w.objectArray("factors", r.factors, [&](const FittedFactor& f) {
            w.field("name", f.key);
            w.field("value", f.value);
            w.field("interval_95", std::vector<double>{f.value - f.halfWidth95, f.value + f.halfWidth95});
        });
        w.field("ascent_rms_before_m", r.rmsBefore_m);
        w.field("ascent_rms_m", r.rmsAfter_m);
        w.field("ascent_rms_pct_of_apogee", 100 * r.rmsAfter_m / apogee);
        w.field("samples", r.samples);
        w.field("iterations", r.iterations);
        w.field("converged", r.converged);
        std::vector<std::string> notes = log.notes;
        notes.insert(notes.end(), r.notes.begin(), r.notes.end());
        w.field("notes", notes);
        w.endObject();
        out << "\n";
        return Ok;
    }
    char line[200];
    out << "Design: " << args.positional()[0] << "\nLog:    " << log.path << "\n\n";
    for (const FittedFactor& f : r.factors) {
        std::snprintf(line, sizeof line, "  %-13s %.4f  (95 %% interval %.4f .. %.4f)\n", f.key.c_str(), f.value,
                      f.value - f.halfWidth95, f.value + f.halfWidth95);
        out << line;
    }
    std::snprintf(line, sizeof line,
                  "\n  Ascent RMS altitude difference: %.1f m before, %.1f m after (%.2f %% of the apogee), "
                  "%d samples, %d iterations%s\n",
                  r.rmsBefore_m, r.rmsAfter_m, 100 * r.rmsAfter_m / apogee, r.samples, r.iterations,
                  r.converged ? "" : " (not converged)");
    out << line;
    for (const std::string& n : r.notes)
        out << "  - " << n << "\n";
    if (const auto path = args.value("out"))
        out << "  Calibrated design written to " << *path << "\n";
    return Ok;
}

} // namespace

LOFT_REGISTER_COMMAND("calibrate", "fit a design's drag or thrust scale to a flight log", runCalibrate);

} // namespace loft::cli
