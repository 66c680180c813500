#include "sim/MotorSetup.h"

#include "util/NumericCsv.h"
#include "util/InputError.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace loft {

namespace {

[[noreturn]] void fail(const std::string& file, const std::string& key, const std::string& msg)
{
    throw InputError({file, 0, "motor/" + key}, msg);
}

std::string num(double v)
{
    std::ostringstream s;
    s << v;
    return s.str();
}

double lerp(const std::vector<double>& x, const std::vector<double>& y, std::size_t k, double t)
{
    const double w = (t - x[k]) / (x[k + 1] - x[k]);
    return y[k] + w * (y[k + 1] - y[k]);
}

// Cuts the curve at t (0 < t < burnout): the thrust steps to zero there, as a cropped
// static-test curve does.
void crop(Motor& m, double t)
{
    std::size_t k = 0;
    while (k + 1 < m.time_s.size() && m.time_s[k + 1] <= t)
        ++k;
    if (m.time_s[k] == t) {
        m.time_s.resize(k + 1);
        m.thrust_n.resize(k + 1);
        if (!m.mass_kg.empty())
            m.mass_kg.resize(k + 1);
        if (!m.cg_m.empty())
            m.cg_m.resize(k + 1);
        return;
    }
    const double f = lerp(m.time_s, m.thrust_n, k, t);
    const double mass = m.mass_kg.empty() ? 0 : lerp(m.time_s, m.mass_kg, k, t);
    const double cg = m.cg_m.empty() ? 0 : lerp(m.time_s, m.cg_m, k, t);
    m.thrust_n.resize(k + 1);
    m.thrust_n.push_back(f);
    if (!m.mass_kg.empty()) {
        m.mass_kg.resize(k + 1);
        m.mass_kg.push_back(mass);
    }
    if (!m.cg_m.empty()) {
        m.cg_m.resize(k + 1);
        m.cg_m.push_back(cg);
    }
    m.time_s.resize(k + 1);
    m.time_s.push_back(t);
}

void readCurve(const std::string& path, MotorDetail& d)
{
    const NumericCsv csv = NumericCsv::read(path, CsvHeader::Optional, {"time", "mass"});
    if (csv.columnCount() != 2)
        throw InputError({path, csv.headerLine(), "columns"},
                         "a propellant-mass curve has two columns: time (s), propellant left (kg)");
    for (const NumericCsv::Row& r : csv.rows()) {
        const double t = r.values[0], m = r.values[1];
        if (t < 0 || (!d.curveTime_s.empty() && !(t > d.curveTime_s.back())))
            throw InputError(csv.at(r.line, 0), "times must start at 0 or later and increase");
        if (m < 0)
            throw InputError(csv.at(r.line, 1), "the propellant mass must not be negative");
        d.curveTime_s.push_back(t);
        d.curveMass_kg.push_back(m);
    }
    if (d.curveTime_s.empty())
        throw InputError({path, 0, "mass"}, "the propellant-mass curve has no points");
    for (std::size_t i = 1; i < d.curveMass_kg.size(); ++i)
        if (d.curveMass_kg[i] > d.curveMass_kg[i - 1] * (1 + 1e-9))
            throw InputError(csv.at(csv.rows()[i].line, 1), "the propellant left must not increase");
}

bool agrees(double a, double b) { return std::abs(a - b) <= 1e-6 * std::max(std::abs(a), std::abs(b)); }

} // namespace

void reshapeThrust(Motor& m, const MotorSettings& s, const std::string& file)
{
    if (s.burnTime_s) {
        const double t = *s.burnTime_s, burn = m.burnTime_s();
        if (s.burnTimeMode == MotorSettings::BurnTimeMode::Crop) {
            if (t > burn * (1 + 1e-12))
                fail(file, "burn_time", "cannot crop to " + num(t) + " s: the thrust curve ends at "
                                            + num(burn) + " s (use burn_time_mode stretch)");
            if (t < burn)
                crop(m, t);
        } else {
            // Time axis scaled by k, thrust by 1/k: the same impulse over the new burn time.
            const double k = t / burn;
            for (double& x : m.time_s)
                x *= k;
            for (double& f : m.thrust_n)
                f /= k;
        }
        m.finalize();
    }
    double scale = s.thrustMultiplier;
    if (s.totalImpulse_ns)
        scale *= *s.totalImpulse_ns / m.totalImpulse_ns();
    if (scale != 1) {
        for (double& f : m.thrust_n)
            f *= scale;
        m.finalize();
    }
}

double motorForeX(const MotorMountInfo& mount, const Motor& motor)
{
    return mount.aftX_m - motor.length_m;
}

MassProperties motorMassAboutNose(const Motor& motor, double foreX_m, double t, MotorCurveHint* hint)
{
    const MotorMassState ms = hint ? motor.massState(t, *hint) : motor.massState(t);
    return {ms.mass_kg, foreX_m + ms.cg_m, ms.ixx_kgm2, ms.iyy_kgm2};
}

MassProperties motorMassInMount(const Motor& motor, const MotorMountInfo& mount, double t)
{
    return copiesAt(motorMassAboutNose(motor, motorForeX(mount, motor), t), mount.instances);
}

Motor applyMotorSettings(Motor m, const Design& design)
{
    return applyMotorSettings(std::move(m), design.motorSettings, design);
}

Motor applyMotorSettings(Motor m, const MotorSettings& s, const Design& design)
{
    const std::string& file = design.sourcePath;
    if (s.empty())
        return m;
    reshapeThrust(m, s, file);
    if (s.diameter_m)
        m.diameter_m = *s.diameter_m;
    if (s.length_m)
        m.length_m = *s.length_m;

    auto d = std::make_shared<MotorDetail>();
    if (!s.propellantMassCurve.empty())
        readCurve(design.resolvePath(s.propellantMassCurve), *d);
    if (s.hasGrains()) {
        GrainGeometry g;
        g.count = *s.grainCount;
        g.outerRadius_m = s.grainOuterRadius_m.value_or(0);
        g.innerRadius_m = s.grainInnerRadius_m.value_or(0);
        g.height_m = s.grainHeight_m.value_or(0);
        g.separation_m = s.grainSeparation_m.value_or(0);
        g.density_kgm3 = s.grainDensity_kgm3.value_or(0);
        if (!s.grainOuterRadius_m || !s.grainHeight_m || !s.grainDensity_kgm3)
            fail(file, "grain_count", "grains need grain_outer_radius, grain_height and grain_density");
        if (!(g.innerRadius_m < g.outerRadius_m))
            fail(file, "grain_inner_radius", "the grain's inner radius must be smaller than its outer radius");
        d->grains = g;
    }

    const double fileProp = m.propellantMass_kg, fileTotal = m.totalMass_kg;
    double prop = fileProp;
    if (s.propellantMass_kg)
        prop = *s.propellantMass_kg;
    else if (d->grains)
        prop = d->grains->initialMass_kg();
    else if (!d->curveMass_kg.empty())
        prop = d->curveMass_kg.front();
    if (d->grains && !agrees(prop, d->grains->initialMass_kg()))
        fail(file, "propellant_mass", "propellant_mass " + num(prop) + " kg disagrees with the grains' "
                                          + num(d->grains->initialMass_kg()) + " kg");
    if (!d->curveMass_kg.empty() && !agrees(prop, d->curveMass_kg.front()))
        fail(file, "propellant_mass_curve", "the curve starts at " + num(d->curveMass_kg.front())
                                                + " kg of propellant, the motor has " + num(prop) + " kg");
    double dry = 0;
    if (s.dryMass_kg) {
        dry = *s.dryMass_kg;
        if (s.loadedMass_kg && !agrees(dry + prop, *s.loadedMass_kg))
            fail(file, "loaded_mass", "loaded_mass " + num(*s.loadedMass_kg) + " kg is not dry_mass + propellant = "
                                          + num(dry + prop) + " kg");
    } else if (s.loadedMass_kg) {
        dry = *s.loadedMass_kg - prop;
    } else if (fileTotal > 0) {
        dry = fileTotal - fileProp;
    }
    if (dry < -1e-9 * prop)
        fail(file, s.loadedMass_kg ? "loaded_mass" : "propellant_mass",
             "the propellant (" + num(prop) + " kg) is more than the loaded motor ("
                 + num(dry + prop) + " kg)");
    dry = std::max(0.0, dry);
    m.propellantMass_kg = prop;
    m.totalMass_kg = dry + prop;

    const bool detailed = s.dryCg_m || s.propellantCg_m || s.dryIxx_kgm2 || s.dryIyy_kgm2 || d->grains
                          || !d->curveMass_kg.empty();
    if (detailed) {
        d->dryMass_kg = dry;
        d->propellantMass_kg = prop;
        d->dryCg_m = s.dryCg_m.value_or(0.5 * m.length_m);
        d->propellantCg_m = s.propellantCg_m.value_or(0.5 * m.length_m);
        d->dryIxx_kgm2 = s.dryIxx_kgm2;
        d->dryIyy_kgm2 = s.dryIyy_kgm2;
        m.detail = d;
    } else if (s.propellantMass_kg || s.loadedMass_kg || s.dryMass_kg) {
        // The file's per-point whole-motor masses no longer describe this motor.
        m.mass_kg.clear();
    }
    m.finalize();
    return m;
}

} // namespace loft
