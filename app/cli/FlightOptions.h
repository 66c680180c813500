#pragma once
// The design-loading and launch-override options shared by `simulate` and `montecarlo`:
// DESIGN [--motor MFR:DESIGNATION|FILE] [--rail-length M] [--rail-angle DEG]
// [--rail-azimuth DEG] [--wind SPEED@FROM_DEG] [--site-elevation M] [--weather FILE] [--time T]
// [--rtol X] [--sim N|NAME] [--config NAME]
#include "Args.h"
#include "model/Design.h"
#include "sim/FlightSetup.h"
#include "util/InputError.h"

#include <iosfwd>
#include <set>
#include <string>
#include <vector>

namespace loft::cli {

// Option names (taking a value) that loadDesignWithOverrides understands.
const std::set<std::string>& flightValueOptions();
// Help text lines for those options.
const std::string& flightOptionsHelp();

// The help of `--axial-thrust` (simulate, ork-compare: withAxialThrust), one line per entry,
// without the option's name.
const std::vector<std::string>& axialThrustHelp();

// Opens the design named by the first positional argument and applies the overrides; exactly
// `filesAfterDesign` more positional arguments must follow it (compare's LOG).
// Warnings go to `err`. Throws UsageError / InputError.
Design loadDesignWithOverrides(const Args& args, std::ostream& err, size_t filesAfterDesign = 0);

// makeFlightSetup(design) with its warnings written to `err`, one "warning: ..." line each.
FlightSetup makeFlightSetupReporting(const Design& design, std::ostream& err);

} // namespace loft::cli
