#pragma once
// What a design says about its motor beyond naming it: numbers the motor file lacks or the team
// measured, each optional and each overriding the file, and how to reshape the thrust curve.
// Written in the .loft file inside <motor> (docs/design-format.md, "The motor"); turned into the
// flown motor by core/sim/MotorSetup.h, which checks their consistency (InputError).
//
// Units: SI (kg, m, s, N s, kg/m^3). Positions are from the nozzle end (the motor's aft end),
// forward positive. An empty optional means "as the motor file gives it" (or the fallback of
// Motor.h when the file has nothing).
#include <optional>
#include <string>

namespace loft {

struct MotorSettings {
    std::optional<double> propellantMass_kg, loadedMass_kg, dryMass_kg;
    // The propellant mass is an estimate (from the impulse and a typical specific impulse), not a
    // measured or published number: kept so that every view can say so.
    bool propellantMassEstimated = false;
    std::optional<double> diameter_m, length_m;
    std::optional<double> dryCg_m, propellantCg_m;        // from the nozzle end
    std::optional<double> dryIxx_kgm2, dryIyy_kgm2;       // about the dry CG
    // Propellant grains (all or none of count, outer radius, inner radius, height, density;
    // separation defaults to 0).
    std::optional<int> grainCount;
    std::optional<double> grainOuterRadius_m, grainInnerRadius_m, grainHeight_m, grainSeparation_m,
        grainDensity_kgm3;
    // Thrust curve: crop (cut at) or stretch (time axis scaled, impulse kept) to a burn time;
    // scale to a total impulse; then multiply by a factor.
    enum class BurnTimeMode { Crop = 0, Stretch };
    std::optional<double> burnTime_s;
    BurnTimeMode burnTimeMode = BurnTimeMode::Crop;
    std::optional<double> totalImpulse_ns;
    double thrustMultiplier = 1;
    // CSV of time (s), propellant left (kg), relative to the design file; empty: none.
    std::string propellantMassCurve;

    bool hasGrains() const { return grainCount.has_value(); }
    bool empty() const
    {
        return !propellantMass_kg && !loadedMass_kg && !dryMass_kg && !diameter_m && !length_m
               && !dryCg_m && !propellantCg_m && !dryIxx_kgm2 && !dryIyy_kgm2 && !grainCount
               && !grainOuterRadius_m && !grainInnerRadius_m && !grainHeight_m
               && !grainSeparation_m && !grainDensity_kgm3 && !burnTime_s && !totalImpulse_ns
               && thrustMultiplier == 1 && propellantMassCurve.empty();
    }
};

} // namespace loft
