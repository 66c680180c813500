#pragma once
// A design together with everything it names by reference, read once.
//
// resolveDesign() is the only code that opens the files a flight needs: the motor (a library id
// or a thrust-curve file, "file.eng#DESIGNATION" for one motor of a multi-motor file, with the
// design's motor settings applied, which may read a propellant-mass curve), the C_D(Mach)
// tables of the table drag model, the atmosphere table and the weather file. The CLI, the app and
// Monte Carlo all call it; makeFlightSetup(ResolvedDesign) then opens no file, so a Monte Carlo
// draw that changes the rocket or the launch time reads nothing.
//
// The weather file (LaunchConditions::weatherFile) is read once at the site's latitude and
// longitude, for the launch time and, when the conditions hold a launch window, for every
// instant of the window (weather/WeatherSeries.h). Precedence of the air a flight flies
// (FlightSetup.h applyLaunchConditions): the weather file, else the atmosphere table, else the
// site temperature and pressure (use_site_atmosphere), else the standard atmosphere; and for the
// wind: the weather file's (when it has wind), else the wind levels, else the constant wind.
// Errors of the weather file name the design file and the field: "weather_file" (missing or
// unreadable file, bad contents: the message names the weather file), "launch_time_utc" (no
// time for a weather model's file, a time outside its times), "launch_time_window", "latitude"
// or "longitude" (the site outside its grid).
//
// Rules (one set, for every reference): a relative path is relative to the design file's folder
// (resolveBeside, util/RelativePath.h), never to the current folder; a motor reference that is
// no file there and does not look like a path is a library id. Every error is an InputError
// naming the design file and the field ("motor", "drag table", "atmosphere table", the weather
// fields above).
#include "atmosphere/Atmosphere.h"
#include "aero/DragTable.h"
#include "model/Design.h"
#include "motor/Motor.h"
#include "util/InputError.h"
#include "weather/WeatherSeries.h"

#include <memory>
#include <optional>
#include <vector>

namespace loft {

struct DesignReferences {
    std::optional<Motor> motor;                          // nullopt: the design names no motor
    // The motor of each stage above the aft-most (Stage::motorRef / motor, its settings
    // applied), by stage index from the top; nullopt where the stage has none. Empty for a
    // one-stage rocket.
    std::vector<std::optional<Motor>> stageMotors;
    // The motor of each pod or booster set that holds one (PodSet::motorRef / motor, its
    // settings applied), by the set's index path from the rocket (Component::indexInParent of
    // each level); a draw's design has the same tree, so the paths hold for it too.
    struct SetMotor {
        std::vector<int> path;
        Motor motor;
    };
    std::vector<SetMotor> setMotors;
    const Motor* setMotor(const std::vector<int>& path) const;
    // The own motor of each inner tube that holds one (InnerTube::motor, model/InnerParts.h: a
    // mount beside its stage's), its settings applied, by the tube's index path, as setMotors.
    std::vector<SetMotor> tubeMotors;
    const Motor* tubeMotor(const std::vector<int>& path) const;
    std::optional<DragTable> dragPowerOff, dragPowerOn;  // read for the table drag model only
    std::optional<Atmosphere> atmosphereTable;           // read when the conditions name one
    std::optional<WeatherSeries> weather;                // read when the conditions name a file
};

struct ResolvedDesign {
    Design design;  // the design as it flies: its motor configuration applied (configuredDesign)
    std::shared_ptr<const DesignReferences> refs;  // immutable, shared between copies

    // `d` with these references: for a version of the design that names the same files (a
    // Monte Carlo draw changes values, never references).
    ResolvedDesign withDesign(Design d) const { return {std::move(d), refs}; }
};

// Reads every reference of the rocket `design` flies: its motor configuration applied first
// (model/MotorConfigurations.h configuredDesign; an unknown configuration is an InputError). `motor`, when given, replaces the design's motor as it is
// (the design's motor settings apply to the motor the design names, not to one passed in).
// Warnings of the table readers go to `warnings`. Throws InputError.
ResolvedDesign resolveDesign(const Design& design, const Motor* motor = nullptr,
                             Warnings* warnings = nullptr);

// The motor part of resolveDesign alone (the stability panel shows it without needing the
// tables): the design's own curve (Design::motor) if set, else its motorRef; the motor
// settings applied. nullopt when the design names no motor. Throws InputError.
std::optional<Motor> resolveDesignMotor(const Design& design);
// The motors of the stages above the aft-most, as DesignReferences::stageMotors holds them (the
// stability panel's upper stacks). Throws InputError.
std::vector<std::optional<Motor>> resolveStageMotors(const Design& design);
// The motors of the design's pod and booster sets, as DesignReferences::setMotors holds them.
// Throws InputError.
std::vector<DesignReferences::SetMotor> resolveSetMotors(const Design& design);
// The own motors of the design's inner tubes, as DesignReferences::tubeMotors holds them.
// Throws InputError.
std::vector<DesignReferences::SetMotor> resolveTubeMotors(const Design& design);
// The index path of `c` from the root of its tree.
std::vector<int> indexPathOf(const Component& c);

} // namespace loft
