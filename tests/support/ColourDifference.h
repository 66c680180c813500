#pragma once
// CIE 1976 colour difference (Delta E*ab) of two sRGB colours, for tests that hold charts to
// distinguishable colours: sRGB decoded to linear light and to XYZ (IEC 61966-2-1, D65; the matrix to 7 digits), XYZ to
// CIELAB with the D65 white (CIE 15:2004, section 8.2.1), the Euclidean distance there.
#include <QColor>

#include <array>
#include <cmath>

namespace loft::test {

inline std::array<double, 3> cieLab(const QColor& c)
{
    const auto linear = [](double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); };
    const double r = linear(c.redF()), g = linear(c.greenF()), b = linear(c.blueF());
    // Lindbloom's sRGB-to-XYZ matrix (brucelindbloom.com, "RGB/XYZ Matrices", sRGB D65).
    const double x = 0.4124564 * r + 0.3575761 * g + 0.1804375 * b;
    const double y = 0.2126729 * r + 0.7151522 * g + 0.0721750 * b;
    const double z = 0.0193339 * r + 0.1191920 * g + 0.9503041 * b;
    const double d = 6.0 / 29.0;
    const auto f = [d](double t) { return t > d * d * d ? std::cbrt(t) : t / (3 * d * d) + 4.0 / 29.0; };
    const double fx = f(x / 0.95047), fy = f(y / 1.0), fz = f(z / 1.08883);
    return {116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)};
}

inline double colourDifference(const QColor& a, const QColor& b)
{
    const auto p = cieLab(a), q = cieLab(b);
    return std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
}

} // namespace loft::test
