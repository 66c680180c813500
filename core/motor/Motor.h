#pragma once
// One rocket motor: its thrust curve, its masses and the quantities derived from them.
//
// Units: SI throughout (s, N, kg, m, N*s). Lengths along the motor are measured aft from its fore
// end. The thrust curve is piecewise linear between the points; every integral here is the exact
// integral of that polyline (the trapezoid rule on the points), so nothing is resampled.
//
// Contract of a finalized motor (finalize() establishes it or throws loft::InputError):
//   time_s strictly increasing, time_s[0] == 0 (a (0, 0) point is inserted when the file starts
//   later, as RASP and OpenRocket do), at least two points, all values finite, thrust >= 0,
//   total impulse > 0, 0 <= propellant mass <= total mass (when the total is known, i.e. > 0),
//   mass_kg / cg_m empty or one value per time point.
// The last point is burnout: thrust(t) is 0 for t < 0 and t > burnTime_s().
//
// Mass model (aero-methods.md "Motor"): with a constant effective exhaust velocity the propellant
// burnt is proportional to the impulse delivered, so
//     propellant(t) = propellantMass_kg * (1 - I(t) / I_total),   I(t) = integral_0^t F dt,
//     mass(t)       = (totalMass_kg - propellantMass_kg) + propellant(t).
// A file that gives a mass curve (RockSim .rse) overrides this: mass_kg is interpolated.
// CG: cg_m interpolated when given, else the middle of the motor (length_m / 2).
// Inertia: the motor's current mass spread as a solid cylinder of the motor's diameter and length,
//     Ixx = m r^2 / 2 (roll),  Iyy = m (3 r^2 + L^2) / 12 (pitch/yaw, about the motor CG).
// This is a coarse approximation (a real motor's case and grain put mass further out), chosen
// because the files give no geometry of the grain; the motor's inertia is small next to the
// rocket's, which is dominated by the parallel-axis term of its mass at its CG.
//
// A design may add what the file lacks (motor/MotorDetail.h: dry and propellant CG, grains, a
// propellant-mass curve); with `detail` set, massState() and massFlow_kgps() follow that model.
//
// After changing any public field call finalize() again: the queries use values it precomputes.
#include "motor/MotorDetail.h"
#include "util/InputError.h"

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace loft {

// Where the last lookup of one flight found its time on the motor's curves: the segment of
// time_s and that of the detail's propellant-mass curve. Only a starting guess: a query given a
// hint returns the same bits as one without (the segment found is the same, checked before it is
// used), and writes the segment it found back. It belongs to the caller (one per motor per
// flight), never to the Motor, which the threads of a Monte Carlo share: thread-safe by
// construction. A flight's times move a little between evaluations (Dormand-Prince's stages go
// forward and back within a step), so the guess or its neighbour nearly always holds.
struct MotorCurveHint {
    std::size_t segment = 0;        // in time_s
    std::size_t detailSegment = 0;  // in detail->curveTime_s
};

struct MotorMassState {
    double mass_kg = 0;
    double cg_m = 0;      // from the motor's fore end
    double ixx_kgm2 = 0;  // about the long axis through the motor CG
    double iyy_kgm2 = 0;  // transverse, about the motor CG
};

class Motor {
public:
    std::string manufacturer;      // full name, e.g. "AeroTech", "Cesaroni Technology Inc."
    std::string manufacturerCode;  // the abbreviation the file used, e.g. "AT", "CTI" (may be empty)
    std::string designation;       // e.g. "K550W" (without the delay list)
    std::string commonName;        // e.g. "K550" if known, else empty
    std::string motorType;         // "SINGLE", "RELOAD", "HYBRID", "single-use", ... if known
    std::vector<double> delays_s;  // empty if none given
    bool plugged = false;          // "P" in the delay list
    double diameter_m = 0, length_m = 0;
    double propellantMass_kg = 0, totalMass_kg = 0;  // loaded (initial) masses; 0 = unknown
    std::string sourceFile;
    std::string digest;            // e.g. the ThrustCurve digest from a "; ... digest <hex>" comment
    std::vector<double> time_s, thrust_n;
    std::vector<double> mass_kg;   // optional, total motor mass per time point
    std::vector<double> cg_m;      // optional, from the motor's fore end, per time point
    Warnings warnings;             // non-fatal issues found while reading (repaired points, ...)
    std::shared_ptr<const MotorDetail> detail;  // optional; see MotorDetail.h

    // Queries; valid for any t. Outside [0, burnTime] thrust is 0 and the mass state is the end
    // (or start) value.
    double thrust(double t) const;                 // linear interpolation, N
    double impulse_ns(double t) const;             // impulse delivered from 0 to t, N*s
    MotorMassState massState(double t) const;
    double massFlow_kgps(double t) const;          // -dm/dt >= 0
    double totalImpulse_ns() const;
    double averageThrust_n() const;                // totalImpulse / burnTime
    double maxThrust_n() const;
    double burnTime_s() const;                     // time of the last point (burnout)
    std::string impulseClass() const;              // "A".."O" (and beyond), "1/2A", "1/4A", "1/8A"
    std::string id() const;                        // "Manufacturer:Designation"
    // thrust(t) and massState(t), the same bits, with the curve segment searched from `hint`
    // first (see MotorCurveHint; the flight's hot path).
    double thrust(double t, MotorCurveHint& hint) const;
    MotorMassState massState(double t, MotorCurveHint& hint) const;

    // Validates the contract above (throws InputError naming sourceFile and the field), inserts
    // the (0, 0) point if the curve starts after t = 0 and precomputes the cumulative impulse.
    void finalize();

private:
    std::vector<double> cumulativeImpulse_;  // I(time_s[i]); empty until finalize()
    double totalImpulse_ = 0;
    double maxThrust_ = 0;

    bool finalized() const { return cumulativeImpulse_.size() == time_s.size() && !time_s.empty(); }
    double cumulativeAt(std::size_t i) const;
    double totalImpulseValue() const;
    // The queries with an optional hint (nullptr: none); the public ones call these.
    double thrustAt(double t, MotorCurveHint* hint) const;
    double impulseAt(double t, MotorCurveHint* hint) const;
    MotorMassState massStateAt(double t, MotorCurveHint* hint) const;
    double propellantLeft(const MotorDetail& d, double t, MotorCurveHint* hint) const;  // t clamped to the burn
    MotorMassState detailedMassState(const MotorDetail& d, double t, MotorCurveHint* hint) const;
};

// The listed ejection delay to pick for a flight whose optimum delay (burnout to apogee) is
// `optimum_s`: the longest one that fires at or before apogee (a charge after apogee opens the
// recovery on a rocket already falling), or, when every listed delay is longer, the shortest.
// nullopt for an empty list or a non-finite optimum. Delays are in seconds, in any order.
std::optional<double> chooseEjectionDelay(const std::vector<double>& delays_s, double optimum_s);

} // namespace loft
