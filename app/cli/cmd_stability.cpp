// loft-cli stability: mass, CG, CP, CN-alpha and static margin of a design, per component.
#include "Args.h"

#include "util/Angles.h"
#include "CommandRegistry.h"
#include "FlightOptions.h"
#include "Json.h"
#include "aero/Stability.h"
#include "model/MotorConfigurations.h"
#include "sim/FlightSetup.h"
#include "sim/MotorSetup.h"

#include <cmath>
#include <cstdio>
#include <optional>
#include <ostream>

namespace loft::cli {
namespace {

int runStability(const std::vector<std::string>& argv, std::ostream& out, std::ostream& err)
{
    std::set<std::string> values = flightValueOptions();
    values.insert({"mach", "aoa", "cross-flow"});
    const Args args(argv, values, {"json", "help"});
    if (args.flag("help")) {
        out << "Usage: loft-cli stability DESIGN [--mach M] [--aoa DEG] [--cross-flow DEG] [--motor ...]\n"
               "                           [--sim N|NAME] [--config NAME] [--json]\n"
               "Static stability with the motor loaded (at ignition): mass, CG, CP, CN-alpha,\n"
               "margin in calibers and in % of length, with each component's contribution, of the\n"
               "rocket the simulation's motor configuration flies (printed; none: as built).\n"
               "  --sim N|NAME  which of the design's simulations (default: the active one)\n"
               "  --config NAME fly the design's motor configuration NAME instead of the simulation's\n"
               "  --mach M      Mach number (default 0.3)\n"
               "  --aoa DEG     angle of attack (default 0)\n"
               "  --cross-flow DEG  direction of the cross flow about the axis, measured as a fin\n"
               "                set's rotation: sets of 1 or 2 fins take it (techdoc eq. 3.52);\n"
               "                without it, their average over the roll angle\n"
               "  --json        print one JSON object\n";
        return Ok;
    }
    const Design chosen = loadDesignWithOverrides(args, err);
    // The rocket the configuration flies: its switched-off stages gone, its mounts' motors in
    // place (resolveDesign below applies it again to the copy it is given: a no-op).
    const Design design = configuredDesign(chosen);
    const double mach = args.number("mach").value_or(0.3);
    const double aoa = args.number("aoa").value_or(0.0);
    if (mach < 0 || mach > 10)
        throw UsageError("option --mach: must be between 0 and 10");
    if (aoa < 0 || aoa > 90)
        throw UsageError("option --aoa: must be between 0 and 90 degrees");
    const std::optional<double> crossFlow = args.number("cross-flow");
    if (crossFlow && !(std::abs(*crossFlow) <= 360))
        throw UsageError("option --cross-flow: must be between -360 and 360 degrees");
    MassProperties motorMass;
    const MassProperties* motorPtr = nullptr;
    std::string motorId;
    if (!design.motorRef.empty()) {
        const FlightSetup setup = makeFlightSetup(resolveDesign(design));
        motorMass = setup.loadedMotorMass();
        motorPtr = &motorMass;
        motorId = setup.liftoffMotor().id();
    }
    StabilityReport s;
    try {
        s = computeStability(*design.rocket, motorPtr, mach, degToRad(aoa),
                             crossFlow ? degToRad(*crossFlow) : AeroBuildUp::kRollAveraged);
    } catch (const InputError& e) {
        throw e.inFile(design.sourcePath);  // the geometry's checks know only values
    }
    if (args.flag("json")) {
        JsonWriter w(out);
        w.beginObject();
        w.field("motor", motorId);
        w.field("configuration", chosen.configuration);
        w.field("mach", mach);
        w.field("aoa_deg", aoa);
        w.field("mass_kg", s.mass_kg);
        w.field("cg_m", s.cg_m);
        w.field("cp_m", s.cp_m);
        w.field("cn_alpha", s.cnAlpha);
        w.field("margin_cal", s.margin_cal);
        w.field("margin_percent", s.margin_percent);
        w.field("length_m", s.length_m);
        w.field("reference_diameter_m", s.referenceDiameter_m);
        w.key("components").beginArray();
        for (const auto& c : s.components) {
            w.beginObject();
            w.field("name", c.name);
            w.field("cn_alpha", c.cnAlpha);
            w.field("cp_m", c.cp_m);
            w.endObject();
        }
        w.endArray();
        w.endObject();
        return Ok;
    }
    char line[160];
    out << "Stability at Mach " << mach << ", angle of attack " << aoa << " deg"
        << (motorId.empty() ? " (no motor)" : " with " + motorId) << "\n"
        << "  Configuration: "
        << (chosen.configuration.empty() ? std::string("as built") : "'" + chosen.configuration + "'")
        << "\n";
    std::snprintf(line, sizeof line,
                  "  Mass %.3f kg   CG %.1f mm   CP %.1f mm   CN-alpha %.3f /rad\n"
                  "  Margin %.2f cal (%.1f %% of length %.1f mm, diameter %.1f mm)\n",
                  s.mass_kg, s.cg_m * 1000, s.cp_m * 1000, s.cnAlpha, s.margin_cal,
                  s.margin_percent, s.length_m * 1000, s.referenceDiameter_m * 1000);
    out << line << "\n  Component                      CN-alpha    CP (mm)\n";
    for (const auto& c : s.components) {
        std::snprintf(line, sizeof line, "  %-28s %10.4f %10.1f\n", c.name.c_str(), c.cnAlpha, c.cp_m * 1000);
        out << line;
    }
    if (s.margin_cal < 1.0)
        out << "\n  Warning: margin below 1 caliber.\n";
    return Ok;
}

} // namespace

LOFT_REGISTER_COMMAND("stability", "static stability margin and per-component CP", runStability);

} // namespace loft::cli
