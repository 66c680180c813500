#include "files/DesignFiles.h"

#include "files/FileKind.h"
#include "io/LoftFile.h"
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
// The stored simulation's design with the exact motor curve OpenRocket flew (digest-matched,
// clusters folded), which a library reference alone could not name.
Design openOrk(const std::string& path, Warnings* warnings, const std::string& simulation)
{
    OrkFlight f = readOrkFlight(path, simulation, warnings);
    if (f.motor)
        f.design.motor = std::make_shared<const Motor>(*f.motor);
    return std::move(f.design);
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
    if (!simulation.empty() && warnings)
        warnings->push_back({{path, 0, "simulation"}, "--sim applies to OpenRocket files only; ignored"});
    return readLoftFile(path, warnings);
}

void saveDesign(const Design& design, const std::string& path, Warnings* warnings)
{
    if (lowerExtension(path) == "ork")
        writeOrkFile(design, path, warnings, design.motor.get());
    else
        writeLoftFile(design, path);
}

} // namespace loft
