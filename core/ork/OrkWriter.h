#pragma once
// Export of a Loft design as an OpenRocket design: plain XML (a container every OpenRocket
// release reads), format version 1.8 with both the <axialoffset method=...> positions of
// OpenRocket 22+ and the <position type=...> of earlier releases, so OpenRocket 15.03 and later
// open it. Only elements that OpenRocket's own files use are written.
//
// Written: the rocket tree (every Loft component has an OpenRocket counterpart), materials by
// name and density, finishes, mass, CG and C_D overrides with their "subcomponents" flags (a
// stage's override covers its parts, as in Loft; in a cluster of N inner tubes, where OpenRocket
// weighs a clustered tube's override as the set's and each part inside once per tube, the tube
// gets Loft's mass and each part inside Loft's mass / N, so OpenRocket weighs what Loft does:
// OrkWriter.cpp, orkMassOverride), each stage's separation rule, the motor
// configurations (OrkConfigurationPlan.h: one per Loft configuration and simulation motor, named
// as the configuration, its switched-off stages inactive; every mount's motor in each, with its
// delay and ignition; manufacturer, designation and OpenRocket digest when the curve has one) and
// the launch conditions (rod, wind, site, ISA or site atmosphere) of every simulation of the
// design's list, each a simulation of its name flying its configuration (the active one's the
// default). Numbers are written as the shortest text that reads back exactly. Loft-only settings (integrator
// tolerance, drag model choice, Monte Carlo dispersions, wind levels' turbulence, inertia
// overrides, the weather file, launch time and Monte Carlo launch window) have no OpenRocket
// element and are listed as warnings (saveDesign, files/DesignFiles.h, first turns a weather
// file's profile into what OpenRocket holds). Each mount's motor is written in its mount (an
// inner tube's own motor too, with its ignition). A motor still folded from several OpenRocket
// motors (OrkFile.h: motors in pods lit with the stage's) is written as one motor of its
// designation, which OpenRocket cannot find.
//
// Units as in OpenRocket files: SI, angles in degrees except the wind direction (radians).
// A motor reference that does not resolve is left out with a warning. Throws InputError if the
// design has no rocket or the file cannot be written.
#include "model/Design.h"
#include "motor/Motor.h"
#include "util/InputError.h"

#include <string>

namespace loft {

// `motor`, when given, is written for the active simulation instead of the one design.motorRef
// names (an imported design's exact curve: OrkFlight::libraryMotor); the other simulations'
// motors are their own exact curves (SimulationCase::motor) or references.
std::string serializeOrk(const Design& design, Warnings* warnings = nullptr, const Motor* motor = nullptr);
// Replaces `path` atomically (util/AtomicFile.h); throws InputError naming the file.
void writeOrkFile(const Design& design, const std::string& path, Warnings* warnings = nullptr,
                  const Motor* motor = nullptr);

} // namespace loft
