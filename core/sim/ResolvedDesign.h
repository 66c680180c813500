#pragma once
// A design together with everything it names by reference, read once.
//
// resolveDesign() is the only code that opens the files a flight needs: the motor (a library id
// or a thrust-curve file, "file.eng#DESIGNATION" for one motor of a multi-motor file, with the
// design's motor settings applied, which may read a propellant-mass curve), the C_D(Mach)
// tables of the table drag model and the atmosphere table. The CLI, the app and Monte Carlo all
// call it; makeFlightSetup(ResolvedDesign) then opens no file, so a Monte Carlo draw that
// changes the rocket reads nothing. Weather files and flight logs join DesignReferences when a
// design can name them.
//
// Rules (one set, for every reference): a relative path is relative to the design file's folder
// (resolveBeside, util/RelativePath.h), never to the current folder; a motor reference that is
// no file there and does not look like a path is a library id. Every error is an InputError
// naming the design file and the field ("motor", "drag table", "atmosphere table").
#include "atmosphere/Atmosphere.h"
#include "aero/DragTable.h"
#include "model/Design.h"
#include "motor/Motor.h"
#include "util/InputError.h"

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
    std::optional<DragTable> dragPowerOff, dragPowerOn;  // read for the table drag model only
    std::optional<Atmosphere> atmosphereTable;           // read when the conditions name one
};

struct ResolvedDesign {
    Design design;
    std::shared_ptr<const DesignReferences> refs;  // immutable, shared between copies

    // `d` with these references: for a version of the design that names the same files (a
    // Monte Carlo draw changes values, never references).
    ResolvedDesign withDesign(Design d) const { return {std::move(d), refs}; }
};

// Reads every reference of `design`. `motor`, when given, replaces the design's motor as it is
// (the design's motor settings apply to the motor the design names, not to one passed in).
// Warnings of the table readers go to `warnings`. Throws InputError.
ResolvedDesign resolveDesign(const Design& design, const Motor* motor = nullptr,
                             Warnings* warnings = nullptr);

// The motor part of resolveDesign alone (the stability panel shows it without needing the
// tables): the design's own curve (Design::motor) if set, else its motorRef; the motor
// settings applied. nullopt when the design names no motor. Throws InputError.
std::optional<Motor> resolveDesignMotor(const Design& design);

} // namespace loft
