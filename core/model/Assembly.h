#pragma once
// Flattened, absolute-position views of a design tree, computed once per snapshot and consumed
// by aero, mass and simulation code (which never walk the tree in the hot loop).
// All x positions are from the nose tip, positive aft, metres.
#include "model/ClusterPattern.h"
#include "model/FinSet.h"
#include "model/MassProperties.h"
#include "model/RecoveryDevice.h"
#include "model/Rocket.h"
#include "model/Shape.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace loft {

class PodSet;

struct BodySegment {
    ComponentType kind = ComponentType::BodyTube;  // NoseCone, BodyTube or Transition
    std::string name;
    double x0_m = 0, length_m = 0;
    double foreRadius_m = 0, aftRadius_m = 0;
    NoseShape shape = NoseShape::Conical;
    double kappa = 0;
    double roughness_m = 0;
    bool dragOverridden = false;  // a C_D override covers it (RocketGeometry::cdOverride)
    double radiusAt(double xLocal) const;  // outer radius at local x (from the segment's fore end)
    bool isCylinder() const { return kind == ComponentType::BodyTube; }
};

struct FinGeometry {
    std::string name;
    double xRootLeadingEdge_m = 0;
    int count = 3;
    FinPlanform planform;
    double thickness_m = 0;
    double cant_rad = 0;
    FinCrossSection crossSection = FinCrossSection::Square;
    double bodyRadius_m = 0;
    double roughness_m = 0;
    double liftSlope_perRad = 0;  // the section's 2D lift-curve slope; 0: thin plate (2 pi)
    // (Mach, per rad) points of the section's slope against Mach; when not empty it replaces
    // liftSlope_perRad (FinSet::liftSlopeTable).
    std::vector<std::pair<double, double>> liftSlopeByMach;
    bool dragOverridden = false;  // a C_D override covers it (RocketGeometry::cdOverride)
    // The first fin's angle about the rocket's axis (FinSet::rotation_rad, plus the angle of the
    // pod instance it sits on: see PodGeometry::instanceAngle_rad).
    double rotation_rad = 0;
    // The body part the fins sit on, as an identity (0: not known, e.g. a geometry built by
    // hand): fin-fin interference counts the sets on the same part only (AeroBuildUp).
    std::uintptr_t mountId = 0;
};

struct Protuberance {
    enum Kind { Lug, Button } kind = Lug;
    std::string name;
    double x_m = 0;            // fore end
    double length_m = 0;
    double frontalArea_m2 = 0; // all of them together
    double wettedArea_m2 = 0;
    int count = 1;
    bool dragOverridden = false;  // a C_D override covers it (RocketGeometry::cdOverride)
};

struct TubeFinGeometry {       // a TubeFinSet, flattened
    std::string name;
    double x_m = 0;            // fore end of the tubes
    int count = 0;
    double length_m = 0, outerRadius_m = 0, innerRadius_m = 0;
    double bodyRadius_m = 0;   // of the body tube they sit on
    double roughness_m = 0;
    bool dragOverridden = false;  // a C_D override covers it (RocketGeometry::cdOverride)
    double angle_rad = 0;      // of the first tube, for drawing
    double axisDistance_m() const { return bodyRadius_m + outerRadius_m; }
};

// One pod or booster set as the parts of one of its instances (positions from the rocket's nose
// tip; each instance's own axis, `radialDistance_m` off the rocket's) and how many instances it
// has (a set inside a set's instance multiplies). Aerodynamics counts every instance's nose,
// body, fins and tube fins (AeroBuildUp).
struct PodGeometry {
    std::string name;
    int instances = 1;
    double radialDistance_m = 0;
    double angleOffset_rad = 0;  // of the first instance about the rocket's axis
    // Instance i's angle, the instances spread evenly from angleOffset_rad (a pod set inside a
    // pod set is taken as one set of instances * count spread evenly: an approximation of its
    // angles, which only the normal force of 1- and 2-fin sets on it depends on).
    double instanceAngle_rad(int i) const { return angleOffset_rad + 2 * M_PI * i / std::max(1, instances); }
    std::vector<BodySegment> body;  // fore to aft; empty for a set of fins on a phantom tube
    std::vector<FinGeometry> fins;
    std::vector<TubeFinGeometry> tubeFins;  // on the instance's own tubes (bodyRadius_m: theirs)
    std::vector<Protuberance> protuberances;
};

struct RocketGeometry {
    std::vector<BodySegment> body;  // fore to aft, contiguous
    std::vector<FinGeometry> fins;
    std::vector<TubeFinGeometry> tubeFins;
    std::vector<Protuberance> protuberances;
    std::vector<PodGeometry> pods;  // pod and booster sets, beside the body
    double length_m = 0;
    double referenceRadius_m = 0;   // largest body radius (OpenRocket's reference)
    double aftRadius_m = 0;         // radius at the aft end (base drag)
    double aftGuideX_m = 0;         // aft end of the aft-most rail guide; length if none
    // The parts' C_D overrides (OpenRocket's): the sum of the override of every outer part that
    // overrides its C_D and is not covered by an ancestor's override of its contents, referred
    // to referenceArea_m2() at every Mach. The friction, pressure and base drag of every part
    // they cover (dragOverridden) are not computed.
    double cdOverride = 0;
    double referenceArea_m2() const;
    double referenceLength_m() const { return 2 * referenceRadius_m; }
};

// Throws InputError if the rocket has no body or an invalid one (zero reference radius).
RocketGeometry buildGeometry(const Rocket& rocket);

// A part with everything below it, about the nose tip, every override in the subtree applied
// (the part's own too).
MassProperties massWithContents(const Component& c);
// Dry mass (everything but the motor) about the nose tip, with part, stage and rocket overrides.
MassProperties dryMass(const Rocket& rocket);

struct MotorMountInfo {
    bool found = false;
    std::string name;
    double aftX_m = 0;       // where the motor's aft end sits (tube aft end + overhang)
    double innerRadius_m = 0;
    double foreX_m = 0;      // the tube's fore end
    const Component* tube = nullptr;  // the mount itself (null when not found)
    // A cluster's motor positions about the rocket's axis (InnerTube::clusterOffsets); empty for
    // a single tube: one motor on the axis.
    std::vector<LateralOffset> instances;
};
// The mount a body tube or inner tube makes (found = false for any other part).
MotorMountInfo mountInfo(const Component& tube);
// Why a motor of this diameter and length does not fit the mount: wider than its bore, longer
// than the tube with its overhang (the motor would reach past the tube's fore end). Empty if it
// fits or there is no mount.
std::vector<std::string> motorFitProblems(const MotorMountInfo& mount, double motorDiameter_m, double motorLength_m);
// The first component of the subtree `root` (the rocket, or one stage of it) flagged as motor
// mount (depth first); else its aft-most inner tube or, failing that, its aft-most body tube
// with its aft end as mount.
MotorMountInfo findMotorMount(const Component& root);
// The mount of the design's motor: findMotorMount of the rocket's aft-most stage (the whole
// rocket's if it has no stage). Upper stages hold their own motors in their own mounts.
MotorMountInfo findDesignMotorMount(const Rocket& rocket);
// The mount of a pod or booster set's motor (model/PodSet.h): findMotorMount of the set, its
// `instances` one copy per instance of the set and per cluster tube of the instance's mount,
// each at the instance's place across the rocket's axis (PodSet::instanceOffsets) plus the
// tube's own. The one reading of where a set's motors sit, for the flight
// (sim/FlightSetup.cpp), the stability of each stack (sim/StackStability.h) and the profile.
MotorMountInfo setMotorMount(const PodSet& set);

struct RecoveryInfo {
    std::string name;
    double cdArea_m2 = 0;    // C_D x reference area
    double cd = 0, area_m2 = 0;
    DeployEvent event = DeployEvent::Apogee;
    double delay_s = 0;
    double altitude_m = 0;   // above ground, for DeployEvent::Altitude
    double mass_kg = 0;
    // Flight times of the events of the device's own stage, set by the flight set-up from its
    // staging plan: its motor's ejection charge (DeployEvent::Ejection), the stage's separation
    // (DeployEvent::Separation) and the separation of the stage below (LowerSeparation), the
    // delay added to both separations. Infinite: never (no motor, a plugged one; the uppermost
    // stage never separates, the aft-most has none below).
    double ejectionTime_s = std::numeric_limits<double>::infinity();
    double separationTime_s = std::numeric_limits<double>::infinity();
    double lowerSeparationTime_s = std::numeric_limits<double>::infinity();
};
// The recovery devices of the subtree `root` (the rocket, or one stage of it), with those of its
// pod sets (one device standing for a set's instances: their drag area and mass together); a
// booster set's are its own, for its flight after separation, and not listed.
std::vector<RecoveryInfo> recoveryDevices(const Component& root);

} // namespace loft
