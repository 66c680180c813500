#pragma once
// Motors of an OpenRocket motor configuration: finding the curve an .ork <motor> element means,
// and folding the motors one configuration burns into the single Motor a Loft flight takes.
//
// Matching: OpenRocket names a motor by manufacturer and designation and pins the curve by its
// <digest>, an MD5 over the curve's time, mass, CG and thrust points rounded to ms, 0.1 g, mm
// and mN (OpenRocket's MotorDigest class comment). The bundled library keeps OpenRocket's
// digest of each curve in a comment (Motor::digest), so the curve is the one among the curves
// of that designation whose digest equals the stored one. When no curve has that digest (files
// from OpenRocket 1.x used an older digest) the first curve of the designation is taken and the
// caller warns; when the designation is unknown but the digest is found, the digest wins.
//
// Folding (combineBurns): N motors of one cluster lit together are one motor with N times the
// thrust and mass (exact for the axial motion). Motors lit at different times, or different
// motors, give the sum of the curves on the union of their time points, with the summed mass
// and the mass-weighted CG as per-point curves (Motor::mass_kg, Motor::cg_m). The result is
// positioned like the primary (first) burn: its length and fore end are the primary motor's,
// the other motors' CGs are measured from there.
#include "motor/Motor.h"
#include "motor/MotorLibrary.h"

#include <optional>
#include <string>
#include <vector>

namespace loft {

struct OrkMotorRef {
    std::string manufacturer;   // "Estes", "AeroTech"
    std::string designation;    // "A8", "K550W"
    std::string digest;         // 32 hex digits, or empty
    std::string type;           // "single", "reload", "hybrid", or empty
    double diameter_m = 0, length_m = 0;
    std::optional<double> delay_s;  // ejection delay; nullopt = "none" (plugged)
};

struct OrkMotorMatch {
    const Motor* motor = nullptr;
    bool byDigest = false;      // the stored digest picked the curve
    int candidates = 0;         // curves of that manufacturer and designation in the library
    std::string note;           // why the match is uncertain (empty when by digest)
};

OrkMotorMatch matchOrkMotor(const OrkMotorRef& ref, const MotorLibrary& library);

// An ejection delay as OpenRocket's texts show it: "3" for 3.0, "6.5"; `plugged` for none (no
// charge: "none" in a file, "P" in a configuration's name).
std::string orkDelayText(const std::optional<double>& delay_s, const std::string& plugged);

// The same for the text of a <delay> element ("none", "3.0"); text that is not a number is kept.
std::string orkDelayText(const std::string& delayElement, const std::string& plugged);

// The reference a design stores for `m`, a curve the import matched by OpenRocket's digest: the
// library's exact reference ("id@source" where the designation has several curves,
// MotorLibrary::referenceOf) when `m` is the bundled library's, so that a .loft written from the
// import flies that curve again; else the plain id.
std::string orkMotorReference(const Motor& m);

// One motor (or cluster of identical motors) of a configuration.
struct OrkBurn {
    const Motor* motor = nullptr;
    int count = 1;              // motors in the cluster
    double ignition_s = 0;      // ignition time after launch
    double foreX_m = 0;         // fore end of the motor, from the nose tip
};

// The burns folded into one motor (see above); `burns` must not be empty and every motor must
// be finalized. The first burn is the primary one. Throws InputError if the sum is not a valid
// motor (it always is for valid inputs).
Motor combineBurns(const std::vector<OrkBurn>& burns);

} // namespace loft
