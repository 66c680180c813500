#include "model/Component.h"

#include "model/BodyTube.h"
#include "model/FinSet.h"
#include "model/InnerParts.h"
#include "model/MassComponent.h"
#include "model/NoseCone.h"
#include "model/PodSet.h"
#include "model/Protuberances.h"
#include "model/RecoveryDevice.h"
#include "model/Rocket.h"
#include "model/Transition.h"
#include "model/TubeFinSet.h"
#include "util/InputError.h"

#include <algorithm>
#include <cstring>

namespace loft {

namespace {
struct TypeInfo {
    ComponentType type;
    const char* key;
    const char* label;
};
const TypeInfo kTypes[] = {
    {ComponentType::Rocket, "rocket", "Rocket"},
    {ComponentType::Stage, "stage", "Stage"},
    {ComponentType::NoseCone, "nosecone", "Nose cone"},
    {ComponentType::BodyTube, "bodytube", "Body tube"},
    {ComponentType::Transition, "transition", "Transition"},
    {ComponentType::TrapezoidalFinSet, "trapezoidfinset", "Trapezoidal fin set"},
    {ComponentType::EllipticalFinSet, "ellipticalfinset", "Elliptical fin set"},
    {ComponentType::FreeformFinSet, "freeformfinset", "Free-form fin set"},
    {ComponentType::LaunchLug, "launchlug", "Launch lug"},
    {ComponentType::RailButton, "railbutton", "Rail buttons"},
    {ComponentType::InnerTube, "innertube", "Inner tube"},
    {ComponentType::CenteringRing, "centeringring", "Centering ring"},
    {ComponentType::Bulkhead, "bulkhead", "Bulkhead"},
    {ComponentType::MassComponent, "masscomponent", "Mass component"},
    {ComponentType::Parachute, "parachute", "Parachute"},
    {ComponentType::Streamer, "streamer", "Streamer"},
    {ComponentType::PodSet, "podset", "Pod set"},
    {ComponentType::BoosterSet, "boosterset", "Booster set"},
    {ComponentType::TubeFinSet, "tubefinset", "Tube fin set"},
};

// Roughness heights per finish, in the spirit of techdoc Table 3.2 (OpenRocket's finish names).
const double kFinishRoughness_m[] = {500e-6, 150e-6, 60e-6, 20e-6, 2e-6, 0.0};
} // namespace

const char* typeKey(ComponentType t)
{
    for (const auto& i : kTypes)
        if (i.type == t)
            return i.key;
    return "component";
}

const char* typeLabel(ComponentType t)
{
    for (const auto& i : kTypes)
        if (i.type == t)
            return i.label;
    return "Component";
}

bool typeFromKey(const std::string& key, ComponentType* out)
{
    for (const auto& i : kTypes)
        if (key == i.key) {
            *out = i.type;
            return true;
        }
    return false;
}

const std::vector<std::string>& finishNames()
{
    static const std::vector<std::string> names{"rough", "unfinished", "normal", "smooth",
                                                "polished", "mirror"};
    return names;
}

std::vector<PropertySpec> withCommonSpecs(double defaultDensity, Quantity densityQuantity,
                                          std::vector<PropertySpec> own)
{
    std::vector<PropertySpec> s;
    s.push_back({"axial_method", "Position relative to", Quantity::Choice, 0, 0, 4, false,
                 {"after", "top", "middle", "bottom", "absolute"},
                 "after: behind the previous sibling; top/middle/bottom: aligned in the parent; "
                 "absolute: from the nose tip"});
    s.push_back({"axial_offset", "Axial offset", Quantity::Length, 0, -100, 100, false, {},
                 "Shift from the chosen reference, positive aft"});
    s.push_back({"override_mass", "Override mass", Quantity::Flag, 0, 0, 1, false, {}, ""});
    s.push_back({"mass", "Mass", Quantity::Mass, 0, 0, 1e4, false, {},
                 "Measured mass of this part (used when override is on)"});
    s.push_back({"override_subcomponents_mass", "Mass covers contents", Quantity::Flag, 0, 0, 1, false, {},
                 "The mass override is this part's with everything inside it (OpenRocket's "
                 "\"override for all subcomponents\"); their CG stays the computed one"});
    s.push_back({"override_cg", "Override CG", Quantity::Flag, 0, 0, 1, false, {}, ""});
    s.push_back({"cg", "CG from fore end", Quantity::Length, 0, -100, 100, false, {},
                 "Measured CG of this part (used when override is on)"});
    s.push_back({"override_subcomponents_cg", "CG covers contents", Quantity::Flag, 0, 0, 1, false, {},
                 "The CG override is that of this part with everything inside it"});
    s.push_back({"override_cd", "Override C_D", Quantity::Flag, 0, 0, 1, false, {}, ""});
    s.push_back({"part_cd", "Drag coefficient", Quantity::Ratio, 0, 0, 100, false, {},
                 "Zero-lift C_D of this part referred to the rocket's reference area (the "
                 "largest body cross-section), at every Mach; replaces its computed friction, "
                 "pressure and base drag"});
    s.push_back({"override_subcomponents_cd", "C_D covers contents", Quantity::Flag, 0, 0, 1, false, {},
                 "The C_D override is that of this part with everything attached to it: their "
                 "own drag is not computed"});
    s.push_back({"density", "Material density", densityQuantity, defaultDensity, 0, 1e5, false,
                 {}, "Density of the material the part is made of"});
    s.push_back({"finish", "Surface finish", Quantity::Choice, 2, 0, 5, false, finishNames(),
                 "Roughness of the outer surface, for skin friction"});
    for (auto& o : own)
        s.push_back(std::move(o));
    return s;
}

Component::Component(ComponentType type, const std::vector<PropertySpec>* specs, std::string name)
    : type_(type), name_(std::move(name)), props_(specs)
{
}

Component::~Component() = default;

const std::string& Component::materialName(int densityIndex) const
{
    static const std::string none;
    const auto it = materials_.find(densityIndex);
    return it == materials_.end() ? none : it->second;
}

void Component::setMaterialName(int densityIndex, const std::string& m)
{
    if (m.empty())
        materials_.erase(densityIndex);
    else
        materials_[densityIndex] = m;
}

void Component::setName(const std::string& n)
{
    name_ = n;
    notify(ChangeName);
}

void Component::setProperty(int index, double value)
{
    props_.set(index, value);
    notify(ChangeGeometry | ChangeMass | ChangeAero);
}

void Component::setProperty(const std::string& key, double value)
{
    const int i = props_.indexOf(key);
    if (i < 0)
        throw InputError({"", 0, key}, std::string("a ") + typeLabel(type_) + " has no such property");
    setProperty(i, value);
}

void Component::setSigma(int index, double sigma)
{
    props_.setSigma(index, sigma);
    notify(0);
}

int Component::indexInParent() const
{
    if (!parent_)
        return -1;
    const auto& sib = parent_->children_;
    for (size_t i = 0; i < sib.size(); ++i)
        if (sib[i].get() == this)
            return static_cast<int>(i);
    return -1;
}

bool Component::canHaveChild(ComponentType t) const
{
    using T = ComponentType;
    const bool internal = t == T::InnerTube || t == T::CenteringRing || t == T::Bulkhead
                          || t == T::MassComponent || t == T::Parachute || t == T::Streamer;
    switch (type_) {
    case T::Rocket: return t == T::Stage;
    case T::Stage: return t == T::NoseCone || t == T::BodyTube || t == T::Transition;
    case T::BodyTube:
        return internal || t == T::TrapezoidalFinSet || t == T::EllipticalFinSet
               || t == T::FreeformFinSet || t == T::LaunchLug || t == T::RailButton
               || t == T::PodSet || t == T::BoosterSet || t == T::TubeFinSet;
    case T::PodSet:
    case T::BoosterSet: return t == T::NoseCone || t == T::BodyTube || t == T::Transition;
    case T::NoseCone:
    case T::Transition:
        // Fins on a nose cone or transition (OpenRocket allows them) take the body radius at
        // their root leading edge (FinSet::bodyRadius), as OpenRocket's fin-body interference does.
        return internal || t == T::TrapezoidalFinSet || t == T::EllipticalFinSet || t == T::FreeformFinSet;
    case T::InnerTube: return internal;
    default: return false;
    }
}

Component& Component::addChild(std::unique_ptr<Component> c, int index)
{
    if (!c)
        throw InputError({"", 0, "component"}, "no component to add");
    if (!canHaveChild(c->type()))
        throw InputError({"", 0, c->name()}, std::string("a ") + typeLabel(c->type())
                                                 + " cannot be placed in a " + typeLabel(type_));
    c->parent_ = this;
    Component& ref = *c;
    if (index < 0 || static_cast<size_t>(index) >= children_.size())
        children_.push_back(std::move(c));
    else
        children_.insert(children_.begin() + index, std::move(c));
    notify(ChangeTree | ChangeGeometry | ChangeMass | ChangeAero);
    return ref;
}

std::unique_ptr<Component> Component::takeChild(size_t index)
{
    std::unique_ptr<Component> c = std::move(children_.at(index));
    children_.erase(children_.begin() + static_cast<long>(index));
    c->parent_ = nullptr;
    notify(ChangeTree | ChangeGeometry | ChangeMass | ChangeAero);
    return c;
}

std::unique_ptr<Component> Component::clone() const
{
    std::unique_ptr<Component> c = cloneSelf();
    c->name_ = name_;
    c->materials_ = materials_;
    c->props_ = props_;
    c->copyExtraFrom(*this);
    for (const auto& ch : children_) {
        auto cc = ch->clone();
        cc->parent_ = c.get();
        c->children_.push_back(std::move(cc));
    }
    return c;
}

Rocket* Component::rocket()
{
    Component* c = this;
    while (c->parent_)
        c = c->parent_;
    return c->type_ == ComponentType::Rocket ? static_cast<Rocket*>(c) : nullptr;
}

const Rocket* Component::rocket() const
{
    return const_cast<Component*>(this)->rocket();
}

void Component::visit(const std::function<void(const Component&)>& f) const
{
    f(*this);
    for (const auto& c : children_)
        c->visit(f);
}

void Component::visitMutable(const std::function<void(Component&)>& f)
{
    f(*this);
    for (auto& c : children_)
        c->visitMutable(f);
}

void Component::notify(unsigned flags)
{
    if (Rocket* r = rocket())
        r->componentChanged(*this, flags);
}

double Component::absoluteX() const
{
    if (!parent_)
        return 0;
    const double px = parent_->absoluteX();
    if (type_ == ComponentType::Stage) {
        // Stages follow each other along the rocket.
        double x = px;
        for (const auto& s : parent_->children_) {
            if (s.get() == this)
                break;
            x += s->length();
        }
        return x;
    }
    const double off = props_.get(AxialOffset);
    const double L = length();
    // Body parts of a stage (or of a pod or booster set) always stack; nothing else would make
    // a body of revolution.
    const bool stacks = parent_->type() == ComponentType::Stage || isInstanceSet(parent_->type());
    const auto method = stacks && isBodyComponent()
                            ? AxialMethod::After
                            : static_cast<AxialMethod>(static_cast<int>(props_.get(AxialMethodP)));
    switch (method) {
    case AxialMethod::After: {
        // Behind the previous sibling that is positioned the same way (a stack of body parts).
        const int i = indexInParent();
        for (int j = i - 1; j >= 0; --j) {
            const Component& prev = *parent_->children_[static_cast<size_t>(j)];
            if (static_cast<int>(prev.props_.get(AxialMethodP)) == static_cast<int>(AxialMethod::After)
                || prev.isBodyComponent())
                return prev.absoluteX() + prev.length() + off;
        }
        return px + off;
    }
    case AxialMethod::Top: return px + off;
    case AxialMethod::Middle: return px + 0.5 * (parent_->length() - L) + off;
    case AxialMethod::Bottom: return px + parent_->length() - L + off;
    case AxialMethod::Absolute: return off;
    }
    return px + off;
}

MassProperties Component::massProperties() const
{
    MassProperties m = computedMass();
    if (props_.get(OverrideMass) != 0.0 && props_.get(OverrideSubcomponentsMass) == 0.0) {
        const double newMass = props_.get(MassOverride);
        const double scale = m.mass_kg > 0 ? newMass / m.mass_kg : 0.0;
        m.ixx_kgm2 *= scale;
        m.iyy_kgm2 *= scale;
        if (m.mass_kg <= 0) {
            // No geometry-based inertia to scale: treat the part as a thin rod along its length.
            const double L = length();
            m.iyy_kgm2 = newMass * L * L / 12.0;
            m.cg_m = 0.5 * L;
        }
        m.mass_kg = newMass;
    }
    if (props_.get(OverrideCg) != 0.0 && props_.get(OverrideSubcomponentsCg) == 0.0)
        m.cg_m = props_.get(CgOverride);
    return m;
}

double Component::roughness_m() const
{
    const int f = static_cast<int>(props_.get(FinishP));
    return kFinishRoughness_m[std::clamp(f, 0, 5)];
}

std::unique_ptr<Component> createComponent(ComponentType t)
{
    using T = ComponentType;
    switch (t) {
    case T::Rocket: return std::make_unique<Rocket>();
    case T::Stage: return std::make_unique<Stage>();
    case T::NoseCone: return std::make_unique<NoseCone>();
    case T::BodyTube: return std::make_unique<BodyTube>();
    case T::Transition: return std::make_unique<Transition>();
    case T::TrapezoidalFinSet: return std::make_unique<TrapezoidalFinSet>();
    case T::EllipticalFinSet: return std::make_unique<EllipticalFinSet>();
    case T::FreeformFinSet: return std::make_unique<FreeformFinSet>();
    case T::LaunchLug: return std::make_unique<LaunchLug>();
    case T::RailButton: return std::make_unique<RailButton>();
    case T::InnerTube: return std::make_unique<InnerTube>();
    case T::CenteringRing: return std::make_unique<CenteringRing>();
    case T::Bulkhead: return std::make_unique<Bulkhead>();
    case T::MassComponent: return std::make_unique<MassComponent>();
    case T::Parachute: return std::make_unique<Parachute>();
    case T::Streamer: return std::make_unique<Streamer>();
    case T::PodSet: return std::make_unique<PodSet>();
    case T::BoosterSet: return std::make_unique<BoosterSet>();
    case T::TubeFinSet: return std::make_unique<TubeFinSet>();
    }
    return nullptr;
}

} // namespace loft
