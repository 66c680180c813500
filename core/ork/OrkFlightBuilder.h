#pragma once
// Internals of the .ork import shared by OrkFile.cpp (one stored simulation's flight) and
// OrkDesignReader.cpp (the whole design: every configuration and simulation). Not part of the
// ork domain's API.
#include "ork/OrkFile.h"
#include "ork/OrkRocketReader.h"

#include <optional>
#include <string>
#include <vector>

namespace loft {

// Which flight buildOrkFlight builds: the stored simulation `simulation` (as readOrkFlight's
// argument) for its conditions; the motor configuration `configId` instead of the simulation's
// when given; with allStages, every stage is in the tree whatever the configuration switches
// off (the whole design's tree: the configuration's motors in it, model/MotorConfiguration.h
// then removes the stages it does not fly).
struct OrkFlightRequest {
    std::string simulation;
    std::optional<std::string> configId;
    bool allStages = false;
};

// readOrkFlight is buildOrkFlight with the simulation alone.
OrkFlight buildOrkFlight(const std::string& path, const OrkFlightRequest& request, Warnings* warnings);

// One motor configuration as OpenRocket lists and names it.
struct OrkConfigurationEntry {
    OrkConfiguration config;   // id, <name> and stage activity
    std::string shownName;     // <name>, else OpenRocket's default "[C6-7; B6-0]" (OrkConfigurations.cpp)
};

// Every <motorconfiguration> of the rocket element in file order, then every configuration id a
// motor or a simulation names that is not listed (OpenRocket 1.x listed none).
std::vector<OrkConfigurationEntry> readOrkConfigurations(const pugi::xml_node& rocketElement,
                                                         const pugi::xml_node& simulationsElement);

// readOrkConfigurations of the file at `path` (read without warnings: readOrkFlight lists them).
std::vector<OrkConfigurationEntry> listOrkConfigurations(const std::string& path);

} // namespace loft
