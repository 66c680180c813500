#include "model/PodSet.h"

#include <algorithm>
#include <cmath>

namespace loft {

namespace {
// Placed by default with its aft end at its parent tube's aft end (as OpenRocket's boosters).
std::vector<PropertySpec> podSpecs()
{
    std::vector<PropertySpec> s = withCommonSpecs(0, Quantity::Density, {
        {"instance_count", "Instances", Quantity::Count, 2, 1, 32, false, {},
         "Number of identical copies, spread evenly around the body"},
        {"radial_distance", "Radial distance", Quantity::Length, 0.05, 0, 100, false, {},
         "From the rocket's axis to each copy's axis"},
        {"angle_offset", "Angle offset", Quantity::Angle, 0, -2 * M_PI, 2 * M_PI, false, {},
         "Angle of the first copy about the rocket's axis"},
    });
    s[Component::AxialMethodP].defaultValue = static_cast<double>(AxialMethod::Bottom);
    return s;
}

const std::vector<PropertySpec>* podSetSpecs()
{
    static const std::vector<PropertySpec> specs = podSpecs();
    return &specs;
}

const std::vector<PropertySpec>* boosterSetSpecs()
{
    static const std::vector<PropertySpec> specs = [] {
        std::vector<PropertySpec> s = podSpecs();
        // The choices of a Stage's separation_event (model/Rocket.h: SeparationEvent).
        s.push_back({"separation_event", "Separates at", Quantity::Choice, 0, 0, 4, false,
                     {"ejection", "burnout", "upper_ignition", "launch", "never"},
                     "What separates the boosters from the body: their own motor's ejection "
                     "charge or burnout, the ignition of the stage above, launch, never"});
        s.push_back({"separation_delay", "Separation delay", Quantity::Time, 0, 0, 1000, false, {},
                     "Time from the separation event to the separation"});
        s.push_back({"motor_delay", "Motor ejection delay", Quantity::Time, 0, 0, 100, false, {},
                     "From the boosters' burnout to their ejection charge"});
        s.push_back({"motor_plugged", "Motor plugged", Quantity::Flag, 0, 0, 1, false, {},
                     "The boosters' motors have no ejection charge"});
        return s;
    }();
    return &specs;
}
} // namespace

PodSet::PodSet() : PodSet(ComponentType::PodSet, podSetSpecs()) {}

PodSet::PodSet(ComponentType t, const std::vector<PropertySpec>* specs)
    : Component(t, specs, t == ComponentType::BoosterSet ? "Booster set" : "Pod set")
{
}

BoosterSet::BoosterSet() : PodSet(ComponentType::BoosterSet, boosterSetSpecs()) {}

double PodSet::instanceAngle_rad(int i) const
{
    const int n = std::max(1, instanceCount());
    return angleOffset_rad() + 2 * M_PI * i / n;
}

double PodSet::length() const
{
    double L = 0;
    for (const auto& c : children())
        if (c->isBodyComponent())
            L += c->length();
    return L;
}

std::vector<LateralOffset> PodSet::instanceOffsets() const
{
    std::vector<LateralOffset> out;
    const double d = radialDistance_m();
    for (int i = 0; i < std::max(1, instanceCount()); ++i)
        out.push_back(offsetAt(d, instanceAngle_rad(i)));
    return out;
}

MassProperties PodSet::instancesMass(const MassProperties& one) const
{
    const double n = std::max(1, instanceCount());
    const double d2 = radialDistance_m() * radialDistance_m();
    MassProperties m = one;
    m.mass_kg = n * one.mass_kg;
    // Parallel-axis theorem: each copy's axis lies d from the rocket's. About the roll axis the
    // whole d^2 counts; about a transverse axis through the axis, d^2 sin^2(angle), whose mean
    // over the two transverse axes is d^2 / 2 for any count (and each axis's value for 3 or
    // more evenly spread copies). A single pod's CG off the axis is not represented: Loft's
    // mass model is axially symmetric (MassProperties.h).
    m.ixx_kgm2 = n * (one.ixx_kgm2 + one.mass_kg * d2);
    m.iyy_kgm2 = n * (one.iyy_kgm2 + 0.5 * one.mass_kg * d2);
    return m;
}

int instanceMultiplier(const Component& c)
{
    int n = 1;
    for (const Component* a = c.parent(); a; a = a->parent())
        if (isInstanceSet(a->type()))
            n *= std::max(1, static_cast<const PodSet*>(a)->instanceCount());
    return n;
}

const BoosterSet* enclosingBoosterSet(const Component& c)
{
    for (const Component* a = &c; a; a = a->parent())
        if (a->type() == ComponentType::BoosterSet)
            return static_cast<const BoosterSet*>(a);
    return nullptr;
}

BoosterSet* enclosingBoosterSet(Component& c)
{
    return const_cast<BoosterSet*>(enclosingBoosterSet(static_cast<const Component&>(c)));
}

std::vector<const BoosterSet*> separatingBoosterSets(const Component& rocket)
{
    std::vector<const BoosterSet*> found;
    for (const auto& stage : rocket.children())
        if (stage->type() == ComponentType::Stage)
            visitOwnParts(*stage, [&](const Component& c) {
                if (c.type() == ComponentType::BoosterSet)
                    found.push_back(static_cast<const BoosterSet*>(&c));
            });
    return found;
}

bool isInstanceSet(ComponentType t)
{
    return t == ComponentType::PodSet || t == ComponentType::BoosterSet;
}

void visitOwnParts(const Component& root, const std::function<void(const Component&)>& f)
{
    f(root);
    for (const auto& c : root.children()) {
        if (isInstanceSet(c->type()))
            f(*c);
        else
            visitOwnParts(*c, f);
    }
}

} // namespace loft
