#include "report/ReportXml.h"

#include "sim/FlightSummaryFields.h"
#include "util/LoftNumbers.h"
#include "io/LoftProperties.h"
#include "io/LoftXmlContext.h"
#include "model/Assembly.h"
#include "util/AtomicFile.h"
#include "util/UtcTime.h"

#include <cmath>
#include <cstring>
#include <sstream>
#include <functional>
#include <ostream>
#include <stdexcept>

namespace loft {

namespace {

struct StreamWriter : pugi::xml_writer {
    explicit StreamWriter(std::ostream& o) : out(o) {}
    void write(const void* data, size_t size) override
    {
        out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
    }
    std::ostream& out;
};

} // namespace

pugi::xml_node beginReport(pugi::xml_document& doc, const char* kind)
{
    pugi::xml_node decl = doc.append_child(pugi::node_declaration);
    decl.append_attribute("version") = "1.0";
    decl.append_attribute("encoding") = "UTF-8";
    pugi::xml_node root = doc.append_child("loft_report");
    root.append_attribute("version") = kReportFormatVersion;
    root.append_attribute("kind") = kind;
    root.append_attribute("generator") = "Loft";
    return root;
}

void setReportNumber(pugi::xml_node node, const char* name, double v)
{
    if (std::isfinite(v))
        node.append_attribute(name) = formatLoftNumber(v).c_str();
}

void setReportText(pugi::xml_node node, const char* name, const std::string& v)
{
    node.append_attribute(name) = v.c_str();
}

pugi::xml_node appendIndexed(pugi::xml_node parent, const char* element, long long index)
{
    pugi::xml_node e = parent.append_child(element);
    e.append_attribute("index") = index;
    return e;
}

pugi::xml_node appendDescribed(pugi::xml_node parent, const char* element, const std::string& key,
                               const std::string& label, const std::string& unit)
{
    pugi::xml_node e = parent.append_child(element);
    setReportText(e, "key", key);
    setReportText(e, "label", label);
    setReportText(e, "unit", unit);
    return e;
}

void writeReportProperties(pugi::xml_node parent, const PropertySet& props)
{
    const auto& specs = props.specs();
    for (size_t i = 0; i < specs.size(); ++i) {
        const PropertySpec& s = specs[i];
        const PropertyValue& v = props.raw(static_cast<int>(i));
        pugi::xml_node p = appendDescribed(parent, "property", s.key, s.label, fileUnit(s.quantity));
        setReportText(p, "value", loftPropertyText(s, v.value));
        if (v.sigma > 0 && s.quantity != Quantity::Choice && s.quantity != Quantity::Flag)
            setReportNumber(p, "sigma", v.sigma * fileScale(s.quantity));
    }
}

void writeReportDesign(pugi::xml_node root, const Design& d)
{
    const Rocket& rocket = *d.rocket;
    pugi::xml_node design = root.append_child("design");
    setReportText(design, "name", rocket.name());
    setReportText(design, "source", d.sourcePath);
    setReportText(design, "motor_ref", d.motorRef);
    setReportText(design, "designer", rocket.designer);
    if (!rocket.comment.empty())
        design.append_child("comment").text() = rocket.comment.c_str();
    // Totals need a valid body; a design that has none still gets its component list.
    try {
        const RocketGeometry g = buildGeometry(rocket);
        const MassProperties m = dryMass(rocket);
        pugi::xml_node t = design.append_child("totals");
        setReportNumber(t, "length_m", g.length_m);
        setReportNumber(t, "reference_diameter_m", g.referenceLength_m());
        setReportNumber(t, "dry_mass_kg", m.mass_kg);
        setReportNumber(t, "dry_cg_m", m.cg_m);
    } catch (const InputError&) {
    }
    pugi::xml_node comps = design.append_child("components");
    int index = 0;
    std::function<void(const Component&, int)> walk = [&](const Component& c, int depth) {
        pugi::xml_node e = appendIndexed(comps, "component", index++);
        setReportText(e, "type", typeKey(c.type()));
        setReportText(e, "name", c.name());
        e.append_attribute("depth") = depth;
        if (!c.materialName().empty())
            setReportText(e, "material", c.materialName());
        setReportNumber(e, "x_m", c.absoluteX());
        setReportNumber(e, "length_m", c.length());
        setReportNumber(e, "mass_kg", c.massProperties().mass_kg);
        // The values Monte Carlo varies, with their sigmas; the rest is in the .loft file.
        const PropertySet& p = c.props();
        for (size_t k = 0; k < p.size(); ++k) {
            if (!(p.sigma(static_cast<int>(k)) > 0))
                continue;
            const PropertySpec& s = p.specs()[k];
            pugi::xml_node v = appendDescribed(e, "property", s.key, s.label, fileUnit(s.quantity));
            setReportNumber(v, "value", p.get(static_cast<int>(k)) * fileScale(s.quantity));
            setReportNumber(v, "sigma", p.sigma(static_cast<int>(k)) * fileScale(s.quantity));
        }
        for (const auto& child : c.children())
            walk(*child, depth + 1);
    };
    walk(rocket, 0);

    pugi::xml_node cond = root.append_child("conditions");
    writeReportProperties(cond, d.conditions.props);
    if (!d.conditions.windLevels.empty()) {
        pugi::xml_node levels = cond.append_child("wind_levels");
        int i = 0;
        for (const auto& l : d.conditions.windLevels) {
            pugi::xml_node e = appendIndexed(levels, "level", i++);
            setReportNumber(e, "altitude_m", l.altitude_m);
            setReportNumber(e, "speed_mps", l.speed_mps);
            setReportNumber(e, "from_deg", l.from_rad * fileScale(Quantity::Angle));
        }
    }
    if (!d.conditions.atmosphereTable.empty())
        setReportText(cond.append_child("atmosphere_table"), "path", d.conditions.atmosphereTable);
    // The day's weather the flight flew: the file, the instant and the Monte Carlo window (the
    // site is the latitude, longitude and elevation properties above).
    if (!d.conditions.weatherFile.empty())
        setReportText(cond.append_child("weather_file"), "path", d.conditions.weatherFile);
    if (std::isfinite(d.conditions.launchTime_s))
        setReportText(cond.append_child("launch_time"), "utc", formatUtcTime(d.conditions.launchTime_s));
    if (d.conditions.hasLaunchWindow()) {
        pugi::xml_node w = cond.append_child("launch_time_window");
        setReportText(w, "start_utc", formatUtcTime(d.conditions.launchWindowStart_s));
        setReportText(w, "end_utc", formatUtcTime(d.conditions.launchWindowEnd_s));
    }

    pugi::xml_node sim = root.append_child("simulation");
    writeReportProperties(sim, d.options.props);
    if (!d.options.dragTablePowerOff.empty())
        setReportText(sim.append_child("drag_table_power_off"), "path", d.options.dragTablePowerOff);
    if (!d.options.dragTablePowerOn.empty())
        setReportText(sim.append_child("drag_table_power_on"), "path", d.options.dragTablePowerOn);

    writeReportProperties(root.append_child("dispersion"), d.dispersion.props);
}

void saveReport(const pugi::xml_document& doc, std::ostream& out)
{
    StreamWriter w(out);
    doc.save(w, "  ", pugi::format_default, pugi::encoding_utf8);
}

void saveReportFile(const pugi::xml_document& doc, const std::string& path)
{
    std::ostringstream text;
    saveReport(doc, text);
    writeFileAtomically(path, text.str());
}

namespace {

// One <event index=...> per event under `parent`.
void writeEvents(pugi::xml_node parent, const std::vector<FlightEvent>& events)
{
    int i = 0;
    for (const FlightEvent& e : events) {
        pugi::xml_node n = appendIndexed(parent, "event", i++);
        setReportText(n, "type", e.type);
        if (!e.name.empty())
            setReportText(n, "name", e.name);
        setReportNumber(n, "time_s", e.time_s);
        setReportNumber(n, "altitude_m", e.altitude_m);
        setReportNumber(n, "velocity_mps", e.velocity_mps);
    }
}

void writeFlightDocument(pugi::xml_document& doc, const Design& design, const FlightSetup& setup,
                         const FlightResult& r)
{
    pugi::xml_node root = beginReport(doc, "flight");
    writeReportDesign(root, design);

    pugi::xml_node motor = root.append_child("motor");
    if (setup.hasMotor()) {
        const Motor& m = setup.liftoffMotor();
        setReportText(motor, "id", m.id());
        setReportText(motor, "class", m.impulseClass());
        setReportNumber(motor, "total_impulse_ns", m.totalImpulse_ns());
        setReportNumber(motor, "burn_time_s", m.burnTime_s());
        setReportNumber(motor, "average_thrust_n", m.averageThrust_n());
        setReportNumber(motor, "max_thrust_n", m.maxThrust_n());
        setReportNumber(motor, "total_mass_kg", m.totalMass_kg);
        setReportNumber(motor, "propellant_mass_kg", m.propellantMass_kg);
        setReportNumber(motor, "diameter_m", m.diameter_m);
        setReportNumber(motor, "length_m", m.length_m);
    } else {
        setReportText(motor, "id", "");
    }

    pugi::xml_node rocket = root.append_child("rocket");
    setReportNumber(rocket, "length_m", setup.geometry.length_m);
    setReportNumber(rocket, "reference_diameter_m", setup.geometry.referenceLength_m());
    setReportNumber(rocket, "dry_mass_kg", setup.dry.mass_kg);
    setReportNumber(rocket, "dry_cg_m", setup.dry.cg_m);
    setReportNumber(rocket, "dry_iyy_kgm2", setup.dry.iyy_kgm2);
    setReportNumber(rocket, "liftoff_mass_kg", setup.massAt(0).mass_kg);
    setReportNumber(rocket, "motor_fore_x_m", setup.hasMotor() ? setup.motors.front().foreX_m : 0.0);
    setReportNumber(rocket, "rail_travel_m", setup.railTravel_m);

    const FlightPerturbation& p = setup.perturbation;
    pugi::xml_node pert = root.append_child("perturbation");
    setReportNumber(pert, "thrust_scale", p.thrustScale);
    setReportNumber(pert, "burn_time_scale", p.burnTimeScale);
    setReportNumber(pert, "cd_scale", p.cdScale);
    setReportNumber(pert, "cna_scale", p.cnaScale);
    setReportNumber(pert, "cp_shift_m", p.cpShift_m);
    setReportNumber(pert, "chute_cd_scale", p.chuteCdScale);

    pugi::xml_node flight = root.append_child("flight");
    flight.append_attribute("ok") = r.ok();
    setReportText(flight, "failure", failureKey(r.failure));
    if (!r.ok())
        setReportText(flight, "message", r.failureMessage);
    pugi::xml_node summary = flight.append_child("summary");
    const auto value = [&](const char* key, const char* unit, double v) {
        if (!std::isfinite(v))
            return;
        pugi::xml_node e = summary.append_child("value");
        setReportText(e, "key", key);
        setReportText(e, "unit", unit);
        e.text() = formatLoftNumber(v).c_str();
    };
    for (const FlightSummaryField& f : flightSummaryFields())
        if (const auto v = f.value(r, setup.liftoffMotor().delays_s))
            value(f.key, f.unit, *v);

    pugi::xml_node events = flight.append_child("events");
    writeEvents(events, r.events);
    pugi::xml_node deps = flight.append_child("deployments");
    int i = 0;
    for (const DeploymentSummary& dsum : r.deployments) {
        pugi::xml_node n = appendIndexed(deps, "deployment", i++);
        setReportText(n, "name", dsum.name);
        setReportNumber(n, "time_s", dsum.time_s);
        setReportNumber(n, "altitude_m", dsum.altitude_m);
        setReportNumber(n, "velocity_mps", dsum.velocity_mps);
        setReportNumber(n, "descent_rate_mps", dsum.descentRate_mps);
    }
    // Every branch: the main one (the summary above) first, then each separated part.
    pugi::xml_node branches = flight.append_child("branches");
    std::vector<const FlightResult*> all{&r};
    for (const FlightResult& b : r.branches)
        all.push_back(&b);
    i = 0;
    for (const FlightResult* b : all) {
        pugi::xml_node n = appendIndexed(branches, "branch", i++);
        setReportText(n, "name", b->branchName);
        if (!b->ok()) {  // a failed branch is never silent (the main one's is the flight's too)
            setReportText(n, "failure", failureKey(b->failure));
            setReportText(n, "message", b->failureMessage);
        }
        setReportNumber(n, "apogee_m", b->apogee_m);
        setReportNumber(n, "time_to_apogee_s", b->timeToApogee_s);
        setReportNumber(n, "max_velocity_mps", b->maxVelocity_mps);
        setReportNumber(n, "landing_east_m", b->landingEast_m);
        setReportNumber(n, "landing_north_m", b->landingNorth_m);
        setReportNumber(n, "ground_hit_velocity_mps", b->groundHitVelocity_mps);
        setReportNumber(n, "flight_time_s", b->flightTime_s);
        writeEvents(n, b->events);
    }
}

} // namespace

void writeFlightReportXml(const Design& design, const FlightSetup& setup, const FlightResult& result,
                          std::ostream& out)
{
    pugi::xml_document doc;
    writeFlightDocument(doc, design, setup, result);
    saveReport(doc, out);
}

void writeFlightReportXmlFile(const Design& design, const FlightSetup& setup, const FlightResult& result,
                              const std::string& path)
{
    pugi::xml_document doc;
    writeFlightDocument(doc, design, setup, result);
    saveReportFile(doc, path);
}

double ReportReadBack::number(const std::string& path) const
{
    const auto it = numbers.find(path);
    if (it == numbers.end())
        throw std::out_of_range("report has no number at '" + path + "'");
    return it->second;
}

namespace {

std::string segmentOf(const pugi::xml_node& e)
{
    for (const char* id : {"key", "index", "sigma"})
        if (pugi::xml_attribute a = e.attribute(id))
            return std::string(e.name()) + "[" + a.value() + "]";
    const pugi::xml_node parent = e.parent();
    int count = 0, position = 0;
    for (pugi::xml_node s = parent.child(e.name()); s; s = s.next_sibling(e.name())) {
        if (s == e)
            position = count;
        ++count;
    }
    if (count > 1)
        return std::string(e.name()) + "[" + std::to_string(position) + "]";
    return e.name();
}

void collect(const LoftXmlContext& ctx, const pugi::xml_node& e, const std::string& path, ReportReadBack& out)
{
    const auto put = [&](const std::string& p, const char* text) {
        if (!out.texts.emplace(p, text).second)
            ctx.fail(e, p, "two values have this path");
        double v = 0;
        if (parseLoftNumber(text, &v)) {
            if (!std::isfinite(v))
                ctx.fail(e, p, std::string("not a finite number: '") + text + "'");
            out.numbers[p] = v;
        }
    };
    for (const pugi::xml_attribute& a : e.attributes())
        put(path + "@" + a.name(), a.value());
    bool hasElements = false;
    for (const pugi::xml_node& c : e.children()) {
        if (c.type() == pugi::node_element) {
            hasElements = true;
            collect(ctx, c, path + "/" + segmentOf(c), out);
        }
    }
    const std::string text = e.child_value();
    if (!hasElements && !text.empty())
        put(path, text.c_str());
}

} // namespace

ReportReadBack readReportXml(const std::string& xml, const std::string& fileName)
{
    const LoftXmlContext ctx(xml, fileName, nullptr);
    pugi::xml_document doc;
    const pugi::xml_parse_result pr = doc.load_buffer(xml.data(), xml.size(), pugi::parse_default, pugi::encoding_utf8);
    if (!pr)
        throw InputError({fileName, ctx.lineOfOffset(pr.offset), ""}, std::string("malformed XML: ") + pr.description());
    const pugi::xml_node root = doc.document_element();
    if (std::strcmp(root.name(), "loft_report") != 0)
        ctx.fail(root, "", std::string("the root element is <") + root.name() + ">, not <loft_report>");
    ReportReadBack out;
    double version = 0;
    if (!parseLoftNumber(root.attribute("version").value(), &version) || version < 1)
        ctx.fail(root, "version", "missing or invalid report version");
    if (version > kReportFormatVersion)
        ctx.fail(root, "version", "report version " + formatLoftNumber(version) + " is newer than this Loft ("
                                      + std::to_string(kReportFormatVersion) + ")");
    out.version = static_cast<int>(version);
    out.kind = root.attribute("kind").value();
    if (out.kind != "flight" && out.kind != "montecarlo")
        ctx.fail(root, "kind", "unknown report kind '" + out.kind + "'");
    for (const char* section : {"design", "conditions", "simulation", "dispersion"})
        if (!root.child(section))
            ctx.fail(root, section, std::string("the report has no <") + section + "> section");
    const char* body = out.kind == "flight" ? "flight" : "montecarlo";
    if (!root.child(body))
        ctx.fail(root, body, std::string("a ") + out.kind + " report needs a <" + body + "> section");
    for (const pugi::xml_node& c : root.children())
        if (c.type() == pugi::node_element)
            collect(ctx, c, segmentOf(c), out);
    return out;
}

} // namespace loft
