#pragma once
// Shared state of one .loft read: the file name for messages, the map from buffer offsets to
// line numbers, the warning sink, and the names of the design's motor configurations (read
// before the rest, so that every reference to one is checked where it stands). Every located message of the reader goes through here so
// that errors and warnings read alike: "file:line: field: message" (util/InputError.h).
#include "util/InputError.h"

#include <pugixml.hpp>

#include <string>
#include <vector>

namespace loft {

class LoftXmlContext {
public:
    // `buffer` is the exact text pugixml parsed (offsets refer to it); `warnings` may be null.
    LoftXmlContext(const std::string& buffer, std::string fileName, Warnings* warnings);

    const std::string& fileName() const { return fileName_; }
    // 1-based line of a buffer offset, or of a parsed node (0 if the node has no offset).
    int lineOfOffset(std::ptrdiff_t offset) const;
    int lineOf(const pugi::xml_node& node) const;

    [[noreturn]] void fail(const pugi::xml_node& node, const std::string& field,
                           const std::string& message) const;
    void warn(const pugi::xml_node& node, const std::string& field,
              const std::string& message) const;
    // Warns about every attribute of `node` not named in `known` (nullptr-terminated).
    void warnUnknownAttributes(const pugi::xml_node& node, const std::string& field,
                               const char* const* known) const;

    // The design's motor configuration names (io/LoftConfigurations.h), set once they are read.
    void setConfigurationNames(std::vector<std::string> names) { configurations_ = std::move(names); }
    const std::vector<std::string>& configurationNames() const { return configurations_; }

private:
    std::string fileName_;
    std::vector<std::string> configurations_;
    std::vector<std::ptrdiff_t> lineStarts_;  // offset of the first character of each line
    Warnings* warnings_;
};

} // namespace loft
