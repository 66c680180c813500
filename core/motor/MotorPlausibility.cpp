#include "motor/MotorPlausibility.h"

#include <cmath>
#include <sstream>

namespace loft {

namespace {

std::string num(double v)
{
    std::ostringstream s;
    s << v;
    return s.str();
}

// Throws unless 0 <= v <= limit (v finite); `what` names the quantity in the message.
void require(double v, double limit, const char* unit, const SourceLocation& where, const char* what)
{
    if (std::isfinite(v) && v <= limit)
        return;
    throw InputError(where, std::string(what) + " " + num(v) + " " + unit + " is beyond any real motor (at most "
                                + num(limit) + " " + unit + "); the file is not a physical motor");
}

} // namespace

void checkPlausibleCurve(const motortext::RawCurve& curve, const std::string& file, double massScale,
                         double lengthScale)
{
    using L = MotorLimits;
    for (const motortext::RawPoint& p : curve.points) {
        require(std::abs(p.t), L::maxTime_s, "s", {file, p.line, "time"}, "time");
        require(std::abs(p.f), L::maxThrust_n, "N", {file, p.line, "thrust"}, "thrust");
        if (curve.hasMass)
            require(std::abs(p.m * massScale), L::maxMass_kg, "kg", {file, p.line, "mass"}, "mass");
        if (curve.hasCg)
            require(std::abs(p.cg * lengthScale), L::maxLength_m, "m", {file, p.line, "cg"}, "CG");
    }
}

void checkPlausibleMotor(const Motor& m, int line)
{
    using L = MotorLimits;
    const std::string& f = m.sourceFile;
    require(m.totalImpulse_ns(), L::maxImpulse_ns, "N s", {f, line, "thrust"}, "total impulse");
    require(m.propellantMass_kg, L::maxMass_kg, "kg", {f, line, "propellant mass"}, "propellant mass");
    require(m.totalMass_kg, L::maxMass_kg, "kg", {f, line, "total mass"}, "total mass");
    require(m.diameter_m, L::maxDiameter_m, "m", {f, line, "diameter"}, "diameter");
    require(m.length_m, L::maxLength_m, "m", {f, line, "length"}, "length");
    for (double v : m.mass_kg)
        require(v, L::maxMass_kg, "kg", {f, line, "mass"}, "motor mass");
    for (double v : m.cg_m)
        require(std::abs(v), L::maxLength_m, "m", {f, line, "cg"}, "CG");
}

} // namespace loft
