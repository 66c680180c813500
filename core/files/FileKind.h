#pragma once
// What a file is, by its content (not its name): the one place that tells a design from a motor
// file, so that the CLI and the app can say "this is a motor file; use ... " instead of a parser's
// error about the wrong format.
//
//   LoftDesign      XML whose root element is <loft>
//   OrkDesign       a ZIP or gzip container, or XML whose root element is <openrocket>
//   RockSimMotor    XML whose root element is <engine-database> or <engine>
//   RaspMotor       text that the RASP reader accepts (motor/MotorFile.h)
//   ThrustCurveCsv  text that the thrust-curve CSV reader accepts
//   Unknown         anything else (including XML with another root, or an unreadable file)
// Never throws; reading stops after the first 4 MB (motor files are far smaller; designs are
// recognised from their first bytes).
#include <string>

namespace loft {

enum class FileKind { LoftDesign, OrkDesign, RockSimMotor, RaspMotor, ThrustCurveCsv, Unknown };

FileKind detectFileKind(const std::string& path);
// The same from the bytes of a file; `path` only names it for the motor readers.
FileKind detectFileKindOfText(const std::string& text, const std::string& path);

bool isMotorKind(FileKind k);
// "a RASP motor file (.eng)", "a Loft design", ...
std::string describeFileKind(FileKind k);

} // namespace loft
