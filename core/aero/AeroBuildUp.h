#pragma once
// The component build-up of a rocket's aerodynamics (OpenRocket techdoc 3.2-3.4): per body
// segment and fin set, everything that does not depend on the flight condition, plus the direct
// (untabulated) Mach- and alpha-dependent evaluations. AeroModel tabulates these for the
// simulator's hot path; computeStability() uses them directly.
//
// Body segments (techdoc 3.2.1, Barrowman 1967):
//   CN_alpha = 2 (A_aft - A_fore)/A_ref, normal force CN_alpha sin(alpha) (eq. 3.18-3.19),
//   at X = x0 + (l A_aft - V)/(A_aft - A_fore) (eq. 3.28);
//   body lift (Galejs): C_N = 1.1 (A_plan/A_ref) sin^2(alpha) at the planform centroid (eq. 3.26-3.27).
// Positions are from the nose tip; areas and coefficients are referenced to A_ref = pi r_ref^2.
#include "aero/BodyPressureDrag.h"
#include "aero/FinAero.h"
#include "aero/TubeFinAero.h"
#include "model/Assembly.h"

#include <limits>
#include <string>
#include <vector>

namespace loft {

// One component's share of the normal force: CN_alpha = C_N/alpha at the given alpha (techdoc
// eq. 3.8; the alpha -> 0 slope at alpha = 0) and where it acts. Summing cnAlpha and the
// cnAlpha-weighted cp_m over all components gives the rocket's (eq. 3.29).
struct ComponentAero {
    std::string name;
    double cnAlpha = 0;
    double cp_m = 0;
};

struct BodySegmentAero {
    std::string name;
    double x0_m = 0, length_m = 0;
    double cnAlpha = 0;        // 2 (A_aft - A_fore) / A_ref
    double cp_m = 0;           // Barrowman CP from the nose tip (planform centroid if cnAlpha = 0)
    double lift = 0;           // K A_plan / A_ref, K = 1.1
    double liftCp_m = 0;       // planform centroid from the nose tip
    double wettedArea_m2 = 0;
    double volume_m3 = 0;
    double planformArea_m2 = 0;
    double roughness_m = 0;
    bool dragOverridden = false;  // its drag is in a part's C_D override (not computed)
    BodyPressureDrag pressure;
};

class AeroBuildUp {
public:
    static constexpr double kBodyLiftK = 1.1;  // Galejs / Hoerner cross-flow constant (eq. 3.26)

    explicit AeroBuildUp(const RocketGeometry& g);

    const std::vector<BodySegmentAero>& bodies() const { return bodies_; }
    const std::vector<FinAero>& fins() const { return fins_; }
    const std::vector<TubeFinAero>& tubeFins() const { return tubeFins_; }
    double refArea_m2() const { return aRef_; }
    double refLength_m() const { return dRef_; }
    double length_m() const { return length_; }
    double baseArea_m2() const { return baseArea_; }

    // Per body segment (in order), per fin set, then per tube fin set, at this Mach and angle of
    // attack. crossFlowAngle_rad: the direction of the cross flow about the rocket's axis, in the
    // fins' angle convention (FinAero::rollFactor): sets of 1 or 2 fins give eq. 3.52 at it; NaN
    // (the default) takes their roll-angle average, as the flight does.
    std::vector<ComponentAero> contributions(double mach, double alpha_rad,
                                             double crossFlowAngle_rad = kRollAveraged) const;
    static constexpr double kRollAveraged = std::numeric_limits<double>::quiet_NaN();

    // Sums over the body segments (linear CN_alpha, its moment about the tip, lift and its moment);
    // the linear sums include the tube fin sets, whose normal force is linear in sin(alpha) too.
    double bodyCnAlpha() const { return bodyCnAlpha_; }
    double bodyCnAlphaMoment() const { return bodyMoment_; }
    double bodyLift() const { return bodyLift_; }
    double bodyLiftMoment() const { return bodyLiftMoment_; }

    // Zero-alpha drag parts referenced to A_ref (techdoc 3.4). A part under a C_D override
    // (RocketGeometry::cdOverride) has no friction, pressure, base or parasitic drag of its own:
    // the override replaces them and is counted with the pressure drag.
    double pressureDrag(double mach) const;    // nose (incl. a blunt tip), transitions, boat tails, fins, overrides
    double cdOverride() const { return cdOverride_; }
    double parasiticDrag(double mach) const;   // launch lugs and rail buttons (eq. 3.95-3.96)
    // Base drag coefficient per unit base area over A_ref: base drag = this x (area behind).
    double baseDragPerArea(double mach) const;

    // Abrupt radius changes between body segments (a narrower tube between wider parts). A
    // forward-facing step's face has stagnation drag, a backward-facing one base drag on its
    // annulus; both sit inside the boundary layer grown from the nose tip, see stepDrag().
    struct BodyStep {
        double x_m = 0;       // from the nose tip
        double area_m2 = 0;   // annulus
        double height_m = 0;
        bool forward = true;  // faces the flow
        bool dragOverridden = false;  // the part whose face it is has a C_D override
    };
    const std::vector<BodyStep>& steps() const { return steps_; }
    // C_D of all steps over A_ref at this Mach and Reynolds number per metre (speed / nu).
    double stepDrag(double mach, double reynoldsPerMetre) const;
    // C_D of the flow through the tube fins' bores (TubeFinAero::ductDrag) over A_ref.
    double tubeDuctDrag(double reynoldsPerMetre) const;
    // Mean dynamic pressure over a face of height h at the wall, relative to the free stream,
    // for a turbulent boundary layer of thickness delta with the 1/7-power profile
    // u/U = (y/delta)^(1/7): q/q_inf = (y/delta)^(2/7) averaged over 0..h.
    static double submergedDynamicPressure(double h, double delta);

    // Friction: surfaces grouped by roughness. `area` is the form-factor-weighted wetted area over
    // A_ref (eq. 3.85); C_D,friction = sum C_f(Re, M, Rs/L) x area.
    struct FrictionGroup {
        double roughnessRatio = 0;  // Rs / L
        double area = 0;
    };
    const std::vector<FrictionGroup>& frictionGroups() const { return friction_; }
    double frictionDrag(double reynolds, double mach) const;
    double fineness() const { return fineness_; }

    // Integral of the body radius from the tip to x (clamped to the body), m^2; for pitch damping.
    double radiusIntegral(double x) const;
    // Pitch damping coefficient per (omega/v)^2 about a CG at cg_m (techdoc eq. 3.59-3.60).
    double pitchDampingFactor(double cg_m) const;

private:
    std::vector<BodySegmentAero> bodies_;
    std::vector<FinAero> fins_;
    std::vector<bool> finDragOverridden_;
    std::vector<TubeFinAero> tubeFins_;
    std::vector<Protuberance> lugs_;
    double cdOverride_ = 0;
    std::vector<FrictionGroup> friction_;
    double aRef_ = 0, dRef_ = 0, length_ = 0, fineness_ = 0, baseArea_ = 0;
    double noseFaceArea_ = 0;  // a blunt nose tip (fore radius > 0), in the free stream
    std::vector<BodyStep> steps_;
    double bodyCnAlpha_ = 0, bodyMoment_ = 0, bodyLift_ = 0, bodyLiftMoment_ = 0;
    std::vector<double> radiusCum_;  // integral of r on a uniform grid over [0, length]
};

} // namespace loft
