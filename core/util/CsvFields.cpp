#include "util/CsvFields.h"

#include "util/InputError.h"

#include <algorithm>
#include <fstream>
#include <sstream>

namespace loft {

namespace {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f'; }

std::string_view trimBlanks(std::string_view s)
{
    while (!s.empty() && isBlank(s.front()))
        s.remove_prefix(1);
    while (!s.empty() && isBlank(s.back()))
        s.remove_suffix(1);
    return s;
}

std::string trimField(std::string_view s)
{
    s = trimBlanks(s);
    if (s.size() >= 2 && s.front() == '"' && s.back() == '"')
        s = trimBlanks(s.substr(1, s.size() - 2));
    return std::string(s);
}

} // namespace

std::vector<std::string> splitCsvFields(std::string_view line)
{
    std::vector<std::string> fields;
    char sep = 0;
    if (line.find(';') != std::string_view::npos)
        sep = ';';
    else if (line.find(',') != std::string_view::npos)
        sep = ',';
    else if (line.find('\t') != std::string_view::npos)
        sep = '\t';

    if (sep == 0) {
        std::size_t i = 0;
        while (i < line.size()) {
            while (i < line.size() && isBlank(line[i]))
                ++i;
            const std::size_t start = i;
            while (i < line.size() && !isBlank(line[i]))
                ++i;
            if (i > start)
                fields.push_back(trimField(line.substr(start, i - start)));
        }
        return fields;
    }
    std::size_t start = 0;
    while (true) {
        const std::size_t pos = line.find(sep, start);
        std::string f = trimField(line.substr(start, pos == std::string_view::npos ? std::string_view::npos : pos - start));
        if (sep == ';' && f.find('.') == std::string::npos)
            std::replace(f.begin(), f.end(), ',', '.');
        fields.push_back(std::move(f));
        if (pos == std::string_view::npos)
            break;
        start = pos + 1;
    }
    while (!fields.empty() && fields.back().empty())
        fields.pop_back();
    return fields;
}

std::string readCsvText(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError({path, 0, ""}, "cannot open the file");
    std::ostringstream buffer;
    buffer << in.rdbuf();
    std::string text = buffer.str();
    if (text.size() >= 2 && ((text[0] == '\xFF' && text[1] == '\xFE') || (text[0] == '\xFE' && text[1] == '\xFF')))
        throw InputError({path, 1, ""}, "the file is UTF-16; save it as UTF-8 or plain text");
    if (text.size() >= 3 && text.compare(0, 3, "\xEF\xBB\xBF") == 0)
        text.erase(0, 3);
    return text;
}

std::vector<std::string> splitCsvLines(const std::string& text)
{
    std::vector<std::string> lines;
    std::string current;
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '\r' || c == '\n') {
            lines.push_back(current);
            current.clear();
            if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n')
                ++i;
        } else {
            current += c;
        }
    }
    if (!current.empty())
        lines.push_back(current);
    return lines;
}

std::string quoteCsvField(const std::string& s)
{
    if (s.find_first_of(",\"\n\r") == std::string::npos)
        return s;
    std::string q = "\"";
    for (char c : s) {
        if (c == '"')
            q += '"';
        q += c;
    }
    return q + "\"";
}

} // namespace loft
