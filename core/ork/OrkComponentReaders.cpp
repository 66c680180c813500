// The readers of the OpenRocket component elements (see OrkFile.h for the mapping).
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
#include "util/Angles.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>

namespace loft::ork_detail {

// ---------------------------------------------------------------------------------------------
// Body components

void OrkRocketBuilder::addShoulder(Component& body, const pugi::xml_node& e, const char* prefix, bool fore,
                          double bodyThickness, bool filled)
{
    const std::string p = prefix;
    const double r = ctx_.number(e, (p + "shoulderradius").c_str(), 0);
    const double L = ctx_.number(e, (p + "shoulderlength").c_str(), 0);
    const double t = ctx_.number(e, (p + "shoulderthickness").c_str(), bodyThickness);
    const bool capped = ctx_.boolean(e, (p + "shouldercapped").c_str()).value_or(false);
    const bool nose = body.type() == ComponentType::NoseCone;
    const char* lengthKey = nose ? "shoulder_length" : (fore ? "fore_shoulder_length" : "aft_shoulder_length");
    const char* radiusKey = nose ? "shoulder_radius" : (fore ? "fore_shoulder_radius" : "aft_shoulder_radius");
    if (r <= 0 || L <= 0) {
        // No shoulder (Loft's nose cone would otherwise keep its default one).
        set(body, lengthKey, 0, e);
        return;
    }
    if (std::abs(t - bodyThickness) < 1e-9 && !capped && !filled) {
        set(body, lengthKey, L, e);
        set(body, radiusKey, r, e);
        return;
    }
    // Loft's built-in shoulder shares the body's wall thickness and has no cap; a shoulder of
    // its own thickness (OpenRocket's <...shoulderthickness>) or with an end cap
    // (<...shouldercapped>) is kept exactly as an inner tube and a bulkhead of the body's
    // material inside the body, so its mass and CG are OpenRocket's.
    set(body, lengthKey, 0, e);
    const double rho = body.prop(Component::DensityP);
    auto tube = std::make_unique<InnerTube>();
    tube->setName(body.name() + " shoulder");
    tube->setMaterialName(body.materialName());
    tube->mutableProps().set(Component::DensityP, rho);
    set(*tube, "length", L, e);
    set(*tube, "outer_radius", r, e);
    set(*tube, "thickness", std::min(t, r), e);
    tube->mutableProps().set(Component::AxialMethodP, static_cast<int>(fore ? AxialMethod::Top : AxialMethod::Bottom));
    tube->mutableProps().set(Component::AxialOffset, fore ? -L : L);
    body.addChild(std::move(tube));
    if (capped && t > 0) {
        auto cap = std::make_unique<Bulkhead>();
        cap->setName(body.name() + " shoulder cap");
        cap->setMaterialName(body.materialName());
        cap->mutableProps().set(Component::DensityP, rho);
        set(*cap, "length", std::min(t, L), e);
        set(*cap, "outer_radius", r, e);
        cap->mutableProps().set(Component::AxialMethodP, static_cast<int>(fore ? AxialMethod::Top : AxialMethod::Bottom));
        cap->mutableProps().set(Component::AxialOffset, fore ? -L : L);
        body.addChild(std::move(cap));
    }
}

// Nose cone: OpenRocket's <aftradius> is the base. A flipped nose cone (<isflipped>, a tail
// cone) is a transition narrowing to zero.
std::unique_ptr<Component> OrkRocketBuilder::noseCone(const pugi::xml_node& e)
{
    if (ctx_.boolean(e, "isflipped").value_or(false))
        return transition(e, true);
    auto n = std::make_unique<NoseCone>();
    readCommon(*n, e, false);
    readMaterial(*n, e, "material", "density");
    warnUnknown(e, {"length", "thickness", "shape", "shapeparameter", "shapeclipped", "aftradius",
                    "aftshoulderradius", "aftshoulderlength", "aftshoulderthickness",
                    "aftshouldercapped", "filled", "foreradius"});
    if (const auto s = OrkXmlContext::text(e, "shape")) {
        const auto& names = noseShapeNames();
        const auto it = std::find(names.begin(), names.end(), *s);
        if (it != names.end())
            n->mutableProps().set(ShapedBody::ShapeP, static_cast<double>(it - names.begin()));
        else
            warn(e.child("shape"), "unknown shape '" + *s + "'; ogive used");
    }
    if (const auto k = ctx_.number(e, "shapeparameter"))
        set(*n, "shape_parameter", *k, e.child("shapeparameter"));
    else if (n->shape() == NoseShape::Haack || n->shape() == NoseShape::PowerSeries
             || n->shape() == NoseShape::ParabolicSeries)
        set(*n, "shape_parameter", n->shape() == NoseShape::Haack ? 0.0 : 0.5, e);
    if (!setFrom(*n, "length", e, "length"))
        return nullptr;
    const std::string th = OrkXmlContext::text(e, "thickness").value_or("");
    bool filled = th == "filled" || ctx_.boolean(e, "filled").value_or(false);
    if (filled)
        n->mutableProps().set(ShapedBody::Filled, 1);
    else
        setFrom(*n, "thickness", e, "thickness");
    const auto R = ctx_.autoNumber(e, "aftradius");
    if (R.value && *R.value > 0)
        set(*n, "base_radius", *R.value, e.child("aftradius"));
    if (R.automatic)
        autoRadius_[n.get()].aft = true;
    addShoulder(*n, e, "aft", false, n->thickness(), filled);
    return n;
}

std::unique_ptr<Component> OrkRocketBuilder::transition(const pugi::xml_node& e, bool flippedNose)
{
    auto t = std::make_unique<Transition>();
    readCommon(*t, e, false);
    readMaterial(*t, e, "material", "density");
    warnUnknown(e, {"length", "thickness", "shape", "shapeparameter", "shapeclipped", "foreradius",
                    "aftradius", "foreshoulderradius", "foreshoulderlength", "foreshoulderthickness",
                    "foreshouldercapped", "aftshoulderradius", "aftshoulderlength",
                    "aftshoulderthickness", "aftshouldercapped", "filled"});
    if (const auto s = OrkXmlContext::text(e, "shape")) {
        const auto& names = noseShapeNames();
        const auto it = std::find(names.begin(), names.end(), *s);
        if (it != names.end())
            t->mutableProps().set(ShapedBody::ShapeP, static_cast<double>(it - names.begin()));
        else
            warn(e.child("shape"), "unknown shape '" + *s + "'; conical used");
    }
    t->mutableProps().set(ShapedBody::Kappa, 1);
    if (const auto k = ctx_.number(e, "shapeparameter"))
        set(*t, "shape_parameter", *k, e.child("shapeparameter"));
    if (ctx_.boolean(e, "shapeclipped").value_or(false))
        warn(e.child("shapeclipped"), "a clipped transition profile is drawn unclipped (Loft's transition profile)");
    if (!setFrom(*t, "length", e, "length"))
        return nullptr;
    const std::string th = OrkXmlContext::text(e, "thickness").value_or("");
    const bool filled = th == "filled" || ctx_.boolean(e, "filled").value_or(false);
    if (filled)
        t->mutableProps().set(ShapedBody::Filled, 1);
    else
        setFrom(*t, "thickness", e, "thickness");
    if (flippedNose) {
        // A nose cone pointing aft: its base is the fore end.
        const auto R = ctx_.autoNumber(e, "aftradius");
        if (R.value)
            set(*t, "fore_radius", *R.value, e.child("aftradius"));
        if (R.automatic)
            autoRadius_[t.get()].fore = true;
        set(*t, "aft_radius", 0, e);
        addShoulder(*t, e, "aft", true, t->thickness(), filled);
        return t;
    }
    const auto fr = ctx_.autoNumber(e, "foreradius");
    const auto ar = ctx_.autoNumber(e, "aftradius");
    if (fr.value)
        set(*t, "fore_radius", *fr.value, e.child("foreradius"));
    if (ar.value)
        set(*t, "aft_radius", *ar.value, e.child("aftradius"));
    autoRadius_[t.get()].fore = fr.automatic;
    autoRadius_[t.get()].aft = ar.automatic;
    addShoulder(*t, e, "fore", true, t->thickness(), filled);
    addShoulder(*t, e, "aft", false, t->thickness(), filled);
    return t;
}

std::unique_ptr<Component> OrkRocketBuilder::bodyTube(const pugi::xml_node& e, int stageNumber, bool standIn)
{
    auto b = std::make_unique<BodyTube>();
    readCommon(*b, e, false);
    readMaterial(*b, e, "material", "density");
    warnUnknown(e, {"length", "thickness", "radius", "outerradius", "motormount", "filled"});
    const double length = ctx_.number(e, "length", 0);
    const auto R = ctx_.autoNumber(e, "radius");
    if ((standIn || inSet_ > 0) && (length <= 0 || (R.value && *R.value <= 0) || (!R.value && !R.automatic))) {
        // OpenRocket pods hold parts such as winglets on a "phantom" tube of zero size. Inside a
        // pod or booster set (or a part kept as mass only), the tube becomes a micrometre one
        // that carries their mass and, in a set, their fins (a body of no area, no force).
        b->mutableProps().set(BodyTube::Length, std::max(length, 1e-6));
        b->mutableProps().set(BodyTube::OuterRadius, R.value && *R.value > 0 ? *R.value : 1e-6);
        b->mutableProps().set(BodyTube::Thickness, 0);
        addChildren(*b, e, stageNumber, standIn);
        return b;
    }
    if (!setFrom(*b, "length", e, "length"))
        return nullptr;
    if (R.value && !set(*b, "outer_radius", *R.value, e.child("radius")))
        return nullptr;
    if (R.automatic)
        autoRadius_[b.get()].fore = autoRadius_[b.get()].aft = true;
    const std::string th = OrkXmlContext::text(e, "thickness").value_or("");
    if (th == "filled" || ctx_.boolean(e, "filled").value_or(false))
        set(*b, "thickness", b->outerRadius(), e);
    else
        setFrom(*b, "thickness", e, "thickness");
    if (const pugi::xml_node mm = e.child("motormount"))
        readMotorMount(*b, mm, stageNumber, standIn, 1);
    return b;
}

// ---------------------------------------------------------------------------------------------
// Inner parts

std::unique_ptr<Component> OrkRocketBuilder::innerTube(const pugi::xml_node& e, int stageNumber, bool standIn, bool coupler)
{
    auto t = std::make_unique<InnerTube>();
    readCommon(*t, e);
    readMaterial(*t, e, "material", "density");
    warnUnknown(e, {"length", "thickness", "outerradius", "motormount", "clusterconfiguration"});
    if (coupler && !e.child("axialoffset") && !e.child("position"))
        t->mutableProps().set(Component::AxialMethodP, static_cast<int>(AxialMethod::Top));
    if (!setFrom(*t, "length", e, "length"))
        return nullptr;
    const auto R = ctx_.autoNumber(e, "outerradius");
    if (R.value) {
        if (!set(*t, "outer_radius", *R.value, e.child("outerradius")))
            return nullptr;
    } else if (R.automatic) {
        couplerOuterAuto_.insert(t.get());
    }
    setFrom(*t, "thickness", e, "thickness");
    int n = 1;
    if (const auto cc = OrkXmlContext::text(e, "clusterconfiguration")) {
        n = clusterCount(*cc);
        if (n == 0) {
            warn(e.child("clusterconfiguration"), "unknown cluster configuration '" + *cc + "'; read as a single tube");
            n = 1;
        }
    }
    if (n > 1) {
        clusters_[t.get()] = n;
        // The pattern places the motors, one per tube (model/ClusterPattern.h); assembleMotors
        // (OrkFile.cpp) sets the count back to 1 where it folds the motors into one on the axis.
        const std::string cc = OrkXmlContext::text(e, "clusterconfiguration").value_or("");
        const bool row = cc.size() > 4 && cc.compare(cc.size() - 4, 4, "-row") == 0;
        const bool known = row || cc == "double" || cc == "triangle" || cc == "square" || cc == "diamond"
                           || (cc.size() > 5 && cc.compare(cc.size() - 5, 5, "-ring") == 0);
        if (!known)
            warn(e.child("clusterconfiguration"), "cluster configuration '" + cc + "' is read as a ring of "
                                                     + std::to_string(n) + " tubes");
        set(*t, "cluster_count", n, e.child("clusterconfiguration"));
        set(*t, "cluster_arrangement", row ? 1 : 0, e.child("clusterconfiguration"));
        set(*t, "cluster_scale", ctx_.number(e, "clusterscale", 1), e.child("clusterscale"));
        set(*t, "cluster_rotation", degToRad(std::remainder(ctx_.number(e, "clusterrotation", 0), 360.0)), e.child("clusterrotation"));
        warn(e, "a cluster of " + std::to_string(n) + " tubes is one tube with " + std::to_string(n)
                    + " times the mass (of it and its parts) on the axis; its motors sit one in each tube");
    }
    if (const pugi::xml_node mm = e.child("motormount"))
        readMotorMount(*t, mm, stageNumber, standIn, n);
    return t;
}

std::unique_ptr<Component> OrkRocketBuilder::ring(const pugi::xml_node& e, bool engineBlock)
{
    auto r = std::make_unique<CenteringRing>();
    readCommon(*r, e);
    readMaterial(*r, e, "material", "density");
    warnUnknown(e, {"length", "outerradius", "innerradius", "thickness", "instanceseparation"});
    if (!setFrom(*r, "length", e, "length"))
        return nullptr;
    // Automatic outer radius = the parent tube's inner radius: Loft's outer radius 0.
    const auto ro = ctx_.autoNumber(e, "outerradius");
    set(*r, "outer_radius", ro.automatic || !ro.value ? 0.0 : *ro.value, e.child("outerradius"));
    if (engineBlock) {
        // An engine block is a ring whose wall is <thickness> thick inside the parent tube.
        engineBlocks_[r.get()] = ctx_.number(e, "thickness", 0.005);
    } else {
        const auto ri = ctx_.autoNumber(e, "innerradius");
        if (ri.automatic)
            ringInnerAuto_.insert(r.get());
        set(*r, "inner_radius", ri.automatic || !ri.value ? 0.0 : *ri.value, e.child("innerradius"));
    }
    return r;
}

std::unique_ptr<Component> OrkRocketBuilder::bulkhead(const pugi::xml_node& e)
{
    auto b = std::make_unique<Bulkhead>();
    readCommon(*b, e);
    readMaterial(*b, e, "material", "density");
    warnUnknown(e, {"length", "outerradius", "instanceseparation"});
    if (!setFrom(*b, "length", e, "length"))
        return nullptr;
    const auto ro = ctx_.autoNumber(e, "outerradius");
    set(*b, "outer_radius", ro.automatic || !ro.value ? 0.0 : *ro.value, e.child("outerradius"));
    return b;
}

std::unique_ptr<Component> OrkRocketBuilder::massComponent(const pugi::xml_node& e, bool shockCord)
{
    auto m = std::make_unique<MassComponent>();
    readCommon(*m, e);
    warnUnknown(e, {"mass", "packedlength", "packedradius", "masscomponenttype", "cordlength"});
    const double L = ctx_.autoNumber(e, "packedlength").value.value_or(0);
    const double r = ctx_.autoNumber(e, "packedradius").value.value_or(0);
    set(*m, "length", L, e.child("packedlength"));
    set(*m, "radius", r, e.child("packedradius"));
    if (shockCord) {
        // A shock cord weighs its length times the line material's mass per length.
        double perLength = 0;
        if (const pugi::xml_node mat = e.child("material")) {
            perLength = ctx_.attributeNumber(mat, "density").value_or(0);
            m->setMaterialName(mat.text().get());
        }
        set(*m, "component_mass", ctx_.number(e, "cordlength", 0) * perLength, e);
        m->mutableProps().set(MassComponent::Kind, 5);
        return m;
    }
    set(*m, "component_mass", ctx_.number(e, "mass", 0), e.child("mass"));
    // OpenRocket's mass component types -> Loft's kinds (mass, altimeter, battery, payload,
    // ballast, shock_cord, tracker).
    const std::string kind = OrkXmlContext::text(e, "masscomponenttype").value_or("masscomponent");
    static const std::map<std::string, int> kinds{
        {"masscomponent", 0}, {"altimeter", 1}, {"flightcomputer", 1}, {"battery", 2},
        {"payload", 3}, {"deploymentcharge", 0}, {"recoveryhardware", 0}, {"tracker", 6}};
    const auto it = kinds.find(kind);
    m->mutableProps().set(MassComponent::Kind, it == kinds.end() ? 0 : it->second);
    return m;
}

// ---------------------------------------------------------------------------------------------
// External parts

std::unique_ptr<Component> OrkRocketBuilder::finSet(const pugi::xml_node& e)
{
    const std::string tag = e.name();
    std::unique_ptr<FinSet> f;
    if (tag == "trapezoidfinset")
        f = std::make_unique<TrapezoidalFinSet>();
    else if (tag == "ellipticalfinset")
        f = std::make_unique<EllipticalFinSet>();
    else
        f = std::make_unique<FreeformFinSet>();
    readCommon(*f, e);
    readMaterial(*f, e, "material", "density");
    warnUnknown(e, {"fincount", "thickness", "crosssection", "cant", "tabheight", "tablength",
                    "tabposition", "filletradius", "rootchord", "tipchord", "sweeplength",
                    "sweepangle", "height", "finpoints"});
    if (const auto n = ctx_.number(e, "fincount"))
        set(*f, "count", *n, e.child("fincount"));
    setFrom(*f, "thickness", e, "thickness");
    setFrom(*f, "cant", e, "cant", kRadiansPerDegree);
    // <rotation> (deg): the first fin's angle about the body; OpenRocket 23+ also writes it as
    // <angleoffset>. A file with neither has the first fin at 0.
    for (const char* tagName : {"rotation", "angleoffset"})
        if (const auto a = ctx_.number(e, tagName)) {
            set(*f, "rotation", std::remainder(*a * kRadiansPerDegree, 2 * M_PI), e.child(tagName));
            break;
        }
    if (const auto cs = OrkXmlContext::text(e, "crosssection")) {
        const int i = *cs == "square" ? 0 : *cs == "rounded" ? 1 : *cs == "airfoil" ? 2 : -1;
        if (i < 0)
            warn(e.child("crosssection"), "unknown cross section '" + *cs + "'; square used");
        f->mutableProps().set(FinSet::CrossSectionP, std::max(i, 0));
    }
    if (tag == "trapezoidfinset") {
        if (!setFrom(*f, "root_chord", e, "rootchord") || !setFrom(*f, "span", e, "height"))
            return nullptr;
        setFrom(*f, "tip_chord", e, "tipchord");
        setFrom(*f, "sweep", e, "sweeplength");
    } else if (tag == "ellipticalfinset") {
        if (!setFrom(*f, "root_chord", e, "rootchord") || !setFrom(*f, "span", e, "height"))
            return nullptr;
    } else {
        std::vector<std::pair<double, double>> pts;
        for (const pugi::xml_node& p : e.child("finpoints").children("point")) {
            const auto x = ctx_.attributeNumber(p, "x");
            const auto y = ctx_.attributeNumber(p, "y");
            if (x && y)
                pts.emplace_back(*x, *y);
        }
        // OpenRocket's points run from the root leading edge over the tip to the root trailing
        // edge; round-off can leave the ends a hair off the root, and the root can lie a little
        // below y = 0 when the fin sits on a curved body: put both ends on y = 0.
        if (pts.size() >= 3) {
            const double span = std::max_element(pts.begin(), pts.end(),
                                                 [](auto& a, auto& b) { return a.second < b.second; })->second;
            const double tol = 1e-3 * std::max(span, 1e-9);
            const auto a = pts.front(), b = pts.back();
            if ((std::abs(a.second) > tol || std::abs(b.second) > tol) && std::abs(b.first - a.first) > 1e-9) {
                // A fin on a nose cone or transition has its root on the sloping surface. The
                // outline is sheared so that the root lies on y = 0: a shear keeps the area and
                // the chordwise centroid, so mass and CG stay OpenRocket's.
                for (auto& p : pts)
                    p.second -= a.second + (b.second - a.second) * (p.first - a.first) / (b.first - a.first);
                warn(e.child("finpoints"), "the fin root follows a sloping body; the outline is sheared onto a straight root");
            }
            if (std::abs(pts.front().second) <= tol)
                pts.front().second = 0;
            if (std::abs(pts.back().second) <= tol)
                pts.back().second = 0;
            for (auto& p : pts)
                if (p.second < 0) {
                    warn(e.child("finpoints"), "fin points below the root are moved onto it");
                    p.second = 0;
                }
        }
        try {
            static_cast<FreeformFinSet&>(*f).setPoints(pts);
        } catch (const InputError& err) {
            warn(e.child("finpoints"), std::string("unusable fin outline: ") + err.message() + "; fin set left out");
            return nullptr;
        }
    }
    FinExtras x;
    x.tabHeight = ctx_.number(e, "tabheight", 0);
    x.tabLength = ctx_.number(e, "tablength", 0);
    if (const pugi::xml_node tp = e.child("tabposition")) {
        x.tabOffset = OrkXmlContext::parseNumber(tp.text().get()).value_or(0);
        x.tabRelativeTo = tp.attribute("relativeto").value();
    }
    x.filletRadius = ctx_.number(e, "filletradius", 0);
    if (const pugi::xml_node fm = e.child("filletmaterial"))
        x.filletDensity = ctx_.attributeNumber(fm, "density").value_or(0);
    if ((x.tabHeight > 0 && x.tabLength > 0) || (x.filletRadius > 0 && x.filletDensity > 0))
        finExtras_[f.get()] = x;
    return f;
}

std::unique_ptr<Component> OrkRocketBuilder::launchLug(const pugi::xml_node& e)
{
    auto l = std::make_unique<LaunchLug>();
    readCommon(*l, e);
    readMaterial(*l, e, "material", "density");
    warnUnknown(e, {"radius", "outerradius", "length", "thickness", "instanceseparation"});
    const auto r = ctx_.autoNumber(e, e.child("radius") ? "radius" : "outerradius");
    if (!r.value || !set(*l, "outer_radius", *r.value, e) || !setFrom(*l, "length", e, "length"))
        return nullptr;
    setFrom(*l, "thickness", e, "thickness");
    return l;
}

// <tubefinset>: <fincount>, <length>, <thickness>, <rotation> (deg) and <radius>, a number or
// "auto" (OpenRocket 1.9+ writes "auto <resolved radius>"; the automatic radius is recomputed
// from the body, TubeFinSet::outerRadius, so it follows a changed body as OpenRocket's does).
std::unique_ptr<Component> OrkRocketBuilder::tubeFinSet(const pugi::xml_node& e)
{
    auto t = std::make_unique<TubeFinSet>();
    readCommon(*t, e);
    readMaterial(*t, e, "material", "density");
    warnUnknown(e, {"fincount", "radius", "outerradius", "length", "thickness"});
    const auto r = ctx_.autoNumber(e, e.child("radius") ? "radius" : "outerradius");
    if (r.automatic)
        t->mutableProps().set(TubeFinSet::AutoRadius, 1);
    if (r.value && !set(*t, "outer_radius", *r.value, e))
        return nullptr;
    if (!r.automatic && !r.value) {
        warn(e, "the tube fin set has no radius; left out");
        return nullptr;
    }
    if (!setFrom(*t, "length", e, "length"))
        return nullptr;
    setFrom(*t, "thickness", e, "thickness");
    if (const auto n = ctx_.number(e, "fincount"))
        set(*t, "tube_count", *n, e);
    if (const auto a = ctx_.number(e, "rotation"))
        set(*t, "angle", degToRad(std::remainder(*a, 360.0)), e);
    return t;
}

std::unique_ptr<Component> OrkRocketBuilder::railButton(const pugi::xml_node& e)
{
    auto b = std::make_unique<RailButton>();
    readCommon(*b, e);
    readMaterial(*b, e, "material", "density");
    warnUnknown(e, {"outerdiameter", "innerdiameter", "height", "baseheight", "flangeheight",
                    "screwheight", "instanceseparation"});
    set(*b, "count", ctx_.number(e, "instancecount", 1), e);
    set(*b, "spacing", ctx_.number(e, "instanceseparation", 0), e);
    const double D = ctx_.number(e, "outerdiameter", b->outerDiameter());
    const double h = ctx_.number(e, "height", b->height());
    if (!set(*b, "outer_diameter", D, e) || !set(*b, "height", h, e))
        return nullptr;
    // Loft's button is a solid cylinder of the outer diameter; OpenRocket's has a base and a
    // flange of the outer diameter with a neck of the inner diameter between them. The density
    // is scaled so that the button weighs what OpenRocket's volume of that material weighs.
    const double d = ctx_.number(e, "innerdiameter", D);
    const double hb = ctx_.number(e, "baseheight", 0), hf = ctx_.number(e, "flangeheight", 0);
    const double neck = std::max(0.0, h - hb - hf);
    const double vOr = D * D * (std::min(hb + hf, h)) + d * d * neck;
    const double vLoft = D * D * h;
    if (vLoft > 0 && vOr > 0)
        set(*b, "density", b->prop(Component::DensityP) * vOr / vLoft, e);
    return b;
}

std::unique_ptr<Component> OrkRocketBuilder::recovery(const pugi::xml_node& e, bool parachute)
{
    std::unique_ptr<RecoveryDevice> d;
    if (parachute)
        d = std::make_unique<Parachute>();
    else
        d = std::make_unique<Streamer>();
    readCommon(*d, e);
    readMaterial(*d, e, "material", "density");
    warnUnknown(e, {"cd", "deployevent", "deployaltitude", "deploydelay", "deploymentconfiguration",
                    "diameter", "linecount", "linelength", "linematerial", "packedlength",
                    "packedradius", "striplength", "stripwidth", "spillholediameter"});
    set(*d, "packed_length", ctx_.autoNumber(e, "packedlength").value.value_or(0), e.child("packedlength"));
    set(*d, "packed_radius", ctx_.autoNumber(e, "packedradius").value.value_or(0), e.child("packedradius"));
    if (parachute) {
        if (!setFrom(*d, "diameter", e, "diameter"))
            return nullptr;
        setFrom(*d, "line_count", e, "linecount");
        setFrom(*d, "line_length", e, "linelength");
        readMaterial(*d, e, "linematerial", "line_density");
        if (e.child("spillholediameter") && ctx_.number(e, "spillholediameter", 0) > 0)
            warn(e.child("spillholediameter"), "the spill hole is not modelled (full canopy area used)");
    } else {
        if (!setFrom(*d, "strip_length", e, "striplength") || !setFrom(*d, "strip_width", e, "stripwidth"))
            return nullptr;
    }
    // Drag coefficient: a number, or "auto": 0.8 for a parachute (techdoc 4.2.5) and for a
    // streamer the empirical fit of techdoc appendix C, eq. C.6,
    //   C_D = 0.034 (rho_m + 25 g/m^2) / (105 g/m^2) (l + 1 m) / l.
    const std::string cd = OrkXmlContext::text(e, "cd").value_or("auto");
    double cdValue;
    if (cd.compare(0, 4, "auto") == 0) {
        if (parachute) {
            cdValue = 0.8;
        } else {
            const double rho = d->prop(Component::DensityP);
            const double l = d->prop(Streamer::StripLength);
            cdValue = 0.034 * (rho + 0.025) / 0.105 * (l + 1.0) / l;
        }
    } else {
        cdValue = OrkXmlContext::parseNumber(cd).value_or(parachute ? 0.8 : 0.6);
    }
    set(*d, "cd", cdValue, e.child("cd"));

    // Deployment: the device's own settings, or this configuration's override of them.
    pugi::xml_node dep = e;
    for (const pugi::xml_node& dc : e.children("deploymentconfiguration"))
        if (config_.id == dc.attribute("configid").value())
            dep = dc;
    const std::string event = OrkXmlContext::text(dep, "deployevent").value_or("ejection");
    const double delay = ctx_.number(dep, "deploydelay", 0);
    const double altitude = ctx_.number(dep, "deployaltitude", 200);
    int loftEvent = 0;
    if (event == "never") {
        loftEvent = static_cast<int>(DeployEvent::Never);  // stays packed, its packed mass aboard
    } else if (event == "apogee") {
        loftEvent = static_cast<int>(DeployEvent::Apogee);
    } else if (event == "altitude") {
        loftEvent = static_cast<int>(DeployEvent::Altitude);
        if (delay > 0)
            warn(dep, "the deployment delay after reaching the altitude is not modelled (deploys at the altitude)");
    } else if (event == "ejection") {
        loftEvent = static_cast<int>(DeployEvent::Ejection);
        if (delay > 0)
            warn(dep, "the deployment delay after the ejection charge is not modelled (deploys at ejection)");
    } else if (event == "separation") {
        loftEvent = static_cast<int>(DeployEvent::Separation);
    } else if (event == "lowerstageseparation") {
        loftEvent = static_cast<int>(DeployEvent::LowerSeparation);
    } else if (event == "launch") {
        loftEvent = static_cast<int>(DeployEvent::Launch);
    } else {
        warn(dep, "deployment at '" + event + "' is not supported; Loft deploys it at apogee");
        loftEvent = static_cast<int>(DeployEvent::Apogee);
    }
    d->mutableProps().set(RecoveryDevice::DeployEventP, loftEvent);
    set(*d, "deploy_delay", delay, dep);
    set(*d, "deploy_altitude", altitude, dep);
    return d;
}

} // namespace loft::ork_detail
