#include "model/Quantity.h"

#include "util/Angles.h"
#include <cmath>

namespace loft {

double fileScale(Quantity q)
{
    return q == Quantity::Angle ? kDegreesPerRadian : 1.0;
}

const char* fileUnit(Quantity q)
{
    switch (q) {
    case Quantity::Length: return "m";
    case Quantity::Mass: return "kg";
    case Quantity::Angle: return "deg";
    case Quantity::Density: return "kg/m3";
    case Quantity::SurfaceDensity: return "kg/m2";
    case Quantity::LinearDensity: return "kg/m";
    case Quantity::Time: return "s";
    case Quantity::Speed: return "m/s";
    case Quantity::Temperature: return "K";
    case Quantity::Pressure: return "Pa";
    case Quantity::Inertia: return "kg m2";
    default: return "";
    }
}

} // namespace loft
