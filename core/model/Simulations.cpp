#include "model/Simulations.h"

#include <cstdlib>

namespace loft {

namespace {
// The settings a simulation consists of, from a Design or a SimulationCase into the other (both
// name them alike).
template <class To, class From>
void copySettings(To& into, const From& from)
{
    into.motorRef = from.motorRef;
    into.motorSettings = from.motorSettings;
    into.motor = from.motor;
    into.configuration = from.configuration;
    into.conditions = from.conditions;
    into.options = from.options;
}

bool inRange(const Design& d, int index)
{
    return index >= 0 && index < static_cast<int>(d.simulations.size());
}
} // namespace

void storeActiveSimulation(Design& d)
{
    if (d.simulations.empty()) {
        d.simulations.push_back(captureSimulation(d, "Simulation 1"));
        d.activeSimulation = 0;
        return;
    }
    if (!inRange(d, d.activeSimulation))
        d.activeSimulation = 0;
    copySettings(d.simulations[static_cast<size_t>(d.activeSimulation)], d);
}

void activateSimulation(Design& d, int index)
{
    storeActiveSimulation(d);
    if (!inRange(d, index) || index == d.activeSimulation)
        return;
    d.activeSimulation = index;
    copySettings(d, d.simulations[static_cast<size_t>(index)]);
}

void replaceSimulations(Design& d, std::vector<SimulationCase> list, int active)
{
    if (list.empty())
        return;
    d.simulations = std::move(list);
    d.activeSimulation = inRange(d, active) ? active : 0;
    copySettings(d, d.simulations[static_cast<size_t>(d.activeSimulation)]);
}

Design simulationDesign(const Design& d, int index)
{
    Design copy(d);
    activateSimulation(copy, index);
    return copy;
}

SimulationCase captureSimulation(const Design& d, const std::string& name)
{
    SimulationCase c;
    c.name = name;
    copySettings(c, d);
    return c;
}

int findSimulation(const Design& d, const std::string& numberOrName)
{
    for (size_t i = 0; i < d.simulations.size(); ++i)
        if (d.simulations[i].name == numberOrName)
            return static_cast<int>(i);
    char* end = nullptr;
    const long n = std::strtol(numberOrName.c_str(), &end, 10);
    if (!numberOrName.empty() && end && *end == '\0' && n >= 1
        && n <= static_cast<long>(d.simulations.size()))
        return static_cast<int>(n - 1);
    return -1;
}

std::string describeSimulations(const Design& d)
{
    std::string out;
    for (size_t i = 0; i < d.simulations.size(); ++i)
        out += (i ? ", " : "") + std::to_string(i + 1) + " '" + d.simulations[i].name + "'";
    return out;
}

} // namespace loft
