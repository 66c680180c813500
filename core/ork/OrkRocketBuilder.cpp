// The .ork rocket reader: stages, the component tree, stand-ins for parts Loft cannot model,
// motor mounts, and the public functions of OrkRocketReader.h.
#include "ork/OrkRocketReader.h"

#include "model/Assembly.h"
#include "model/BodyOfRevolution.h"
#include "model/BodyTube.h"
#include "model/FinSet.h"
#include "model/InnerParts.h"
#include "model/MassComponent.h"
#include "model/NoseCone.h"
#include "model/PodSet.h"
#include "model/Protuberances.h"
#include "model/RecoveryDevice.h"
#include "model/Transition.h"
#include "motor/MotorLibrary.h"
#include "ork/OrkRocketBuilder.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>

namespace loft {

bool OrkConfiguration::isStageActive(int number) const
{
    const auto it = stageActive.find(number);
    return it == stageActive.end() || it->second;
}

OrkConfiguration readOrkConfiguration(const pugi::xml_node& rocketElement, const std::string& configId)
{
    OrkConfiguration c;
    pugi::xml_node chosen, first, marked;
    for (const pugi::xml_node& m : rocketElement.children("motorconfiguration")) {
        if (!first)
            first = m;
        if (!marked && m.attribute("default").as_bool())
            marked = m;
        if (!configId.empty() && configId == m.attribute("configid").value()) {
            chosen = m;
            break;
        }
    }
    if (configId.empty())
        chosen = marked ? marked : first;
    c.id = chosen ? chosen.attribute("configid").value() : configId;
    if (chosen) {
        c.name = chosen.child_value("name");
        for (const pugi::xml_node& s : chosen.children("stage"))
            c.stageActive[s.attribute("number").as_int(-1)] = s.attribute("active").as_bool(true);
    }
    return c;
}

namespace ork_detail {

// Elements that only affect how OpenRocket draws or catalogues a part (or its place around the
// axis, which an axially symmetric mass and aero model does not use): read silently.
const std::set<std::string>& ignoredElements()
{
    static const std::set<std::string> s{
        "id", "appearance", "insideappearance", "color", "linestyle", "comment", "preset",
        "radialposition", "radialdirection", "radiusoffset", "angleoffset", "rotation",
        "angleposition", "shoulderappearance", "decal", "instancecount", "position",
        "axialoffset", "name", "material", "finish", "overridemass", "overridecg",
        "overridesubcomponents", "overridesubcomponentsmass", "overridesubcomponentscg",
        "overridesubcomponentscd", "overridecd", "subcomponents", "clusterrotation", "clusterscale",
        "filletmaterial", "isflipped", "designtype"};
    return s;
}

int axialMethodIndex(const std::string& m)
{
    if (m == "after")
        return static_cast<int>(AxialMethod::After);
    if (m == "top")
        return static_cast<int>(AxialMethod::Top);
    if (m == "middle")
        return static_cast<int>(AxialMethod::Middle);
    if (m == "bottom")
        return static_cast<int>(AxialMethod::Bottom);
    if (m == "absolute")
        return static_cast<int>(AxialMethod::Absolute);
    return -1;
}

// Cluster configurations (OpenRocket's ClusterConfiguration names): "single", "double",
// "triangle", "square", or a count followed by the arrangement ("3-row", "4-ring", "6-ring").
int clusterCount(const std::string& name)
{
    if (name.empty() || name == "single")
        return 1;
    if (name == "double")
        return 2;
    if (name == "triangle")
        return 3;
    if (name == "square" || name == "diamond")
        return 4;
    int n = 0;
    std::size_t i = 0;
    while (i < name.size() && std::isdigit(static_cast<unsigned char>(name[i])))
        n = 10 * n + (name[i++] - '0');
    return (i > 0 && n > 0 && n < 100) ? n : 0;
}

// Total mass properties of c and everything below it, about c's fore end.
MassProperties subtreeMass(const Component& c)
{
    // A pod or booster set weighs as all its instances (model/Assembly.h: massWithContents).
    return massWithContents(c).shifted(-c.absoluteX());
}

// Multiplies the mass of c and every part below it by f, keeping each part's CG.
void scaleSubtreeMass(Component& c, double f)
{
    c.visitMutable([f](Component& p) {
        if (p.type() == ComponentType::Rocket || p.type() == ComponentType::Stage)
            return;
        const double m = p.massProperties().mass_kg;
        const double cg = p.massProperties().cg_m;
        PropertySet& props = p.mutableProps();
        props.set(Component::OverrideMass, 1);
        props.setUnchecked(Component::MassOverride, m * f);
        if (!(p.computedMass().mass_kg > 0)) {
            // Keep the CG where it was (an override on a part without computed mass would put
            // it at the part's middle).
            props.set(Component::OverrideCg, 1);
            props.setUnchecked(Component::CgOverride, cg);
        }
    });
}

void OrkRocketBuilder::warnUnknown(const pugi::xml_node& e, std::initializer_list<const char*> known)
{
    for (const pugi::xml_node& ch : e.children()) {
        if (ch.type() != pugi::node_element)
            continue;
        const std::string n = ch.name();
        if (ignoredElements().count(n))
            continue;
        bool ok = false;
        for (const char* k : known)
            ok = ok || n == k;
        if (!ok)
            warn(ch, "element <" + n + "> is not read");
    }
}

void OrkRocketBuilder::readMaterial(Component& c, const pugi::xml_node& e, const char* element, const char* densityKey)
{
    const pugi::xml_node m = e.child(element);
    if (!m)
        return;
    // The name belongs to the density property it sets (<material> -> density, a parachute's
    // <linematerial> -> line_density).
    const std::string name = m.text().get();
    if (!name.empty() && c.props().has(densityKey))
        c.setMaterialName(c.props().indexOf(densityKey), name);
    if (const auto d = ctx_.attributeNumber(m, "density"))
        set(c, densityKey, *d, m);
}

void OrkRocketBuilder::readOverrides(Component& c, const pugi::xml_node& e)
{
    Overrides o;
    o.mass = ctx_.number(e, "overridemass");
    o.cg = ctx_.number(e, "overridecg");
    // Format 1.0-1.8 had one flag for mass, CG and C_D; 1.9+ has one per quantity.
    const bool all = ctx_.boolean(e, "overridesubcomponents").value_or(false);
    o.subMass = ctx_.boolean(e, "overridesubcomponentsmass").value_or(all);
    o.subCg = ctx_.boolean(e, "overridesubcomponentscg").value_or(all);
    // The C_D override is the model's own (Component::OverrideCd; an assembly's always covers
    // its parts), set directly: unlike mass, nothing added later must stay outside it.
    if (const auto cd = ctx_.number(e, "overridecd")) {
        const double v = std::clamp(*cd, 0.0, 100.0);
        if (v != *cd)
            warn(e.child("overridecd"), "C_D override outside 0..100; limited to it");
        PropertySet& p = c.mutableProps();
        if (c.type() == ComponentType::Rocket || c.type() == ComponentType::Stage) {
            p.set(AssemblyOverrides::OverrideCdP, 1);
            p.set(AssemblyOverrides::CdP, v);
        } else {
            p.set(Component::OverrideCd, 1);
            p.set(Component::CdOverride, v);
            p.set(Component::OverrideSubcomponentsCd,
                  ctx_.boolean(e, "overridesubcomponentscd").value_or(all) ? 1 : 0);
        }
    }
    if (o.mass || o.cg)
        overrides_[&c] = o;
}

void OrkRocketBuilder::readCommon(Component& c, const pugi::xml_node& e, bool positioned)
{
    out_.sourceLines[&c] = ctx_.lineOf(e);
    const std::string name = e.child_value("name");
    if (!name.empty())
        c.setName(name);
    if (const auto f = OrkXmlContext::text(e, "finish")) {
        const auto& names = finishNames();
        const auto it = std::find(names.begin(), names.end(), *f);
        if (it != names.end())
            c.mutableProps().set(Component::FinishP, static_cast<double>(it - names.begin()));
        else
            warn(e.child("finish"), "unknown finish '" + *f + "'; 'normal' used");
    }
    readOverrides(c, e);
    if (!positioned)
        return;
    // 1.9+ writes <axialoffset method=...>; older files only <position type=...> (same values).
    pugi::xml_node pos = e.child("axialoffset");
    std::string method = pos.attribute("method").value();
    if (!pos) {
        pos = e.child("position");
        method = pos.attribute("type").value();
    }
    if (!pos)
        return;
    const int m = axialMethodIndex(method);
    if (m < 0) {
        warn(pos, "unknown position method '" + method + "'; the part's default is kept");
        return;
    }
    c.mutableProps().set(Component::AxialMethodP, m);
    if (const auto v = OrkXmlContext::parseNumber(pos.text().get()))
        set(c, "axial_offset", *v, pos);
    else
        warn(pos, std::string("position '") + pos.text().get() + "' is not a number");
}

// ---------------------------------------------------------------------------------------------
// Motors

// OpenRocket's separation rule of a stage, the configuration's when it has its own.
void OrkRocketBuilder::readSeparation(Component& stage, const pugi::xml_node& se)
{
    pugi::xml_node rule = se;
    for (const pugi::xml_node& sc : se.children("separationconfiguration"))
        if (config_.id == sc.attribute("configid").value())
            rule = sc;
    const std::string event = OrkXmlContext::text(rule, "separationevent").value_or("upperignition");
    static const std::pair<const char*, SeparationEvent> events[] = {
        {"ejection", SeparationEvent::Ejection}, {"burnout", SeparationEvent::Burnout},
        {"upperignition", SeparationEvent::UpperIgnition}, {"launch", SeparationEvent::Launch},
        {"never", SeparationEvent::Never}};
    SeparationEvent e = SeparationEvent::UpperIgnition;
    bool known = false;
    for (const auto& [name, value] : events)
        if (event == name) {
            e = value;
            known = true;
        }
    if (!known)
        warn(rule.child("separationevent"), "separation at '" + event + "' is not supported; Loft separates at the ignition of the stage above");
    set(stage, "separation_event", static_cast<int>(e), rule);
    set(stage, "separation_delay", ctx_.number(rule, "separationdelay", 0), rule.child("separationdelay"));
}

void OrkRocketBuilder::readMotorMount(Component& tube, const pugi::xml_node& mm, int stageNumber, bool standIn, int cluster)
{
    set(tube, "motor_overhang", ctx_.number(mm, "overhang", 0), mm.child("overhang"));
    const std::string defEvent = OrkXmlContext::text(mm, "ignitionevent").value_or("automatic");
    const double defDelay = ctx_.number(mm, "ignitiondelay", 0);
    for (const pugi::xml_node& ch : mm.children()) {
        const std::string n = ch.name();
        if (n != "motor" && n != "ignitionconfiguration" && n != "ignitionevent" && n != "ignitiondelay"
            && n != "overhang")
            warn(ch, "element <" + n + "> of a motor mount is not read");
    }
    if (config_.id.empty())
        return;
    for (const pugi::xml_node& m : mm.children("motor")) {
        if (config_.id != m.attribute("configid").value())
            continue;
        OrkMountedMotor mo;
        mo.ref.manufacturer = OrkXmlContext::text(m, "manufacturer").value_or("");
        mo.ref.designation = OrkXmlContext::text(m, "designation").value_or("");
        mo.ref.digest = OrkXmlContext::text(m, "digest").value_or("");
        mo.ref.type = OrkXmlContext::text(m, "type").value_or("");
        mo.ref.diameter_m = ctx_.number(m, "diameter", 0);
        mo.ref.length_m = ctx_.number(m, "length", 0);
        const std::string delay = OrkXmlContext::text(m, "delay").value_or("none");
        if (delay != "none")
            mo.ref.delay_s = OrkXmlContext::parseNumber(delay);
        mo.stageNumber = stageNumber;
        mo.standIn = standIn;
        mo.mount = &tube;
        mo.clusterCount = cluster;
        mo.ignitionEvent = defEvent;
        mo.ignitionDelay_s = defDelay;
        for (const pugi::xml_node& ic : mm.children("ignitionconfiguration"))
            if (config_.id == ic.attribute("configid").value()) {
                mo.ignitionEvent = OrkXmlContext::text(ic, "ignitionevent").value_or(defEvent);
                mo.ignitionDelay_s = ctx_.number(ic, "ignitiondelay", defDelay);
            }
        out_.motors.push_back(mo);
    }
}

// ---------------------------------------------------------------------------------------------
// Stand-ins for parts Loft cannot model

std::unique_ptr<Component> OrkRocketBuilder::makeStandIn(Component& c)
{
    // Mass and CG of the part with everything inside it (its overrides and clusters applied),
    // about its own fore end.
    applyMassOverrides(c);
    const MassProperties m = subtreeMass(c);
    forget(c);
    auto s = std::make_unique<MassComponent>();
    s->setName(c.name() + " (mass only)");
    s->mutableProps().set(Component::AxialMethodP, c.prop(Component::AxialMethodP));
    s->mutableProps().set(Component::AxialOffset, c.prop(Component::AxialOffset));
    set(*s, "length", std::max(0.0, c.length()), {});
    set(*s, "component_mass", m.mass_kg, {});
    double r = 0.01;
    if (c.props().has("outer_radius") && c.props().get("outer_radius") > 0)
        r = c.props().get("outer_radius");
    set(*s, "radius", r, {});
    s->mutableProps().set(Component::OverrideCg, 1);
    set(*s, "cg", m.cg_m, {});
    return s;
}

int OrkRocketBuilder::countStages(const pugi::xml_node& e) const
{
    int n = 0;
    for (const pugi::xml_node& ch : e.child("subcomponents").children()) {
        const std::string t = ch.name();
        n += (t == "stage" || t == "parallelstage") ? 1 : 0;
        n += countStages(ch);
    }
    return n;
}

// Pods and parallel booster sets: the set with its body parts (and everything they hold), read
// as a stage's are; OpenRocket's instances, angle and radial position become the set's.
std::unique_ptr<Component> OrkRocketBuilder::instanceSet(const pugi::xml_node& e, int stageNumber, bool booster)
{
    std::unique_ptr<PodSet> s = booster ? std::make_unique<BoosterSet>() : std::make_unique<PodSet>();
    readCommon(*s, e);
    if (overrides_.erase(s.get()))
        warn(e, "the mass and CG overrides of a pod or booster set are not read: its parts' masses are used");
    set(*s, "instance_count", std::round(ctx_.number(e, "instancecount", 1)), e.child("instancecount"));
    set(*s, "angle_offset", degToRad(ctx_.number(e, "angleoffset", 0)), e.child("angleoffset"));
    const pugi::xml_node radius = e.child("radiusoffset");
    setRadii_[s.get()] = {radius.attribute("method").value(), ctx_.number(e, "radiusoffset", 0)};
    if (booster) {
        readSeparation(*s, e);
        out_.boosterSetNumbers[s.get()] = stageNumber;
    }
    for (const pugi::xml_node& ce : e.child("subcomponents").children()) {
        if (ce.type() != pugi::node_element)
            continue;
        const std::string t = ce.name();
        if (t != "nosecone" && t != "bodytube" && t != "transition") {
            warn(ce, std::string("<") + t + "> directly in a " + (booster ? "booster" : "pod")
                         + " set is not read (only nose cones, body tubes and transitions)");
            continue;
        }
        ++inSet_;
        auto c = make(ce, stageNumber, false);
        --inSet_;
        if (c)
            addTo(*s, std::move(c), ce);
    }
    return s;
}

// ---------------------------------------------------------------------------------------------
// Tree

std::unique_ptr<Component> OrkRocketBuilder::make(const pugi::xml_node& e, int stageNumber, bool standIn)
{
    const std::string t = e.name();
    const std::size_t unusableBefore = unusable_.size();
    std::unique_ptr<Component> c;
    if (t == "nosecone")
        c = noseCone(e);
    else if (t == "bodytube") {
        c = bodyTube(e, stageNumber, standIn);
        if (c && !c->children().empty())
            return c;  // a phantom tube read with its parts
    }
    else if (t == "transition")
        c = transition(e, false);
    else if (t == "trapezoidfinset" || t == "ellipticalfinset" || t == "freeformfinset")
        c = finSet(e);
    else if (t == "launchlug")
        c = launchLug(e);
    else if (t == "railbutton")
        c = railButton(e);
    else if (t == "innertube")
        c = innerTube(e, stageNumber, standIn, false);
    else if (t == "tubecoupler")
        c = innerTube(e, stageNumber, standIn, true);
    else if (t == "centeringring")
        c = ring(e, false);
    else if (t == "engineblock")
        c = ring(e, true);
    else if (t == "bulkhead")
        c = bulkhead(e);
    else if (t == "masscomponent")
        c = massComponent(e, false);
    else if (t == "shockcord")
        c = massComponent(e, true);
    else if (t == "parachute")
        c = recovery(e, true);
    else if (t == "streamer")
        c = recovery(e, false);
    else if (t == "tubefinset")
        c = tubeFinSet(e);
    else if (t == "podset")
        return instanceSet(e, stageNumber, false);
    else if (t == "parallelstage") {
        const int number = nextStage_++;
        if (!config_.isStageActive(number)) {
            nextStage_ += countStages(e);
            return nullptr;
        }
        return instanceSet(e, number, true);
    } else {
        warn(e, "component type <" + t + "> is not supported; left out");
        return nullptr;
    }
    if (!c) {
        // Name the values it could not use (recorded by set/setFrom while it was read).
        std::string why;
        int line = ctx_.lineOf(e);
        for (std::size_t i = unusableBefore; i < unusable_.size(); ++i) {
            if (why.empty())
                line = unusable_[i].where.line;
            why += (why.empty() ? "" : "; ") + unusable_[i].message;
        }
        if (why.empty())
            why = "a size it needs is missing or zero";
        warn(e, "left out: " + why);
        if (t == "nosecone" || t == "bodytube" || t == "transition")
            droppedBodies_.push_back({{ctx_.fileName(), line, label(e)}, "left out: " + why});
        return nullptr;
    }
    addChildren(*c, e, stageNumber, standIn);
    return c;
}

void OrkRocketBuilder::addChildren(Component& c, const pugi::xml_node& e, int stageNumber, bool standIn)
{
    const Component* previous = nullptr;
    for (const pugi::xml_node& ce : e.child("subcomponents").children()) {
        if (ce.type() != pugi::node_element)
            continue;
        if (auto child = make(ce, stageNumber, standIn))
            previous = addTo(c, std::move(child), ce, previous);
    }
}

Component* OrkRocketBuilder::addTo(Component& parent, std::unique_ptr<Component> c, const pugi::xml_node& e,
                          const Component* previous)
{
    // OpenRocket's "after" places a part behind the part listed before it, whatever that part
    // is; Loft's "after" chains only parts positioned "after". The position is fixed here as an
    // offset from the parent's top.
    if (!c->isBodyComponent()
        && static_cast<int>(c->prop(Component::AxialMethodP)) == static_cast<int>(AxialMethod::After)) {
        const double start = previous ? previous->absoluteX() + previous->length() - parent.absoluteX() : 0.0;
        c->mutableProps().set(Component::AxialMethodP, static_cast<int>(AxialMethod::Top));
        c->mutableProps().set(Component::AxialOffset, std::clamp(start + c->prop(Component::AxialOffset), -100.0, 100.0));
    }
    // Parts OpenRocket repeats along the axis (<instancecount> rings, lugs, bulkheads) become
    // that many copies <instanceseparation> apart.
    const int copies = (c->type() == ComponentType::CenteringRing || c->type() == ComponentType::Bulkhead
                        || c->type() == ComponentType::LaunchLug)
                           ? std::max(1, static_cast<int>(ctx_.number(e, "instancecount", 1)))
                           : 1;
    const bool counted = copies > 1 || c->type() == ComponentType::RailButton || c->type() == ComponentType::TubeFinSet
                         || dynamic_cast<const FinSet*>(c.get()) || isInstanceSet(c->type());
    if (!counted && ctx_.number(e, "instancecount", 1) > 1)
        warn(e, "the instance count " + std::string(e.child_value("instancecount")) + " is not read: one part");
    const double sep = ctx_.number(e, "instanceseparation", 0);
    std::vector<std::unique_ptr<Component>> repeats;
    for (int i = 1; i < copies; ++i) {
        auto copy = c->clone();
        copy->mutableProps().set(Component::AxialOffset, c->prop(Component::AxialOffset) + i * sep);
        if (engineBlocks_.count(c.get()))
            engineBlocks_[copy.get()] = engineBlocks_[c.get()];
        if (ringInnerAuto_.count(c.get()))
            ringInnerAuto_.insert(copy.get());
        if (overrides_.count(c.get()))
            overrides_[copy.get()] = overrides_[c.get()];
        if (out_.sourceLines.count(c.get()))
            out_.sourceLines[copy.get()] = out_.sourceLines[c.get()];
        repeats.push_back(std::move(copy));
    }
    if (!repeats.empty()) {
        Component* first = addTo(parent, std::move(c), e.parent() ? pugi::xml_node() : e, previous);
        Component* last = first;
        for (auto& r : repeats)
            last = addTo(parent, std::move(r), pugi::xml_node(), last);
        return last;
    }
    if (parent.canHaveChild(c->type()))
        return &parent.addChild(std::move(c));
    // Loft places fins only on body tubes, nose cones and transitions, and lugs and buttons only outside them: a part
    // elsewhere keeps its mass at its place and loses its aerodynamics.
    const std::string what = std::string(typeLabel(c->type())) + " '" + c->name() + "' on a "
                             + typeLabel(parent.type());
    if (!parent.canHaveChild(ComponentType::MassComponent)) {
        warn(e, what + " is not supported and is left out");
        return nullptr;
    }
    auto standIn = makeStandIn(*c);
    warn(e, what + " is kept as mass only: Loft does not model it there aerodynamically");
    out_.notModelled.push_back(what + ": mass only");
    return &parent.addChild(std::move(standIn));
}

// A recovery device set to deploy at the ejection charge never deploys when the stage's motors
// are all plugged (delay "none"): OpenRocket fires no ejection event for them. It stays aboard,
// packed (DeployEvent::Never), so that every configuration's tree holds the same devices.
void OrkRocketBuilder::replacePluggedEjection(Rocket& rocket)
{
    if (out_.activeStageNumbers.empty())
        return;
    const int bottom = out_.activeStageNumbers.back();
    bool anyMotor = false, anyCharge = false;
    for (const OrkMountedMotor& m : out_.motors)
        if (m.stageNumber == bottom && !m.standIn) {
            anyMotor = true;
            anyCharge = anyCharge || m.ref.delay_s.has_value();
        }
    if (!anyMotor || anyCharge)
        return;
    std::vector<Component*> devices;
    rocket.visitMutable([&](Component& c) {
        if ((c.type() == ComponentType::Parachute || c.type() == ComponentType::Streamer)
            && static_cast<const RecoveryDevice&>(c).deployEvent() == DeployEvent::Ejection)
            devices.push_back(&c);
    });
    for (Component* d : devices) {
        d->mutableProps().set(RecoveryDevice::DeployEventP, static_cast<double>(static_cast<int>(DeployEvent::Never)));
        if (Warnings* w = ctx_.warnings()) {
            Warning warning;
            warning.where = SourceLocation{ctx_.fileName(), 0, d->name()};
            warning.message = "deploys at the ejection charge, but the motors are plugged (delay 'none'): "
                              "it never deploys and stays packed";
            w->push_back(std::move(warning));
        }
    }
}

OrkRocket OrkRocketBuilder::build(const pugi::xml_node& rocketEl)
{
    out_.rocket = std::make_unique<Rocket>();
    Rocket& rocket = *out_.rocket;
    readCommon(rocket, rocketEl, false);
    rocket.designer = rocketEl.child_value("designer");
    rocket.comment = rocketEl.child_value("comment");
    for (const pugi::xml_node& ch : rocketEl.children()) {
        const std::string n = ch.name();
        static const std::set<std::string> known{
            "name", "id", "designer", "comment", "revision", "designtype", "motorconfiguration",
            "flightconfiguration", "referencetype", "customreference", "subcomponents",
            "axialoffset", "position", "appearance", "overridemass", "overridecg",
            "overridesubcomponents", "overridesubcomponentsmass", "overridesubcomponentscg",
            "overridesubcomponentscd", "optimization", "photostudio"};
        if (ch.type() == pugi::node_element && !known.count(n))
            warn(ch, "element <" + n + "> of the rocket is not read");
    }
    const std::string ref = OrkXmlContext::text(rocketEl, "referencetype").value_or("maximum");
    if (ref != "maximum")
        warn(rocketEl.child("referencetype"), "reference diameter '" + ref
                                                  + "': Loft always refers coefficients to the largest "
                                                    "body diameter (forces are the same)");

    bool anyStage = false, skippedAbove = false;
    for (const pugi::xml_node& se : rocketEl.child("subcomponents").children()) {
        if (se.type() != pugi::node_element)
            continue;
        if (std::string(se.name()) != "stage") {
            warn(se, std::string("<") + se.name() + "> directly in the rocket is not read (only stages)");
            continue;
        }
        anyStage = true;
        const int number = nextStage_++;
        if (!config_.isStageActive(number)) {
            nextStage_ += countStages(se);
            skippedAbove = true;
            continue;
        }
        if (skippedAbove && se.select_node(".//*[@method='absolute']"))
            warn(se, "a stage above is switched off in this configuration: parts of this stage "
                     "positioned from the nose tip ('absolute') keep their offset from the new tip");
        auto stage = std::make_unique<Stage>();
        readCommon(*stage, se, false);
        readSeparation(*stage, se);
        for (const pugi::xml_node& ch : se.children()) {
            const std::string n = ch.name();
            static const std::set<std::string> known{"separationevent", "separationaltitude",
                                                     "separationdelay", "separationconfiguration"};
            if (ch.type() == pugi::node_element && !ignoredElements().count(n) && !known.count(n))
                warn(ch, "element <" + n + "> of a stage is not read");
        }
        Component& st = rocket.addChild(std::move(stage));
        for (const pugi::xml_node& ce : se.child("subcomponents").children()) {
            if (ce.type() != pugi::node_element)
                continue;
            const std::string t = ce.name();
            if (t != "nosecone" && t != "bodytube" && t != "transition") {
                warn(ce, "<" + t + "> directly in a stage is not read (only nose cones, body tubes and transitions)");
                continue;
            }
            if (auto c = make(ce, number, false))
                addTo(st, std::move(c), ce);
        }
        if (st.children().empty()) {
            warn(se, "the stage has no body parts and is left out");
            rocket.takeChild(rocket.childCount() - 1);
            continue;
        }
        out_.activeStageNumbers.push_back(number);
    }
    if (!anyStage)
        ctx_.fail(rocketEl, "rocket", "the rocket has no stage");
    if (rocket.children().empty()) {
        // Say which body part was dropped and why, rather than only that none is left.
        if (!droppedBodies_.empty())
            throw InputError(droppedBodies_.front().where,
                             droppedBodies_.front().message + ", so no stage of the flown configuration has a "
                                                              "nose cone, body tube or transition");
        ctx_.fail(rocketEl, "rocket", "no stage of the flown configuration has a nose cone, body tube or transition");
    }

    finishTree(rocket);
    replacePluggedEjection(rocket);
    return std::move(out_);
}

} // namespace ork_detail

void addUnfiredMotorMass(Component& mount, const Motor& m, int count)
{
    for (Component* a = mount.parent(); a; a = a->parent())
        if (a->type() == ComponentType::Stage || a->type() == ComponentType::Rocket)
            ork_detail::materializeAssemblyOverride(*a);
    auto c = std::make_unique<MassComponent>();
    c->setName((count > 1 ? std::to_string(count) + " x " : std::string()) + m.id() + " (not fired)");
    PropertySet& p = c->mutableProps();
    p.set(Component::AxialMethodP, static_cast<int>(AxialMethod::Bottom));
    p.set(Component::AxialOffset, std::clamp(mount.props().has("motor_overhang") ? mount.props().get("motor_overhang") : 0.0, -10.0, 10.0));
    p.set(MassComponent::Length, std::clamp(m.length_m, 0.0, 10.0));
    p.set(MassComponent::Radius, std::clamp(0.5 * m.diameter_m, 0.0, 10.0));
    p.set(MassComponent::ComponentMass, std::clamp(count * m.massState(0).mass_kg, 0.0, 1e4));
    if (mount.canHaveChild(ComponentType::MassComponent))
        mount.addChild(std::move(c));
}

OrkRocket readOrkRocket(const OrkXmlContext& ctx, const pugi::xml_node& rocketElement,
                        const OrkConfiguration& config)
{
    ork_detail::OrkRocketBuilder b(ctx, config);
    return b.build(rocketElement);
}

} // namespace loft

