#pragma once
// resolveMotor(fileOrId): a motor file path or a library query -> one Motor (see MotorLibrary.h).
// resolveMotorReference(ref, designPath): the motor a design names, by the rules of every
// reference a design holds (sim/ResolvedDesign.h).
#include "motor/MotorLibrary.h"

#include <optional>
#include <string>

namespace loft {

// `ref` as a design holds it: "file.eng", "file.eng#DESIGNATION" (one motor of a multi-motor
// file) or a library id ("AeroTech:K550W"). A file is looked for beside the design
// (resolveBeside, util/RelativePath.h), never in the current folder; a reference that is no file
// there and looks like a path (a '/' or a motor-file extension) is a missing file, anything else
// a library id. Throws InputError naming `designPath` (field "motor") for a missing file, the
// motor file for a bad one.
Motor resolveMotorReference(const std::string& ref, const std::string& designPath);

// The motor file a design's reference names, by the rules above: `file` as the reference writes
// it (relative to the design's folder, or absolute), `designation` what follows its '#' (empty
// for none). Nothing for a library id (or an empty reference). A path whose file is missing is
// still a file reference. Used to re-express the reference from another folder (files/DesignPaths.h).
struct MotorFileReference {
    std::string file;
    std::string designation;
};
std::optional<MotorFileReference> motorFileOf(const std::string& ref, const std::string& designPath);

} // namespace loft
