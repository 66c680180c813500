#include "files/DesignFiles.h"

#include "files/DesignPaths.h"
#include "files/FileKind.h"
#include "files/WeatherForOrk.h"
#include "io/LoftFile.h"
#include "model/Simulations.h"
#include "ork/OrkFile.h"
#include "ork/OrkWriter.h"

#include <algorithm>
#include <cctype>
#include <fstream>

namespace loft {

namespace {
std::string lowerExtension(const std::string& path)
{
    const auto dot = path.find_last_of('.');
    const auto slash = path.find_last_of('/');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
        return {};
    std::string ext = path.substr(dot + 1);
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext;
}
// The whole design, every configuration and stored simulation (ork/OrkFile.h readOrkFile).
Design openOrk(const std::string& path, Warnings* warnings, const std::string& simulation)
{
    return readOrkFile(path, warnings, simulation);
}

// The .loft design with simulation `simulation` (number or name) active.
Design openLoft(const std::string& path, Warnings* warnings, const std::string& simulation)
{
    Design d = readLoftFile(path, warnings);
    if (simulation.empty())
        return d;
    const int index = findSimulation(d, simulation);
    if (index < 0)
        throw InputError({path, 0, "simulation"}, "no simulation '" + simulation
                                                      + "' in this design; it holds " + describeSimulations(d));
    activateSimulation(d, index);
    return d;
}
} // namespace

Design openDesign(const std::string& path, Warnings* warnings, const std::string& simulation)
{
    if (!std::ifstream(path, std::ios::binary))
        throw InputError({path, 0, ""}, "cannot open the file");
    // The content decides (FileKind.h): a motor file given as a design says what it is and
    // what takes it, rather than failing as malformed XML.
    const FileKind kind = detectFileKind(path);
    if (isMotorKind(kind))
        throw InputError({path, 0, "file"},
                         "this is " + describeFileKind(kind)
                             + ", not a design: 'loft-cli motor FILE' reads it, 'loft-cli simulate DESIGN --motor FILE' "
                               "flies a design with it, and the app imports it (Motor > Import thrust curve)");
    const std::string ext = lowerExtension(path);
    if (ext == "ork" || (ext != "loft" && kind == FileKind::OrkDesign))
        return openOrk(path, warnings, simulation);
    return openLoft(path, warnings, simulation);
}

void saveDesign(const Design& design, const std::string& path, Warnings* warnings)
{
    // The file names the design's files from its own folder.
    Design placed(design);
    rebaseDesignPaths(placed, path);
    if (lowerExtension(path) != "ork") {
        writeLoftFile(placed, path);
        return;
    }
    // The design's own conditions are the active simulation's; the others' are in the list.
    for (size_t i = 0; i < std::max<size_t>(1, placed.simulations.size()); ++i) {
        const bool active = placed.simulations.empty() || static_cast<int>(i) == placed.activeSimulation;
        const std::string name = placed.simulations.empty() ? std::string("Simulation 1") : placed.simulations[i].name;
        weatherAsOrkConditions(active ? placed.conditions : placed.simulations[i].conditions, placed.sourcePath, name,
                               warnings);
    }
    writeOrkFile(placed, path, warnings, placed.motor.get());
}

} // namespace loft
