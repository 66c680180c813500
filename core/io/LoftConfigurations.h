#pragma once
// Named motor configurations in a .loft file (model/MotorConfiguration.h; the file form is
// docs/design-format.md, "Motor configurations"):
//
//   <configurations active="Sustainer only">     the list; `active` (written when set): the one
//     <configuration name="Full stack" />          the active simulation flies (Design::
//     <configuration name="Sustainer only">        configuration, one home as the design's <motor>)
//       <inactive_stage>Booster</inactive_stage>  a stage or booster set that does not fly in it
//     </configuration>
//   </configurations>
//
// and in a stage, pod set, booster set or inner tube, after its own <motor>, one entry per configuration that
// gives the mount another motor (sorted by name):
//
//   <motor configuration="NAME" ref="...">   the children of <motor> (io/LoftMotor.h), and first
//     ...                                      the mount's numbers for that motor, as the mount's
//   </motor>                                   own properties: a stage's ignition_event,
//                                              ignition_delay, motor_delay, motor_plugged; a
//                                              booster set's motor_delay, motor_plugged (every
//                                              one written; missing ones take their defaults)
//   <motor configuration="NAME" />           the mount is empty in that configuration
//
// and after them, in a stage or booster set, one entry per configuration that separates it by
// another rule, and in a parachute or streamer one per configuration that deploys it otherwise
// (sorted by name; children as the part's own properties, every one written; missing ones
// take their defaults):
//
//   <separation configuration="NAME">        <separation_event>, <separation_delay>
//   <deployment configuration="NAME">        <deploy_event>, <deploy_delay>, <deploy_altitude>
//
// Errors (InputError naming file, line, field): a configuration name that is empty or given twice
// ("configurations/configuration N/name"), an `active` that names none of them
// ("configurations/active"), a mount entry naming no configuration of the list
// ("<mount>/motor/configuration", "<part>/separation/configuration",
// "<part>/deployment/configuration"; a <separation> or <deployment> without one fails alike), an
// inactive_stage that names no stage or booster set of the rocket
// ("configurations/configuration N/inactive_stage"), an invalid number of an entry (a bad event
// name, a negative delay: "<mount>/motor[NAME]/<key>", "<part>/separation[NAME]/<key>",
// "<part>/deployment[NAME]/<key>"). A case's configuration is checked by readLoftConfigurationName.
#include "io/LoftXmlContext.h"
#include "model/Design.h"

#include <pugixml.hpp>

#include <string>

namespace loft {

// Writes <configurations> when the design has any (a design without keeps its bytes).
void writeLoftConfigurations(pugi::xml_node root, const Design& d);
// Writes every configuration entry of part `c`: a mount's motors, then a stage's or booster set's
// <separation>s, a recovery device's <deployment>s (nothing for other components).
void writeLoftConfigurationEntries(pugi::xml_node part, const Component& c);
// Writes the motor entries of a stage, a pod / booster set or an inner tube (nothing for other
// components).
void writeLoftMountMotors(pugi::xml_node mount, const Component& c);

// An inner tube's own motor (model/InnerParts.h InnerTube::motor: a mount beside its stage's),
// in the tube, before its configuration entries:
//   <motor ref="...">   a stage's ignition_event, ignition_delay, motor_delay, motor_plugged
//     ...               (every one written; missing ones take their defaults), then the
//   </motor>            children of <motor> (io/LoftMotor.h)
// Written only when it holds one (a file without keeps its bytes). Errors as an entry's
// ("<tube>/motor/<key>"); a motor without `ref` fails with "<tube>/motor/ref".
class InnerTube;
void writeLoftTubeMotor(pugi::xml_node tube, const InnerTube& t);
void readLoftTubeMotor(const LoftXmlContext& ctx, const pugi::xml_node& motor, InnerTube& tube,
                       const std::string& owner);

// Reads <configurations> into d.configurations and d.configuration, and gives `ctx` the names, so
// that it is read before the rest of the file.
void readLoftConfigurations(LoftXmlContext& ctx, const pugi::xml_node& list, Design& d);
// Once the rocket is read: every inactive_stage of `list` names one of its stages or booster sets.
void checkLoftInactiveStages(const LoftXmlContext& ctx, const pugi::xml_node& list, const Design& d);

// The configuration `node`'s attribute `attribute` names (empty if it has none), checked against
// the names `ctx` holds; an unknown or empty name fails with `field`.
std::string readLoftConfigurationName(const LoftXmlContext& ctx, const pugi::xml_node& node,
                                      const char* attribute, const std::string& field);

// If `motor` (a <motor> child of stage or set `mount`, its field prefix `owner`) is an entry
// (it carries `configuration`), reads it into the mount's configurationMotors and returns true;
// returns false for the mount's own motor.
bool readLoftMountMotor(const LoftXmlContext& ctx, const pugi::xml_node& motor, Component& mount,
                        const std::string& owner);

// If `e` is a <separation> of a stage or booster set, or a <deployment> of a recovery device,
// reads it into the part's entries and returns true; false for any other element.
bool readLoftRuleEntry(const LoftXmlContext& ctx, const pugi::xml_node& e, Component& part,
                       const std::string& owner);

} // namespace loft
