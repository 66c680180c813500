#include "io/LoftFile.h"

#include "io/LoftComponents.h"
#include "io/LoftConfigurations.h"
#include "io/LoftMotor.h"
#include "util/LoftNumbers.h"
#include "io/LoftProperties.h"
#include "io/LoftXmlContext.h"
#include "model/Simulations.h"
#include "util/AtomicFile.h"
#include "util/UtcTime.h"

#include <pugixml.hpp>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <sstream>

namespace loft {

namespace {

const char* const kHeaderComment =
    " Loft design, format version 2. Units: SI (m, kg, s, K, Pa), angles in degrees;"
    " sigma=\"...\" is a standard deviation for Monte Carlo. See docs/design-format.md. ";

struct StringWriter : pugi::xml_writer {
    std::string out;
    void write(const void* data, size_t size) override
    {
        out.append(static_cast<const char*>(data), size);
    }
};

void appendText(pugi::xml_node parent, const char* name, const std::string& text)
{
    parent.append_child(name).text() = text.c_str();
}

std::string trimmedText(const pugi::xml_node& e)
{
    std::string t = e.child_value();
    const auto b = t.find_first_not_of(" \t\r\n");
    if (b == std::string::npos)
        return {};
    return t.substr(b, t.find_last_not_of(" \t\r\n") - b + 1);
}

// Reads a section holding the properties of `props` plus the elements `extra` accepts
// (it returns false for names it does not know).
void readSection(const LoftXmlContext& ctx, const pugi::xml_node& section, PropertySet& props,
                 const std::string& owner,
                 const std::function<bool(const pugi::xml_node&)>& extra = {})
{
    static const char* const none[] = {nullptr};
    ctx.warnUnknownAttributes(section, owner, none);
    std::vector<bool> seen(props.size(), false);
    for (const pugi::xml_node& ch : section.children()) {
        if (ch.type() != pugi::node_element) {
            if (ch.type() == pugi::node_pcdata || ch.type() == pugi::node_cdata)
                ctx.warn(section, owner, std::string("text directly inside <") + section.name()
                                             + "> ignored");
            continue;
        }
        const int i = readLoftProperty(ctx, ch, props, owner);
        if (i >= 0) {
            if (seen[static_cast<size_t>(i)])
                ctx.warn(ch, owner + "/" + ch.name(), "given twice; the last value is used");
            seen[static_cast<size_t>(i)] = true;
            continue;
        }
        if (extra && extra(ch))
            continue;
        ctx.warn(ch, owner + "/" + ch.name(),
                 std::string("unknown element in <") + section.name() + "> ignored");
    }
}

double levelValue(const LoftXmlContext& ctx, const pugi::xml_node& level, const char* name,
                  const char* unit)
{
    const std::string field = std::string("conditions/wind_levels/") + name;
    const pugi::xml_attribute a = level.attribute(name);
    if (!a)
        ctx.fail(level, field,
                 std::string("a <level> needs altitude (m), speed (m/s) and from (deg); ") + name
                     + " is missing");
    double v = 0;
    if (!parseLoftNumber(a.value(), &v) || !std::isfinite(v))
        ctx.fail(level, field,
                 std::string("'") + a.value() + "' is not a number (in " + unit + ")");
    return v;
}

void readWindLevels(const LoftXmlContext& ctx, const pugi::xml_node& levels, LaunchConditions& c)
{
    static const char* const none[] = {nullptr};
    static const char* const known[] = {"altitude", "speed", "from", nullptr};
    const std::string owner = "conditions/wind_levels";
    ctx.warnUnknownAttributes(levels, owner, none);
    c.windLevels.clear();
    for (const pugi::xml_node& l : levels.children()) {
        if (l.type() != pugi::node_element)
            continue;
        if (std::string(l.name()) != "level") {
            ctx.warn(l, owner + "/" + l.name(), "unknown element in <wind_levels> ignored");
            continue;
        }
        ctx.warnUnknownAttributes(l, owner, known);
        const double alt = levelValue(ctx, l, "altitude", "m");
        const double speed = levelValue(ctx, l, "speed", "m/s");
        const double from = levelValue(ctx, l, "from", "deg");
        if (alt < 0)
            ctx.fail(l, owner + "/altitude", "must be at least 0 m (height above ground)");
        // Same speed limit as the wind model (atmosphere/Wind.h).
        if (speed < 0 || speed > 200)
            ctx.fail(l, owner + "/speed", "must be between 0 and 200 m/s");
        // Same direction range as the wind model and the design's wind_from.
        if (!(std::abs(from) <= 360))
            ctx.fail(l, owner + "/from", "must be between -360 and 360 deg");
        for (const auto& w : c.windLevels)
            if (w.altitude_m == alt)
                ctx.fail(l, owner + "/altitude",
                         "altitude " + formatLoftNumber(alt) + " m is given twice");
        c.windLevels.push_back({alt, speed, from / fileScale(Quantity::Angle)});
    }
}

// An ISO 8601 UTC instant (util/UtcTime.h) as unix seconds; an error names the file, line and
// field; an empty text is "not given" (NaN).
double readUtcTime(const LoftXmlContext& ctx, const pugi::xml_node& node, const std::string& text,
                   const std::string& field)
{
    if (text.empty())
        return NAN;
    try {
        return parseUtcTime(text, field);
    } catch (const InputError& e) {
        ctx.fail(node, field, e.message());
    }
}

// <launch_time_window start="..." end="..."/>: both given, start not after end.
void readLaunchWindow(const LoftXmlContext& ctx, const pugi::xml_node& x, LaunchConditions& c,
                      const std::string& field)
{
    static const char* const known[] = {"start", "end", nullptr};
    ctx.warnUnknownAttributes(x, field, known);
    const double start = readUtcTime(ctx, x, x.attribute("start").value(), field + "/start");
    const double end = readUtcTime(ctx, x, x.attribute("end").value(), field + "/end");
    if (std::isnan(start) || std::isnan(end))
        ctx.fail(x, field, "needs both start and end (ISO 8601 UTC, e.g. 2023-10-13T12:00:00Z)");
    if (end < start)
        ctx.fail(x, field, "end " + formatUtcTime(end) + " is before start " + formatUtcTime(start));
    c.launchWindowStart_s = start;
    c.launchWindowEnd_s = end;
}

void writeConditions(pugi::xml_node parent, const LaunchConditions& c)
{
    pugi::xml_node cond = parent.append_child("conditions");
    writeLoftProperties(cond, c.props);
    pugi::xml_node levels = cond.append_child("wind_levels");
    for (const auto& w : c.windLevels) {
        pugi::xml_node l = levels.append_child("level");
        l.append_attribute("altitude") = formatLoftNumber(w.altitude_m).c_str();
        l.append_attribute("speed") = formatLoftNumber(w.speed_mps).c_str();
        l.append_attribute("from") =
            formatLoftNumber(w.from_rad * fileScale(Quantity::Angle)).c_str();
    }
    appendText(cond, "atmosphere_table", c.atmosphereTable);
    // The day's weather: written only when set, so designs without it keep their bytes.
    if (!c.weatherFile.empty())
        appendText(cond, "weather_file", c.weatherFile);
    if (!std::isnan(c.launchTime_s))
        appendText(cond, "launch_time_utc", formatUtcTime(c.launchTime_s));
    if (c.hasLaunchWindow()) {
        pugi::xml_node w = cond.append_child("launch_time_window");
        w.append_attribute("start") = formatUtcTime(c.launchWindowStart_s).c_str();
        w.append_attribute("end") = formatUtcTime(c.launchWindowEnd_s).c_str();
    }
}

void writeOptions(pugi::xml_node parent, const SimulationOptions& o)
{
    pugi::xml_node sim = parent.append_child("simulation");
    writeLoftProperties(sim, o.props);
    appendText(sim, "drag_table_power_off", o.dragTablePowerOff);
    appendText(sim, "drag_table_power_on", o.dragTablePowerOn);
}

// OpenRocket's stored results of a case: attribute name and field, SI.
struct StoredField {
    const char* key;
    double StoredFlightResults::*field;
};
const StoredField kStoredFields[] = {
    {"apogee", &StoredFlightResults::apogee_m},
    {"max_velocity", &StoredFlightResults::maxVelocity_mps},
    {"time_to_apogee", &StoredFlightResults::timeToApogee_s},
    {"optimum_delay", &StoredFlightResults::optimumDelay_s},
    {"ground_hit_velocity", &StoredFlightResults::groundHitVelocity_mps},
    {"flight_time", &StoredFlightResults::flightTime_s},
};

const char* const kSavedStatus[] = {"not_run", "flown", "failed", "could_not_run"};

// <loft status="flown" inputs="..." apogee_m="..." .../>: Loft's last results of a case.
void writeSavedResults(pugi::xml_node e, const SavedFlightResults& r)
{
    if (r.status == SavedFlightResults::Status::NotRun)
        return;
    pugi::xml_node o = e.append_child("loft");
    o.append_attribute("status") = kSavedStatus[static_cast<int>(r.status)];
    o.append_attribute("inputs") = r.inputs.c_str();
    if (!r.message.empty())
        o.append_attribute("message") = r.message.c_str();
    for (const auto& [key, v] : r.values)
        if (std::isfinite(v))
            o.append_attribute(key.c_str()) = formatLoftNumber(v).c_str();
}

void readSavedResults(const LoftXmlContext& ctx, const pugi::xml_node& e, SavedFlightResults& r,
                      const std::string& owner)
{
    const std::string status = e.attribute("status").value();
    bool known = false;
    for (int i = 1; i < 4; ++i)
        if (status == kSavedStatus[i]) {
            r.status = static_cast<SavedFlightResults::Status>(i);
            known = true;
        }
    if (!known)
        ctx.fail(e, owner + "/status", "'" + status + "' is not flown, failed or could_not_run");
    r.inputs = e.attribute("inputs").value();
    r.message = e.attribute("message").value();
    // Every other attribute is a summary value (sim/FlightSummaryFields.h keys; the app shows the
    // keys it knows).
    for (const pugi::xml_attribute& a : e.attributes()) {
        const std::string key = a.name();
        if (key == "status" || key == "inputs" || key == "message")
            continue;
        double v = 0;
        if (!parseLoftNumber(a.value(), &v) || !std::isfinite(v))
            ctx.fail(e, owner + "/" + key, std::string("'") + a.value() + "' is not a number");
        r.values.emplace_back(key, v);
    }
}

// <simulations active="N">: one <case name="..."> per simulation. The active case holds only its
// name (its settings are the sections above); the others hold <motor>, <conditions> and
// <simulation> as the design does. <openrocket .../> carries OpenRocket's stored results, <loft
// .../> Loft's last ones.
void writeSimulations(pugi::xml_node root, const Design& d)
{
    pugi::xml_node list = root.append_child("simulations");
    list.append_attribute("active") = d.activeSimulation + 1;
    if (d.simulations.empty())  // a design built by hand without a list: its own settings
        list.append_child("case").append_attribute("name") = "Simulation 1";
    for (size_t i = 0; i < d.simulations.size(); ++i) {
        const SimulationCase& c = d.simulations[i];
        pugi::xml_node e = list.append_child("case");
        e.append_attribute("name") = c.name.c_str();
        if (static_cast<int>(i) != d.activeSimulation) {
            if (!c.configuration.empty())
                e.append_attribute("configuration") = c.configuration.c_str();
            writeLoftMotor(e, c.motorRef, c.motorSettings);
            writeConditions(e, c.conditions);
            writeOptions(e, c.options);
        }
        if (c.openRocket.any()) {
            pugi::xml_node o = e.append_child("openrocket");
            for (const StoredField& f : kStoredFields)
                if (!std::isnan(c.openRocket.*f.field))
                    o.append_attribute(f.key) = formatLoftNumber(c.openRocket.*f.field).c_str();
        }
        writeSavedResults(e, c.loft);
    }
}

void readConditions(const LoftXmlContext& ctx, const pugi::xml_node& e, LaunchConditions& c,
                    const std::string& owner)
{
    readSection(ctx, e, c.props, owner, [&](const pugi::xml_node& x) {
        const std::string n = x.name();
        if (n == "wind_levels")
            readWindLevels(ctx, x, c);
        else if (n == "atmosphere_table")
            c.atmosphereTable = trimmedText(x);
        else if (n == "weather_file")
            c.weatherFile = trimmedText(x);
        else if (n == "launch_time_utc")
            c.launchTime_s = readUtcTime(ctx, x, trimmedText(x), owner + "/launch_time_utc");
        else if (n == "launch_time_window")
            readLaunchWindow(ctx, x, c, owner + "/launch_time_window");
        else
            return false;
        return true;
    });
}

void readOptions(const LoftXmlContext& ctx, const pugi::xml_node& e, SimulationOptions& o,
                 const std::string& owner)
{
    readSection(ctx, e, o.props, owner, [&](const pugi::xml_node& x) {
        const std::string n = x.name();
        if (n == "drag_table_power_off")
            o.dragTablePowerOff = trimmedText(x);
        else if (n == "drag_table_power_on")
            o.dragTablePowerOn = trimmedText(x);
        else
            return false;
        return true;
    });
}

void readStoredResults(const LoftXmlContext& ctx, const pugi::xml_node& e, StoredFlightResults& r,
                       const std::string& owner)
{
    for (const pugi::xml_attribute& a : e.attributes()) {
        const StoredField* f = nullptr;
        for (const StoredField& k : kStoredFields)
            if (std::string(a.name()) == k.key)
                f = &k;
        if (!f) {
            ctx.warn(e, owner + "/" + a.name(), "unknown attribute ignored");
            continue;
        }
        double v = 0;
        if (!parseLoftNumber(a.value(), &v) || !std::isfinite(v))
            ctx.fail(e, owner + "/" + a.name(), std::string("'") + a.value() + "' is not a number");
        r.*(f->field) = v;
    }
}

void readSimulations(const LoftXmlContext& ctx, const pugi::xml_node& list, Design& d)
{
    static const char* const listKnown[] = {"active", nullptr};
    static const char* const caseKnown[] = {"name", "configuration", nullptr};
    ctx.warnUnknownAttributes(list, "simulations", listKnown);
    d.simulations.clear();
    std::vector<pugi::xml_node> cases;
    for (const pugi::xml_node& c : list.children()) {
        if (c.type() != pugi::node_element)
            continue;
        if (std::string(c.name()) != "case") {
            ctx.warn(c, std::string("simulations/") + c.name(), "unknown element in <simulations> ignored");
            continue;
        }
        cases.push_back(c);
    }
    if (cases.empty())
        ctx.fail(list, "simulations", "the list holds no <case>: a design has at least one simulation");
    double active = 1;
    if (const pugi::xml_attribute a = list.attribute("active"))
        if (!parseLoftNumber(a.value(), &active) || active != std::floor(active) || active < 1
            || active > static_cast<double>(cases.size()))
            ctx.fail(list, "simulations/active",
                     std::string("'") + a.value() + "' is not a case number from 1 to "
                         + std::to_string(cases.size()));
    d.activeSimulation = static_cast<int>(active) - 1;
    for (size_t i = 0; i < cases.size(); ++i) {
        const pugi::xml_node& e = cases[i];
        ctx.warnUnknownAttributes(e, "simulations/case", caseKnown);
        SimulationCase c;
        c.name = e.attribute("name").value();
        const std::string owner = "simulations/case " + std::to_string(i + 1);
        if (c.name.empty())
            ctx.fail(e, owner + "/name", "a simulation needs a name");
        for (const SimulationCase& other : d.simulations)
            if (other.name == c.name)
                ctx.fail(e, owner + "/name", "the name '" + c.name + "' is given twice");
        const bool isActive = static_cast<int>(i) == d.activeSimulation;
        if (isActive && e.attribute("configuration"))
            ctx.warn(e, owner + "/configuration",
                     "the active case flies the design's own configuration (<configurations "
                     "active>); this one is ignored");
        else
            c.configuration = readLoftConfigurationName(ctx, e, "configuration", owner + "/configuration");
        for (const pugi::xml_node& x : e.children()) {
            if (x.type() != pugi::node_element)
                continue;
            const std::string n = x.name();
            if (n == "openrocket")
                readStoredResults(ctx, x, c.openRocket, owner + "/openrocket");
            else if (n == "loft")
                readSavedResults(ctx, x, c.loft, owner + "/loft");
            else if (isActive && (n == "motor" || n == "conditions" || n == "simulation"))
                ctx.warn(x, owner + "/" + n,
                         "the active case takes the design's own settings; this one is ignored");
            else if (n == "motor")
                readLoftMotor(ctx, x, c.motorRef, c.motorSettings);
            else if (n == "conditions")
                readConditions(ctx, x, c.conditions, owner + "/conditions");
            else if (n == "simulation")
                readOptions(ctx, x, c.options, owner + "/simulation");
            else
                ctx.warn(x, owner + "/" + n, "unknown element in <case> ignored");
        }
        d.simulations.push_back(std::move(c));
    }
}

std::string readAll(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError({path, 0, "file"}, std::string("cannot open: ") + std::strerror(errno));
    std::ostringstream s;
    s << in.rdbuf();
    if (in.bad())
        throw InputError({path, 0, "file"}, std::string("cannot read: ") + std::strerror(errno));
    return s.str();
}

} // namespace

std::string serializeLoft(const Design& d)
{
    pugi::xml_document doc;
    pugi::xml_node decl = doc.append_child(pugi::node_declaration);
    decl.append_attribute("version") = "1.0";
    decl.append_attribute("encoding") = "UTF-8";
    doc.append_child(pugi::node_comment).set_value(kHeaderComment);
    pugi::xml_node root = doc.append_child("loft");
    root.append_attribute("version") = kLoftFormatVersion;

    if (d.rocket)
        writeLoftComponent(root, *d.rocket);
    writeLoftMotor(root, d.motorRef, d.motorSettings);
    writeLoftConfigurations(root, d);

    writeConditions(root, d.conditions);
    writeOptions(root, d.options);
    writeLoftProperties(root.append_child("dispersion"), d.dispersion.props);
    writeSimulations(root, d);

    StringWriter w;
    doc.save(w, "  ", pugi::format_default, pugi::encoding_utf8);
    return w.out;
}

Design parseLoft(const std::string& xml, const std::string& fileName, Warnings* warnings)
{
    LoftXmlContext ctx(xml, fileName, warnings);
    pugi::xml_document doc;
    const pugi::xml_parse_result r =
        doc.load_buffer(xml.data(), xml.size(), pugi::parse_default, pugi::encoding_utf8);
    if (!r)
        throw InputError({fileName, ctx.lineOfOffset(r.offset), "XML"},
                         std::string("not well-formed XML: ") + r.description());

    const pugi::xml_node root = doc.document_element();
    if (std::string(root.name()) != "loft")
        ctx.fail(root, "loft", std::string("the root element is <") + root.name()
                                   + ">, not <loft>: this is not a Loft design file");
    static const char* const rootKnown[] = {"version", nullptr};
    ctx.warnUnknownAttributes(root, "loft", rootKnown);
    const pugi::xml_attribute va = root.attribute("version");
    double version = 0;
    if (!va)
        ctx.fail(root, "loft/version", "the <loft> element needs a format version (version=\"1\")");
    if (!parseLoftNumber(va.value(), &version) || version != std::floor(version) || version < 1)
        ctx.fail(root, "loft/version", std::string("'") + va.value() + "' is not a format version");
    if (version > kLoftFormatVersion)
        ctx.fail(root, "loft/version",
                 "format version " + formatLoftNumber(version)
                     + " was written by a newer Loft; this one reads up to version "
                     + std::to_string(kLoftFormatVersion));

    Design d;
    d.sourcePath = fileName;
    // The motor configurations first: the rocket's mounts and the cases name them.
    const pugi::xml_node configurations = root.child("configurations");
    if (configurations)
        readLoftConfigurations(ctx, configurations, d);
    bool seenRocket = false, seenMotor = false, seenCond = false, seenSim = false, seenDisp = false,
         seenList = false, seenConfigurations = false;
    auto once = [&](bool& seen, const pugi::xml_node& e) {
        if (seen)
            ctx.warn(e, e.name(), "section given twice; this one is ignored");
        const bool first = !seen;
        seen = true;
        return first;
    };
    for (const pugi::xml_node& e : root.children()) {
        if (e.type() != pugi::node_element)
            continue;
        const std::string name = e.name();
        if (name == "rocket") {
            if (once(seenRocket, e)) {
                std::unique_ptr<Component> c = readLoftComponent(ctx, e, ComponentType::Rocket);
                d.rocket.reset(static_cast<Rocket*>(c.release()));
            }
        } else if (name == "motor") {
            if (once(seenMotor, e))
                readLoftMotor(ctx, e, d.motorRef, d.motorSettings);
        } else if (name == "conditions") {
            if (once(seenCond, e))
                readConditions(ctx, e, d.conditions, "conditions");
        } else if (name == "simulation") {
            if (once(seenSim, e))
                readOptions(ctx, e, d.options, "simulation");
        } else if (name == "dispersion") {
            if (once(seenDisp, e))
                readSection(ctx, e, d.dispersion.props, "dispersion");
        } else if (name == "simulations") {
            if (once(seenList, e))
                readSimulations(ctx, e, d);
        } else if (name == "configurations") {
            once(seenConfigurations, e);  // the first was read above
        } else {
            ComponentType t;
            if (typeFromKey(name, &t))
                ctx.fail(e, name, std::string("a ") + typeLabel(t)
                                      + " must be inside <rocket>, not directly in <loft>");
            ctx.warn(e, name, "unknown element in <loft> ignored");
        }
    }
    if (configurations)
        checkLoftInactiveStages(ctx, configurations, d);
    // A file without a list (written before there was one) has one simulation: its settings.
    if (!seenList) {
        d.simulations.assign(1, SimulationCase{});
        d.simulations[0].name = "Simulation 1";
        d.activeSimulation = 0;
    }
    storeActiveSimulation(d);
    return d;
}

Design readLoftFile(const std::string& path, Warnings* warnings)
{
    return parseLoft(readAll(path), path, warnings);
}

void writeLoftFile(const Design& d, const std::string& path)
{
    writeFileAtomically(path, serializeLoft(d));
}

} // namespace loft
