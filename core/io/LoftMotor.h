#pragma once
// The <motor> element of a .loft file: the motor reference (attribute `ref`) and the design's own
// motor numbers (MotorSettings), one child element each, written only when set
// (docs/design-format.md, "The motor"). Values outside their range, a grain count that is not a
// whole number, an unknown burn_time_mode are errors naming file, line and "motor/<key>"; an
// unknown child element is a warning.
#include "io/LoftXmlContext.h"
#include "model/MotorSettings.h"

#include <pugixml.hpp>

#include <functional>
#include <string>

namespace loft {

// What an element in the form of <motor> may hold beyond a motor (a mount's entry for a named
// motor configuration, io/LoftConfigurations.h): one more attribute, and the child elements
// `child` takes (it returns false for those it does not know, which then warn).
struct LoftMotorExtras {
    const char* attribute = nullptr;
    std::function<bool(const pugi::xml_node&)> child;
};

void readLoftMotor(const LoftXmlContext& ctx, const pugi::xml_node& motor, std::string& ref,
                   MotorSettings& settings, const LoftMotorExtras& extras = {});
// Appends <motor ref="..."> with the numbers that are set; returns it.
pugi::xml_node writeLoftMotor(pugi::xml_node parent, const std::string& ref,
                              const MotorSettings& settings);

} // namespace loft
