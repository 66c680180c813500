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

protected:
    std::unique_ptr<Component> cloneSelf() const override { return std::make_unique<InnerTube>(); }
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
