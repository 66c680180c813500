#pragma once
// The angle in [0, pi] of a direction given by its cosine c and its sine s >= 0 (for the angle of
// attack: c = v.x / |v|, s = |v_perp| / |v|), without the libm call where the angle is small.
//
// Why: the 6-DOF right-hand side needs the angle of attack itself (the fins' stall limit, the
// axial drag factor, the tumble check), and std::acos took about 80 instructions of every
// evaluation (issue 16, docs/performance.md). In flight the angle is nearly always small, where
// asin(s) is also better conditioned than acos(c) (acos loses half the digits as c -> 1).
//
// Contract: for 0 <= s < kSeriesLimit the result is asin(s) (or pi - asin(s) when c < 0) from
// its Maclaurin series, asin x = sum_n (2n)! / (4^n (n!)^2 (2n + 1)) x^(2n+1) (Abramowitz &
// Stegun 4.4.40), with 12 terms: the first term left out is below 0.0065 x^24 < 2.4e-17 x at
// x < 1/4, under a quarter of the last bit, so the result is asin(s) to rounding (a few ulp;
// tests/core/util/test_angle_from_cos_sin.cpp). Otherwise (larger angles, s not in [0, 1], NaN)
// it is std::acos(c), exactly as before.
#include <array>
#include <cmath>
#include <cstddef>

namespace loft {

namespace detail {
constexpr std::size_t kAsinTerms = 12;
// c_n = (2n)! / (4^n (n!)^2 (2n + 1)), from c_0 = 1 and the ratio of successive binomial terms
// (2n - 1) / (2n) of (2n)! / (4^n (n!)^2).
constexpr std::array<double, kAsinTerms> asinSeriesCoefficients()
{
    std::array<double, kAsinTerms> c{};
    double central = 1;  // (2n)! / (4^n (n!)^2)
    for (std::size_t n = 0; n < kAsinTerms; ++n) {
        if (n > 0)
            central *= static_cast<double>(2 * n - 1) / static_cast<double>(2 * n);
        c[n] = central / static_cast<double>(2 * n + 1);
    }
    return c;
}
inline constexpr std::array<double, kAsinTerms> kAsinSeries = asinSeriesCoefficients();
} // namespace detail

// Below this sine the series is used (about 14.5 degrees).
constexpr double kAngleSeriesLimit = 0.25;

// asin(x) for 0 <= x < kAngleSeriesLimit, by the series above (Horner in x^2).
inline double asinSmall(double x)
{
    const double x2 = x * x;
    double sum = detail::kAsinSeries[detail::kAsinTerms - 1];
    for (std::size_t n = detail::kAsinTerms - 1; n-- > 0;)
        sum = detail::kAsinSeries[n] + x2 * sum;
    return x * sum;
}

inline double angleFromCosSin(double c, double s)
{
    if (s >= 0 && s < kAngleSeriesLimit) {
        const double a = asinSmall(s);
        return c >= 0 ? a : M_PI - a;
    }
    return std::acos(c);
}

} // namespace loft
