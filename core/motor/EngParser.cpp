// RASP .eng reader (format: see MotorFile.h; the RASP layout as OpenRocket and ThrustCurve.org
// write it, shared/motors/README.md).
#include "motor/Manufacturers.h"
#include "motor/MotorFile.h"
#include "motor/MotorPlausibility.h"
#include "motor/RawCurve.h"
#include "motor/TextScan.h"

#include <cctype>
#include <optional>

namespace loft {

using namespace motortext;

namespace {

struct CommentMeta {
    std::string digest, manufacturer, commonName, type;
};

bool isHex(char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'); }

// Reads the library's comment conventions:
//   "; Converted from ... ; digest 976282261671421bd3548938af89454c"
//   "; manufacturer: Animal Motor Works; common name: J440; type: RELOAD; case: ...".
void readComment(std::string_view comment, CommentMeta& meta, std::string& low)
{
    lowerInto(comment, low);
    for (std::size_t at = low.find("digest"); at != std::string::npos; at = low.find("digest", at + 1)) {
        std::size_t i = at + 6;
        while (i < low.size() && (low[i] == ' ' || low[i] == ':' || low[i] == '=' || low[i] == '\t'))
            ++i;
        std::size_t j = i;
        while (j < low.size() && isHex(low[j]))
            ++j;
        if (j - i >= 8) {
            meta.digest = low.substr(i, j - i);
            break;
        }
    }
    if (low.find("manufacturer:") == std::string::npos && low.find("common name:") == std::string::npos)
        return;
    std::size_t start = 0;
    while (start <= comment.size()) {
        std::size_t end = comment.find(';', start);
        if (end == std::string_view::npos)
            end = comment.size();
        const std::string_view part = trim(comment.substr(start, end - start));
        const std::size_t colon = part.find(':');
        if (colon != std::string_view::npos) {
            const std::string key = lower(trim(part.substr(0, colon)));
            const std::string value(trim(part.substr(colon + 1)));
            if (key == "manufacturer")
                meta.manufacturer = value;
            else if (key == "common name")
                meta.commonName = value;
            else if (key == "type")
                meta.type = value;
        }
        start = end + 1;
    }
}

void parseDelays(std::string_view token, Motor& m, const std::string& file, int line, Warnings& warnings)
{
    std::size_t start = 0;
    while (start <= token.size()) {
        std::size_t end = token.find_first_of("-,/", start);
        if (end == std::string_view::npos)
            end = token.size();
        const std::string_view part = trim(token.substr(start, end - start));
        double v = 0;
        if (part == "P" || part == "p")
            m.plugged = true;
        else if (parseNumber(part, v) && v >= 0)
            m.delays_s.push_back(v);
        else if (!part.empty())
            warnings.push_back({{file, line, "delays"}, "delay '" + std::string(part) + "' ignored"});
        start = end + 1;
    }
}

double headerNumber(std::string_view token, const std::string& file, int line, const char* field)
{
    double v = 0;
    if (!parseNumber(token, v))
        throw InputError({file, line, field}, "not a number: '" + std::string(token) + "'");
    if (v < 0)
        throw InputError({file, line, field}, "must not be negative: '" + std::string(token) + "'");
    return v;
}

// Names a motor whose file has no header: "no-header-bom_Cesaroni_M1101" -> Cesaroni, "M1101".
void nameFromFile(const std::string& file, Motor& m)
{
    const std::string stem = fileStem(file);
    std::vector<std::string> parts;
    std::size_t start = 0;
    while (start <= stem.size()) {
        std::size_t end = stem.find('_', start);
        if (end == std::string::npos)
            end = stem.size();
        if (end > start)
            parts.push_back(stem.substr(start, end - start));
        start = end + 1;
    }
    if (parts.size() > 1 && parts.back().size() == 8) {
        bool hex = true;
        for (char c : parts.back())
            hex = hex && isHex(c);
        if (hex)
            parts.pop_back();
    }
    for (std::size_t i = 0; i + 1 < parts.size(); ++i)
        if (isKnownManufacturer(parts[i])) {
            m.manufacturerCode = parts[i];
            m.manufacturer = canonicalManufacturer(parts[i]);
            std::string rest;
            for (std::size_t k = i + 1; k < parts.size(); ++k)
                rest += (rest.empty() ? "" : "_") + parts[k];
            m.designation = rest;
            return;
        }
    m.designation = stem.empty() ? "motor" : stem;
}

struct Pending {
    Motor motor;
    RawCurve curve;
    bool broken = false;  // an error was found; skip its lines until the next header
};

// `lenient` null: throw on the first invalid motor; else skip it and report it there.
std::vector<Motor> parseEngImpl(const std::string& text, const std::string& file, Warnings* lenient)
{
    std::vector<Motor> motors;
    std::optional<InputError> firstError;
    Pending cur;          // the motor being read
    bool active = false;  // cur holds a motor
    CommentMeta meta;
    bool metaSinceData = false;  // comments after a motor's data belong to the next header

    auto fail = [&](const InputError& e) {
        if (!lenient)
            throw e;
        if (!firstError)
            firstError = e;
        lenient->push_back({e.where(), "motor skipped: " + e.message()});
        if (active)
            cur.broken = true;
    };
    auto finish = [&]() {
        if (!active || cur.broken) {
            cur = Pending{};
            active = false;
            return;
        }
        try {
            checkPlausibleCurve(cur.curve, file);
            cur.curve.repair(file, cur.motor.warnings);
            cur.curve.moveInto(cur.motor);
            cur.motor.finalize();
            checkPlausibleMotor(cur.motor, cur.curve.firstLine);
            if (cur.motor.commonName.empty())
                cur.motor.commonName = commonNameFromDesignation(cur.motor.designation, cur.motor.impulseClass());
            motors.push_back(std::move(cur.motor));
        } catch (const InputError& e) {
            fail(e);
        }
        cur = Pending{};
        active = false;
    };

    LineCursor cursor(text);
    Line line;
    std::string lowered;                   // scratch buffers reused for every line
    std::vector<std::string_view> tokens;
    while (cursor.next(line)) {
        std::string_view s = trim(line.text);
        if (s.empty())
            continue;
        if (s.front() == ';') {
            if (!metaSinceData) {
                meta = CommentMeta{};
                metaSinceData = true;
            }
            readComment(s.substr(1), meta, lowered);
            continue;
        }
        const std::size_t semicolon = s.find(';');
        if (semicolon != std::string_view::npos)
            s = trim(s.substr(0, semicolon));
        if (s.empty())
            continue;
        splitBlanks(s, tokens);
        double first = 0;
        // A data line is numbers only; a header has 6-7 fields, some of them words, and its
        // designation may itself look like a number ("1000 54 300 P 0.5 1.0 XX").
        bool allNumbers = true;
        for (std::size_t i = 1; tokens.size() >= 6 && i < tokens.size() && allNumbers; ++i) {
            double v = 0;
            allNumbers = parseNumber(tokens[i], v);
        }
        if (parseNumber(tokens[0], first) && allNumbers) {
            if (!active) {
                // Data before any header: the whole file is one headerless motor.
                active = true;
                cur.motor.sourceFile = file;
                cur.curve.firstLine = line.number;
                nameFromFile(file, cur.motor);
                cur.motor.warnings.push_back({{file, line.number, "header"},
                                               "no header line: named from the file name; diameter, "
                                               "length and masses unknown"});
            }
            metaSinceData = false;
            if (cur.broken)
                continue;
            double t = first, f = 0;
            if (tokens.size() < 2) {
                fail(InputError({file, line.number, "thrust"}, "a data line needs a time and a thrust"));
                continue;
            }
            if (!parseNumber(tokens[1], f)) {
                fail(InputError({file, line.number, "thrust"}, "not a number: '" + std::string(tokens[1]) + "'"));
                continue;
            }
            if (tokens.size() > 2)
                cur.motor.warnings.push_back({{file, line.number, "thrust"}, "extra values after the thrust ignored"});
            cur.curve.points.push_back({t, f, 0, 0, line.number});
            continue;
        }

        // A header line starts the next motor.
        finish();
        active = true;
        Motor& m = cur.motor;
        m.sourceFile = file;
        cur.curve.firstLine = line.number;
        m.designation = std::string(tokens[0]);
        const CommentMeta here = metaSinceData ? meta : CommentMeta{};
        metaSinceData = false;
        try {
            if (tokens.size() < 6)
                throw InputError({file, line.number, "header"},
                                 "expected 'designation diameter length delays propellant-mass total-mass "
                                 "manufacturer', found " + std::to_string(tokens.size()) + " fields");
            m.diameter_m = headerNumber(tokens[1], file, line.number, "diameter") * 1e-3;
            m.length_m = headerNumber(tokens[2], file, line.number, "length") * 1e-3;
            parseDelays(tokens[3], m, file, line.number, m.warnings);
            m.propellantMass_kg = headerNumber(tokens[4], file, line.number, "propellant mass");
            m.totalMass_kg = headerNumber(tokens[5], file, line.number, "total mass");
            std::string code;
            for (std::size_t i = 6; i < tokens.size(); ++i)
                code += (code.empty() ? "" : " ") + std::string(tokens[i]);
            if (code.empty())
                m.warnings.push_back({{file, line.number, "manufacturer"}, "no manufacturer in the header"});
            m.manufacturerCode = code;
            m.manufacturer = here.manufacturer.empty() ? canonicalManufacturer(code) : here.manufacturer;
            m.commonName = here.commonName;
            m.digest = here.digest;
            m.motorType = here.type;
        } catch (const InputError& e) {
            fail(e);
        }
    }
    finish();

    if (motors.empty()) {
        if (firstError)
            throw *firstError;
        throw InputError({file, 0, "header"}, "no motor found (expected a RASP .eng header and time/thrust lines)");
    }
    return motors;
}

} // namespace

std::vector<Motor> parseEng(const std::string& text, const std::string& fileName)
{
    return parseEngImpl(text, fileName, nullptr);
}

std::vector<Motor> parseEng(const std::string& text, const std::string& fileName, Warnings& warnings)
{
    return parseEngImpl(text, fileName, &warnings);
}

} // namespace loft
