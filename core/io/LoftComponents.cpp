#include "io/LoftComponents.h"

#include "util/LoftNumbers.h"
#include "io/LoftConfigurations.h"
#include "io/LoftMotor.h"
#include "io/LoftProperties.h"
#include "model/BodyTube.h"
#include "model/FinSet.h"
#include "model/InnerParts.h"
#include "model/Materials.h"
#include "model/PodSet.h"
#include "model/Protuberances.h"
#include "model/Rocket.h"
#include "model/TubeFinSet.h"

#include <cmath>

namespace loft {

namespace {

// A list of <point a=".." b=".."/> children, as written for fin points and lift-slope tables.
struct PointList {
    const char* element;  // "points", "lift_slope_table"
    const char* a;        // first attribute
    const char* b;        // second attribute
    const char* units;    // for messages: "x and y (in m)"
};
const PointList kFinPoints{"points", "x", "y", "x and y (in m)"};
const PointList kLiftSlopeTable{"lift_slope_table", "mach", "slope", "mach and slope (per rad)"};

// The attribute naming the material of each density property (model/Materials.h materialKey:
// "material", a parachute's "line_material"), in spec order.
std::vector<std::pair<int, std::string>> materialAttributes(const PropertySet& props)
{
    std::vector<std::pair<int, std::string>> out;
    for (size_t i = 0; i < props.size(); ++i) {
        MaterialKind kind;
        const std::string attribute = materialKey(props.specs()[i].key);
        if (materialKindOf(props.specs()[i].quantity, &kind) && !attribute.empty())
            out.emplace_back(static_cast<int>(i), attribute);
    }
    return out;
}

void writePointList(pugi::xml_node e, const PointList& list,
                    const std::vector<std::pair<double, double>>& points)
{
    pugi::xml_node pts = e.append_child(list.element);
    for (const auto& p : points) {
        pugi::xml_node q = pts.append_child("point");
        q.append_attribute(list.a) = formatLoftNumber(p.first).c_str();
        q.append_attribute(list.b) = formatLoftNumber(p.second).c_str();
    }
}

double pointCoordinate(const LoftXmlContext& ctx, const pugi::xml_node& point, const PointList& list,
                       const char* name, const std::string& field)
{
    const pugi::xml_attribute a = point.attribute(name);
    if (!a)
        ctx.fail(point, field, std::string("a <point> needs attributes ") + list.units + "; " + name
                                   + " is missing");
    double v = 0;
    if (!parseLoftNumber(a.value(), &v) || !std::isfinite(v))
        ctx.fail(point, field, std::string(name) + " '" + a.value() + "' is not a number");
    return v;
}

std::vector<std::pair<double, double>> readPointList(const LoftXmlContext& ctx, const pugi::xml_node& pts,
                                                     const PointList& list, const std::string& field)
{
    static const char* const none[] = {nullptr};
    const char* const ab[] = {list.a, list.b, nullptr};
    ctx.warnUnknownAttributes(pts, field, none);
    std::vector<std::pair<double, double>> p;
    for (const pugi::xml_node& q : pts.children()) {
        if (q.type() != pugi::node_element) {
            if (q.type() == pugi::node_pcdata || q.type() == pugi::node_cdata)
                ctx.warn(pts, field, std::string("text inside <") + list.element + "> ignored");
            continue;
        }
        if (std::string(q.name()) != "point") {
            ctx.warn(q, field,
                     std::string("unknown element <") + q.name() + "> in <" + list.element + "> ignored");
            continue;
        }
        ctx.warnUnknownAttributes(q, field, ab);
        const double a = pointCoordinate(ctx, q, list, list.a, field);
        const double b = pointCoordinate(ctx, q, list, list.b, field);
        p.emplace_back(a, b);
    }
    return p;
}

// The element that set property i, for the line of an error; the component's own if none did.
struct PropertyNodes {
    const pugi::xml_node& component;
    std::vector<pugi::xml_node> nodes;
    pugi::xml_node at(int i) const
    {
        const pugi::xml_node& n = nodes[static_cast<size_t>(i)];
        return n ? n : component;
    }
};

// Checks that involve two properties of one component (the spec ranges cover single values).
void crossCheck(const LoftXmlContext& ctx, const Component& c, const PropertyNodes& at,
                const std::string& owner)
{
    const PropertySet& p = c.props();
    auto wallCheck = [&](int thickness, int outer) {
        if (p.get(thickness) > p.get(outer))
            ctx.fail(at.at(thickness), owner + "/" + p.specs()[static_cast<size_t>(thickness)].key,
                     "wall thickness " + formatLoftNumber(p.get(thickness))
                         + " m is larger than the outer radius " + formatLoftNumber(p.get(outer))
                         + " m");
    };
    switch (c.type()) {
    case ComponentType::BodyTube: wallCheck(BodyTube::Thickness, BodyTube::OuterRadius); break;
    case ComponentType::InnerTube: wallCheck(InnerTube::Thickness, InnerTube::OuterRadius); break;
    case ComponentType::LaunchLug: wallCheck(LaunchLug::Thickness, LaunchLug::OuterRadius); break;
    case ComponentType::TubeFinSet:
        if (p.get(TubeFinSet::AutoRadius) == 0.0)
            wallCheck(TubeFinSet::Thickness, TubeFinSet::OuterRadius);
        break;
    case ComponentType::CenteringRing: {
        const double ro = p.get(CenteringRing::OuterRadius), ri = p.get(CenteringRing::InnerRadius);
        if (ro > 0 && ri >= ro)
            ctx.fail(at.at(CenteringRing::InnerRadius), owner + "/inner_radius",
                     "inner radius " + formatLoftNumber(ri)
                         + " m is not smaller than the outer radius " + formatLoftNumber(ro)
                         + " m");
        break;
    }
    default: break;
    }
}

} // namespace

void writeLoftComponent(pugi::xml_node parent, const Component& c)
{
    pugi::xml_node e = parent.append_child(typeKey(c.type()));
    e.append_attribute("name") = c.name().c_str();
    for (const auto& [index, attribute] : materialAttributes(c.props()))
        if (!c.materialName(index).empty())
            e.append_attribute(attribute.c_str()) = c.materialName(index).c_str();
    if (c.type() == ComponentType::Rocket) {
        const auto& r = static_cast<const Rocket&>(c);
        e.append_child("designer").text() = r.designer.c_str();
        e.append_child("comment").text() = r.comment.c_str();
    }
    writeLoftProperties(e, c.props());
    if (c.type() == ComponentType::Stage) {
        const auto& st = static_cast<const Stage&>(c);
        if (!st.motorRef.empty() || !st.motorSettings.empty())
            writeLoftMotor(e, st.motorRef, st.motorSettings);
    }
    if (isInstanceSet(c.type())) {
        const auto& set = static_cast<const PodSet&>(c);
        if (!set.motorRef.empty() || !set.motorSettings.empty())
            writeLoftMotor(e, set.motorRef, set.motorSettings);
    }
    if (c.type() == ComponentType::InnerTube)
        writeLoftTubeMotor(e, static_cast<const InnerTube&>(c));
    writeLoftConfigurationEntries(e, c);
    if (c.type() == ComponentType::FreeformFinSet)
        writePointList(e, kFinPoints, static_cast<const FreeformFinSet&>(c).planformPoints());
    if (const auto* f = dynamic_cast<const FinSet*>(&c); f && !f->liftSlopeTable().empty())
        writePointList(e, kLiftSlopeTable, f->liftSlopeTable());
    for (const auto& ch : c.children())
        writeLoftComponent(e, *ch);
}

std::unique_ptr<Component> readLoftComponent(const LoftXmlContext& ctx, const pugi::xml_node& elem,
                                             ComponentType type)
{
    std::unique_ptr<Component> c = createComponent(type);
    if (pugi::xml_attribute a = elem.attribute("name"))
        c->setName(a.value());
    const auto materialAttrs = materialAttributes(c->props());
    std::vector<const char*> known{"name"};
    for (const auto& [index, attribute] : materialAttrs) {
        if (pugi::xml_attribute a = elem.attribute(attribute.c_str()))
            c->setMaterialName(index, a.value());
        known.push_back(attribute.c_str());
    }
    known.push_back(nullptr);
    const std::string owner = c->name().empty() ? typeKey(type) : c->name();
    ctx.warnUnknownAttributes(elem, owner, known.data());

    PropertyNodes given{elem, std::vector<pugi::xml_node>(c->props().size())};
    bool seenPoints = false, seenSlopes = false, seenDesigner = false, seenComment = false;
    for (const pugi::xml_node& ch : elem.children()) {
        if (ch.type() != pugi::node_element) {
            if (ch.type() == pugi::node_pcdata || ch.type() == pugi::node_cdata)
                ctx.warn(elem, owner,
                         std::string("text directly inside <") + elem.name() + "> ignored");
            continue;
        }
        const std::string name = ch.name();
        const int index = readLoftProperty(ctx, ch, c->mutableProps(), owner);
        if (index >= 0) {
            if (given.nodes[static_cast<size_t>(index)])
                ctx.warn(ch, owner + "/" + name, "given twice; the last value is used");
            given.nodes[static_cast<size_t>(index)] = ch;
            continue;
        }
        ComponentType childType;
        if (typeFromKey(name, &childType)) {
            if (!c->canHaveChild(childType))
                ctx.fail(ch, owner + "/" + name,
                         std::string("a ") + typeLabel(childType) + " cannot be placed in a "
                             + typeLabel(type));
            c->addChild(readLoftComponent(ctx, ch, childType));
            continue;
        }
        if (type == ComponentType::Rocket && (name == "designer" || name == "comment")) {
            bool& seen = name == "designer" ? seenDesigner : seenComment;
            if (seen)
                ctx.warn(ch, owner + "/" + name, "given twice; the last value is used");
            seen = true;
            auto& r = static_cast<Rocket&>(*c);
            (name == "designer" ? r.designer : r.comment) = ch.child_value();
            continue;
        }
        if (name == "motor" && readLoftMountMotor(ctx, ch, *c, owner))
            continue;  // a named configuration's motor (io/LoftConfigurations.h)
        if (readLoftRuleEntry(ctx, ch, *c, owner))
            continue;  // a named configuration's separation or deployment (the same)
        if (type == ComponentType::Stage && name == "motor") {
            auto& st = static_cast<Stage&>(*c);
            if (!st.motorRef.empty() || !st.motorSettings.empty())
                ctx.warn(ch, owner + "/motor", "given twice; the last value is used");
            st.motorSettings = MotorSettings();
            readLoftMotor(ctx, ch, st.motorRef, st.motorSettings);
            continue;
        }
        if (type == ComponentType::InnerTube && name == "motor") {
            readLoftTubeMotor(ctx, ch, static_cast<InnerTube&>(*c), owner);
            continue;
        }
        if (isInstanceSet(type) && name == "motor") {
            auto& set = static_cast<PodSet&>(*c);
            if (!set.motorRef.empty() || !set.motorSettings.empty())
                ctx.warn(ch, owner + "/motor", "given twice; the last value is used");
            set.motorSettings = MotorSettings();
            readLoftMotor(ctx, ch, set.motorRef, set.motorSettings);
            continue;
        }
        if (type == ComponentType::FreeformFinSet && name == "points") {
            if (seenPoints)
                ctx.warn(ch, owner + "/points", "given twice; the last value is used");
            seenPoints = true;
            const std::string field = owner + "/points";
            auto pts = readPointList(ctx, ch, kFinPoints, field);
            try {
                static_cast<FreeformFinSet&>(*c).setPoints(std::move(pts));
            } catch (const InputError& e) {
                ctx.fail(ch, field, e.message());
            }
            continue;
        }
        if (auto* f = dynamic_cast<FinSet*>(c.get()); f && name == kLiftSlopeTable.element) {
            const std::string field = owner + "/" + name;
            if (seenSlopes)
                ctx.warn(ch, field, "given twice; the last value is used");
            seenSlopes = true;
            auto table = readPointList(ctx, ch, kLiftSlopeTable, field);
            try {
                f->setLiftSlopeTable(std::move(table));
            } catch (const InputError& e) {
                ctx.fail(ch, field, e.message());
            }
            continue;
        }
        ctx.warn(ch, owner + "/" + name,
                 std::string("unknown element in <") + elem.name() + "> ignored");
    }
    if (type == ComponentType::FreeformFinSet && !seenPoints)
        ctx.fail(elem, owner + "/points", "a free-form fin set needs its <points>");
    crossCheck(ctx, *c, given, owner);
    return c;
}

} // namespace loft
