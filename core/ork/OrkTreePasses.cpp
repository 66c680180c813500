// Passes over a finished tree: automatic radii, fin tabs and fillets, mass overrides.
#include "model/Assembly.h"
#include "model/BodyOfRevolution.h"
#include "model/BodyTube.h"
#include "model/FinSet.h"
#include "model/InnerParts.h"
#include "model/MassComponent.h"
#include "model/NoseCone.h"
#include "model/Protuberances.h"
#include "model/RecoveryDevice.h"
#include "model/Transition.h"
#include "model/TubeFinSet.h"
#include "motor/MotorLibrary.h"
#include "ork/OrkRocketBuilder.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>

namespace loft::ork_detail {

// ---------------------------------------------------------------------------------------------
// Passes over the finished tree

void OrkRocketBuilder::resolveBodyRadii(Component& root)
{
    // OpenRocket's automatic radii (SymmetricComponent, BodyTube, Transition): the body parts in
    // order from the nose, across stage boundaries (within a pod when root is one).
    //   What a part offers the part behind it: a cone or transition its aft radius unless that
    //   end is automatic (then nothing); an automatic tube passes the question to the part ahead.
    //   What it offers the part ahead: its fore radius, the same way round.
    //   An automatic tube takes what the part ahead offers, else what the part behind offers,
    //   else OpenRocket's default 0.025 m; an automatic fore (aft) end the part ahead's (behind's).
    // Every format is resolved here: the number some formats write after "auto" is the part's
    // own last manual value, not what OpenRocket flew. 02.Two-stage.ork (1.8) has "auto 0.025"
    // at both ends of a transition between 0.0199 m and 0.0191 m tubes; "Dual parachute
    // deployment.ork" (1.10) has "auto 0.025" on a tube between 0.028321 m parts, and the base
    // drag OpenRocket stored for it (0.140 at Mach 0.396, = 0.12 + 0.13 M^2 over the full
    // reference area) has no 0.031 for the annulus a 0.025 m tube would leave behind the nose.
    std::vector<Component*> body;
    root.visitMutable([&](Component& c) {
        if (c.isBodyComponent() && c.parent() && c.parent()->type() == ComponentType::Stage)
            body.push_back(&c);
    });
    const int n = static_cast<int>(body.size());
    auto autoOf = [&](int i) {
        const auto it = autoRadius_.find(body[static_cast<std::size_t>(i)]);
        return it == autoRadius_.end() ? AutoRadius{} : it->second;
    };
    auto isTube = [&](int i) { return body[static_cast<std::size_t>(i)]->type() == ComponentType::BodyTube; };
    auto radiusAt = [&](int i, bool aftEnd) {
        const Component* c = body[static_cast<std::size_t>(i)];
        if (c->type() == ComponentType::BodyTube)
            return static_cast<const BodyTube*>(c)->outerRadius();
        const auto* s = static_cast<const ShapedBody*>(c);
        return aftEnd ? s->aftRadius() : s->foreRadius();
    };
    std::function<double(int)> offeredBehind = [&](int i) -> double {
        if (i < 0)
            return -1;
        if (isTube(i))
            return autoOf(i).fore ? offeredBehind(i - 1) : radiusAt(i, true);
        return autoOf(i).aft ? -1 : radiusAt(i, true);
    };
    std::function<double(int)> offeredAhead = [&](int i) -> double {
        if (i >= n)
            return -1;
        if (isTube(i))
            return autoOf(i).fore ? offeredAhead(i + 1) : radiusAt(i, false);
        return autoOf(i).fore ? -1 : radiusAt(i, false);
    };
    constexpr double kDefault = 0.025;
    std::vector<std::pair<double, double>> resolved(static_cast<std::size_t>(n), {-1, -1});
    for (int i = 0; i < n; ++i) {
        const AutoRadius a = autoOf(i);
        if (isTube(i)) {
            if (a.fore) {
                double r = offeredBehind(i - 1);
                if (r < 0)
                    r = offeredAhead(i + 1);
                resolved[static_cast<std::size_t>(i)].first = r > 0 ? r : kDefault;
            }
            continue;
        }
        if (a.fore) {
            const double r = offeredBehind(i - 1);
            resolved[static_cast<std::size_t>(i)].first = r > 0 ? r : kDefault;
        }
        if (a.aft) {
            const double r = offeredAhead(i + 1);
            resolved[static_cast<std::size_t>(i)].second = r > 0 ? r : kDefault;
        }
    }
    for (int i = 0; i < n; ++i) {
        Component* c = body[static_cast<std::size_t>(i)];
        const auto [fore, aft] = resolved[static_cast<std::size_t>(i)];
        if (c->type() == ComponentType::BodyTube) {
            if (fore > 0)
                c->mutableProps().set(BodyTube::OuterRadius, fore);
        } else if (c->type() == ComponentType::NoseCone) {
            if (aft > 0)
                c->mutableProps().set(NoseCone::BaseRadius, aft);
        } else {
            if (fore > 0)
                c->mutableProps().set(Transition::ForeRadius, fore);
            if (aft > 0)
                c->mutableProps().set(Transition::AftRadius, aft);
        }
    }
}

void OrkRocketBuilder::resolveInnerRadii(Component& root)
{
    root.visitMutable([&](Component& c) {
        if (couplerOuterAuto_.count(&c)) {
            const double r = parentInnerRadius(c);
            if (r > 0)
                c.mutableProps().set(InnerTube::OuterRadius, r);
        }
    });
    root.visitMutable([&](Component& c) {
        const auto eb = engineBlocks_.find(&c);
        if (eb != engineBlocks_.end()) {
            auto& ring = static_cast<CenteringRing&>(c);
            const double ro = ring.outerRadius();
            c.mutableProps().set(CenteringRing::InnerRadius, std::max(0.0, ro - eb->second));
        }
        if (!ringInnerAuto_.count(&c) || !c.parent())
            return;
        // OpenRocket's automatic inner radius of a centering ring: the largest outer radius of
        // the inner tubes beside it that overlap it axially, at most its outer radius; 0 if none.
        auto& ring = static_cast<CenteringRing&>(c);
        const double x0 = c.absoluteX(), x1 = x0 + c.length();
        double r = 0;
        for (const auto& sib : c.parent()->children()) {
            if (sib->type() != ComponentType::InnerTube)
                continue;
            const double s0 = sib->absoluteX(), s1 = s0 + sib->length();
            if (x1 < s0 || x0 > s1)
                continue;
            r = std::max(r, static_cast<const InnerTube&>(*sib).outerRadius());
        }
        c.mutableProps().set(CenteringRing::InnerRadius, std::min(r, ring.outerRadius()));
    });
}

// Cross-section area of one concave fillet of radius r between a flat fin and a body tube of
// radius R, tangent to both: the triangle (tube centre, fin tangent point, fillet centre) less
// the tube's sector and the fillet circle's sector inside it. With the fillet centre at
// distance R + r from the axis and r from the fin plane, d = sqrt((R + r)^2 - r^2) and
// theta = atan(r / d):  A = r d / 2 - R^2 theta / 2 - r^2 (pi/2 - theta) / 2.
double filletArea(double r, double R)
{
    const double d = std::sqrt((R + r) * (R + r) - r * r);
    const double theta = std::atan2(r, d);
    return std::max(0.0, 0.5 * r * d - 0.5 * R * R * theta - 0.5 * r * r * (M_PI / 2 - theta));
}

void OrkRocketBuilder::addFinExtras(Component& root)
{
    std::vector<FinSet*> fins;
    root.visitMutable([&](Component& c) {
        if (finExtras_.count(&c))
            fins.push_back(static_cast<FinSet*>(&c));
    });
    for (FinSet* f : fins) {
        const FinExtras& x = finExtras_[f];
        Component* parent = f->parent();
        if (!parent || !parent->canHaveChild(ComponentType::MassComponent))
            continue;
        const auto ov = overrides_.find(f);
        if (ov != overrides_.end() && ov->second.mass)
            continue;  // the fin set's measured mass already includes its tabs and fillets
        const double chord = f->length();
        const double rootX = f->absoluteX() - parent->absoluteX();
        const double rho = f->prop(Component::DensityP);
        auto addMass = [&](const std::string& name, double mass, double start, double length) {
            if (!(mass > 0))
                return;
            auto m = std::make_unique<MassComponent>();
            m->setName(f->name() + " " + name);
            m->mutableProps().set(Component::AxialMethodP, static_cast<int>(AxialMethod::Top));
            set(*m, "axial_offset", rootX + start, {});
            set(*m, "length", length, {});
            set(*m, "radius", f->bodyRadius(), {});
            set(*m, "component_mass", mass, {});
            parent->addChild(std::move(m));
        };
        if (x.tabHeight > 0 && x.tabLength > 0) {
            // Tab leading edge from the root leading edge: <tabposition relativeto="front">
            // measures from the root's leading edge, "center"/"middle" between the centres,
            // "end"/"bottom" between the trailing edges.
            double start = x.tabOffset;
            if (x.tabRelativeTo == "center" || x.tabRelativeTo == "middle")
                start = 0.5 * (chord - x.tabLength) + x.tabOffset;
            else if (x.tabRelativeTo == "end" || x.tabRelativeTo == "bottom")
                start = chord - x.tabLength + x.tabOffset;
            addMass("tabs", f->count() * x.tabHeight * x.tabLength * f->thickness() * rho, start, x.tabLength);
        }
        if (x.filletRadius > 0 && x.filletDensity > 0) {
            const double area = filletArea(x.filletRadius, f->bodyRadius());
            addMass("fillets", f->count() * 2 * area * chord * x.filletDensity, 0, chord);
        }
    }
}

// Children first: a cluster multiplies what is inside it, then an override on an assembly sees
// the final masses of its parts (OpenRocket's MassCalculation merges children before applying
// the parent's override).
void OrkRocketBuilder::applyMassOverrides(Component& c)
{
    for (const auto& ch : c.children())
        applyMassOverrides(*ch);
    const auto cl = clusters_.find(&c);
    if (cl != clusters_.end())
        scaleSubtreeMass(c, cl->second);
    const auto it = overrides_.find(&c);
    if (it == overrides_.end())
        return;
    const Overrides& o = it->second;
    if (c.type() == ComponentType::Rocket || c.type() == ComponentType::Stage) {
        // An assembly has no mass of its own: its override always covers its parts.
        PropertySet& p = c.mutableProps();
        if (o.mass) {
            p.set(AssemblyOverrides::OverrideMassP, 1);
            p.set(AssemblyOverrides::MassP, std::clamp(*o.mass, 0.0, 1e5));
        }
        if (o.cg) {
            p.set(AssemblyOverrides::OverrideCgP, 1);
            p.set(AssemblyOverrides::CgP, std::clamp(*o.cg, -100.0, 100.0));
        }
        return;
    }
    PropertySet& p = c.mutableProps();
    const bool wholeMass = o.mass && o.subMass && !c.children().empty();
    const bool wholeCg = o.cg && o.subCg && !c.children().empty();
    if (wholeCg) {
        // The subtree's mass (overridden or not) sits at the overridden CG: all of it is put on
        // this part and its parts weigh nothing.
        const double total = wholeMass ? *o.mass : subtreeMass(c).mass_kg;
        for (const auto& ch : c.children())
            scaleSubtreeMass(*ch, 0);
        p.set(Component::OverrideMass, 1);
        p.setUnchecked(Component::MassOverride, std::max(0.0, total));
        p.set(Component::OverrideCg, 1);
        p.setUnchecked(Component::CgOverride, *o.cg);
        return;
    }
    if (o.cg) {
        p.set(Component::OverrideCg, 1);
        p.setUnchecked(Component::CgOverride, *o.cg);
    }
    if (wholeMass) {
        // The subtree weighs the override; every part keeps its share and its CG, so the
        // subtree's CG is the computed one (OpenRocket sets the weight of the merged CG).
        const double total = subtreeMass(c).mass_kg;
        if (total > 0) {
            scaleSubtreeMass(c, std::max(0.0, *o.mass) / total);
        } else {
            p.set(Component::OverrideMass, 1);
            p.setUnchecked(Component::MassOverride, std::max(0.0, *o.mass));
        }
    } else if (o.mass) {
        p.set(Component::OverrideMass, 1);
        p.setUnchecked(Component::MassOverride, std::max(0.0, *o.mass));
    }
}

void OrkRocketBuilder::forget(const Component& root)
{
    root.visit([&](const Component& c) {
        for (OrkMountedMotor& m : out_.motors)
            if (m.mount == &c) {
                m.mount = nullptr;
                m.standIn = true;
            }
        overrides_.erase(&c);
        out_.sourceLines.erase(&c);
        clusters_.erase(&c);
        autoRadius_.erase(&c);
        finExtras_.erase(&c);
        engineBlocks_.erase(&c);
        ringInnerAuto_.erase(&c);
        couplerOuterAuto_.erase(&c);
    });
}

// OpenRocket's radial position of a pod or booster set (RadiusMethod): "relative" from the
// parent's surface to the set's own (the parent's radius + the set's largest body radius +
// offset), "surface" from the parent's surface, "free" from the axis, "coaxial" on it.
void OrkRocketBuilder::resolveSetRadii(Component& root)
{
    root.visitMutable([&](Component& c) {
        const auto it = setRadii_.find(&c);
        if (it == setRadii_.end())
            return;
        const auto& [method, offset] = it->second;
        const Component* parent = c.parent();
        const double parentRadius = parent ? parent->outerRadiusAt(0.5 * parent->length()) : 0.0;
        double own = 0;
        for (const auto& ch : c.children())
            own = std::max({own, ch->outerRadiusAt(0), ch->outerRadiusAt(0.5 * ch->length()), ch->outerRadiusAt(ch->length())});
        double d = offset;
        if (method == "relative")
            d = parentRadius + own + offset;
        else if (method == "surface")
            d = parentRadius + offset;
        else if (method == "coaxial")
            d = 0;
        set(c, "radial_distance", std::max(0.0, d), {});
    });
}

void OrkRocketBuilder::finishTree(Component& root)
{
    resolveBodyRadii(root);
    resolveSetRadii(root);
    resolveInnerRadii(root);
    limitWalls(root);
    addFinExtras(root);
    applyMassOverrides(root);
}

// OpenRocket keeps a wall thicker than its tube's radius (the tube is then solid) and a ring
// whose inner radius reaches its outer one (no volume); a .loft file refuses both (its readers'
// cross-checks), so an imported design saved as .loft would not open again. The wall becomes
// the radius (same solid tube, same mass: the mass models use max(0, outer - thickness)) and
// the ring's inner radius a hair under its outer one (its mass stays zero to 1e-9), with a
// warning each. Found by fuzzing the import (tests/fuzz/fuzz_ork).
void OrkRocketBuilder::limitWalls(Component& root)
{
    auto note = [this](const Component& c, const std::string& what) {
        const auto line = out_.sourceLines.find(&c);
        if (Warnings* w = ctx_.warnings())
            w->push_back({{ctx_.fileName(), line == out_.sourceLines.end() ? 0 : line->second, c.name()}, what});
    };
    root.visitMutable([&](Component& c) {
        PropertySet& p = c.mutableProps();
        int thickness = -1, outer = -1;
        switch (c.type()) {
        case ComponentType::BodyTube: thickness = BodyTube::Thickness; outer = BodyTube::OuterRadius; break;
        case ComponentType::InnerTube: thickness = InnerTube::Thickness; outer = InnerTube::OuterRadius; break;
        case ComponentType::LaunchLug: thickness = LaunchLug::Thickness; outer = LaunchLug::OuterRadius; break;
        case ComponentType::TubeFinSet: thickness = TubeFinSet::Thickness; outer = TubeFinSet::OuterRadius; break;
        case ComponentType::CenteringRing: {
            const double ro = p.get(CenteringRing::OuterRadius), ri = p.get(CenteringRing::InnerRadius);
            if (ro > 0 && ri >= ro) {
                p.set(CenteringRing::InnerRadius, ro * (1 - 1e-9));
                note(c, "inner radius not smaller than the outer radius: the ring has no volume");
            }
            return;
        }
        default: return;
        }
        if (p.get(thickness) > p.get(outer)) {
            p.set(thickness, p.get(outer));
            note(c, "wall thicker than the radius: read as a solid tube");
        }
    });
}

// Turns a stage's (or the rocket's) mass and CG override into overrides of its parts, so that
// mass added to it afterwards (a motor that is carried but not fired) stays outside the
// override, as motors do in OpenRocket's mass calculation. Mass only: every part is scaled to
// the total (the merged CG stays). With a CG: the whole total sits on the first part at that CG.
void materializeAssemblyOverride(Component& a)
{
    PropertySet& p = a.mutableProps();
    const bool mass = p.get(AssemblyOverrides::OverrideMassP) != 0.0;
    const bool cg = p.get(AssemblyOverrides::OverrideCgP) != 0.0;
    if ((!mass && !cg) || a.children().empty())
        return;
    MassProperties total;
    for (const auto& ch : a.children())
        total += subtreeMass(*ch).shifted(ch->absoluteX());
    const double M = mass ? p.get(AssemblyOverrides::MassP) : total.mass_kg;
    if (cg) {
        Component& carrier = *a.child(0);
        for (const auto& ch : a.children())
            scaleSubtreeMass(*ch, 0);
        PropertySet& cp = carrier.mutableProps();
        cp.set(Component::OverrideMass, 1);
        cp.setUnchecked(Component::MassOverride, M);
        cp.set(Component::OverrideCg, 1);
        cp.setUnchecked(Component::CgOverride, a.absoluteX() + p.get(AssemblyOverrides::CgP) - carrier.absoluteX());
    } else if (total.mass_kg > 0) {
        for (const auto& ch : a.children())
            scaleSubtreeMass(*ch, M / total.mass_kg);
    }
    p.set(AssemblyOverrides::OverrideMassP, 0);
    p.set(AssemblyOverrides::OverrideCgP, 0);
}
} // namespace loft::ork_detail

namespace loft {

// The import's mass passes (overrides, clusters, assembly overrides, unfired motors) write
// products of the file's numbers unchecked, and a product can leave a field's range (a part's
// mass override of 5283495 kg, found by fuzzing the import): the design would fly, but saved as
// .loft it would not open again. Every field outside its range is brought to the nearest bound
// (a value no bound can repair, to the field's default), with a warning naming the part, its
// line and the field.
void limitToFieldRanges(const OrkXmlContext& ctx, Component& root, const std::map<const Component*, int>& sourceLines)
{
    auto lineOf = [&](const Component* c) {
        for (; c; c = c->parent())
            if (const auto it = sourceLines.find(c); it != sourceLines.end())
                return it->second;
        return 0;
    };
    root.visitMutable([&](Component& c) {
        PropertySet& p = c.mutableProps();
        for (int i = 0; i < static_cast<int>(p.size()); ++i) {
            const double v = p.get(i);
            const std::string why = p.validate(i, v);
            if (why.empty())
                continue;
            const PropertySpec& s = p.specs()[static_cast<std::size_t>(i)];
            double limited = std::isfinite(v) ? std::clamp(v, s.min, s.max) : s.defaultValue;
            if (!p.validate(i, limited).empty())
                limited = s.defaultValue;
            p.set(i, limited);
            if (Warnings* w = ctx.warnings())
                w->push_back({{ctx.fileName(), lineOf(&c), c.name() + "/" + s.key},
                              s.label + " " + why + " (after the file's overrides were applied); limited to "
                                  + std::to_string(limited)});
        }
    });
}

} // namespace loft
