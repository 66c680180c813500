#pragma once
// Aerodynamics of one fin set (OpenRocket techdoc 3.2.2, 3.2.3, 3.3, 3.4.2, 3.4.4), for any
// planform given as a polygon (trapezoidal, elliptical and free-form fins all arrive that way).
// The planform is cut into chordwise strips along the span; between vertex heights the chord and
// leading edge are linear in y, so 3-point Gauss quadrature on each piece integrates the MAC, the
// roll sums etc. exactly for polygons.
//
// Normal force of one fin, per radian, referenced to the rocket's A_ref:
//   M <= 0.9  Barrowman/Diederich, eq. 3.40: 2 pi s^2/A_ref / (1 + sqrt(1 + (beta s^2/(A_fin cos Gc))^2))
//   M >= 1.5  Busemann strip theory, eq. 3.41-3.49, flat plate, both surfaces:
//             (A_fin/A_ref) (2 K1 F + 2 K3 alpha^2), K1 = 2/beta (the windward surface gives
//             +K1 eta, the leeward -K1 eta; the even K2 term cancels), F the fin-tip Mach-cone
//             factor 1 - 1/(2 beta A), joined to slender-wing theory below beta A = 1.
//             Both depart from the techdoc's simplified eq. 3.49 (one surface, no tip
//             correction); FinAero.cpp gives the reasons.
//   between   cubic Hermite in M through value and slope at 0.9 and 1.5 (the alpha^2 term is
//             faded in with a smoothstep).
// The set: (N/2) x fin-count interference (eq. 3.54: 1 up to 4 fins, 0.948, 0.913, 0.854, 0.810,
// 0.75 for 5, 6, 7, 8, more parallel fins) x body interference 1 + r/(s + r) (eq. 3.56). N/2 is the
// roll-angle average of sum sin^2(Lambda_k) for 1 or 2 fins and exact for N >= 3 (eq. 3.53);
// rollFactor() gives eq. 3.52 for 1 or 2 fins at a given direction of the cross flow.
// Above a 20 deg stall angle the fin normal force is held (alpha is clamped).
// CP: leading edge of the MAC + p(M) MAC, p = 0.25 up to M 0.5, eq. 3.35 from M 2, the quintic of
// eq. 3.36 between; p is kept within [0.25, 0.5] (eq. 3.35 has a pole at A beta = 0.5 and drops
// under the quarter chord below A beta = 0.84, where the quarter chord is kept).
// Strips: the planform polygon is cut directly (not through FinPlanform::chordAt/leadingEdgeAt),
// because the MAC needs the leading-to-trailing-edge extent and the force the real chord.
// A fin with zero span or area contributes nothing (every coefficient is 0).
#include "model/Assembly.h"
#include "util/Angles.h"

#include <cmath>
#include <string>
#include <vector>

namespace loft {

// The stall angle of the fin model: above it a fin's (or a strip's) normal force is held
// (the 20 deg of the header comment, also AeroModel's clamp of the fin term).
constexpr double kFinStallAngle_rad = degToRad(20.0);

class FinAero {
public:
    // `interferenceFinCount`: fins of all sets that overlap this one along the body (>= count).
    FinAero(const FinGeometry& fins, double refArea_m2, double refLength_m, int interferenceFinCount);

    const std::string& name() const { return name_; }
    int count() const { return count_; }
    bool active() const { return active_; }

    // --- geometry (one fin) ---
    double area_m2() const { return area_; }
    double span_m() const { return span_; }
    double mac_m() const { return mac_; }
    double macLeadingEdge_m() const { return macLead_; }   // from the root leading edge
    double macSpanwise_m() const { return macSpan_; }      // from the root
    double midChordSweep_rad() const { return midSweep_; }
    double leadingEdgeSweep_rad() const { return leSweep_; }
    double aspectRatio() const { return aspect_; }
    double rollSumSquare() const { return rollS2_; }        // integral c(y) (r + y)^2 dy, m^4

    // --- normal force ---
    double singleFinCnAlphaLinear(double mach) const;  // (CN_alpha)_1, alpha -> 0 part
    double singleFinCnAlphaCubic(double mach) const;   // coefficient of alpha^2 in (CN_alpha)_1
    double setFactor() const { return setFactor_; }    // (N/2) x fin-count x body interference
    // Eq. 3.52 over its roll average: sum_k sin^2(theta - phi_k) / (N/2), phi_k = rotation +
    // 2 pi k / N the fins' angles about the rocket's axis and theta the direction of the cross
    // flow measured the same way (OpenRocket's FlightConditions theta, its fin instances' x
    // rotation). 1 for N >= 3 (the sum is N/2 at any theta) and for a NaN theta (the average).
    double rollFactor(double crossFlowAngle_rad) const;
    // True for the sets whose normal force depends on the cross flow's direction (1 or 2 fins).
    bool rollDependent() const { return count_ == 1 || count_ == 2; }
    // rollFactor for a roll-dependent set from cos 2 theta and sin 2 theta, without trigonometry:
    // for one fin 2 sin^2(theta - phi), for two opposite fins the same, = 1 - cos 2(theta - phi).
    // For the flight's hot path (AeroModel::evaluate), which gets the two from the cross flow.
    double rollFactor2(double cos2Theta, double sin2Theta) const
    {
        return 1.0 - (cos2Theta * cos2Rotation_ + sin2Theta * sin2Rotation_);
    }
    // CN_alpha of the set at angle of attack alpha (stall-clamped), per rad.
    double cnAlpha(double mach, double alpha_rad) const;
    // Normal force coefficient of the set at alpha.
    double cn(double mach, double alpha_rad) const;
    double cpFraction(double mach) const;               // position of the CP along the MAC, 0..1
    double cp_m(double mach) const;                     // from the nose tip

    // --- roll (techdoc 3.3) ---
    // Roll forcing coefficient from cant, eq. 3.66: N (y_MAC + r) (CN_alpha)_1 delta / d.
    double rollForcing(double mach) const;
    // Mach coefficients k1, k3 of the strip lift per unit inclination eta: k1 eta + k3 eta^3
    // (subsonic 2 pi/beta, eq. 3.38/3.67; supersonic 2 K1 and 2 K3; linear in M between).
    void rollStripCoefficients(double mach, double* k1, double* k3) const;
    // Roll damping coefficient (>= 0) for |roll rate| / airspeed = omegaOverV (1/m), eq. 3.69/3.72,
    // with each strip's inclination omega xi / v held at the stall angle.
    double rollDamping(double k1, double k3, double omegaOverV) const;

    // --- pitch damping (eq. 3.60): 0.6 min(N, 4) A_fin, acting at the fin centroid ---
    double dampingArea_m2() const { return dampingArea_; }
    double centroid_m() const { return centroidX_; }

    // --- drag ---
    // Friction: wetted area of both sides of all fins times the thickness factor 1 + 2 t/MAC (eq. 3.85).
    double frictionArea_m2() const { return frictionArea_; }
    // Pressure drag (leading edge x cos^2 of the LE sweep + trailing edge), eq. 3.89-3.93,
    // referenced to the rocket's A_ref.
    double pressureDrag(double mach) const;

    static double finCountInterference(int parallelFins);  // eq. 3.54 factor

private:
    double subsonicLinear(double mach) const;
    double subsonicLinearSlope(double mach) const;
    double supersonicLinear(double mach) const;

    std::string name_;
    int count_ = 0;
    bool active_ = false;
    double refArea_ = 1, refLength_ = 1;
    double xRoot_ = 0, bodyRadius_ = 0, thickness_ = 0, cant_ = 0, rotation_ = 0;
    double cos2Rotation_ = 1, sin2Rotation_ = 0;  // of 2 x rotation_, for rollFactor2
    FinCrossSection section_ = FinCrossSection::Square;
    double sectionSlope_ = 2 * M_PI;  // 2D lift-curve slope at low speed, per rad
    std::vector<std::pair<double, double>> slopeTable_;  // (Mach, per rad); replaces sectionSlope_
    // The section slope a0 at `mach` (the table's, interpolated linearly and held at its ends,
    // else sectionSlope_) and, into *dSlope, its derivative in Mach (0 outside the table).
    double sectionSlope(double mach, double* dSlope = nullptr) const;
    double area_ = 0, span_ = 0, mac_ = 0, macLead_ = 0, macSpan_ = 0;
    double midSweep_ = 0, leSweep_ = 0, aspect_ = 0, cosMidSweep_ = 1;
    double rollS2_ = 0, rollS4_ = 0;
    std::vector<double> stripChordXiDxi_, stripXi_;  // quadrature nodes: w c xi, and xi
    double setFactor_ = 0;
    double cpPoly_[6] = {0.25, 0, 0, 0, 0, 0};  // quintic in (M - 2) for 0.5 < M < 2
    double dampingArea_ = 0, centroidX_ = 0, frictionArea_ = 0;
};

} // namespace loft
