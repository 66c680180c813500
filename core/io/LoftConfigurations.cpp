#include "io/LoftConfigurations.h"

#include "io/LoftMotor.h"
#include "io/LoftProperties.h"
#include "model/InnerParts.h"
#include "model/PodSet.h"
#include "model/RecoveryDevice.h"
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
    if (t == ComponentType::Stage || t == ComponentType::InnerTube)
        return kStageNumbers;
    if (t == ComponentType::BoosterSet)
        return kBoosterNumbers;
    return kNoNumbers;
}

// The specs of a mount's numbers (entryNumbers' properties index them): its own, but for an inner
// tube, whose motor's numbers are a stage's (ignition_event ... motor_plugged: one statement of
// their keys, units and ranges).
const std::vector<PropertySpec>& numberSpecs(const Component& c)
{
    static const Stage stage;
    return c.type() == ComponentType::InnerTube ? stage.props().specs() : c.props().specs();
}

// The entries of a mount; null for a component that is no mount.
const std::map<std::string, MountMotor>* entriesOf(const Component& c)
{
    if (c.type() == ComponentType::Stage)
        return &static_cast<const Stage&>(c).configurationMotors;
    if (c.type() == ComponentType::InnerTube)
        return &static_cast<const InnerTube&>(c).configurationMotors;
    if (isInstanceSet(c.type()))
        return &static_cast<const PodSet&>(c).configurationMotors;
    return nullptr;
}

std::map<std::string, MountMotor>* entriesOf(Component& c)
{
    return const_cast<std::map<std::string, MountMotor>*>(entriesOf(static_cast<const Component&>(c)));
}

// A part's separation or deployment entries (<separation>, <deployment>): the element, the
// part's properties an entry stands for (in spec order, the order they are written in), and the
// entries as those properties' values.
struct RuleEntries {
    const char* element = nullptr;
    std::vector<int> properties;
    std::map<std::string, std::vector<double>> values;  // by configuration name
};

std::vector<double> valuesOf(const SeparationRule& r)
{
    return {static_cast<double>(static_cast<int>(r.event)), r.delay_s};
}

std::vector<double> valuesOf(const Deployment& d)
{
    return {static_cast<double>(static_cast<int>(d.event)), d.delay_s, d.altitude_m};
}

template <class Rule>
std::map<std::string, std::vector<double>> valuesOf(const std::map<std::string, Rule>& entries)
{
    std::map<std::string, std::vector<double>> out;
    for (const auto& [name, r] : entries)
        out[name] = valuesOf(r);
    return out;
}

// The rule entries `c` holds (element null for a part that holds none).
RuleEntries ruleEntriesOf(const Component& c)
{
    if (c.type() == ComponentType::Stage)
        return {"separation", {Stage::SeparationEventP, Stage::SeparationDelayP},
                valuesOf(static_cast<const Stage&>(c).configurationSeparations)};
    if (c.type() == ComponentType::BoosterSet)
        return {"separation", {BoosterSet::SeparationEventP, BoosterSet::SeparationDelayP},
                valuesOf(static_cast<const BoosterSet&>(c).configurationSeparations)};
    if (const auto* d = dynamic_cast<const RecoveryDevice*>(&c))
        return {"deployment",
                {RecoveryDevice::DeployEventP, RecoveryDevice::DeployDelay, RecoveryDevice::DeployAltitude},
                valuesOf(d->configurationDeployments)};
    return {};
}

// Stores values `v` (in RuleEntries::properties order) as `c`'s entry for configuration `name`.
void setRuleEntry(Component& c, const std::string& name, const std::vector<double>& v)
{
    if (c.type() == ComponentType::Stage || c.type() == ComponentType::BoosterSet) {
        const SeparationRule r{static_cast<SeparationEvent>(static_cast<int>(v[0])), v[1]};
        if (c.type() == ComponentType::Stage)
            static_cast<Stage&>(c).configurationSeparations[name] = r;
        else
            static_cast<BoosterSet&>(c).configurationSeparations[name] = r;
    } else if (auto* d = dynamic_cast<RecoveryDevice*>(&c)) {
        d->configurationDeployments[name] = {static_cast<DeployEvent>(static_cast<int>(v[0])), v[2], v[1]};
    }
}

bool holdsRule(const Component& c, const std::string& name)
{
    const RuleEntries r = ruleEntriesOf(c);
    return r.values.count(name) > 0;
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

void writeLoftConfigurationEntries(pugi::xml_node part, const Component& c)
{
    const auto& specs = c.props().specs();
    const RuleEntries rules = ruleEntriesOf(c);
    const auto* entries = entriesOf(c);
    if (entries)
        writeLoftMountMotors(part, c);
    for (const auto& [name, values] : rules.values) {
        pugi::xml_node e = part.append_child(rules.element);
        e.append_attribute("configuration") = name.c_str();
        for (std::size_t i = 0; i < rules.properties.size(); ++i) {
            const PropertySpec& spec = specs[static_cast<size_t>(rules.properties[i])];
            e.append_child(spec.key.c_str()).text() = loftPropertyText(spec, values[i]).c_str();
        }
    }
}

namespace {

// Appends mount `c`'s motor `m` as <motor>: for configuration `name` (its attribute; empty for
// an inner tube's own motor), the mount's numbers first, then the motor's children.
void writeMountMotor(pugi::xml_node mount, const Component& c, const std::string& name, const MountMotor& m)
{
    if (m.motorRef.empty() && m.motorSettings.empty()) {
        mount.append_child("motor").append_attribute("configuration") = name.c_str();
        return;
    }
    const auto& specs = numberSpecs(c);
    pugi::xml_node e = writeLoftMotor(mount, m.motorRef, m.motorSettings);
    if (!name.empty())
        e.prepend_attribute("configuration") = name.c_str();
    const pugi::xml_node firstMotorNumber = e.first_child();
    for (const EntryNumber& n : entryNumbers(c.type())) {
        const PropertySpec& spec = specs[static_cast<size_t>(n.property)];
        pugi::xml_node x = firstMotorNumber ? e.insert_child_before(spec.key.c_str(), firstMotorNumber)
                                            : e.append_child(spec.key.c_str());
        x.text() = loftPropertyText(spec, n.get(m)).c_str();
    }
}

// Reads `motor` (a <motor> child of `mount`; `attribute` the one more attribute it may carry,
// or null) with the mount's numbers, fields under `entryOwner`.
MountMotor readMountMotor(const LoftXmlContext& ctx, const pugi::xml_node& motor, const Component& mount,
                          const std::string& entryOwner, const char* attribute)
{
    // The mount's numbers, read as its own properties are (range, unit, choice names), from
    // their defaults.
    PropertySet numbers(&numberSpecs(mount));
    const std::vector<EntryNumber>& which = entryNumbers(mount.type());
    LoftMotorExtras extras;
    extras.attribute = attribute;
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
    return m;
}

} // namespace

void writeLoftMountMotors(pugi::xml_node mount, const Component& c)
{
    const auto* entries = entriesOf(c);
    if (!entries)
        return;
    for (const auto& [name, m] : *entries)
        writeMountMotor(mount, c, name, m);
}

void writeLoftTubeMotor(pugi::xml_node tube, const InnerTube& t)
{
    if (t.hasOwnMotor())
        writeMountMotor(tube, t, "", t.motor);
}

void readLoftTubeMotor(const LoftXmlContext& ctx, const pugi::xml_node& motor, InnerTube& tube,
                       const std::string& owner)
{
    const std::string field = owner + "/motor";
    if (tube.hasOwnMotor())
        ctx.warn(motor, field, "given twice; the last value is used");
    MountMotor m = readMountMotor(ctx, motor, tube, field, nullptr);
    if (m.motorRef.empty())
        ctx.fail(motor, field + "/ref", "a mount's own motor names its motor (ref=\"...\")");
    tube.motor = std::move(m);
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
    std::vector<std::string> stages;  // and booster sets: a configuration switches them off alike
    if (d.rocket)
        d.rocket->visit([&](const Component& c) {
            if (c.type() == ComponentType::Stage || c.type() == ComponentType::BoosterSet)
                stages.push_back(c.name());
        });
    const std::vector<pugi::xml_node> elements = configurationElements(list);
    for (size_t i = 0; i < elements.size(); ++i)
        for (const pugi::xml_node& x : elements[i].children("inactive_stage")) {
            const std::string stage = trimmed(x.child_value());
            if (std::find(stages.begin(), stages.end(), stage) == stages.end())
                ctx.fail(x, owner(i) + "/inactive_stage",
                         "no stage or booster set named '" + stage + "' in the rocket (its stages and booster sets: "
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
    MountMotor m = readMountMotor(ctx, motor, mount, entryOwner, "configuration");
    if (entries->count(name))
        ctx.warn(motor, entryOwner, "given twice; the last one is used");
    (*entries)[name] = std::move(m);
    return true;
}

} // namespace loft

namespace loft {

bool readLoftRuleEntry(const LoftXmlContext& ctx, const pugi::xml_node& e, Component& part,
                       const std::string& owner)
{
    const RuleEntries rules = ruleEntriesOf(part);
    if (!rules.element || std::string(e.name()) != rules.element)
        return false;
    static const char* const known[] = {"configuration", nullptr};
    const std::string field = owner + "/" + rules.element;
    ctx.warnUnknownAttributes(e, field, known);
    if (!e.attribute("configuration"))
        ctx.fail(e, field + "/configuration",
                 std::string("a <") + rules.element + "> entry names the motor configuration it is for");
    const std::string name = readLoftConfigurationName(ctx, e, "configuration", field + "/configuration");
    const std::string entryOwner = field + "[" + name + "]";
    // The part's numbers, read as its own properties are (range, unit, choice names), from
    // their defaults (as a motor entry's).
    PropertySet numbers(&part.props().specs());
    for (const pugi::xml_node& x : e.children()) {
        if (x.type() != pugi::node_element)
            continue;
        const std::string key = x.name();
        bool isRule = false;
        for (int p : rules.properties)
            isRule |= numbers.specs()[static_cast<size_t>(p)].key == key;
        if (!isRule) {
            ctx.warn(x, entryOwner + "/" + key, std::string("unknown element in <") + rules.element + "> ignored");
            continue;
        }
        const int index = readLoftProperty(ctx, x, numbers, entryOwner);
        if (numbers.sigma(index) > 0)
            ctx.warn(x, entryOwner + "/" + key, "a configuration's numbers carry no sigma; it is ignored");
    }
    if (holdsRule(part, name))
        ctx.warn(e, entryOwner, "given twice; the last one is used");
    std::vector<double> values;
    for (int p : rules.properties)
        values.push_back(numbers.get(p));
    setRuleEntry(part, name, values);
    return true;
}

} // namespace loft
