#pragma once
// Where a marker stands in a test's own text: the line an error or warning must name, found
// independently of the reader's line map.
#include <string>

namespace loft::test {

// 1-based line of the first occurrence of `marker` in `text`; -1 if it is not there.
inline int lineOf(const std::string& text, const std::string& marker)
{
    const auto pos = text.find(marker);
    if (pos == std::string::npos)
        return -1;
    int line = 1;
    for (size_t i = 0; i < pos; ++i)
        line += text[i] == '\n';
    return line;
}

} // namespace loft::test
