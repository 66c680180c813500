#include "model/InnerParts.h"

#include "model/BodyOfRevolution.h"
#include "model/ShapedBody.h"

#include <cmath>

namespace loft {

static const std::vector<PropertySpec>* innerTubeSpecs()
{
    static const std::vector<PropertySpec> specs = [] {
        std::vector<PropertySpec> own = tubeSpecs(0.2, 0.0145, 0.0005);
        own.push_back({"cluster_count", "Cluster tubes", Quantity::Count, 1, 1, 64, false, {},
                       "How many tubes (and motors) this cluster holds; 1 = a single tube on the axis"});
        own.push_back({"cluster_arrangement", "Cluster arrangement", Quantity::Choice, 0, 0, 1, false,
                       {"ring", "row"}, "The tubes on a circle or in a straight row"});
        own.push_back({"cluster_scale", "Cluster spacing", Quantity::Ratio, 1, 0, 100, false, {},
                       "Centre-to-centre spacing of neighbouring tubes in tube diameters (1 = touching)"});
        own.push_back({"cluster_rotation", "Cluster rotation", Quantity::Angle, 0, -2 * M_PI, 2 * M_PI, false, {},
                       "Angle of the first tube from the body's y axis"});
        auto s = withCommonSpecs(680, Quantity::Density, std::move(own));
        s[Component::AxialMethodP].defaultValue = static_cast<double>(AxialMethod::Bottom);
        return s;
    }();
    return &specs;
}

InnerTube::InnerTube() : Component(ComponentType::InnerTube, innerTubeSpecs(), "Inner tube") {}

void InnerTube::copyExtraFrom(const Component& o)
{
    const auto& t = static_cast<const InnerTube&>(o);
    motor = t.motor;
    configurationMotors = t.configurationMotors;
}

MassProperties InnerTube::computedMass() const
{
    return tubeMass(outerRadius(), innerRadius(), length(), prop(DensityP));
}

std::vector<LateralOffset> InnerTube::clusterOffsets() const
{
    return loft::clusterOffsets(static_cast<int>(prop(ClusterCount)),
                                static_cast<ClusterArrangement>(static_cast<int>(prop(ClusterArrangementP))),
                                outerRadius(), prop(ClusterScale), prop(ClusterRotation));
}

double parentInnerRadius(const Component& c)
{
    const Component* p = c.parent();
    if (!p)
        return 0;
    if (p->type() == ComponentType::BodyTube)
        return static_cast<const BodyTube*>(p)->innerRadius();
    if (p->type() == ComponentType::InnerTube)
        return static_cast<const InnerTube*>(p)->innerRadius();
    if (p->type() == ComponentType::NoseCone || p->type() == ComponentType::Transition) {
        const auto* s = static_cast<const ShapedBody*>(p);
        const double x = c.absoluteX() - p->absoluteX();
        return std::max(0.0, p->outerRadiusAt(x) - s->thickness());
    }
    return 0;
}

static const std::vector<PropertySpec>* ringSpecs()
{
    static const std::vector<PropertySpec> specs = withCommonSpecs(630, Quantity::Density, {
        {"length", "Thickness", Quantity::Length, 0.005, 0, 1, true, {}, ""},
        {"outer_radius", "Outer radius", Quantity::Length, 0, 0, 10, false, {},
         "0 = fit the parent tube"},
        {"inner_radius", "Inner radius", Quantity::Length, 0.0145, 0, 10, false, {}, ""},
    });
    return &specs;
}

CenteringRing::CenteringRing()
    : Component(ComponentType::CenteringRing, ringSpecs(), "Centering ring")
{
}

double CenteringRing::outerRadius() const
{
    return prop(OuterRadius) > 0 ? prop(OuterRadius) : parentInnerRadius(*this);
}

MassProperties CenteringRing::computedMass() const
{
    return tubeMass(outerRadius(), std::min(innerRadius(), outerRadius()), length(), prop(DensityP));
}

static const std::vector<PropertySpec>* bulkheadSpecs()
{
    static const std::vector<PropertySpec> specs = withCommonSpecs(630, Quantity::Density, {
        {"length", "Thickness", Quantity::Length, 0.005, 0, 1, true, {}, ""},
        {"outer_radius", "Outer radius", Quantity::Length, 0, 0, 10, false, {},
         "0 = fit the parent tube"},
    });
    return &specs;
}

Bulkhead::Bulkhead() : Component(ComponentType::Bulkhead, bulkheadSpecs(), "Bulkhead") {}

double Bulkhead::outerRadius() const
{
    return prop(OuterRadius) > 0 ? prop(OuterRadius) : parentInnerRadius(*this);
}

MassProperties Bulkhead::computedMass() const
{
    return tubeMass(outerRadius(), 0, length(), prop(DensityP));
}

} // namespace loft
