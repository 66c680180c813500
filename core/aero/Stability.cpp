#include "aero/Stability.h"

#include <cmath>

namespace loft {

StabilityReport computeStability(const Rocket& rocket, const MassProperties* motor, double mach,
                                 double alpha, double crossFlow)
{
    const RocketGeometry g = buildGeometry(rocket);
    MassProperties m = dryMass(rocket);
    if (motor)
        m += *motor;
    const AeroBuildUp aero(g);

    StabilityReport r;
    r.mass_kg = m.mass_kg;
    r.cg_m = m.cg_m;
    r.length_m = g.length_m;
    r.referenceDiameter_m = g.referenceLength_m();
    r.components = aero.contributions(mach, alpha, crossFlow);
    double cna = 0, mom = 0;
    for (const auto& c : r.components) {
        cna += c.cnAlpha;
        mom += c.cnAlpha * c.cp_m;
    }
    r.cnAlpha = cna;
    // Combined CP by the moment sum (techdoc eq. 3.29); a design with no normal force at all (a bare
    // tube at alpha = 0) has none, and its CP is reported at the middle of the body.
    r.cp_m = std::abs(cna) > 1e-12 ? mom / cna : 0.5 * g.length_m;
    const double dev = r.cp_m - r.cg_m;
    r.margin_cal = r.referenceDiameter_m > 0 ? dev / r.referenceDiameter_m : 0.0;
    r.margin_percent = r.length_m > 0 ? 100.0 * dev / r.length_m : 0.0;
    return r;
}

} // namespace loft
