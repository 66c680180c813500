#include "io/LoftMotor.h"

#include "util/LoftNumbers.h"

#include <cmath>

namespace loft {

namespace {

struct NumberKey {
    const char* key;
    std::optional<double> MotorSettings::*field;
    double min, max;
    bool minExclusive;
    const char* unit;
};

// Ranges: generous physical limits (a 10 t motor, a 10 m grain) that still catch unit slips.
const NumberKey kNumbers[] = {
    {"propellant_mass", &MotorSettings::propellantMass_kg, 0, 10000, false, "kg"},
    {"loaded_mass", &MotorSettings::loadedMass_kg, 0, 10000, true, "kg"},
    {"dry_mass", &MotorSettings::dryMass_kg, 0, 10000, false, "kg"},
    {"diameter", &MotorSettings::diameter_m, 0, 10, true, "m"},
    {"length", &MotorSettings::length_m, 0, 100, true, "m"},
    {"dry_cg", &MotorSettings::dryCg_m, -100, 100, false, "m"},
    {"propellant_cg", &MotorSettings::propellantCg_m, -100, 100, false, "m"},
    {"dry_ixx", &MotorSettings::dryIxx_kgm2, 0, 1e6, false, "kg m2"},
    {"dry_iyy", &MotorSettings::dryIyy_kgm2, 0, 1e6, false, "kg m2"},
    {"grain_outer_radius", &MotorSettings::grainOuterRadius_m, 0, 10, true, "m"},
    {"grain_inner_radius", &MotorSettings::grainInnerRadius_m, 0, 10, false, "m"},
    {"grain_height", &MotorSettings::grainHeight_m, 0, 10, true, "m"},
    {"grain_separation", &MotorSettings::grainSeparation_m, 0, 10, false, "m"},
    {"grain_density", &MotorSettings::grainDensity_kgm3, 0, 100000, true, "kg/m3"},
    {"burn_time", &MotorSettings::burnTime_s, 0, 10000, true, "s"},
    {"total_impulse", &MotorSettings::totalImpulse_ns, 0, 1e9, true, "N s"},
};

const char* const kModes[] = {"crop", "stretch"};

std::string text(const pugi::xml_node& e)
{
    std::string t = e.child_value();
    const auto b = t.find_first_not_of(" \t\r\n");
    if (b == std::string::npos)
        return {};
    return t.substr(b, t.find_last_not_of(" \t\r\n") - b + 1);
}

double number(const LoftXmlContext& ctx, const pugi::xml_node& e, double min, double max,
              bool minExclusive, const char* unit)
{
    const std::string field = std::string("motor/") + e.name();
    double v = 0;
    if (!parseLoftNumber(e.child_value(), &v) || !std::isfinite(v))
        ctx.fail(e, field, "'" + text(e) + "' is not a number (in " + unit + ")");
    if (minExclusive ? !(v > min) : !(v >= min))
        ctx.fail(e, field, std::string("must be ") + (minExclusive ? "greater than " : "at least ")
                               + formatLoftNumber(min) + " " + unit);
    if (v > max)
        ctx.fail(e, field, "must be at most " + formatLoftNumber(max) + " " + unit);
    return v;
}

} // namespace

void readLoftMotor(const LoftXmlContext& ctx, const pugi::xml_node& motor, std::string& ref,
                   MotorSettings& s, const LoftMotorExtras& extras)
{
    const char* const known[] = {"ref", extras.attribute, nullptr};
    ctx.warnUnknownAttributes(motor, "motor", known);
    ref = motor.attribute("ref").value();
    for (const pugi::xml_node& e : motor.children()) {
        if (e.type() != pugi::node_element)
            continue;
        const std::string name = e.name();
        bool done = false;
        for (const NumberKey& k : kNumbers)
            if (name == k.key) {
                s.*k.field = number(ctx, e, k.min, k.max, k.minExclusive, k.unit);
                done = true;
            }
        if (name == "propellant_mass") {
            // source="estimate": a starting value the user has not replaced by a measured one.
            const std::string source = e.attribute("source").value();
            static const char* const known[] = {"source", nullptr};
            ctx.warnUnknownAttributes(e, "motor/propellant_mass", known);
            if (!source.empty() && source != "estimate")
                ctx.warn(e, "motor/propellant_mass", "source '" + source + "' is not 'estimate'; ignored");
            s.propellantMassEstimated = source == "estimate";
        }
        if (done)
            continue;
        if (name == "grain_count") {
            const double n = number(ctx, e, 1, 1000, false, "grains");
            if (n != std::floor(n))
                ctx.fail(e, "motor/grain_count", "must be a whole number");
            s.grainCount = static_cast<int>(n);
        } else if (name == "thrust_multiplier") {
            s.thrustMultiplier = number(ctx, e, 0, 100, true, "");
        } else if (name == "burn_time_mode") {
            const std::string v = text(e);
            if (v == kModes[0])
                s.burnTimeMode = MotorSettings::BurnTimeMode::Crop;
            else if (v == kModes[1])
                s.burnTimeMode = MotorSettings::BurnTimeMode::Stretch;
            else
                ctx.fail(e, "motor/burn_time_mode", "'" + v + "' is not one of: crop, stretch");
        } else if (name == "propellant_mass_curve") {
            s.propellantMassCurve = text(e);
        } else if (!(extras.child && extras.child(e))) {
            ctx.warn(e, "motor/" + name, "unknown element in <motor> ignored");
        }
    }
    // Grain geometry without a count (or the reverse) cannot be flown as meant.
    const bool anyGrain = s.grainOuterRadius_m || s.grainInnerRadius_m || s.grainHeight_m
                          || s.grainSeparation_m || s.grainDensity_kgm3;
    if (anyGrain != s.hasGrains()
        || (s.hasGrains() && (!s.grainOuterRadius_m || !s.grainHeight_m || !s.grainDensity_kgm3)))
        ctx.fail(motor, "motor/grain_count",
                 "grains need grain_count, grain_outer_radius, grain_height and grain_density "
                 "(grain_inner_radius and grain_separation default to 0)");
    if (s.grainOuterRadius_m && s.grainInnerRadius_m && !(*s.grainInnerRadius_m < *s.grainOuterRadius_m))
        ctx.fail(motor, "motor/grain_inner_radius", "must be smaller than grain_outer_radius");
}

pugi::xml_node writeLoftMotor(pugi::xml_node parent, const std::string& ref, const MotorSettings& s)
{
    pugi::xml_node m = parent.append_child("motor");
    m.append_attribute("ref") = ref.c_str();
    auto put = [&](const char* key, const std::string& v) { m.append_child(key).text() = v.c_str(); };
    for (const NumberKey& k : kNumbers) {
        if (std::string(k.key) == "grain_outer_radius" && s.grainCount)
            put("grain_count", std::to_string(*s.grainCount));
        if (const std::optional<double>& v = s.*k.field) {
            put(k.key, formatLoftNumber(*v));
            if (k.field == &MotorSettings::propellantMass_kg && s.propellantMassEstimated)
                m.last_child().append_attribute("source") = "estimate";
        }
        if (std::string(k.key) == "burn_time" && s.burnTime_s)
            put("burn_time_mode", kModes[static_cast<int>(s.burnTimeMode)]);
    }
    if (s.thrustMultiplier != 1)
        put("thrust_multiplier", formatLoftNumber(s.thrustMultiplier));
    if (!s.propellantMassCurve.empty())
        put("propellant_mass_curve", s.propellantMassCurve);
    return m;
}

} // namespace loft
