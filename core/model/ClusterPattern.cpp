#include "model/ClusterPattern.h"

#include <algorithm>
#include <cmath>

namespace loft {

std::vector<LateralOffset> clusterOffsets(int count, ClusterArrangement arrangement, double tubeOuterRadius_m,
                                          double scale, double rotation_rad)
{
    const int n = std::max(1, count);
    if (n == 1)
        return {LateralOffset{}};
    const double spacing = 2 * tubeOuterRadius_m * scale;  // centre to centre of neighbours
    std::vector<LateralOffset> out;
    for (int k = 0; k < n; ++k) {
        double u = 0, angle = rotation_rad;  // a row's copies lie along the turned y axis
        if (arrangement == ClusterArrangement::Row) {
            u = (k - 0.5 * (n - 1)) * spacing;
        } else {
            // Neighbours on a circle of radius R are 2 R sin(pi / N) apart.
            u = spacing / (2 * std::sin(M_PI / n));
            angle += 2 * M_PI * k / n;
        }
        out.push_back(offsetAt(u, angle));
    }
    return out;
}

LateralOffset offsetAt(double r, double angle)
{
    LateralOffset o{r * std::cos(angle), r * std::sin(angle)};
    const double tiny = 1e-12 * std::abs(r);
    if (std::abs(o.y_m) < tiny)
        o.y_m = 0;
    if (std::abs(o.z_m) < tiny)
        o.z_m = 0;
    return o;
}

LateralOffset offsetSum(const std::vector<LateralOffset>& at)
{
    LateralOffset sum;
    double reach = 0;
    for (const LateralOffset& o : at) {
        sum.y_m += o.y_m;
        sum.z_m += o.z_m;
        reach += std::hypot(o.y_m, o.z_m);
    }
    if (std::hypot(sum.y_m, sum.z_m) <= 1e-12 * reach)
        return {};
    return sum;
}

MassProperties copiesAt(const MassProperties& one, const std::vector<LateralOffset>& at)
{
    if (at.empty())
        return one;
    MassProperties out{0, one.cg_m, 0, 0};
    for (const LateralOffset& o : at) {
        const double r2 = o.y_m * o.y_m + o.z_m * o.z_m;
        out.mass_kg += one.mass_kg;
        out.ixx_kgm2 += one.ixx_kgm2 + one.mass_kg * r2;
        out.iyy_kgm2 += one.iyy_kgm2 + 0.5 * one.mass_kg * r2;
    }
    return out;
}

} // namespace loft
