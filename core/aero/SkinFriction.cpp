#include "aero/SkinFriction.h"

#include "aero/AeroMath.h"

#include <cmath>
#include <limits>

namespace loft::friction {

double laminar(double re)
{
    return 1.328 / std::sqrt(re);  // Blasius flat plate
}

double transitional(double re) { return transitional(re, std::log(re)); }

double transitional(double re, double lnRe)
{
    // Prandtl-Schlichting form: turbulent 1/5-power law minus the laminar run up to Rc. The
    // constant is evaluated at the critical Reynolds number (seed-errata 10: BIRD used Re).
    static const double rc = kLaminarTransitionRe;
    static const double atRc = 0.074 / std::pow(rc, 0.2) - 1.328 / std::sqrt(rc);
    // Re^0.2 as exp(0.2 ln Re): the same to a few ulps at a third of pow's cost (hot path).
    return 0.074 / std::exp(0.2 * lnRe) - (rc / re) * atRc;
}

double roughCriticalRe(double ratio)
{
    if (!(ratio > 0))
        return std::numeric_limits<double>::infinity();
    return 51.0 * std::pow(ratio, -1.039);  // techdoc eq. 3.79
}

double roughLimit(double ratio)
{
    if (!(ratio > 0))
        return 0.0;
    return 0.032 * std::pow(ratio, 0.2);  // techdoc eq. 3.80
}

double smoothIncompressible(double re)
{
    // ln Re only where the transitional branch reads it (a NaN Re goes to the laminar value).
    return smoothIncompressible(re, re >= kLaminarTransitionRe ? std::log(re) : 0.0);
}

double smoothIncompressible(double re, double lnRe)
{
    if (!(re >= kMinimumRe))
        re = kMinimumRe;  // techdoc 3.4.2: below Re 1e4 use the value at 1e4
    return re < kLaminarTransitionRe ? laminar(re) : transitional(re, lnRe);
}

double smoothCompressibility(double mach)
{
    mach = std::max(0.0, mach);
    const double m2 = mach * mach;
    const double sub = 1.0 - 0.1 * m2;                   // eq. 3.82
    const double sup = std::pow(1.0 + 0.15 * m2, -0.58); // eq. 3.83
    return aeromath::blend(mach, 0.9, 1.1, sub, sup);
}

double roughCompressibility(double mach)
{
    mach = std::max(0.0, mach);
    const double m2 = mach * mach;
    const double sub = 1.0 - 0.1 * m2;      // eq. 3.82
    const double sup = 1.0 / (1.0 + 0.18 * m2);  // eq. 3.84
    return aeromath::blend(mach, 0.9, 1.1, sub, sup);
}

RoughSurface roughSurface(double ratio)
{
    RoughSurface r;
    r.cf = roughLimit(ratio);
    r.criticalRe = roughCriticalRe(ratio);
    r.lnBlendStart = std::log(0.5 * r.criticalRe);  // +inf without a rough limit
    return r;
}

double coefficientFast(double smoothCf, double re, double lnRe, double fs, double fr,
                       const RoughSurface& rough)
{
    const double smooth = smoothCf * fs;
    if (!(rough.cf > 0) || !(re > 0.5 * rough.criticalRe))
        return smooth;
    // Above Rcrit the roughness elements stick out of the laminar sublayer and C_f no longer
    // depends on Re; the compressible rough value is not used below the smooth one (techdoc 3.4.2).
    // The blend's weight is smoothstep in log2(Re / (Rcrit / 2)), from the logarithms at hand.
    constexpr double kInvLn2 = 1.4426950408889634;  // 1 / ln 2
    const double roughCf = std::max(rough.cf * fr, smooth);
    const double w = aeromath::smoothstep((lnRe - rough.lnBlendStart) * kInvLn2);
    return smooth + w * (roughCf - smooth);
}

double coefficient(double re, double mach, double ratio)
{
    if (!(re >= kMinimumRe))
        re = kMinimumRe;
    const double lnRe = std::log(re);
    return coefficientFast(smoothIncompressible(re, lnRe), re, lnRe, smoothCompressibility(mach),
                           roughCompressibility(mach), roughSurface(ratio));
}

} // namespace loft::friction
