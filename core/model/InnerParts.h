#pragma once
// Parts inside the airframe: inner tubes (motor mounts, couplers), centering rings, bulkheads.
// An inner tube may be a cluster (cluster_count > 1, model/ClusterPattern.h): its motor is then
// one copy per tube at the cluster's positions (mass, inertia and thrust, sim/FlightSetup.h); the
// tube's own mass stays one tube's (the .ork importer multiplies a cluster's tubes and the parts
// inside them by N with mass overrides, on the axis, as before).
// An outer radius of 0 on a ring or bulkhead means "fit the parent": the parent tube's inner
// radius (OpenRocket's automatic radius).
#include "model/BodyTube.h"
#include "model/ClusterPattern.h"
#include "model/MotorConfiguration.h"

#include <map>
#include <string>

namespace loft {

class InnerTube : public Component {
public:
    enum Property { Length = CommonCount, OuterRadius, Thickness, MotorMount, MotorOverhang,
                    ClusterCount, ClusterArrangementP, ClusterScale, ClusterRotation };
    InnerTube();
    double length() const override { return prop(Length); }
    double outerRadius() const { return prop(OuterRadius); }
    double innerRadius() const { return std::max(0.0, outerRadius() - prop(Thickness)); }
    bool isMotorMount() const { return prop(MotorMount) != 0.0; }
    double motorOverhang() const { return prop(MotorOverhang); }
    // Where each of the cluster's motors sits about the rocket's axis (one, on it, for a single
    // tube).
    std::vector<LateralOffset> clusterOffsets() const;
    MassProperties computedMass() const override;

    // A motor of the tube's own (issue 11: several motor mounts per stage). Contract:
    //  - only an inner tube among a stage's own parts that is NOT that stage's motor mount
    //    (findMotorMount of the stage, model/Assembly.h) may hold one: the stage's mount burns
    //    the stage's motor (the design's for the aft-most stage, Stage::motorRef above it), one
    //    home for each; sim/FlightSetup.cpp refuses (InputError) a motor in the stage's own mount
    //    or in a mount inside a pod or booster set;
    //  - it carries its reference and numbers, ejection delay / plugged, and its ignition rule
    //    (MountMotor::ignitionEvent: Automatic is launch in the aft-most stage and the ejection
    //    of the stage below above it, as for a stage; ignitionDelay_s after that event), timed
    //    by the stage's staging plan (sim/StagingPlan.h mountTimes);
    //  - it lights nothing and separates nothing: the stage's events (burnout, ejection for the
    //    stage above, its separation) stay those of the stage's own motor;
    //  - a cluster tube flies one copy per tube, as the stage's mount does.
    // Empty (MountMotor::empty) for every tube of a design that does not set it.
    MountMotor motor;
    // Its motor in each named configuration that gives it another (as Stage::configurationMotors);
    // a configuration without an entry flies `motor`.
    std::map<std::string, MountMotor> configurationMotors;
    bool hasOwnMotor() const { return !motor.empty(); }

protected:
    std::unique_ptr<Component> cloneSelf() const override { return std::make_unique<InnerTube>(); }
    void copyExtraFrom(const Component& o) override;
};

// Inner radius of the tube-like parent of `c` (body tube or inner tube), 0 if none.
double parentInnerRadius(const Component& c);

class CenteringRing : public Component {
public:
    enum Property { Length = CommonCount, OuterRadius, InnerRadius };
    CenteringRing();
    double length() const override { return prop(Length); }
    double outerRadius() const;  // resolves automatic (0)
    double innerRadius() const { return prop(InnerRadius); }
    MassProperties computedMass() const override;

protected:
    std::unique_ptr<Component> cloneSelf() const override { return std::make_unique<CenteringRing>(); }
};

class Bulkhead : public Component {
public:
    enum Property { Length = CommonCount, OuterRadius };
    Bulkhead();
    double length() const override { return prop(Length); }
    double outerRadius() const;  // resolves automatic (0)
    MassProperties computedMass() const override;

protected:
    std::unique_ptr<Component> cloneSelf() const override { return std::make_unique<Bulkhead>(); }
};

} // namespace loft
