#pragma once
// The .loft design file: one Design (model/Design.h) as XML, read and written with pugixml.
// The format is specified in docs/design-format.md; in short:
//
//   <?xml version="1.0" encoding="UTF-8"?>
//   <loft version="1">
//     <rocket name="...">  ...stages and parts, one element per component (io/LoftComponents.h)
//     <motor ref="AeroTech:K550W" />
//     <configurations> ...named motor configurations, when the design has any
//                  (io/LoftConfigurations.h; the mounts' entries are in <rocket>)
//     <conditions> ...LaunchConditions properties, <wind_levels>, <atmosphere_table>,
//                  <weather_file>, <launch_time_utc>, <launch_time_window start end>
//     <simulation> ...SimulationOptions properties, <drag_table_power_off>, <drag_table_power_on>
//     <dispersion> ...DispersionSettings properties
//     <simulations active="N"> ...<case name="..." configuration="..."> each
//   </loft>
//
// Units: SI, except angles in degrees. Every property is written (explicit files are easier to
// edit by hand); any numeric value may carry a standard deviation as sigma="...".
// serializeLoft() is deterministic and parse -> serialize is a fixed point: write -> read ->
// write gives identical bytes.
//
// Reading: missing sections and properties keep their defaults (Design()); elements and
// attributes Loft does not know give a Warning (file, line, element) and are ignored. Everything
// that cannot be a valid design is an InputError naming file, line and field, e.g.
//   "rocket.loft:42: Fins/span: must be greater than 0 m"
// : malformed XML (the parser's line), a root that is not <loft>, a missing or newer format
// version, invalid values (io/LoftProperties.h), misplaced components and geometry checks
// (io/LoftComponents.h), invalid wind levels.
#include "model/Design.h"
#include "util/InputError.h"

#include <string>

namespace loft {

// The format version this code writes and the newest it reads.
constexpr int kLoftFormatVersion = 2;

// Reads a .loft file; Design::sourcePath is set to `path` (relative table paths resolve
// against its folder). Warnings are appended to `warnings` when it is given (else dropped).
// Throws InputError if the file cannot be read or is invalid.
Design readLoftFile(const std::string& path, Warnings* warnings = nullptr);

// Parses .loft text; `fileName` is used in messages and becomes Design::sourcePath.
Design parseLoft(const std::string& xml, const std::string& fileName, Warnings* warnings = nullptr);

// Writes atomically: to a temporary file in the same folder, flushed to disk, then renamed over
// `path`, so a failed save never destroys the previous file. An existing file's permissions are
// kept; a symbolic link is followed (its target is replaced, the link stays). Throws InputError
// (file = path) on any I/O failure.
void writeLoftFile(const Design& d, const std::string& path);

// The file text, UTF-8, two-space indentation, "\n" line ends.
std::string serializeLoft(const Design& d);

} // namespace loft
