#include "model/Rocket.h"

namespace loft {

static std::vector<PropertySpec> overrideSpecs()
{
    return {
        {"override_mass", "Override total mass", Quantity::Flag, 0, 0, 1, false, {}, ""},
        {"mass", "Total mass (no motor)", Quantity::Mass, 0, 0, 1e5, false, {},
         "Weighed mass without motor, used when override is on"},
        {"override_cg", "Override CG", Quantity::Flag, 0, 0, 1, false, {}, ""},
        {"cg", "CG from nose tip (no motor)", Quantity::Length, 0, -100, 100, false, {},
         "Balanced CG without motor, used when override is on"},
        {"override_inertia", "Override inertia", Quantity::Flag, 0, 0, 1, false, {}, ""},
        {"ixx", "Roll inertia", Quantity::Inertia, 0, 0, 1e6, false, {}, "About the long axis"},
        {"iyy", "Pitch inertia", Quantity::Inertia, 0, 0, 1e6, false, {},
         "About a transverse axis through the CG"},
        {"override_cd", "Override C_D", Quantity::Flag, 0, 0, 1, false, {}, ""},
        {"part_cd", "Drag coefficient", Quantity::Ratio, 0, 0, 100, false, {},
         "Zero-lift C_D of everything in it, referred to the rocket's reference area, at every "
         "Mach (OpenRocket's override: an assembly's always covers its parts)"},
    };
}

static const std::vector<PropertySpec>* rocketSpecs()
{
    static const std::vector<PropertySpec> specs = overrideSpecs();
    return &specs;
}

// The choice names are the file's (and OpenRocket's, but for "lower_" where OpenRocket says
// "burnout" / "ejection" of the stage below).
static const std::vector<PropertySpec>* stageSpecs()
{
    static const std::vector<PropertySpec> specs = [] {
        std::vector<PropertySpec> s = overrideSpecs();
        s.push_back({"separation_event", "Separates at", Quantity::Choice, 0, 0, 4, false,
                     {"ejection", "burnout", "upper_ignition", "launch", "never"},
                     "What separates this stage from the stage above: its own motor's ejection "
                     "charge or burnout, the ignition of the stage above, launch, never"});
        s.push_back({"separation_delay", "Separation delay", Quantity::Time, 0, 0, 1000, false, {},
                     "Time from the separation event to the separation"});
        s.push_back({"ignition_event", "Motor ignites at", Quantity::Choice, 0, 0, 4, false,
                     {"automatic", "launch", "lower_burnout", "lower_ejection", "never"},
                     "Automatic: at launch for the aft-most stage, at the ejection charge of "
                     "the stage below for any other"});
        s.push_back({"ignition_delay", "Ignition delay", Quantity::Time, 0, 0, 1000, false, {},
                     "Time from the ignition event to the ignition"});
        s.push_back({"motor_delay", "Motor ejection delay", Quantity::Time, 0, 0, 100, false, {},
                     "From this stage's burnout to its ejection charge (stages above the "
                     "aft-most; the aft-most stage's is the simulation's)"});
        s.push_back({"motor_plugged", "Motor plugged", Quantity::Flag, 0, 0, 1, false, {},
                     "The stage's motor has no ejection charge"});
        return s;
    }();
    return &specs;
}

AssemblyOverrides::AssemblyOverrides(ComponentType t, const std::vector<PropertySpec>* specs, std::string name)
    : Component(t, specs, std::move(name))
{
}

MassProperties AssemblyOverrides::applyOverrides(MassProperties m) const
{
    if (prop(OverrideMassP) != 0.0) {
        const double scale = m.mass_kg > 0 ? prop(MassP) / m.mass_kg : 0.0;
        m.ixx_kgm2 *= scale;
        m.iyy_kgm2 *= scale;
        m.mass_kg = prop(MassP);
    }
    if (prop(OverrideCgP) != 0.0)
        m.cg_m = absoluteX() + prop(CgP);
    if (prop(OverrideInertiaP) != 0.0) {
        m.ixx_kgm2 = prop(IxxP);
        m.iyy_kgm2 = prop(IyyP);
    }
    return m;
}

Stage::Stage() : AssemblyOverrides(ComponentType::Stage, stageSpecs(), "Sustainer") {}

void Stage::copyExtraFrom(const Component& o)
{
    const auto& s = static_cast<const Stage&>(o);
    motorRef = s.motorRef;
    motorSettings = s.motorSettings;
    motor = s.motor;
    configurationMotors = s.configurationMotors;
    configurationSeparations = s.configurationSeparations;
}

double Stage::length() const
{
    // The stage spans from its fore end to the aft end of its last body component.
    double end = absoluteX();
    for (const auto& c : children())
        if (c->isBodyComponent())
            end = std::max(end, c->absoluteX() + c->length());
    return end - absoluteX();
}

Rocket::Rocket() : AssemblyOverrides(ComponentType::Rocket, rocketSpecs(), "Rocket") {}

double Rocket::length() const
{
    double L = 0;
    for (const auto& s : children())
        L += s->length();
    return L;
}

void Rocket::componentChanged(Component& c, unsigned flags)
{
    if (listener_)
        listener_(c, flags);
}

void Rocket::copyExtraFrom(const Component& o)
{
    const auto& r = static_cast<const Rocket&>(o);
    designer = r.designer;
    comment = r.comment;
}

std::unique_ptr<Rocket> Rocket::cloneRocket() const
{
    std::unique_ptr<Component> c = clone();
    return std::unique_ptr<Rocket>(static_cast<Rocket*>(c.release()));
}

const Stage* stageOf(const Component* c)
{
    for (; c; c = c->parent())
        if (c->type() == ComponentType::Stage)
            return static_cast<const Stage*>(c);
    return nullptr;
}

Stage* stageOf(Component* c)
{
    return const_cast<Stage*>(stageOf(static_cast<const Component*>(c)));
}

std::unique_ptr<Rocket> rocketOfStages(const Rocket& rocket, size_t first, size_t last)
{
    std::unique_ptr<Rocket> r = rocket.cloneRocket();
    const size_t n = r->children().size();
    for (size_t i = n; i-- > 0;)
        if (i < first || i > last)
            r->takeChild(i);
    return r;
}

} // namespace loft
