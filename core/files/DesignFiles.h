#pragma once
// Opening and saving designs by file type, for the CLI and the app: .loft (native) and .ork
// (OpenRocket, import only). One place decides which reader a file gets.
#include "model/Design.h"
#include "util/InputError.h"

#include <string>

namespace loft {

// Reads a design; the type is taken from the extension (.loft, .ork), else from the content.
// Throws InputError naming file, line and field; fills `warnings` with what was skipped.
// `simulation` selects the active entry of the design's simulations list (1-based number or
// exact name; empty = the file's own choice): for an .ork, the stored OpenRocket simulation whose
// motor configuration and launch conditions the design takes. Every stored simulation of an .ork
// becomes an entry of the list, with OpenRocket's stored results. An unknown name or number is an
// InputError listing the simulations there are.
Design openDesign(const std::string& path, Warnings* warnings = nullptr,
                  const std::string& simulation = {});

// Saves as .loft, or as an OpenRocket design (plain XML, format 1.8) when the path ends in .ork;
// `warnings` lists what the .ork format cannot hold. The relative paths of the files the design
// names are written as seen from `path`'s folder (rebaseDesignPaths, files/DesignPaths.h), so
// the saved file opens and flies as the design did from its own place.
void saveDesign(const Design& design, const std::string& path, Warnings* warnings = nullptr);

} // namespace loft
