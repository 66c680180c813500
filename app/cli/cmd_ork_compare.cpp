// loft-cli ork-compare: flies every simulation stored in an OpenRocket design and lists Loft's
// results beside the ones OpenRocket stored (<flightdata>), with the relative differences.
#include "Args.h"
#include "CommandRegistry.h"
#include "FlightOptions.h"
#include "Json.h"
#include "ork/OrkFile.h"
#include "sim/FlightSimulator.h"
#include "sim/FlightSummaryFields.h"

#include <cmath>
#include <cstdio>
#include <optional>
#include <ostream>
#include <set>

namespace loft::cli {
namespace {

const char* kHelp =
    "Usage: loft-cli ork-compare FILE.ork [--sim N|NAME] [--axial-thrust] [--json]\n"
    "Flies each simulation stored in an OpenRocket design with its motor configuration and\n"
    "launch conditions, and compares Loft with the results OpenRocket stored: apogee, max\n"
    "velocity, max acceleration, time to apogee, flight time, ground hit velocity and rail\n"
    "exit velocity, each with the relative difference (Loft - OpenRocket) / OpenRocket.\n\n"
    "Options:\n"
    "  --sim N|NAME   compare only this stored simulation (1-based number or name)\n"
    "  --json         print one JSON object instead of tables\n";
const char* kHelpNotes =
    "\n"
    "Flights Loft cannot model exactly (staging, pods, tube fins, simulation extensions) are\n"
    "flown as far as possible and marked. Outdated stored results are marked too.\n"
    "Exit status: 0 success, 2 bad usage or input (a flight that fails is reported, not fatal).\n";

struct Metric {
    const char* key;
    const char* label;
    const char* unit;
    double openRocket;
    double loft;
    double relDiff() const
    {
        return std::isfinite(openRocket) && std::isfinite(loft) && openRocket != 0
                   ? (loft - openRocket) / std::abs(openRocket)
                   : NAN;
    }
};

struct Row {
    OrkStoredSimulation stored;
    std::vector<std::string> notModelled;
    bool singleStage = true;
    bool flown = false;
    std::string motor;
    FlightResult result;
    std::string error;
    std::vector<Metric> metrics;
};

std::vector<Metric> metricsOf(const OrkStoredSimulation& s, const FlightResult& r, bool flown)
{
    // Name, label and unit from the flight summary's list; OpenRocket's stored value beside ours.
    const auto metric = [&](const char* key, double stored) {
        const FlightSummaryField& f = flightSummaryField(key);
        const std::optional<double> loft = flown ? f.value(r, {}) : std::nullopt;
        return Metric{f.key, f.label, f.unit, stored, loft ? *loft : NAN};
    };
    return {
        metric("apogee_m", s.maxAltitude_m),
        metric("max_velocity_mps", s.maxVelocity_mps),
        metric("max_acceleration_mps2", s.maxAcceleration_mps2),
        metric("time_to_apogee_s", s.timeToApogee_s),
        metric("flight_time_s", s.flightTime_s),
        metric("ground_hit_velocity_mps", s.groundHitVelocity_mps),
        metric("rail_exit_velocity_mps", s.launchRodVelocity_mps),
    };
}

Row flyOne(const std::string& path, int number, bool axialThrust, std::set<std::string>& seenWarnings,
          std::ostream& err)
{
    Row row;
    Warnings warnings;
    OrkFlight f = readOrkFlight(path, std::to_string(number), &warnings);
    row.stored = f.stored;
    row.notModelled = f.notModelled;
    row.singleStage = f.singleStage();
    try {
        // The bottom stage may light nothing and a stage above it light at launch
        // (03.Three-stage.ork): the stages' own motors fly it; simulateFlight reports a flight
        // in which nothing lights at launch.
        FlightSetup setup =
            makeFlightSetup(resolveDesign(f.design, f.motor ? &*f.motor : nullptr, &warnings), {}, &warnings);
        if (axialThrust)
            setup = withAxialThrust(std::move(setup));
        row.motor = f.motor ? f.motor->id() : setup.liftoffMotor().id();
        row.result = simulateFlight(setup);
        row.flown = row.result.ok();
        if (!row.flown)
            row.error = row.result.failureMessage;
    } catch (const InputError& e) {
        row.error = e.what();
    }
    for (const Warning& w : warnings)
        if (seenWarnings.insert(w.text()).second)
            err << "warning: " << w.text() << "\n";
    row.metrics = metricsOf(row.stored, row.result, row.flown);
    return row;
}

void writeJson(std::ostream& out, const std::string& path, const std::vector<Row>& rows)
{
    JsonWriter w(out);
    w.beginObject();
    w.field("file", path);
    w.key("simulations").beginArray();
    for (const Row& r : rows) {
        w.beginObject();
        w.field("number", r.stored.number);
        w.field("name", r.stored.name);
        w.field("status", r.stored.status);
        w.field("outdated", r.stored.outdated);
        w.field("openrocket_motors", r.stored.motorSummary);
        w.field("loft_motor", r.motor);
        w.field("single_stage", r.singleStage);
        w.field("fully_modelled", r.notModelled.empty());
        w.key("not_modelled").beginArray();
        for (const std::string& n : r.notModelled)
            w.value(n);
        w.endArray();
        w.field("ok", r.flown);
        if (!r.flown)
            w.field("failure", r.error);
        w.key("branch_failures").beginArray();
        for (const std::string& m : branchFailureMessages(r.result))
            w.value(m);
        w.endArray();
        w.key("metrics").beginObject();
        for (const Metric& m : r.metrics) {
            w.key(m.key).beginObject();
            w.field("openrocket", m.openRocket);
            w.field("loft", m.loft);
            w.field("rel_diff", m.relDiff());
            w.endObject();
        }
        w.endObject();
        w.endObject();
    }
    w.endArray();
    w.endObject();
    out << "\n";
}

void writeTables(std::ostream& out, const std::string& path, const std::vector<Row>& rows)
{
    out << "OpenRocket design: " << path << "\n";
    char line[200];
    for (const Row& r : rows) {
        out << "\nSimulation " << r.stored.number << ": " << r.stored.name << " [" << r.stored.status << "]"
            << (r.stored.outdated ? " (stored results outdated)" : "") << "\n";
        out << "  motors: " << (r.stored.motorSummary.empty() ? "(none)" : r.stored.motorSummary);
        if (!r.motor.empty())
            out << "  ->  Loft: " << r.motor;
        out << "\n";
        for (const std::string& n : r.notModelled)
            out << "  not modelled: " << n << "\n";
        if (!r.flown)
            out << "  Loft could not fly it: " << r.error << "\n";
        for (const std::string& m : branchFailureMessages(r.result))
            out << "  warning: " << m << "\n";
        std::snprintf(line, sizeof line, "  %-30s %12s %12s %9s\n", "", "OpenRocket", "Loft", "diff");
        out << line;
        for (const Metric& m : r.metrics) {
            char a[32], b[32], d[32];
            std::snprintf(a, sizeof a, std::isfinite(m.openRocket) ? "%.3f" : "-", m.openRocket);
            std::snprintf(b, sizeof b, std::isfinite(m.loft) ? "%.3f" : "-", m.loft);
            std::snprintf(d, sizeof d, std::isfinite(m.relDiff()) ? "%+.1f %%" : "-", 100 * m.relDiff());
            const std::string label = std::string(m.label) + " (" + m.unit + ")";
            std::snprintf(line, sizeof line, "  %-30s %12s %12s %9s\n", label.c_str(), a, b, d);
            out << line;
        }
    }
}

int runOrkCompare(const std::vector<std::string>& argv, std::ostream& out, std::ostream& err)
{
    const Args args(argv, {"sim"}, {"json", "help", "axial-thrust"});
    if (args.flag("help")) {
        out << kHelp;
        for (size_t i = 0; i < axialThrustHelp().size(); ++i)
            out << (i == 0 ? "  --axial-thrust " : "                 ") << axialThrustHelp()[i] << "\n";
        out << kHelpNotes;
        return Ok;
    }
    if (args.positional().size() != 1)
        throw UsageError("expected exactly one FILE.ork");
    const std::string path = args.positional()[0];
    std::vector<OrkStoredSimulation> sims = listOrkSimulations(path, nullptr);
    if (sims.empty())
        throw InputError({path, 0, "simulations"}, "the file stores no simulation to compare with");
    std::vector<int> numbers;
    if (auto which = args.value("sim")) {
        Warnings ignored;
        numbers.push_back(readOrkFlight(path, *which, &ignored).stored.number);
    } else {
        for (const OrkStoredSimulation& s : sims)
            numbers.push_back(s.number);
    }
    std::set<std::string> seen;
    std::vector<Row> rows;
    for (int n : numbers)
        rows.push_back(flyOne(path, n, args.flag("axial-thrust"), seen, err));
    if (args.flag("json"))
        writeJson(out, path, rows);
    else
        writeTables(out, path, rows);
    return Ok;
}

} // namespace

LOFT_REGISTER_COMMAND("ork-compare", "fly an OpenRocket design's stored simulations and compare", runOrkCompare);

} // namespace loft::cli
