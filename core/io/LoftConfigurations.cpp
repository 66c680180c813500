#include "io/LoftConfigurations.h"

#include "io/LoftMotor.h"
#include "io/LoftProperties.h"
#include "model/PodSet.h"
#include "model/Rocket.h"

#include <algorithm>

namespace loft {

namespace {

// One number a mount's entry holds beside its motor: the mount's property it stands for (its
// spec gives the key, the unit, the range and the choice names) and the MountMotor field.
struct EntryNumber {
    int property;
    double (*get)(const MountMotor&);
    void (*set)(MountMotor&, double);
};

double delayOf(const MountMotor& m) { return m.ejectionDelay_s; }
void setDelay(MountMotor& m, double v) { m.ejectionDelay_s = v; }
double pluggedOf(const MountMotor& m) { return m.plugged ? 1.0 : 0.0; }
void setPlugged(MountMotor& m, double v) { m.plugged = v != 0.0; }
double ignitionOf(const MountMotor& m) { return static_cast<double>(static_cast<int>(m.ignitionEvent)); }
void setIgnition(MountMotor& m, double v) { m.ignitionEvent = static_cast<IgnitionEvent>(static_cast<int>(v)); }
double ignitionDelayOf(const MountMotor& m) { return m.ignitionDelay_s; }
void setIgnitionDelay(MountMotor& m, double v) { m.ignitionDelay_s = v; }

// In the spec order of the mount's properties (the order they are written in).
const std::vector<EntryNumber> kStageNumbers = {
    {Stage::IgnitionEventP, ignitionOf, setIgnition},
    {Stage::IgnitionDelayP, ignitionDelayOf, setIgnitionDelay},
    {Stage::MotorDelayP, delayOf, setDelay},
    {Stage::MotorPluggedP, pluggedOf, setPlugged},
};
const std::vector<EntryNumber> kBoosterNumbers = {
    {BoosterSet::MotorDelayP, delayOf, setDelay},
    {BoosterSet::MotorPluggedP, pluggedOf, setPlugged},
};
const std::vector<EntryNumber> kNoNumbers;

const std::vector<EntryNumber>& entryNumbers(ComponentType t)
{
    if (t == ComponentType::Stage)
        return kStageNumbers;
    if (t == ComponentType::BoosterSet)
        return kBoosterNumbers;
    return kNoNumbers;
}

// The entries of a mount; null for a component that is no mount.
const std::map<std::string, MountMotor>* entriesOf(const Component& c)
{
    if (c.type() == ComponentType::Stage)
        return &static_cast<const Stage&>(c).configurationMotors;
    if (isInstanceSet(c.type()))
        return &static_cast<const PodSet&>(c).configurationMotors;
    return nullptr;
}

std::map<std::string, MountMotor>* entriesOf(Component& c)
{
    return const_cast<std::map<std::string, MountMotor>*>(entriesOf(static_cast<const Component&>(c)));
}

std::string quotedList(const std::vector<std::string>& names)
{
    std::string s;
    for (const std::string& n : names)
        s += (s.empty() ? "'" : ", '") + n + "'";
    return s;
}

std::string trimmed(const std::string& t)
{
    const auto b = t.find_first_not_of(" \t\r\n");
    if (b == std::string::npos)
        return {};
    return t.substr(b, t.find_last_not_of(" \t\r\n") - b + 1);
}

// The <configuration> elements of the list, in file order (the same walk for reading and for the
// later stage check, so that both number them alike).
std::vector<pugi::xml_node> configurationElements(const pugi::xml_node& list)
{
    std::vector<pugi::xml_node> out;
    for (const pugi::xml_node& e : list.children("configuration"))
        out.push_back(e);
    return out;
}

std::string owner(size_t i)
{
    return "configurations/configuration " + std::to_string(i + 1);
}

} // namespace

void writeLoftConfigurations(pugi::xml_node root, const Design& d)
{
    if (d.configurations.empty() && d.configuration.empty())
        return;
    pugi::xml_node list = root.append_child("configurations");
    if (!d.configuration.empty())
        list.append_attribute("active") = d.configuration.c_str();
    for (const MotorConfiguration& c : d.configurations) {
        pugi::xml_node e = list.append_child("configuration");
        e.append_attribute("name") = c.name.c_str();
        for (const std::string& s : c.inactiveStages)
            e.append_child("inactive_stage").text() = s.c_str();
    }
}

void writeLoftMountMotors(pugi::xml_node mount, const Component& c)
{
    const auto* entries = entriesOf(c);
    if (!entries)
        return;
    const auto& specs = c.props().specs();
    for (const auto& [name, m] : *entries) {
        if (m.motorRef.empty() && m.motorSettings.empty()) {
            mount.append_child("motor").append_attribute("configuration") = name.c_str();
            continue;
        }
        pugi::xml_node e = writeLoftMotor(mount, m.motorRef, m.motorSettings);
        e.prepend_attribute("configuration") = name.c_str();
        const pugi::xml_node firstMotorNumber = e.first_child();
        for (const EntryNumber& n : entryNumbers(c.type())) {
            const PropertySpec& spec = specs[static_cast<size_t>(n.property)];
            pugi::xml_node x = firstMotorNumber ? e.insert_child_before(spec.key.c_str(), firstMotorNumber)
                                                : e.append_child(spec.key.c_str());
            x.text() = loftPropertyText(spec, n.get(m)).c_str();
        }
    }
}

void readLoftConfigurations(LoftXmlContext& ctx, const pugi::xml_node& list, Design& d)
{
    static const char* const listKnown[] = {"active", nullptr};
    static const char* const known[] = {"name", nullptr};
    static const char* const none[] = {nullptr};
    ctx.warnUnknownAttributes(list, "configurations", listKnown);
    for (const pugi::xml_node& e : list.children())
        if (e.type() == pugi::node_element && std::string(e.name()) != "configuration")
            ctx.warn(e, std::string("configurations/") + e.name(),
                     "unknown element in <configurations> ignored");
    const std::vector<pugi::xml_node> elements = configurationElements(list);
    std::vector<std::string> names;
    for (size_t i = 0; i < elements.size(); ++i) {
        const pugi::xml_node& e = elements[i];
        ctx.warnUnknownAttributes(e, owner(i), known);
        MotorConfiguration c;
        c.name = e.attribute("name").value();
        if (c.name.empty())
            ctx.fail(e, owner(i) + "/name", "a motor configuration needs a name");
        if (std::find(names.begin(), names.end(), c.name) != names.end())
            ctx.fail(e, owner(i) + "/name", "the name '" + c.name + "' is given twice");
        for (const pugi::xml_node& x : e.children()) {
            if (x.type() != pugi::node_element)
                continue;
            if (std::string(x.name()) != "inactive_stage") {
                ctx.warn(x, owner(i) + "/" + x.name(), "unknown element in <configuration> ignored");
                continue;
            }
            ctx.warnUnknownAttributes(x, owner(i) + "/inactive_stage", none);
            const std::string stage = trimmed(x.child_value());
            if (!c.isStageActive(stage)) {
                ctx.warn(x, owner(i) + "/inactive_stage", "stage '" + stage + "' is given twice");
                continue;
            }
            c.inactiveStages.push_back(stage);
        }
        names.push_back(c.name);
        d.configurations.push_back(std::move(c));
    }
    ctx.setConfigurationNames(names);
    d.configuration = readLoftConfigurationName(ctx, list, "active", "configurations/active");
}

void checkLoftInactiveStages(const LoftXmlContext& ctx, const pugi::xml_node& list, const Design& d)
{
    std::vector<std::string> stages;
    if (d.rocket)
        for (const auto& c : d.rocket->children())
            if (c->type() == ComponentType::Stage)
                stages.push_back(c->name());
    const std::vector<pugi::xml_node> elements = configurationElements(list);
    for (size_t i = 0; i < elements.size(); ++i)
        for (const pugi::xml_node& x : elements[i].children("inactive_stage")) {
            const std::string stage = trimmed(x.child_value());
            if (std::find(stages.begin(), stages.end(), stage) == stages.end())
                ctx.fail(x, owner(i) + "/inactive_stage",
                         "no stage named '" + stage + "' in the rocket (its stages: "
                             + quotedList(stages) + ")");
        }
}

std::string readLoftConfigurationName(const LoftXmlContext& ctx, const pugi::xml_node& node,
                                      const char* attribute, const std::string& field)
{
    const pugi::xml_attribute a = node.attribute(attribute);
    if (!a)
        return {};
    const std::string name = a.value();
    const std::vector<std::string>& names = ctx.configurationNames();
    if (name.empty())
        ctx.fail(node, field, "names no motor configuration (leave the attribute out for the "
                              "design as built)");
    if (std::find(names.begin(), names.end(), name) == names.end())
        ctx.fail(node, field,
                 "no motor configuration named '" + name + "' in <configurations> ("
                     + (names.empty() ? std::string("the design has none") : "it holds " + quotedList(names))
                     + ")");
    return name;
}

bool readLoftMountMotor(const LoftXmlContext& ctx, const pugi::xml_node& motor, Component& mount,
                        const std::string& owner)
{
    auto* entries = entriesOf(mount);
    if (!entries || !motor.attribute("configuration"))
        return false;
    const std::string name =
        readLoftConfigurationName(ctx, motor, "configuration", owner + "/motor/configuration");
    const std::string entryOwner = owner + "/motor[" + name + "]";
    // The mount's numbers, read as its own properties are (range, unit, choice names), from
    // their defaults.
    PropertySet numbers(&mount.props().specs());
    const std::vector<EntryNumber>& which = entryNumbers(mount.type());
    LoftMotorExtras extras;
    extras.attribute = "configuration";
    extras.child = [&](const pugi::xml_node& e) {
        for (const EntryNumber& n : which)
            if (numbers.specs()[static_cast<size_t>(n.property)].key == e.name()) {
                readLoftProperty(ctx, e, numbers, entryOwner);
                if (numbers.sigma(n.property) > 0)
                    ctx.warn(e, entryOwner + "/" + e.name(),
                             "a configuration's numbers carry no sigma; it is ignored");
                return true;
            }
        return false;
    };
    MountMotor m;
    readLoftMotor(ctx, motor, m.motorRef, m.motorSettings, extras);
    for (const EntryNumber& n : which)
        n.set(m, numbers.get(n.property));
    if (entries->count(name))
        ctx.warn(motor, entryOwner, "given twice; the last one is used");
    (*entries)[name] = std::move(m);
    return true;
}

} // namespace loft
