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
StoredFlightResults storedResults(const OrkStoredSimulation& s)
{
    StoredFlightResults r;
    if (!s.hasFlightData)
        return r;
    r.apogee_m = s.maxAltitude_m;
    r.maxVelocity_mps = s.maxVelocity_mps;
    r.timeToApogee_s = s.timeToApogee_s;
    r.optimumDelay_s = s.optimumDelay_s;
    r.groundHitVelocity_mps = s.groundHitVelocity_mps;
    r.flightTime_s = s.flightTime_s;
    return r;
}

// The stored simulation's design with the exact motor curve OpenRocket flew (digest-matched,
// clusters folded), which a library reference alone could not name. Every stored simulation
// becomes an entry of the simulations list with its own motor, conditions and options and
// OpenRocket's results; the selected one is active. The rocket is the selected simulation's
// configuration (Loft's design has one rocket for all its simulations).
Design openOrk(const std::string& path, Warnings* warnings, const std::string& simulation)
{
    auto flightOf = [&](const std::string& which, Warnings* w) {
        OrkFlight f = readOrkFlight(path, which, w);
        if (f.motor)
            f.design.motor = std::make_shared<const Motor>(*f.motor);
        return f;
    };
    OrkFlight selected = flightOf(simulation, warnings);
    Design d = std::move(selected.design);
    const std::vector<OrkStoredSimulation> stored = listOrkSimulations(path, nullptr);
    if (stored.empty())
        return d;  // no stored simulation: Design's one default entry takes the design's settings
    d.simulations.clear();
    for (const OrkStoredSimulation& s : stored) {
        const std::string number = std::to_string(s.number);
        SimulationCase c;
        if (s.number == selected.stored.number) {
            c = captureSimulation(d, s.name);
            d.activeSimulation = static_cast<int>(d.simulations.size());
        } else {
            // Its warnings would repeat the selected one's (same rocket); they are not listed.
            c = captureSimulation(flightOf(number, nullptr).design, s.name);
        }
        // OpenRocket lets two simulations share a name; the list's names are unique.
        for (const SimulationCase& other : d.simulations)
            if (other.name == c.name)
                c.name += " (" + number + ")";
        if (c.name.empty())
            c.name = "Simulation " + number;
        c.openRocket = storedResults(s);
        d.simulations.push_back(std::move(c));
    }
    return d;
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
