#pragma once
// The motor a design flies: the motor file's Motor with the design's MotorSettings applied
// (model/MotorSettings.h). Pure apart from reading the propellant-mass curve CSV when the
// settings name one (relative to the design file).
//
// Order: the thrust curve is cropped or stretched to the burn time, scaled to the total impulse,
// multiplied; then diameter and length; then the masses, resolved as
//   propellant = the setting, else the grains' mass, else the curve's first value, else the file's;
//   dry       = the setting, else loaded - propellant, else the file's total - its propellant (0 for a
//               file without masses);
// and, when any CG, inertia, grain or curve is given, the detailed mass model of MotorDetail.h
// (CGs not given sit at the motor's middle).
// Errors (InputError naming the design file and the field "motor/<key>"): a propellant setting
// that disagrees with the grains' mass or the curve's first value (more than 1e-6 relative),
// loaded mass below the propellant, dry + propellant != loaded when all three are given, a crop
// time after the curve's end, a scaling that leaves no impulse, a bad curve file.
#include "model/Assembly.h"
#include "model/Design.h"
#include "model/MassProperties.h"
#include "motor/Motor.h"

namespace loft {

Motor applyMotorSettings(Motor motor, const Design& design);
// The same with another set of numbers (an upper stage's, Stage::motorSettings); `design` gives
// the file for errors and relative paths.
Motor applyMotorSettings(Motor motor, const MotorSettings& settings, const Design& design);

// Where a motor sits and what it weighs there, the one home of both for the flight, the
// stability panel and `loft-cli stability`: its aft end at the mount's aft end (overhang
// included), so its fore end lies motor.length_m ahead of it; its mass, CG from the nose tip and
// inertias (about its own CG) at motor time t; `hint`, if given, the flight's MotorCurveHint of
// this motor (the same bits, a faster search).
double motorForeX(const MotorMountInfo& mount, const Motor& motor);
MassProperties motorMassAboutNose(const Motor& motor, double foreX_m, double t,
                                  MotorCurveHint* hint = nullptr);
// The same for every copy of the motor a mount holds (a cluster's tubes, MotorMountInfo::
// instances), each at its own place across the axis (model/ClusterPattern.h: copiesAt).
MassProperties motorMassInMount(const Motor& motor, const MotorMountInfo& mount, double t);

// The thrust-curve part only (crop/stretch, impulse, multiplier); `file` names errors.
void reshapeThrust(Motor& motor, const MotorSettings& s, const std::string& file);

} // namespace loft
