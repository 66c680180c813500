#include "ork/OrkMotors.h"

#include "motor/MotorLibrary.h"

#include "ork/OrkXmlContext.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

namespace loft {

namespace {

std::string lower(std::string s)
{
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

bool sameDigest(const Motor& m, const std::string& digest)
{
    return !digest.empty() && lower(m.digest) == lower(digest);
}

} // namespace

std::string orkDelayText(const std::optional<double>& delay_s, const std::string& plugged)
{
    if (!delay_s)
        return plugged;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", *delay_s);
    return buf;
}

std::string orkDelayText(const std::string& delayElement, const std::string& plugged)
{
    if (delayElement.empty() || delayElement == "none")
        return plugged;
    const auto v = OrkXmlContext::parseNumber(delayElement);
    return v ? orkDelayText(v, plugged) : delayElement;
}

OrkMotorMatch matchOrkMotor(const OrkMotorRef& ref, const MotorLibrary& library)
{
    OrkMotorMatch out;
    std::vector<const Motor*> candidates;
    if (!ref.designation.empty()) {
        candidates = library.findAll(ref.manufacturer + ":" + ref.designation);
        if (candidates.empty())
            candidates = library.findAll(ref.designation);
    }
    out.candidates = static_cast<int>(candidates.size());
    for (const Motor* m : candidates)
        if (sameDigest(*m, ref.digest)) {
            out.motor = m;
            out.byDigest = true;
            return out;
        }
    // The digest identifies the curve even when the designation is spelled differently
    // ("2800CC172L-L540" and "L540" for one HyperTEK motor).
    if (ref.digest.size() >= 32)
        for (const Motor* m : library.findAllByDigest(ref.digest))
            if (sameDigest(*m, ref.digest)) {
                out.motor = m;
                out.byDigest = true;
                return out;
            }
    if (candidates.empty()) {
        out.note = "motor " + ref.manufacturer + " " + ref.designation + " is not in the motor library";
        return out;
    }
    out.motor = candidates.front();
    if (ref.digest.empty())
        out.note = "no digest stored; took " + out.motor->id()
                   + (candidates.size() > 1 ? " (the first of " + std::to_string(candidates.size()) + " curves)" : "");
    else
        out.note = "no bundled curve has OpenRocket's digest " + ref.digest.substr(0, 8)
                   + " (an older OpenRocket digest or a curve Loft does not ship); took " + out.motor->id()
                   + (candidates.size() > 1 ? ", the first of " + std::to_string(candidates.size()) + " curves" : "");
    return out;
}

namespace {

// Thrust of burn b at flight time t (0 before ignition and after burnout).
double burnThrust(const OrkBurn& b, double t)
{
    return b.count * b.motor->thrust(t - b.ignition_s);
}

Motor scaledCluster(const Motor& m, int n)
{
    Motor out = m;
    for (double& f : out.thrust_n)
        f *= n;
    for (double& x : out.mass_kg)
        x *= n;
    out.totalMass_kg *= n;
    out.propellantMass_kg *= n;
    out.designation = std::to_string(n) + "x" + m.designation;
    out.commonName.clear();
    out.digest.clear();
    out.finalize();
    return out;
}

} // namespace

Motor combineBurns(const std::vector<OrkBurn>& burns)
{
    if (burns.empty() || !burns.front().motor)
        throw InputError({"", 0, "motor"}, "no motor to combine");
    const OrkBurn& primary = burns.front();
    bool sameStart = true, sameMotor = true;
    for (const OrkBurn& b : burns) {
        if (!b.motor)
            throw InputError({"", 0, "motor"}, "a motor of the configuration is missing");
        sameStart = sameStart && b.ignition_s == 0;
        sameMotor = sameMotor && b.motor == primary.motor;
    }
    if (burns.size() == 1 && primary.count == 1 && primary.ignition_s == 0)
        return *primary.motor;
    if (sameStart && sameMotor && burns.size() == 1)
        return scaledCluster(*primary.motor, primary.count);

    // Breakpoints of the summed piecewise-linear curve: every burn's points shifted by its
    // ignition time, plus the instants just before ignition and just after burnout, where a
    // curve that starts or ends above zero jumps.
    constexpr double eps = 1e-6;
    std::vector<double> t{0.0};
    for (const OrkBurn& b : burns) {
        const Motor& m = *b.motor;
        if (b.ignition_s > eps)
            t.push_back(b.ignition_s - eps);
        for (double ti : m.time_s)
            t.push_back(b.ignition_s + ti);
        t.push_back(b.ignition_s + m.burnTime_s() + eps);
    }
    std::sort(t.begin(), t.end());
    std::vector<double> times;
    for (double ti : t)
        if (ti >= 0 && (times.empty() || ti - times.back() > 0.5 * eps))
            times.push_back(ti);

    Motor out;
    const Motor& pm = *primary.motor;
    out.manufacturer = pm.manufacturer;
    out.manufacturerCode = pm.manufacturerCode;
    std::string name;
    for (const OrkBurn& b : burns) {
        name += name.empty() ? "" : " + ";
        name += (b.count > 1 ? std::to_string(b.count) + "x" : "") + b.motor->designation;
        if (b.ignition_s > 0) {
            char buf[32];
            std::snprintf(buf, sizeof buf, "@%gs", b.ignition_s);
            name += buf;
        }
    }
    out.designation = name;
    out.motorType = pm.motorType;
    out.delays_s = pm.delays_s;
    out.plugged = pm.plugged;
    out.diameter_m = pm.diameter_m;
    out.length_m = pm.length_m;
    out.sourceFile = pm.sourceFile;
    const double foreP = primary.foreX_m;
    for (const OrkBurn& b : burns) {
        out.totalMass_kg += b.count * b.motor->totalMass_kg;
        out.propellantMass_kg += b.count * b.motor->propellantMass_kg;
    }
    for (double ti : times) {
        double f = 0, m = 0, mx = 0;
        for (const OrkBurn& b : burns) {
            f += burnThrust(b, ti);
            const MotorMassState s = b.motor->massState(ti - b.ignition_s);
            m += b.count * s.mass_kg;
            mx += b.count * s.mass_kg * (b.foreX_m - foreP + s.cg_m);
        }
        out.time_s.push_back(ti);
        out.thrust_n.push_back(std::max(0.0, f));
        out.mass_kg.push_back(m);
        out.cg_m.push_back(m > 0 ? mx / m : 0.5 * pm.length_m);
    }
    out.finalize();
    return out;
}

std::string orkMotorReference(const Motor& m)
{
    const MotorLibrary& lib = MotorLibrary::bundled();
    const std::string ref = lib.referenceOf(m);
    for (const Motor* c : lib.findReference(ref))
        if (c->digest == m.digest)
            return ref;
    return m.id();
}

} // namespace loft
