#pragma once
// Static stability of every stack a staged rocket flies as: the full stack on the pad, and the
// stack above each separation (the stages fore of it, once the stage and everything aft of it
// has left). The live stability panel shows them all; `loft-cli stability` the first.
//
// Each stack is the flight's own body (rocketOfStages: the stages, their overrides, the rocket's
// overrides, positions from the nose tip) with the motors of its stages at their loaded mass,
// each in its stage's mount (motorForeX, as the flight places it): the stack at the moment it
// starts flying, before its remaining motors burn. A stage whose motor has no mount is reported
// (`error`), not guessed.
#include "aero/Stability.h"
#include "model/Rocket.h"
#include "motor/Motor.h"
#include "sim/ResolvedDesign.h"

#include <optional>
#include <string>
#include <vector>

namespace loft {

struct StackStability {
    size_t stageCount = 0;     // stages 0 .. stageCount-1 (fore to aft) make this stack
    std::string name;          // "Sustainer + Booster": its stages' names, fore to aft
    bool hasMotor = false;     // at least one loaded motor is part of the stack
    MassProperties motorMass;  // its loaded motors, about the nose tip
    StabilityReport report;    // valid when error is empty
    std::string error;         // why the stack cannot be computed (InputError's message)
};

// One entry per stack, the full stack first, then each upper stack, largest first (so for
// stages S, B1, B2: S+B1+B2, S+B1, S). `designMotor` burns in the aft-most stage (findDesignMotorMount);
// `stageMotors[i]` in stage i (above the aft-most; missing entries: no motor). A rocket without a
// stage gives one entry, the rocket as a whole with the design's motor. Never throws: each
// stack's problem goes to its `error`. `tubeMotors` (resolveTubeMotors of the design; null: none)
// are the own motors of the inner tubes beside each stage's mount (model/InnerParts.h), each
// loaded in its tube, as the flight carries them; `setMotors` (resolveSetMotors; null: none)
// the motors of the stages' pod and booster sets, one in each instance (setMotorMount).
std::vector<StackStability> stackStability(const Rocket& rocket, const Motor* designMotor,
                                           const std::vector<const Motor*>& stageMotors, double mach,
                                           double alpha_rad,
                                           const std::vector<DesignReferences::SetMotor>* tubeMotors = nullptr,
                                           const std::vector<DesignReferences::SetMotor>* setMotors = nullptr);

} // namespace loft
