#include "motor/Motor.h"

#include "motor/ImpulseClass.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace loft {

namespace {

// Index k of the segment [time[k], time[k+1]] holding t, for time[0] <= t <= time.back():
// the last k with time[k] <= t, at most time.size() - 2.
std::size_t segmentOf(const std::vector<double>& time, double t)
{
    auto it = std::upper_bound(time.begin(), time.end(), t);
    std::size_t k = static_cast<std::size_t>(it - time.begin());
    k = k == 0 ? 0 : k - 1;
    return std::min(k, time.size() - 2);
}

// segmentOf(time, t), trying *hint and its neighbours first and writing the result to it
// (nullptr: no hint). With strictly increasing times, time[k] <= t < time[k + 1] holds for
// exactly one k, and that k is segmentOf's: a hinted answer is the same index, hence the same
// bits of everything computed from it. Anything else (t at or past the last point, before the
// first, NaN, a stale hint) goes to the search.
std::size_t segmentOf(const std::vector<double>& time, double t, std::size_t* hint)
{
    if (hint) {
        const std::size_t n = time.size();
        for (std::size_t k : {*hint, *hint + 1, *hint - 1})  // *hint - 1 wraps to SIZE_MAX at 0: refused
            if (n >= 2 && k <= n - 2 && time[k] <= t && t < time[k + 1])
                return *hint = k;
    }
    const std::size_t k = segmentOf(time, t);
    if (hint)
        *hint = k;
    return k;
}

// Linear interpolation of `values` (one per time point) at t, clamped to the end values.
double interpolate(const std::vector<double>& time, const std::vector<double>& values, double t,
                   std::size_t* hint = nullptr)
{
    if (values.empty())
        return 0;
    if (values.size() == 1 || t <= time.front())
        return values.front();
    if (t >= time.back())
        return values.back();
    const std::size_t k = segmentOf(time, t, hint);
    const double span = time[k + 1] - time[k];
    const double w = span > 0 ? (t - time[k]) / span : 0;
    return values[k] + w * (values[k + 1] - values[k]);
}

// The hint's segment fields, or none.
std::size_t* segmentHint(MotorCurveHint* h) { return h ? &h->segment : nullptr; }
std::size_t* detailHint(MotorCurveHint* h) { return h ? &h->detailSegment : nullptr; }

std::string pointText(std::size_t i, double t)
{
    std::ostringstream s;
    s << "point " << (i + 1) << " (t = " << t << " s)";
    return s.str();
}

} // namespace

double Motor::thrust(double t) const { return thrustAt(t, nullptr); }
double Motor::thrust(double t, MotorCurveHint& hint) const { return thrustAt(t, &hint); }
MotorMassState Motor::massState(double t) const { return massStateAt(t, nullptr); }
MotorMassState Motor::massState(double t, MotorCurveHint& hint) const { return massStateAt(t, &hint); }
double Motor::impulse_ns(double t) const { return impulseAt(t, nullptr); }

double Motor::thrustAt(double t, MotorCurveHint* hint) const
{
    if (time_s.size() < 2 || thrust_n.size() != time_s.size() || !(t >= time_s.front())
        || t > time_s.back())
        return 0;
    return interpolate(time_s, thrust_n, t, segmentHint(hint));
}

double Motor::cumulativeAt(std::size_t i) const
{
    if (finalized())
        return cumulativeImpulse_[i];
    double sum = 0;
    for (std::size_t k = 0; k < i; ++k)
        sum += 0.5 * (time_s[k + 1] - time_s[k]) * (thrust_n[k] + thrust_n[k + 1]);
    return sum;
}

double Motor::totalImpulseValue() const
{
    if (time_s.size() < 2 || thrust_n.size() != time_s.size())
        return 0;
    return finalized() ? totalImpulse_ : cumulativeAt(time_s.size() - 1);
}

double Motor::impulseAt(double t, MotorCurveHint* hint) const
{
    if (time_s.size() < 2 || thrust_n.size() != time_s.size() || !(t > time_s.front()))
        return 0;
    if (t >= time_s.back())
        return totalImpulseValue();
    // Exact integral of the linear segment from its start to t (trapezoid with F(t)).
    const std::size_t k = segmentOf(time_s, t, segmentHint(hint));
    return cumulativeAt(k) + 0.5 * (t - time_s[k]) * (thrust_n[k] + thrustAt(t, hint));
}

double Motor::propellantLeft(const MotorDetail& d, double t, MotorCurveHint* hint) const
{
    if (!d.curveTime_s.empty())
        return interpolate(d.curveTime_s, d.curveMass_kg, t, detailHint(hint));
    if (!mass_kg.empty() && mass_kg.size() == time_s.size()) {
        // The file's per-point masses give the shape of the burn, scaled to the propellant.
        const double span = mass_kg.front() - mass_kg.back();
        return span > 0 ? d.propellantMass_kg * (interpolate(time_s, mass_kg, t, segmentHint(hint)) - mass_kg.back()) / span
                        : d.propellantMass_kg;
    }
    const double itot = totalImpulseValue();
    const double burnt = itot > 0 ? std::clamp(impulseAt(t, hint) / itot, 0.0, 1.0) : 0.0;
    return d.propellantMass_kg * (1 - burnt);
}

MotorMassState Motor::detailedMassState(const MotorDetail& d, double t, MotorCurveHint* hint) const
{
    const double p = std::max(0.0, propellantLeft(d, t, hint));
    const double r = 0.5 * diameter_m;
    // Solid cylinder of the motor's size for a part whose inertia is not given (see Motor.h).
    auto cylinder = [&](double m, double* ixx, double* iyy) {
        *ixx = 0.5 * m * r * r;
        *iyy = m * (3 * r * r + length_m * length_m) / 12;
    };
    double dIxx, dIyy, pIxx, pIyy;
    cylinder(d.dryMass_kg, &dIxx, &dIyy);
    if (d.dryIxx_kgm2)
        dIxx = *d.dryIxx_kgm2;
    if (d.dryIyy_kgm2)
        dIyy = *d.dryIyy_kgm2;
    if (d.grains)
        d.grains->inertia(p, &pIxx, &pIyy);
    else
        cylinder(p, &pIxx, &pIyy);
    // Positions from the fore end; parallel axes about the combined CG.
    const double xDry = length_m - d.dryCg_m, xProp = length_m - d.propellantCg_m;
    MotorMassState s;
    s.mass_kg = d.dryMass_kg + p;
    s.cg_m = s.mass_kg > 0 ? (d.dryMass_kg * xDry + p * xProp) / s.mass_kg : 0.5 * length_m;
    s.ixx_kgm2 = dIxx + pIxx;
    s.iyy_kgm2 = dIyy + d.dryMass_kg * (xDry - s.cg_m) * (xDry - s.cg_m) + pIyy
                 + p * (xProp - s.cg_m) * (xProp - s.cg_m);
    return s;
}

MotorMassState Motor::massStateAt(double t, MotorCurveHint* hint) const
{
    MotorMassState s;
    const double burn = burnTime_s();
    const double tc = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, burn);
    if (detail)
        return detailedMassState(*detail, tc, hint);
    if (!mass_kg.empty() && mass_kg.size() == time_s.size()) {
        s.mass_kg = interpolate(time_s, mass_kg, tc, segmentHint(hint));
    } else {
        const double itot = totalImpulseValue();
        const double burnt = itot > 0 ? std::clamp(impulseAt(tc, hint) / itot, 0.0, 1.0) : 0.0;
        const double casing = std::max(totalMass_kg - propellantMass_kg, 0.0);
        s.mass_kg = casing + propellantMass_kg * (1 - burnt);
    }
    s.cg_m = (!cg_m.empty() && cg_m.size() == time_s.size()) ? interpolate(time_s, cg_m, tc, segmentHint(hint))
                                                             : 0.5 * length_m;
    // Solid cylinder of the motor's outer size holding the current mass (see Motor.h).
    const double r = 0.5 * diameter_m;
    s.ixx_kgm2 = 0.5 * s.mass_kg * r * r;
    s.iyy_kgm2 = s.mass_kg * (3 * r * r + length_m * length_m) / 12;
    return s;
}

double Motor::massFlow_kgps(double t) const
{
    if (time_s.size() < 2 || !(t >= 0) || t > burnTime_s())
        return 0;
    if (detail) {
        // Central difference of the propellant left, inside the burn (the curve is piecewise
        // linear; the step is far below any curve's point spacing).
        const double h = 1e-6 * std::max(burnTime_s(), 1e-3);
        const double a = std::max(0.0, t - h), b = std::min(burnTime_s(), t + h);
        return b > a ? std::max(0.0, (propellantLeft(*detail, a, nullptr) - propellantLeft(*detail, b, nullptr)) / (b - a)) : 0.0;
    }
    if (!mass_kg.empty() && mass_kg.size() == time_s.size()) {
        const std::size_t k = segmentOf(time_s, t);
        const double span = time_s[k + 1] - time_s[k];
        return span > 0 ? std::max(0.0, (mass_kg[k] - mass_kg[k + 1]) / span) : 0.0;
    }
    const double itot = totalImpulseValue();
    // thrust / itot first: the quotient is of the order of 1 / burn time, where the product
    // propellantMass * thrust can overflow before the division.
    return itot > 0 ? propellantMass_kg * (thrust(t) / itot) : 0.0;
}

double Motor::totalImpulse_ns() const { return totalImpulseValue(); }

double Motor::averageThrust_n() const
{
    const double burn = burnTime_s();
    return burn > 0 ? totalImpulseValue() / burn : 0.0;
}

double Motor::maxThrust_n() const
{
    if (finalized())
        return maxThrust_;
    return thrust_n.empty() ? 0.0 : *std::max_element(thrust_n.begin(), thrust_n.end());
}

double Motor::burnTime_s() const { return time_s.empty() ? 0.0 : time_s.back(); }

std::string Motor::impulseClass() const { return impulseClassFor(totalImpulseValue()); }

std::string Motor::id() const
{
    return manufacturer.empty() ? designation : manufacturer + ":" + designation;
}

void Motor::finalize()
{
    cumulativeImpulse_.clear();
    auto fail = [this](const std::string& field, const std::string& message) {
        throw InputError({sourceFile, 0, field}, (designation.empty() ? "" : designation + ": ") + message);
    };
    if (time_s.size() != thrust_n.size())
        fail("thrust", "the time and thrust columns differ in length");
    if (time_s.empty())
        fail("thrust", "the thrust curve has no points");
    for (std::size_t i = 0; i < time_s.size(); ++i) {
        if (!std::isfinite(time_s[i]))
            fail("time", "not a finite number at point " + std::to_string(i + 1));
        if (!std::isfinite(thrust_n[i]))
            fail("thrust", "not a finite number at point " + std::to_string(i + 1));
        if (thrust_n[i] < 0)
            fail("thrust", "negative thrust at " + pointText(i, time_s[i]));
    }
    if (!mass_kg.empty() && mass_kg.size() != time_s.size())
        fail("mass", "the mass column has " + std::to_string(mass_kg.size()) + " values for "
                         + std::to_string(time_s.size()) + " points");
    if (!cg_m.empty() && cg_m.size() != time_s.size())
        fail("cg", "the CG column has " + std::to_string(cg_m.size()) + " values for "
                       + std::to_string(time_s.size()) + " points");
    for (std::size_t i = 0; i < mass_kg.size(); ++i)
        if (!std::isfinite(mass_kg[i]) || mass_kg[i] < 0)
            fail("mass", "not a non-negative number at " + pointText(i, time_s[i]));
    for (std::size_t i = 0; i < cg_m.size(); ++i)
        if (!std::isfinite(cg_m[i]))
            fail("cg", "not a finite number at " + pointText(i, time_s[i]));
    if (time_s.front() < 0)
        fail("time", "negative time at " + pointText(0, time_s.front()));

    // RASP curves usually omit the ignition point; the curve rises linearly from (0, 0).
    if (time_s.front() > 0) {
        time_s.insert(time_s.begin(), 0.0);
        thrust_n.insert(thrust_n.begin(), 0.0);
        if (!mass_kg.empty())
            mass_kg.insert(mass_kg.begin(), mass_kg.front());
        if (!cg_m.empty())
            cg_m.insert(cg_m.begin(), cg_m.front());
    }
    if (time_s.size() < 2)
        fail("thrust", "the thrust curve needs at least two points");
    for (std::size_t i = 1; i < time_s.size(); ++i)
        if (!(time_s[i] > time_s[i - 1]))
            fail("time", "time does not increase at " + pointText(i, time_s[i]));

    auto checkLength = [&](double v, const char* field) {
        if (!std::isfinite(v) || v < 0)
            fail(field, "must be a non-negative number");
    };
    checkLength(diameter_m, "diameter");
    checkLength(length_m, "length");
    checkLength(propellantMass_kg, "propellant mass");
    checkLength(totalMass_kg, "total mass");
    if (totalMass_kg > 0 && propellantMass_kg > totalMass_kg * (1 + 1e-9))
        fail("propellant mass", "propellant mass exceeds the total motor mass");

    cumulativeImpulse_.assign(time_s.size(), 0.0);
    for (std::size_t k = 0; k + 1 < time_s.size(); ++k)
        cumulativeImpulse_[k + 1] = cumulativeImpulse_[k]
                                    + 0.5 * (time_s[k + 1] - time_s[k]) * (thrust_n[k] + thrust_n[k + 1]);
    totalImpulse_ = cumulativeImpulse_.back();
    maxThrust_ = *std::max_element(thrust_n.begin(), thrust_n.end());
    if (!(totalImpulse_ > 0) || !std::isfinite(totalImpulse_)) {
        cumulativeImpulse_.clear();
        fail("thrust", totalImpulse_ > 0 ? "the thrust curve's impulse overflows" : "the thrust curve delivers no impulse");
    }
}

std::optional<double> chooseEjectionDelay(const std::vector<double>& delays_s, double optimum_s)
{
    if (delays_s.empty() || !std::isfinite(optimum_s))
        return std::nullopt;
    std::optional<double> best;
    double shortest = delays_s.front();
    for (double d : delays_s) {
        shortest = std::min(shortest, d);
        if (d <= optimum_s && (!best || d > *best))
            best = d;
    }
    return best ? best : shortest;
}

} // namespace loft
