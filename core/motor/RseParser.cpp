// RockSim .rse reader (format: see MotorFile.h and shared/motors/README.md).
#include "motor/Manufacturers.h"
#include "motor/MotorFile.h"
#include "motor/MotorPlausibility.h"
#include "motor/RawCurve.h"
#include "motor/TextScan.h"

#include <pugixml.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

namespace loft {

using namespace motortext;

namespace {

// Maps byte offsets (as pugixml reports them) to 1-based line numbers.
class LineIndex {
public:
    explicit LineIndex(const std::string& text)
    {
        starts_.push_back(0);
        for (std::size_t i = 0; i < text.size(); ++i)
            if (text[i] == '\n')
                starts_.push_back(static_cast<std::ptrdiff_t>(i + 1));
    }
    int lineOf(std::ptrdiff_t offset) const
    {
        if (offset < 0)
            return 0;
        return static_cast<int>(std::upper_bound(starts_.begin(), starts_.end(), offset) - starts_.begin());
    }

private:
    std::vector<std::ptrdiff_t> starts_;
};

// Finds an attribute ignoring case (RockSim files are hand-edited too).
pugi::xml_attribute attr(const pugi::xml_node& node, const char* name)
{
    const std::string want = lower(name);
    for (pugi::xml_attribute a : node.attributes())
        if (lower(a.name()) == want)
            return a;
    return {};
}

std::optional<double> number(const pugi::xml_node& node, const char* name, const std::string& file, int line)
{
    const pugi::xml_attribute a = attr(node, name);
    if (!a)
        return std::nullopt;
    double v = 0;
    if (!parseNumber(a.value(), v))
        throw InputError({file, line, name}, "not a number: '" + std::string(a.value()) + "'");
    return v;
}

void collectEngines(const pugi::xml_node& node, std::vector<pugi::xml_node>& out)
{
    for (pugi::xml_node child : node.children()) {
        if (child.type() != pugi::node_element)
            continue;
        if (lower(child.name()) == "engine")
            out.push_back(child);
        else
            collectEngines(child, out);
    }
}

Motor readEngine(const pugi::xml_node& engine, const std::string& file, const LineIndex& lines)
{
    Motor m;
    m.sourceFile = file;
    const int line = lines.lineOf(engine.offset_debug());
    const std::string mfg = attr(engine, "mfg").value();
    m.manufacturerCode = mfg;
    m.manufacturer = canonicalManufacturer(mfg);
    m.designation = attr(engine, "code").value();
    if (m.designation.empty())
        throw InputError({file, line, "code"}, "the engine has no code (designation)");
    m.motorType = attr(engine, "Type").value();
    m.diameter_m = number(engine, "dia", file, line).value_or(0) * 1e-3;
    m.length_m = number(engine, "len", file, line).value_or(0) * 1e-3;
    const double initWt_g = number(engine, "initWt", file, line).value_or(0);
    const double propWt_g = number(engine, "propWt", file, line).value_or(0);
    m.totalMass_kg = initWt_g * 1e-3;
    m.propellantMass_kg = propWt_g * 1e-3;
    if (m.diameter_m < 0)
        throw InputError({file, line, "dia"}, "must not be negative");
    if (m.length_m < 0)
        throw InputError({file, line, "len"}, "must not be negative");
    if (initWt_g < 0 || propWt_g < 0)
        throw InputError({file, line, initWt_g < 0 ? "initWt" : "propWt"}, "must not be negative");

    const std::string delays = attr(engine, "delays").value();
    std::size_t start = 0;
    while (start < delays.size()) {
        std::size_t end = delays.find_first_of(",-", start);
        if (end == std::string::npos)
            end = delays.size();
        const std::string_view part = trim(std::string_view(delays).substr(start, end - start));
        double v = 0;
        if (part == "P" || part == "p")
            m.plugged = true;
        else if (parseNumber(part, v) && v >= 0)
            m.delays_s.push_back(v);
        else if (!part.empty())
            m.warnings.push_back({{file, line, "delays"}, "delay '" + std::string(part) + "' ignored"});
        start = end + 1;
    }

    RawCurve curve;
    curve.firstLine = line;
    curve.hasMass = curve.hasCg = true;
    pugi::xml_node data;
    for (pugi::xml_node child : engine.children())
        if (lower(child.name()) == "data")
            data = child;
    for (pugi::xml_node point : data.children()) {
        if (point.type() != pugi::node_element || lower(point.name()) != "eng-data")
            continue;
        const int pl = lines.lineOf(point.offset_debug());
        const auto t = number(point, "t", file, pl);
        const auto f = number(point, "f", file, pl);
        if (!t)
            throw InputError({file, pl, "t"}, "eng-data without a time");
        if (!f)
            throw InputError({file, pl, "f"}, "eng-data without a thrust");
        const auto mass = number(point, "m", file, pl);
        const auto cg = number(point, "cg", file, pl);
        curve.hasMass = curve.hasMass && mass.has_value();
        curve.hasCg = curve.hasCg && cg.has_value();
        curve.points.push_back({*t, *f, mass.value_or(0), cg.value_or(0), pl});
    }
    if (curve.points.empty())
        throw InputError({file, line, "data"}, "the engine has no <eng-data> points");

    // RockSim's m and cg columns are grams and millimetres.
    checkPlausibleCurve(curve, file, 1e-3, 1e-3);
    curve.repair(file, m.warnings);
    curve.moveInto(m);

    if (!m.mass_kg.empty()) {
        // RockSim's m column is the propellant left; a few files give the whole motor instead
        // (first value equal to initWt rather than propWt).
        const double first = m.mass_kg.front();
        const bool whole = initWt_g > 0 && std::abs(first - initWt_g) <= 1e-3 * initWt_g
                           && std::abs(first - propWt_g) > 1e-3 * std::max(propWt_g, 1e-9);
        const double casing_g = whole ? 0.0 : std::max(initWt_g - propWt_g, 0.0);
        for (double& v : m.mass_kg)
            v = (casing_g + v) * 1e-3;
        if (propWt_g <= 0 && !whole) {
            m.mass_kg.clear();
            m.warnings.push_back({{file, line, "propWt"}, "no propellant mass: mass column ignored"});
        }
    }
    for (double& v : m.cg_m)
        v *= 1e-3;
    m.finalize();
    checkPlausibleMotor(m, line);
    m.commonName = commonNameFromDesignation(m.designation, m.impulseClass());
    return m;
}

std::vector<Motor> parseRseImpl(const std::string& text, const std::string& file, Warnings* lenient)
{
    pugi::xml_document doc;
    const pugi::xml_parse_result result = doc.load_buffer(text.data(), text.size());
    const LineIndex lines(text);
    if (!result)
        throw InputError({file, lines.lineOf(result.offset), "xml"}, result.description());
    std::vector<pugi::xml_node> engines;
    collectEngines(doc, engines);
    if (engines.empty())
        throw InputError({file, 0, "engine"}, "no <engine> element found");

    std::vector<Motor> motors;
    std::optional<InputError> firstError;
    for (const pugi::xml_node& engine : engines) {
        try {
            motors.push_back(readEngine(engine, file, lines));
        } catch (const InputError& e) {
            if (!lenient)
                throw;
            if (!firstError)
                firstError = e;
            lenient->push_back({e.where(), "motor skipped: " + e.message()});
        }
    }
    if (motors.empty())
        throw *firstError;
    return motors;
}

} // namespace

std::vector<Motor> parseRse(const std::string& text, const std::string& fileName)
{
    return parseRseImpl(text, fileName, nullptr);
}

std::vector<Motor> parseRse(const std::string& text, const std::string& fileName, Warnings& warnings)
{
    return parseRseImpl(text, fileName, &warnings);
}

} // namespace loft
