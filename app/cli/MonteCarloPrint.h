#pragma once
// How loft-cli prints a Monte Carlo result (montecarlo and montecarlo-merge print the same):
// one JSON object (docs/report-format.md, "loft-cli montecarlo --json") or a table.
#include "montecarlo/MonteCarlo.h"

#include <iosfwd>

namespace loft::cli {

void writeMonteCarloJson(std::ostream& out, const MonteCarloResult& r);
void printMonteCarloTable(std::ostream& out, const MonteCarloResult& r);

} // namespace loft::cli
