#pragma once
// The one exception type core throws for bad user input (files, values, options).
// The CLI turns it into exit code 2, the UI into a message box; nothing else is thrown
// for input problems. It always names where: file, line (0 = unknown) and field.
#include <stdexcept>
#include <string>
#include <vector>

namespace loft {

struct SourceLocation {
    std::string file;   // path as the user gave it; empty for values set in code or the UI
    int line = 0;       // 1-based; 0 when not known
    std::string field;  // e.g. "fin span", "thrust", "motor designation"
};

class InputError : public std::runtime_error {
public:
    InputError(SourceLocation where, const std::string& message);
    const SourceLocation& where() const { return where_; }
    const std::string& message() const { return message_; }
    // This error, naming `file` if it names no file yet: for checks deep in core that see only
    // values (the geometry of a rocket), rethrown by the caller that knows the file.
    InputError inFile(const std::string& file) const;

private:
    SourceLocation where_;
    std::string message_;
};

// Formats "file:line: field: message" leaving out the parts that are unknown.
std::string formatLocated(const SourceLocation& where, const std::string& message);

// Non-fatal problems found while reading input (unknown element, unsupported feature).
struct Warning {
    SourceLocation where;
    std::string message;
    std::string text() const { return formatLocated(where, message); }
};
using Warnings = std::vector<Warning>;

} // namespace loft
