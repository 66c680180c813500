#pragma once
// The <motor> element of a .loft file: the motor reference (attribute `ref`) and the design's own
// motor numbers (MotorSettings), one child element each, written only when set
// (docs/design-format.md, "The motor"). Values outside their range, a grain count that is not a
// whole number, an unknown burn_time_mode are errors naming file, line and "motor/<key>"; an
// unknown child element is a warning.
#include "io/LoftXmlContext.h"
#include "model/MotorSettings.h"

#include <pugixml.hpp>

#include <string>

namespace loft {

void readLoftMotor(const LoftXmlContext& ctx, const pugi::xml_node& motor, std::string& ref,
                   MotorSettings& settings);
void writeLoftMotor(pugi::xml_node parent, const std::string& ref, const MotorSettings& settings);

} // namespace loft
