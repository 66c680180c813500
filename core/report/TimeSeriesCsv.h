#pragma once
// Writes a flight's time series as CSV: one header row "key (unit)" per column
// (FlightTimeSeries::columns()), then one row per output time, numbers with 10 significant
// digits. Angles in degrees, everything else SI. A staged flight (FlightResult::branches) has a
// first column "branch" (the branch's name) and every branch's rows, the main branch's first.
#include "sim/FlightResult.h"

#include <ostream>
#include <string>

namespace loft {

void writeTimeSeriesCsv(const FlightResult& result, std::ostream& out);
// Replaces `path` atomically (util/AtomicFile.h); throws InputError naming the file.
void writeTimeSeriesCsvFile(const FlightResult& result, const std::string& path);

} // namespace loft
