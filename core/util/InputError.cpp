#include "util/InputError.h"

namespace loft {

std::string formatLocated(const SourceLocation& where, const std::string& message)
{
    std::string out;
    if (!where.file.empty()) {
        out += where.file;
        if (where.line > 0)
            out += ":" + std::to_string(where.line);
        out += ": ";
    } else if (where.line > 0) {
        out += "line " + std::to_string(where.line) + ": ";
    }
    if (!where.field.empty())
        out += where.field + ": ";
    return out + message;
}

InputError::InputError(SourceLocation where, const std::string& message)
    : std::runtime_error(formatLocated(where, message)), where_(std::move(where)), message_(message)
{
}

InputError InputError::inFile(const std::string& file) const
{
    if (!where_.file.empty() || file.empty())
        return *this;
    SourceLocation where = where_;
    where.file = file;
    return InputError(where, message_);
}

} // namespace loft
