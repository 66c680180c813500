#pragma once
// Static stability of a design for `loft-cli stability` and the UI's live stability panel:
// mass and CG (dry mass plus an optional motor), CP and CN_alpha from the aerodynamic build-up
// at the given Mach and angle of attack, and the margin. Fast (well under 2 ms for ordinary
// designs): it builds the Mach-independent build-up only, no drag tables.
// Throws InputError (from buildGeometry) for a design without a usable body.
#include "aero/AeroBuildUp.h"
#include "model/Assembly.h"
#include "model/MassProperties.h"
#include "model/Rocket.h"

#include <vector>

namespace loft {

struct StabilityReport {
    double mass_kg = 0;
    double cg_m = 0;               // from the nose tip
    double cp_m = 0;               // from the nose tip
    double cnAlpha = 0;            // C_N / alpha at this alpha (slope at alpha = 0), per rad
    double margin_cal = 0;         // (cp - cg) / reference diameter
    double margin_percent = 0;     // 100 (cp - cg) / length
    double length_m = 0;
    double referenceDiameter_m = 0;
    std::vector<ComponentAero> components;  // per body segment and fin set
};

// motorAboutTip: the motor's mass properties with cg_m from the nose tip (nullptr = no motor).
// crossFlowAngle_rad: the direction of the cross flow about the axis, for sets of 1 or 2 fins
// (AeroBuildUp::contributions); NaN, the default, takes their roll-angle average.
StabilityReport computeStability(const Rocket& rocket, const MassProperties* motorAboutTip,
                                 double mach, double alpha_rad,
                                 double crossFlowAngle_rad = AeroBuildUp::kRollAveraged);

} // namespace loft
