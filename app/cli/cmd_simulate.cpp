// loft-cli simulate: fly one design and print its summary (table or JSON), optionally the
// time series as CSV.
#include "Args.h"
#include "CommandRegistry.h"
#include "FlightOptions.h"
#include "Json.h"
#include "ResultJson.h"
#include "report/ReportXml.h"
#include "report/TimeSeriesCsv.h"
#include "sim/FlightSimulator.h"

#include <ostream>

namespace loft::cli {
namespace {

const char* kHelp =
    "Usage: loft-cli simulate DESIGN [options]\n"
    "Simulates one flight of DESIGN (.loft or .ork) and prints its summary.\n\n"
    "Options:\n";

int runSimulate(const std::vector<std::string>& argv, std::ostream& out, std::ostream& err)
{
    std::set<std::string> values = flightValueOptions();
    values.insert({"csv", "interval", "report-xml"});
    const Args args(argv, values, {"json", "help", "axial-thrust"});
    if (args.flag("help")) {
        out << kHelp << flightOptionsHelp();
        for (size_t i = 0; i < axialThrustHelp().size(); ++i)
            out << (i == 0 ? "  --axial-thrust                " : "                                ")
                << axialThrustHelp()[i] << "\n";
        out << "  --csv FILE                    write the time series (units in the header)\n"
               "  --interval S                  time-series spacing (default 0.05 s)\n"
               "  --json                        print one JSON object instead of a table\n"
               "  --report-xml FILE             XML report of the flight (docs/report-format.md)\n\n"
               "Exit status: 0 success, 1 the flight could not be simulated, 2 bad usage or input.\n";
        return Ok;
    }
    Design design = loadDesignWithOverrides(args, err);
    if (auto v = args.number("interval")) {
        const std::string why = design.options.props.validate(SimulationOptions::OutputInterval, *v);
        if (!why.empty())
            throw UsageError("option --interval: " + why);
        design.options.props.set(SimulationOptions::OutputInterval, *v);
    }
    FlightSetup setup = makeFlightSetupReporting(design, err);
    if (args.flag("axial-thrust"))
        setup = withAxialThrust(std::move(setup));
    SimulationControl control;
    control.recordSeries = args.has("csv");
    const FlightResult result = simulateFlight(setup, control);
    if (auto xml = args.value("report-xml"))
        writeFlightReportXmlFile(design, setup, result, *xml);

    if (args.flag("json")) {
        JsonWriter w(out);
        w.beginObject();
        w.field("ok", result.ok());
        if (!result.ok()) {
            w.field("failure", failureKey(result.failure));
            w.field("message", result.failureMessage);
        }
        w.field("motor", setup.liftoffMotor().id());
        writeFlightSummaryFields(w, result, setup.liftoffMotor().delays_s);
        w.endObject();
    } else if (result.ok()) {
        out << "Motor: " << setup.liftoffMotor().id() << " (" << setup.liftoffMotor().impulseClass() << ", "
            << setup.liftoffMotor().totalImpulse_ns() << " Ns)\n";
        printFlightSummaryTable(out, result, setup.liftoffMotor().delays_s);
    }
    if (!result.ok()) {
        err << "loft-cli simulate: the flight could not be simulated: " << result.failureMessage << "\n";
        return FlightFailed;
    }
    if (auto csv = args.value("csv"))
        writeTimeSeriesCsvFile(result, *csv);
    return Ok;
}

} // namespace

LOFT_REGISTER_COMMAND("simulate", "simulate one flight of a design", runSimulate);

} // namespace loft::cli
