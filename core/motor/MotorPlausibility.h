#pragma once
// Is a motor read from a file physical? The readers (.eng, .rse, thrust CSV) call these so that a
// file whose numbers no real motor has (a thrust of 1e308 N, a 1e6 kg motor) is refused where it
// is read, with file and line, instead of flying a rocket whose arithmetic overflows.
//
// Bounds (each well beyond any real hobby or amateur research motor, so that no real file is
// refused, and far enough below the overflow of double precision that every product and
// integral the simulation forms stays finite):
//   thrust at any point      <= 1e6 N      (the largest certified hobby motors are O class, up to
//                                           40 960 N s, with average thrusts of about 25 kN,
//                                           e.g. Cesaroni's O25000; NFPA 1127 caps high-power
//                                           motors at 40 960 N s; 1e6 N is 40 times that thrust)
//   time of any point        <= 1000 s     (hobby motors burn for under 30 s; long-burn hybrids
//                                           for under 60 s)
//   total impulse            <= 1e7 N s    (244 times the O-class limit; class W and beyond)
//   propellant, total mass   <= 1e4 kg     (an O motor weighs about 20-40 kg loaded)
//   motor mass per point     <= 1e4 kg
//   diameter                 <= 2 m        (the largest hobby motor cases are 152 mm)
//   length, CG from fore end <= 20 m       (the longest hobby motors are under 3 m)
// Every value must also be finite. Errors: loft::InputError naming the file, the line of the
// offending point (or of the motor's header for totals) and the field.
#include "motor/Motor.h"
#include "motor/RawCurve.h"

#include <string>

namespace loft {

struct MotorLimits {
    static constexpr double maxThrust_n = 1e6;
    static constexpr double maxTime_s = 1000;
    static constexpr double maxImpulse_ns = 1e7;
    static constexpr double maxMass_kg = 1e4;
    static constexpr double maxDiameter_m = 2;
    static constexpr double maxLength_m = 20;
};

// The points as read, before repair: time, thrust and (when the curve has them) mass and CG.
// Mass and CG are checked in the file's own unit scaled by `massScale` / `lengthScale` to SI.
void checkPlausibleCurve(const motortext::RawCurve& curve, const std::string& file,
                         double massScale = 1, double lengthScale = 1);

// A finalized motor's totals and sizes; `line` is where the motor starts in its file (0 unknown).
void checkPlausibleMotor(const Motor& motor, int line);

} // namespace loft
