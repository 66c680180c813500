#include "util/NumericCsv.h"

#include "util/CsvFields.h"

#include <cctype>
#include <charconv>
#include <cmath>

namespace loft {

namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f'; }

std::string trim(const std::string& s)
{
    size_t b = 0, e = s.size();
    while (b < e && isSpace(s[b]))
        ++b;
    while (e > b && isSpace(s[e - 1]))
        --e;
    std::string out = s.substr(b, e - b);
    if (out.size() >= 2 && out.front() == '"' && out.back() == '"')
        out = trim(out.substr(1, out.size() - 2));
    return out;
}

// Locale-independent parse of the whole field; false if anything is left over.
bool parseNumber(const std::string& field, double& value)
{
    const char* begin = field.data();
    const char* end = begin + field.size();
    if (begin != end && *begin == '+')
        ++begin;
    if (begin == end)
        return false;
    const auto result = std::from_chars(begin, end, value, std::chars_format::general);
    return result.ec == std::errc() && result.ptr == end;
}

std::string normaliseName(const std::string& s)
{
    std::string out;
    for (char c : trim(s)) {
        if (c == ' ' || c == '-')
            out += '_';
        else
            out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    return out;
}

} // namespace

std::string NumericCsv::fieldName(size_t index) const
{
    if (index < header_.size() && !header_[index].empty())
        return header_[index];
    if (index < defaultNames_.size() && !defaultNames_[index].empty())
        return defaultNames_[index];
    return "column " + std::to_string(index + 1);
}

int NumericCsv::column(std::initializer_list<const char*> names) const
{
    for (const char* name : names)
        for (size_t i = 0; i < header_.size(); ++i)
            if (header_[i] == name)
                return static_cast<int>(i);
    return -1;
}

NumericCsv NumericCsv::read(const std::string& path, CsvHeader headerPolicy,
                            const std::vector<std::string>& defaultNames)
{
    NumericCsv csv;
    csv.path_ = path;
    csv.defaultNames_ = defaultNames;

    const std::string text = readCsvText(path);
    const std::vector<std::string> lines = splitCsvLines(text);
    bool sawContent = false;
    for (size_t i = 0; i < lines.size(); ++i) {
        const int lineNo = static_cast<int>(i) + 1;
        const std::string line = trim(lines[i]);
        if (line.empty() || line[0] == '#')
            continue;
        const std::vector<std::string> fields = splitCsvFields(line);
        if (fields.empty())
            continue;

        std::vector<double> values(fields.size(), 0.0);
        std::vector<bool> numeric(fields.size(), false);
        size_t numericCount = 0;
        for (size_t f = 0; f < fields.size(); ++f) {
            numeric[f] = parseNumber(fields[f], values[f]);
            if (numeric[f])
                ++numericCount;
        }

        if (!sawContent) {
            sawContent = true;
            if (numericCount == 0) {
                csv.headerLine_ = lineNo;
                for (const std::string& f : fields)
                    csv.header_.push_back(normaliseName(f));
                csv.columns_ = fields.size();
                continue;
            }
            if (headerPolicy == CsvHeader::Required)
                throw InputError({path, lineNo, ""},
                                 "a header line naming the columns is required as the first line");
            csv.columns_ = fields.size();
        }

        if (fields.size() != csv.columns_)
            throw InputError({path, lineNo, ""},
                             "expected " + std::to_string(csv.columns_) + " fields, found " +
                                 std::to_string(fields.size()));
        for (size_t f = 0; f < fields.size(); ++f) {
            if (fields[f].empty())
                throw InputError(csv.at(lineNo, f), "empty field");
            if (!numeric[f])
                throw InputError(csv.at(lineNo, f), "'" + fields[f] + "' is not a number");
            if (!std::isfinite(values[f]))
                throw InputError(csv.at(lineNo, f), "'" + fields[f] + "' is not a finite number");
        }
        csv.rows_.push_back({lineNo, std::move(values)});
    }
    if (!sawContent)
        throw InputError({path, 0, ""}, "the file holds no data");
    if (headerPolicy == CsvHeader::Required && csv.header_.empty())
        throw InputError({path, 1, ""}, "a header line naming the columns is required as the first line");
    return csv;
}

} // namespace loft
