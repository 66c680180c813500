#include "motor/MotorDetail.h"

#include <algorithm>
#include <cmath>

namespace loft {

namespace {

// Mass of the grains at inner radius r along the burn-back h = h0 - 2 (r - r0).
double massAt(const GrainGeometry& g, double r)
{
    const double h = std::max(0.0, g.height_m - 2 * (r - g.innerRadius_m));
    return g.count * g.density_kgm3 * M_PI * (g.outerRadius_m * g.outerRadius_m - r * r) * h;
}

} // namespace

double GrainGeometry::initialMass_kg() const { return massAt(*this, innerRadius_m); }

GrainGeometry::Burnt GrainGeometry::burntTo(double remaining_kg) const
{
    // The burn ends when the bore reaches the case (r = R) or the ends meet (h = 0).
    const double rEnd = std::min(outerRadius_m, innerRadius_m + 0.5 * height_m);
    const double full = initialMass_kg();
    if (!(remaining_kg < full))
        return {innerRadius_m, height_m};
    if (!(remaining_kg > 0))
        return {rEnd, std::max(0.0, height_m - 2 * (rEnd - innerRadius_m))};
    // massAt decreases strictly in r on [r0, rEnd]: bisection.
    double lo = innerRadius_m, hi = rEnd;
    for (int i = 0; i < 200 && hi - lo > 1e-15 * outerRadius_m; ++i) {
        const double mid = 0.5 * (lo + hi);
        (massAt(*this, mid) > remaining_kg ? lo : hi) = mid;
    }
    const double r = 0.5 * (lo + hi);
    return {r, std::max(0.0, height_m - 2 * (r - innerRadius_m))};
}

void GrainGeometry::inertia(double remaining_kg, double* ixx, double* iyy) const
{
    const Burnt b = burntTo(remaining_kg);
    const double m = count > 0 ? remaining_kg / count : 0.0;  // one grain
    const double rr = outerRadius_m * outerRadius_m + b.innerRadius_m * b.innerRadius_m;
    *ixx = count * 0.5 * m * rr;
    double sumD2 = 0;
    // Grain centres one initial height plus one separation apart, symmetric about the centre.
    const double pitch = height_m + separation_m;
    for (int i = 0; i < count; ++i) {
        const double d = (i - 0.5 * (count - 1)) * pitch;
        sumD2 += d * d;
    }
    *iyy = count * m * (3 * rr + b.height_m * b.height_m) / 12 + m * sumD2;
}

} // namespace loft
