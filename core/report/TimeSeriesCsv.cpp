#include "report/TimeSeriesCsv.h"

#include "util/AtomicFile.h"
#include "util/CsvFields.h"
#include "util/InputError.h"

#include <cstdio>
#include <sstream>

namespace loft {

void writeTimeSeriesCsv(const FlightResult& result, std::ostream& out)
{
    // A staged flight leads with a "branch" column and lists the main branch's rows, then each
    // separated branch's.
    const bool staged = !result.branches.empty();
    const auto& cols = FlightTimeSeries::columns();
    if (staged)
        out << "branch,";
    for (size_t i = 0; i < cols.size(); ++i) {
        out << (i ? "," : "") << cols[i].key;
        if (cols[i].unit[0])
            out << " (" << cols[i].unit << ")";
    }
    out << "\n";
    char buf[32];
    const auto rows = [&](const FlightResult& r) {
        for (const auto& row : r.series.rows) {
            if (staged)
                out << quoteCsvField(r.branchName) << ",";
            for (size_t i = 0; i < row.size(); ++i) {
                std::snprintf(buf, sizeof buf, "%.10g", row[i]);
                out << (i ? "," : "") << buf;
            }
            out << "\n";
        }
    };
    rows(result);
    for (const FlightResult& b : result.branches)
        rows(b);
}

void writeTimeSeriesCsvFile(const FlightResult& result, const std::string& path)
{
    std::ostringstream text;
    writeTimeSeriesCsv(result, text);
    writeFileAtomically(path, text.str());
}

} // namespace loft
