#pragma once
// Working with a design's named motor configurations (model/MotorConfiguration.h): finding one,
// the design a configuration flies, renaming and removing one across every part. The one place
// that turns a configuration into the rocket that flies.
#include "model/Design.h"
#include "model/InnerParts.h"
#include "model/PodSet.h"
#include "model/RecoveryDevice.h"

#include <string>

namespace loft {

// The configuration named `name` in `d`; null if none (an empty name is "as built": null).
const MotorConfiguration* findConfiguration(const Design& d, const std::string& name);

// The design Design::configuration flies: a copy of `d` in which
//  - every stage and booster set the configuration switches off is removed (with everything in
//    it), so the aft-most remaining stage is the one the simulation's motor (Design::motorRef
//    ...) burns in;
//  - every stage and pod/booster set that holds an entry for the configuration carries that
//    motor: its motorRef, motorSettings and motor replaced, and for a stage its motor_delay,
//    motor_plugged, ignition_event and ignition_delay, for a booster set its motor_delay and
//    motor_plugged; every inner tube with an entry holds that motor as its own (InnerTube::motor:
//    a mount beside the stage's, model/InnerParts.h);
//  - every stage and booster set with a separation entry separates by it (separation_event,
//    separation_delay), every recovery device with a deployment entry deploys by it
//    (deploy_event, deploy_altitude, deploy_delay);
//  - no part holds configuration entries any more and Design::configuration is empty (the copy
//    is "as built"), Design::configurations is kept.
// `d` with no configuration (empty name) is returned as it is. Throws InputError (field
// "configuration") when the name is not one of d.configurations, or when it switches off every
// stage.
Design configuredDesign(const Design& d);

// The motor a stage (or a pod / booster set) carries in configuration `name`: its entry for it,
// else its own as built (for a stage its motor_delay, motor_plugged, ignition_event and
// ignition_delay; for a booster set its motor_delay and motor_plugged). configuredDesign puts
// exactly this motor in place; an empty `name` is as built.
MountMotor carriedMotor(const Stage& s, const std::string& name);
MountMotor carriedMotor(const PodSet& s, const std::string& name);
// The motor an inner tube holds of its own in configuration `name` (InnerTube::motor, or its
// entry for `name`); empty where it holds none.
MountMotor carriedMotor(const InnerTube& t, const std::string& name);

// The separation rule of a stage or booster set, and the deployment of a recovery device, in
// configuration `name`: its entry for it, else its own properties (an empty `name` is as built).
// configuredDesign puts exactly these in place.
SeparationRule separationRule(const Stage& s, const std::string& name);
SeparationRule separationRule(const BoosterSet& s, const std::string& name);
Deployment deploymentOf(const RecoveryDevice& r, const std::string& name);

// Renames configuration `from` to `to` everywhere (the list, every part's entries, every
// simulation that flies it). Returns false (and changes nothing) if `from` does not exist or `to`
// is empty or already taken.
bool renameConfiguration(Design& d, const std::string& from, const std::string& to);

// Renames stage or booster set `s` of `d` to `name`, and in every configuration that switches it
// off (by name).
void renameStage(Design& d, Component& s, const std::string& name);

// Removes configuration `name` and every part's entry for it; simulations that flew it fly the
// design as built. Returns false if there is none of that name.
bool removeConfiguration(Design& d, const std::string& name);

} // namespace loft
