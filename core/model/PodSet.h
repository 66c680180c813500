#pragma once
// Pod sets and parallel booster sets (OpenRocket's <podset> and <parallelstage>): N identical
// copies ("instances") of their own parts beside the body they sit on, at `radial_distance`
// from the rocket's axis and spread evenly in angle from `angle_offset`. A set is placed along
// its parent body tube by the common axial method and offset; its body parts (nose cones, body
// tubes, transitions) stack from its fore end as a stage's do, and hold their own fins, inner
// tubes, masses and recovery devices.
//
// Everything a set holds counts once per instance: mass and inertia (each instance's transverse
// and roll inertia moved to the rocket's axis by the parallel-axis theorem; a symmetric set keeps
// the CG on the axis), and every instance's nose, body and fins give their own normal force and
// drag at their own axial position (model/Assembly.h: RocketGeometry::pods). The set itself has
// no mass or area of its own.
//
// A set may hold a motor (motorRef, motorSettings, motor: as a Stage's), in the mount its
// instance holds (findMotorMount of the set), one copy per instance at the instance's place
// (sim/FlightSetup.h: MountedMotor::instances). A pod set's motor lights with its stage (at
// launch in the aft-most stage); in a .loft file it is the set's <motor> element.
//
// A booster set is a stage beside the body: its motor lights at launch, it separates by its own
// rule (the choices and meaning of a Stage's separation_event, model/Rocket.h) and its delay,
// and it flies on as a body of its own with its own recovery devices (sim/FlightSetup.cpp).
#include "model/ClusterPattern.h"
#include "model/Component.h"
#include "model/MotorConfiguration.h"
#include "model/MotorSettings.h"

#include <map>
#include <memory>
#include <vector>

namespace loft {

class Motor;

class PodSet : public Component {
public:
    enum Property { InstanceCountP = CommonCount, RadialDistanceP, AngleOffsetP, Count };
    PodSet();
    int instanceCount() const { return static_cast<int>(prop(InstanceCountP)); }
    double radialDistance_m() const { return prop(RadialDistanceP); }  // rocket axis to each instance's axis
    double angleOffset_rad() const { return prop(AngleOffsetP); }        // of the first instance
    // The angle of instance i (0 .. count-1) about the rocket's axis.
    double instanceAngle_rad(int i) const;
    double length() const override;  // sum of its body parts
    // Mass of everything below the set, once per instance, in the set's local frame (x from
    // its fore end) with the instances' inertia about the rocket's axis.
    MassProperties instancesMass(const MassProperties& oneInstance) const;
    // Where each instance's axis sits across the rocket's (model/ClusterPattern.h): radial
    // distance at instanceAngle_rad from the body's y axis.
    std::vector<LateralOffset> instanceOffsets() const;

    // The motor of each instance, as a Stage's: a reference (empty: none), the design's numbers
    // for it, and, when a reference cannot name it, the exact curve (set by the .ork importer;
    // not written to .loft files, motorRef is). Immutable, shared between copies.
    std::string motorRef;
    MotorSettings motorSettings;
    std::shared_ptr<const Motor> motor;
    bool hasMotor() const { return motor || !motorRef.empty(); }
    // Its motor in each named configuration that gives it one (model/MotorConfiguration.h), by
    // configuration name; a configuration without an entry flies the fields above.
    std::map<std::string, MountMotor> configurationMotors;

protected:
    PodSet(ComponentType t, const std::vector<PropertySpec>* specs);
    std::unique_ptr<Component> cloneSelf() const override { return std::make_unique<PodSet>(); }
    void copyExtraFrom(const Component& o) override
    {
        const auto& p = static_cast<const PodSet&>(o);
        motorRef = p.motorRef;
        motorSettings = p.motorSettings;
        motor = p.motor;
        configurationMotors = p.configurationMotors;
    }
};

class BoosterSet : public PodSet {
public:
    enum Property { SeparationEventP = PodSet::Count, SeparationDelayP, MotorDelayP, MotorPluggedP, Count };
    BoosterSet();
    int separationEvent() const { return static_cast<int>(prop(SeparationEventP)); }  // SeparationEvent
    double separationDelay_s() const { return prop(SeparationDelayP); }
    double motorDelay_s() const { return prop(MotorDelayP); }
    bool motorPlugged() const { return prop(MotorPluggedP) != 0.0; }

    // Its motor (PodSet::motorRef, motor) lights at launch.

    // Its separation rule in each named configuration that gives it another, by configuration
    // name (as a Stage's); a configuration without an entry separates it by the properties above.
    // A configuration may also switch the whole set off, by name (MotorConfiguration::
    // inactiveStages).
    std::map<std::string, SeparationRule> configurationSeparations;

protected:
    std::unique_ptr<Component> cloneSelf() const override { return std::make_unique<BoosterSet>(); }
    void copyExtraFrom(const Component& o) override
    {
        PodSet::copyExtraFrom(o);
        configurationSeparations = static_cast<const BoosterSet&>(o).configurationSeparations;
    }
};

// How many copies of `c` the rocket holds: the product of the instance counts of the sets
// around it (1 outside any set).
int instanceMultiplier(const Component& c);
// The booster set `c` belongs to (itself, or the innermost around it); null outside any.
const BoosterSet* enclosingBoosterSet(const Component& c);
BoosterSet* enclosingBoosterSet(Component& c);
// The booster sets a flight separates from the rocket (sim/FlightSetup.cpp), each by its own
// rule from the stage that holds it: every one among the own parts (visitOwnParts) of each of
// the rocket's stages, stages fore to aft, each stage's in visiting order. A booster set inside
// a pod or booster set is not among them: it flies attached to its set for the whole flight.
std::vector<const BoosterSet*> separatingBoosterSets(const Component& rocket);
// True for a pod set or a booster set.
bool isInstanceSet(ComponentType t);
// Visits `root` and its descendants (parents before children), and each pod or booster set below
// `root`, but not what such a set holds: the parts of the body itself, one instance each.
void visitOwnParts(const Component& root, const std::function<void(const Component&)>& f);

} // namespace loft
