#pragma once
// A complete Loft document: the rocket, the launch conditions, the chosen motor, the simulation
// options and the Monte Carlo dispersion settings. This is what a .loft file holds
// (docs/design-format.md) and what the UI edits. Copyable (deep) so that a simulation can run on
// a snapshot while the user keeps editing.
#include "model/MotorSettings.h"
#include "model/PropertySet.h"
#include "model/Rocket.h"

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace loft {

class Motor;

// Launch site, rail, atmosphere and wind.
struct LaunchConditions {
    enum Property { RailLength = 0, RailAngle, RailAzimuth, SiteElevation, Latitude, Longitude,
                    UseSiteAtmosphere, SiteTemperature, SitePressure, WindSpeed, WindFrom,
                    Turbulence, TurbulenceSeed, RailExit, Count };
    // When the rail stops guiding the rocket (RailExit). AftGuide: its aft rail guide passes the
    // rail's top, the rocket's aft end starting at the rail's foot (seed-errata 7), Loft's own
    // rule. Travel: it has moved one rail length, whatever its guides: OpenRocket's launch rod
    // (every simulation stored in its files clears the rod when the displacement reaches the rod
    // length, guides far ahead of the aft end included), so the .ork reader sets it.
    enum RailExitChoice { RailExitAftGuide = 0, RailExitTravel };
    static const std::vector<PropertySpec>& specs();
    PropertySet props{&specs()};
    // Optional wind levels (altitude above ground, speed, direction it blows from); when
    // non-empty they replace the constant wind.
    struct WindLevel { double altitude_m, speed_mps, from_rad; };
    std::vector<WindLevel> windLevels;
    std::string atmosphereTable;  // CSV sounding (path, relative to the design file), or empty
    // The day's weather: a weather model's NetCDF file or a sounding (path relative to the design
    // file; core/weather/WeatherProfile.h), or empty. When set it gives the atmosphere and the
    // wind, before the atmosphere table and the site values (sim/ResolvedDesign.h). The launch
    // instant (unix seconds, UTC; NaN: not given) picks the profile of a weather model's file.
    std::string weatherFile;
    double launchTime_s = NAN;
    // Monte Carlo draws the launch instant uniformly from [start, end] (unix seconds, UTC) when
    // both are set (NaN: no window), so each run flies its own hour's weather.
    double launchWindowStart_s = NAN, launchWindowEnd_s = NAN;
    bool hasLaunchWindow() const { return !std::isnan(launchWindowStart_s) && !std::isnan(launchWindowEnd_s); }
    double get(Property p) const { return props.get(p); }
};

// Integrator and output settings and the drag model choice.
struct SimulationOptions {
    enum Property { Rtol = 0, MaxStep, OutputInterval, MaxTime, DragModel, ConstantCd,
                    MotorDelay, DragScalePowerOff, DragScalePowerOn, DragTableAoa, MotorPlugged, Count };
    enum DragModelChoice { DragBuildUp = 0, DragConstant, DragTable };
    enum DragTableAoaChoice { TableAoaGrow = 0, TableAoaAsGiven };
    static const std::vector<PropertySpec>& specs();
    PropertySet props{&specs()};
    std::string dragTablePowerOff;  // C_D(Mach) CSV paths for DragTable (power-on optional)
    std::string dragTablePowerOn;
    double get(Property p) const { return props.get(p); }
};

// Results OpenRocket computed and stored for a simulation (.ork <flightdata>), SI; NaN when not
// stored. Shown beside Loft's own results, never used as Loft's.
struct StoredFlightResults {
    double apogee_m = NAN, maxVelocity_mps = NAN, timeToApogee_s = NAN, optimumDelay_s = NAN,
           groundHitVelocity_mps = NAN, flightTime_s = NAN;
    bool any() const
    {
        return !std::isnan(apogee_m) || !std::isnan(maxVelocity_mps) || !std::isnan(timeToApogee_s)
               || !std::isnan(optimumDelay_s) || !std::isnan(groundHitVelocity_mps)
               || !std::isnan(flightTime_s);
    }
};

// Loft's own last results of a simulation (the app's simulations list), kept in the .loft file so
// that they show again after reopening (docs/design-format.md, "Simulations"). `inputs` names
// what was flown: the app's digest of the simulation's inputs when it flew (ui/flight/
// SimulationsPage fingerprint); a result whose digest is no longer the simulation's is outdated.
// `values` are summary values by the keys of sim/FlightSummaryFields.h, SI, in that order.
struct SavedFlightResults {
    enum class Status { NotRun, Flown, Failed, CouldNotRun };  // Failed: flew, ended in a failure
    Status status = Status::NotRun;
    std::string inputs;
    std::string message;  // why it failed or could not run
    std::vector<std::pair<std::string, double>> values;
    // The value of key `key`; NaN when not stored.
    double value(const std::string& key) const
    {
        for (const auto& [k, v] : values)
            if (k == key)
                return v;
        return NAN;
    }
};

// One entry of a design's simulations list (as OpenRocket's): a name, a motor choice, launch
// conditions and options, the results OpenRocket stored with it, if any, and Loft's last ones.
//
// One home for each setting: the Design's own motorRef / motorSettings / motor / conditions /
// options are the settings of the *active* simulation, the one the editors change. The active
// entry's settings fields are a copy refreshed by storeActiveSimulation() (model/Simulations.h)
// and never read while it is active; the other entries hold their own settings.
struct SimulationCase {
    std::string name;
    std::string motorRef;
    MotorSettings motorSettings;
    std::shared_ptr<const Motor> motor;  // as Design::motor (not written to .loft files)
    std::string configuration;           // as Design::configuration
    LaunchConditions conditions;
    SimulationOptions options;
    StoredFlightResults openRocket;
    SavedFlightResults loft;
};

// Monte Carlo settings: run count, seed, and the default dispersions a flyer expects without
// editing each part (issue 3). Sigmas are absolute in the stated unit, or relative (ratio) where
// the key ends in _rel.
struct DispersionSettings {
    enum Property { Enabled = 0, Runs, Seed, ThrustScaleRel, BurnTimeScaleRel, MotorMassRel,
                    RocketMassRel, RocketCg, CdScaleRel, CnaScaleRel, CpShift, ChuteCdRel,
                    RailAngle, RailAzimuth, WindSpeed, WindDirection, TurbulenceRealisation,
                    SiteTemperature, SitePressure, Count };
    static const std::vector<PropertySpec>& specs();
    PropertySet props{&specs()};
    double get(Property p) const { return props.get(p); }
};

struct Design {
    Design();                                   // a default one-stage rocket tree (empty stage)
    Design(const Design& o);
    Design& operator=(const Design& o);
    Design(Design&&) noexcept = default;
    Design& operator=(Design&&) noexcept = default;

    std::unique_ptr<Rocket> rocket;
    std::string motorRef;        // "AeroTech:K550W" or a thrust-curve file path; empty = none
    // The exact curve to fly when a reference cannot name it (an OpenRocket configuration's
    // digest-matched curve, a cluster folded into one motor). Wins over motorRef when set; not
    // written to .loft files (motorRef is). Immutable, shared between copies.
    std::shared_ptr<const Motor> motor;
    // The design's own numbers for the motor (masses, dimensions, CGs, grains, thrust reshaping,
    // propellant-mass curve), applied on top of the motor's file; see MotorSettings.h.
    MotorSettings motorSettings;
    // The named motor configuration the design flies (model/MotorConfiguration.h; what the
    // simulations list switches, as the motor); empty: the design as built.
    std::string configuration;
    // The design's named motor configurations, in the order the user made them.
    std::vector<MotorConfiguration> configurations;
    LaunchConditions conditions;
    SimulationOptions options;
    DispersionSettings dispersion;
    std::string sourcePath;      // file this design was read from (for relative paths), or empty
    // The simulations list (never empty; Design() holds one, "Simulation 1", with the default
    // settings) and which entry the settings above belong to. See SimulationCase and
    // model/Simulations.h.
    std::vector<SimulationCase> simulations;
    int activeSimulation = 0;

    // Resolves a path stored in the design relative to the design file's folder.
    std::string resolvePath(const std::string& p) const;
};

} // namespace loft
