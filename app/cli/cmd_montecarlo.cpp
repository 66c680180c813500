// loft-cli montecarlo: a Monte Carlo dispersion analysis of one design (core/montecarlo),
// printed as a table or one JSON object, optionally with the per-run samples as CSV and an XML
// report.
#include "Args.h"
#include "CommandRegistry.h"
#include "FlightOptions.h"
#include "MonteCarloPrint.h"
#include "montecarlo/MonteCarlo.h"
#include "report/MonteCarloReportXml.h"
#include "report/SamplesCsv.h"
#include "util/UtcTime.h"

#include <unistd.h>

#include <cstdio>
#include <functional>
#include <ostream>

namespace loft::cli {
namespace {

const char* kHelp =
    "Usage: loft-cli montecarlo DESIGN [options]\n"
    "Flies DESIGN (.loft or .ork) many times, each run with its own draw of every value that\n"
    "carries a sigma and of the design's default dispersions, and prints apogee and landing\n"
    "statistics. The same seed gives the same results for any number of threads.\n"
    "Run i's draws depend only on the seed and i, so shards flown anywhere with\n"
    "--first-run and --samples-csv merge (loft-cli montecarlo-merge) into the one\n"
    "large run (docs/monte-carlo-at-scale.md).\n\n"
    "Options:\n"
    "  --runs N                      number of runs (default: the design's, usually 1000)\n"
    "  --first-run K                 fly runs K .. K+N-1 of the seed's sequence (default 0)\n"
    "  --seed S                      master seed, an integer >= 0 (default: the design's)\n"
    "  --threads T                   worker threads (default 0 = all cores)\n"
    "  --samples-csv FILE            one row per run: inputs, then outputs (units in the\n"
    "                                header), after '#' lines with what a merge needs\n"
    "  --report-xml FILE             XML report (docs/report-format.md)\n"
    "  --time-window START/END       draw each run's launch time uniformly between two UTC\n"
    "                                instants (2023-10-13T10:00:00Z/2023-10-13T16:00:00Z) and fly\n"
    "                                that instant's weather (needs a weather file: the design's\n"
    "                                or --weather); replaces the design's launch window\n"
    "  --json                        print one JSON object instead of a table\n";

int runMonteCarloCommand(const std::vector<std::string>& argv, std::ostream& out, std::ostream& err)
{
    std::set<std::string> values = flightValueOptions();
    values.insert({"runs", "first-run", "seed", "threads", "samples-csv", "report-xml", "time-window"});
    const Args args(argv, values, {"json", "help"});
    if (args.flag("help")) {
        out << kHelp << flightOptionsHelp()
            << "\nExit status: 0 success (failed runs are counted, not fatal), 1 no run could be\n"
               "simulated, 2 bad usage or input.\n";
        return Ok;
    }
    Design design = loadDesignWithOverrides(args, err);
    if (auto v = args.value("time-window")) {
        const auto slash = v->find('/');
        if (slash == std::string::npos)
            throw UsageError("option --time-window: expected START/END in UTC, e.g. "
                             "2023-10-13T10:00:00Z/2023-10-13T16:00:00Z, got '" + *v + "'");
        const double start = parseUtcTime(v->substr(0, slash), "--time-window");
        const double end = parseUtcTime(v->substr(slash + 1), "--time-window");
        if (!(end > start))
            throw UsageError("option --time-window: the end must be after the start");
        if (design.conditions.weatherFile.empty())
            throw UsageError("option --time-window: the design has no weather file (give --weather FILE)");
        design.conditions.launchWindowStart_s = start;
        design.conditions.launchWindowEnd_s = end;
    }
    MonteCarloSettings s = settingsFrom(design.dispersion);
    if (auto v = args.integer("runs")) {
        if (*v < 1)
            throw UsageError("option --runs: must be at least 1");
        s.runs = *v;
    }
    if (auto v = args.integer("first-run")) {
        if (*v < 0)
            throw UsageError("option --first-run: must be an integer >= 0");
        s.firstRun = *v;
    }
    if (auto v = args.integer("seed")) {
        if (*v < 0)
            throw UsageError("option --seed: must be an integer >= 0");
        s.seed = static_cast<uint64_t>(*v);
    }
    if (auto v = args.integer("threads")) {
        if (*v < 0 || *v > 256)
            throw UsageError("option --threads: must be within 0..256 (0 = all cores)");
        s.threads = static_cast<int>(*v);
    }

    // Progress only on a terminal, so that logs and pipes stay clean.
    const bool showProgress = isatty(2) != 0;
    std::function<void(const MonteCarloProgress&)> progress;
    if (showProgress)
        progress = [](const MonteCarloProgress& p) {
            std::fprintf(stderr, "\r  %ld / %ld runs, %.1f s elapsed, %.1f s left   ", p.done, p.total,
                         p.elapsed_s, p.remaining_s);
            std::fflush(stderr);
        };
    const MonteCarloResult r = runMonteCarlo(resolveDesign(design), s, progress);
    if (showProgress)
        std::fprintf(stderr, "\n");
    for (const auto& w : r.warnings)
        err << "warning: " << w.text() << "\n";

    if (auto path = args.value("samples-csv"))
        writeSamplesCsvFile(r, *path, &design);
    if (auto path = args.value("report-xml"))
        writeMonteCarloReportXmlFile(design, r, *path);
    if (args.flag("json"))
        writeMonteCarloJson(out, r);
    else
        printMonteCarloTable(out, r);
    if (r.failures == static_cast<long>(r.runs.size())) {
        err << "loft-cli montecarlo: no run could be simulated";
        if (!r.runs.empty())
            err << ": " << r.runs.front().failureMessage;
        err << "\n";
        return FlightFailed;
    }
    return Ok;
}

} // namespace

LOFT_REGISTER_COMMAND("montecarlo", "Monte Carlo dispersion: apogee statistics and landing ellipses",
                      runMonteCarloCommand);

} // namespace loft::cli
