#pragma once
// The <rocket> element of an .ork file -> a Loft component tree for one motor configuration
// (the mapping is described in OrkFile.h). Also lists the motors that configuration mounts.
//
// OpenRocket numbers its stages (axial stages and parallel booster sets) depth-first from the
// nose, 0 = the top stage; a configuration may switch stages off (<stage number= active=false>),
// and those are left out of the tree.
#include "model/Rocket.h"
#include "ork/OrkMotors.h"
#include "ork/OrkXmlContext.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace loft {

struct OrkConfiguration {
    std::string id;                  // empty: no motor configuration (no motors)
    std::string name;
    std::map<int, bool> stageActive; // stage number -> active; absent = active
    bool isStageActive(int number) const;
};

// The configuration `configId` of the rocket (empty: the one marked default, else the first).
// An id that is not listed still selects motors by that id (OpenRocket 1.x listed none).
OrkConfiguration readOrkConfiguration(const pugi::xml_node& rocketElement, const std::string& configId);

struct OrkMountedMotor {
    OrkMotorRef ref;
    int stageNumber = 0;             // OpenRocket stage number of the mount
    bool standIn = false;            // the mount is inside a part Loft keeps as mass only
    Component* mount = nullptr;      // the Loft tube holding it (null if standIn)
    int clusterCount = 1;
    std::string ignitionEvent = "automatic";
    double ignitionDelay_s = 0;
};

struct OrkRocket {
    std::unique_ptr<Rocket> rocket;
    std::vector<OrkMountedMotor> motors;   // motors of the configuration, in tree order
    std::vector<std::string> notModelled;  // parts kept as mass only, and why
    std::vector<int> activeStageNumbers;   // axial stages flown, top first
    // Each booster set's OpenRocket stage number, by the set built for it (valid while `rocket`
    // holds it; OrkFlight::boosterSetNumbers lists them in tree order).
    std::map<const Component*, int> boosterSetNumbers;
    // The line of each part's element in the file (valid while `rocket` holds the part); parts
    // the import adds (fin tabs, unfired motors, stand-ins) have none.
    std::map<const Component*, int> sourceLines;
};

// Adds the launch mass of `count` motors `m` that Loft does not fire (an upper stage's, a pod's,
// one that never ignites) to their mount tube, where the motor sits: its aft end at the tube's
// aft end plus the tube's motor overhang. OpenRocket carries them as mass, too.
void addUnfiredMotorMass(Component& mount, const Motor& m, int count);

// Brings every field of the tree into its range (PropertySpec) with a warning each, so that the
// imported design saved as .loft reads back. Run after the last mass pass (addUnfiredMotorMass).
// A warning names the part's line (`sourceLines`, else its nearest ancestor's).
void limitToFieldRanges(const OrkXmlContext& ctx, Component& root, const std::map<const Component*, int>& sourceLines);

// Automatic radii are resolved from the neighbouring parts, whatever the format stored after
// "auto" (see OrkRocketBuilder::resolveBodyRadii).
// Throws InputError if the rocket has no stage or no body component in any active stage.
OrkRocket readOrkRocket(const OrkXmlContext& ctx, const pugi::xml_node& rocketElement,
                        const OrkConfiguration& config);

} // namespace loft
