#pragma once
// Saving a design in another folder: every file it names by a relative path (resolveBeside,
// util/RelativePath.h) must still name the same file from the new folder, so that the written
// design opens and flies as it did from its old place (loft-cli calibrate --out, the app's
// Save As).
#include "model/Design.h"

#include <string>

namespace loft {

// Re-expresses every relative path `d` names, as resolved beside `d.sourcePath`, relative to the
// folder of `newPath`, and sets `d.sourcePath = newPath`: the motor file of the design, of each
// upper stage, of each pod and booster set, of every mount's entry for a named motor
// configuration and of each simulation (a "file.eng#DESIGNATION" keeps its designation; a library
// id is no path), their propellant-mass curves, the atmosphere table, the weather file and the
// C_D(Mach) tables (the design's and each simulation's). Absolute paths stay as they are; a
// path that no relative path can reach from the new folder becomes absolute. Nothing changes
// but sourcePath when both are in one folder, or for a design never read from a file (empty
// sourcePath: its paths are taken as given, as resolveBeside takes them).
void rebaseDesignPaths(Design& d, const std::string& newPath);

} // namespace loft
