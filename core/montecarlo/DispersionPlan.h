#pragma once
// What a Monte Carlo varies, and how one run's draw is applied (issue "What varies").
//
// The plan is built once from the nominal design and lists the inputs, in this order:
//  1. every property with sigma > 0 of every component of the rocket tree (Component::props, in
//     visit order), of the launch conditions and of the simulation options; Flag and Choice
//     properties are never sampled. Key "<component name>/<property key>",
//     "conditions/<key>", "simulation/<key>".
//  2. when DispersionSettings::Enabled, the default dispersions with sigma > 0 (the settings'
//     values are the sigmas): thrust_scale, burn_time_scale, motor_mass_scale,
//     rocket_mass_scale, rocket_cg_shift, cd_scale, cna_scale, cp_shift, chute_cd_scale (only
//     with a parachute or streamer in the tree), and for the conditions: rail inclination and
//     azimuth, wind speed and direction, site temperature and pressure (combined with any
//     per-value sigma of the same condition as independent errors: sigma = hypot(a, b)), and a
//     new turbulence seed per run (when the turbulence intensity is > 0 or dispersed).
//  3. with a weather file and a launch window (LaunchConditions::hasLaunchWindow), the launch
//     instant "conditions/launch_time" (unix seconds, UTC), uniform over the window: each run
//     flies the weather of its own instant (the profiles were read by resolveDesign, so a run
//     opens no file; weather/WeatherSeries.h).
// Keys are unique (a repeated one gets "#2", "#3", ...).
//
// Distributions: every input but the turbulence seed is normal with the nominal value as mean,
// truncated to the property's valid range [min, max] (a draw at an exclusive minimum moves to the
// next double above it; Count values are rounded). Relative settings (_rel) give scales of mean 1
// truncated to (0, inf); rocket_cg_shift and cp_shift are offsets of mean 0, unbounded.
// Angles that are directions (rail azimuth, wind direction) are not truncated but wrapped into
// [-pi, pi] when applied (the draw is recorded unwrapped, continuous around the mean).
// Rail inclination and wind speed are magnitudes of a vector whose direction is the azimuth and
// the wind direction: they are drawn signed, symmetric about the nominal value, and a negative
// draw means the opposite direction (inclination |s| toward azimuth + 180 deg; wind of |s| from
// the opposite side). So a vertical rail or a calm day disperses without bias (the tilt or wind
// vector has mean zero) instead of the positive bias a truncation at 0 or abs() would give
// (seed-errata 12). The signed draw is what RunRecord::inputs records.
// With wind levels (LaunchConditions::windLevels) the wind inputs are offsets of mean 0,
// "conditions/wind_speed_offset" and "conditions/wind_direction_offset", added to every level.
// With an atmosphere table, site temperature and pressure are not dispersed (the table rules).
// With a weather file neither they nor the wind speed and direction are (the file gives the air
// and the wind; its launch window, 3. above, is how the day's weather varies).
// Site temperature or pressure dispersed without UseSiteAtmosphere: the mean is the standard
// atmosphere at the site elevation and the run flies with UseSiteAtmosphere set.
//
// Draws: input k of run i is drawn from RandomStream::forRun(seed, i, key_k) (RandomStream.h),
// so it depends on nothing but (seed, i, key).
#include "model/Design.h"

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace loft {

struct InputInfo {
    std::string key;       // stable identifier, see above
    std::string label;     // human label: "Fins: Span", "Thrust scale"
    std::string unit;      // SI unit of mean, sigma, min, max and the drawn values ("rad", "m", "")
    double mean = 0, sigma = 0;
    double min = -std::numeric_limits<double>::infinity();
    double max = std::numeric_limits<double>::infinity();
    Quantity quantity = Quantity::Ratio;   // for unit conversion at the edges (degrees in files)
    std::string distribution = "normal";   // "normal" (truncated to [min, max]), "seed"
                                           // (uniform integer in [0, 2^32 - 1]; mean and sigma 0)
                                           // or "uniform" (in [min, max]; mean and sigma are the
                                           // uniform's: midpoint and width / sqrt(12))
};

// The factors of one draw that apply to the flight setup rather than to the design.
struct SetupDispersion {
    double thrustScale = 1, burnTimeScale = 1;
    double motorMassScale = 1;     // total, propellant and any mass curve of the motor
    double rocketMassScale = 1;    // dry mass and its inertias
    double rocketCgShift_m = 0;    // added to the dry CG (positive aft)
    double cdScale = 1, cnaScale = 1, cpShift_m = 0, chuteCdScale = 1;
};

class DispersionPlan {
public:
    explicit DispersionPlan(const Design& nominal);

    const std::vector<InputInfo>& inputs() const { return inputs_; }
    bool empty() const { return inputs_.empty(); }

    // The inputs of run `run`, SI, in inputs() order.
    std::vector<double> draw(uint64_t seed, long run) const;
    // Writes the design-level values of a draw into `d`, a copy of the nominal design (the tree
    // must have the nominal's shape). Values are set unchecked: they are inside the ranges.
    void applyToDesign(Design& d, const std::vector<double>& values) const;
    // Only the launch-condition part of applyToDesign (a copy of the nominal conditions).
    void applyToConditions(LaunchConditions& c, const std::vector<double>& values) const;
    // True if a draw changes the rocket tree or the simulation options, so that the geometry,
    // aerodynamics and mass must be rebuilt; false if only conditions and setup factors vary.
    bool changesRocketOrOptions() const;
    SetupDispersion setupDispersion(const std::vector<double>& values) const;

private:
    enum class Target {
        ComponentProperty, ConditionProperty, OptionProperty, RailAngleSigned, RailAzimuth,
        WindSpeedSigned, WindFrom, WindSpeedOffset, WindFromOffset, SiteTemperature, SitePressure,
        TurbulenceSeed, LaunchTime, ThrustScale, BurnTimeScale, MotorMassScale, RocketMassScale, RocketCgShift,
        CdScale, CnaScale, CpShift, ChuteCdScale
    };
    struct Entry {
        Target target;
        int component = -1;   // visit-order index, for ComponentProperty
        int property = -1;    // property index in its set
        bool minExclusive = false;
        bool integral = false;
        uint64_t keyHash = 0;
    };
    void add(const InputInfo& info, const Entry& e);

    std::vector<InputInfo> inputs_;
    std::vector<Entry> entries_;
    bool siteAtmosphereNeeded_ = false;  // T or p dispersed: fly with UseSiteAtmosphere
    double meanTemperature_K_ = 0, meanPressure_Pa_ = 0;
};

} // namespace loft
