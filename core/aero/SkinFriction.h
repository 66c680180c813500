#pragma once
// Skin friction coefficient C_f (drag over wetted area) of a surface of roughness height Rs on a
// rocket of length L, from the Reynolds number on that length and the Mach number.
//
// Branches (Barrowman 1967 pp. 43-47 as summarised in the BIRD thesis eq. 28, corrected by
// seed-errata "Eq. 28" and item 10; roughness limit from OpenRocket techdoc 3.4.2):
//   Re < 1e4                    evaluated at Re = 1e4 (techdoc 3.4.2: the fits end there)
//   Re < Rc = 5e5               laminar        1.328 / sqrt(Re)
//   Re >= Rc                    transitional   0.074 / Re^0.2 - (Rc/Re)(0.074/Rc^0.2 - 1.328/sqrt(Rc))
//                               (the bracket is evaluated at the critical Rc, not at Re: errata 10;
//                                it tends to the fully turbulent 0.074/Re^0.2 as Re grows)
//   Re >= Rcrit(Rs/L)           rough limit    0.032 (Rs/L)^0.2, with Rcrit = 51 (Rs/L)^-1.039 (eq. 3.79-3.80)
// Compressibility (techdoc eq. 3.82-3.84): subsonic x (1 - 0.1 M^2); supersonic smooth
// / (1 + 0.15 M^2)^0.58, rough / (1 + 0.18 M^2), the rough value never below the smooth one.
//
// Two joins are smoothed so that drag is continuous in speed (an ODE with error control steps
// badly over jumps): the step up to the rough limit is spread over Rcrit/2 .. Rcrit (smoothstep in
// ln Re), and the sub/supersonic compressibility factors are blended over M 0.9 .. 1.1. Away from
// those bands every value is the published formula exactly.
// Inputs are clamped: Re < 0 or NaN -> 1e4, M < 0 -> 0, Rs/L <= 0 -> no rough limit.

#include <limits>

namespace loft::friction {

constexpr double kLaminarTransitionRe = 5e5;  // Rc, Barrowman's critical Reynolds number
constexpr double kMinimumRe = 1e4;  // below it C_f is held at its value there (techdoc 3.4.1, after eq. 3.80)

double laminar(double re);                           // 1.328 / sqrt(Re)
double transitional(double re);                      // with Rc = 5e5
double roughCriticalRe(double roughnessRatio);       // 51 (Rs/L)^-1.039; +inf for Rs/L <= 0
double roughLimit(double roughnessRatio);            // 0.032 (Rs/L)^0.2; 0 for Rs/L <= 0
double smoothIncompressible(double re);              // laminar / transitional branches
// The same two with ln Re given (lnRe = ln(re), of the re passed; the hot path takes it once for
// the turbulent Re^0.2 and the roughness blend).
double transitional(double re, double lnRe);
double smoothIncompressible(double re, double lnRe);
double smoothCompressibility(double mach);           // factor on the smooth (turbulent) value
double roughCompressibility(double mach);            // factor on the rough-limited value

// The full coefficient. `roughnessRatio` = Rs / L.
double coefficient(double re, double mach, double roughnessRatio);

// The rough-limit constants of one surface, computed once per surface.
struct RoughSurface {
    double cf = 0;          // roughLimit(Rs/L)
    double criticalRe = std::numeric_limits<double>::infinity();    // roughCriticalRe(Rs/L)
    double lnBlendStart = std::numeric_limits<double>::infinity();  // ln(criticalRe / 2): the blend's start
};
RoughSurface roughSurface(double roughnessRatio);

// The same with the Mach factors, the rough constants and ln Re (lnRe = ln(re)) already known
// (hot path): no logarithm of its own.
double coefficientFast(double smoothCfAtRe, double re, double lnRe, double smoothFactor,
                       double roughFactor, const RoughSurface& rough);

} // namespace loft::friction
