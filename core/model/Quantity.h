#pragma once
// Physical quantity of a property: decides its SI unit, its unit in .loft files and the display
// units the UI offers. Values are always stored in SI.
#include <string>

namespace loft {

enum class Quantity {
    Length,        // m
    Mass,          // kg
    Angle,         // rad (written in degrees in .loft files; see docs/design-format.md)
    Density,       // kg/m^3
    SurfaceDensity,// kg/m^2
    LinearDensity, // kg/m (shroud lines, cords)
    Time,          // s
    Speed,         // m/s
    Temperature,   // K
    Pressure,      // Pa
    Inertia,       // kg m^2
    Ratio,         // dimensionless (coefficients, shape parameters, fractions)
    Count,         // integer-valued
    Flag,          // 0 or 1
    Choice,        // index into the property's choice list
};

// Multiplier from SI to the value written in .loft files (1 except angles: degrees).
double fileScale(Quantity q);
// Unit label in .loft files and in JSON, e.g. "m", "kg", "deg".
const char* fileUnit(Quantity q);

} // namespace loft
