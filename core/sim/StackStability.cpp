#include "sim/StackStability.h"

#include "model/Assembly.h"
#include "model/PodSet.h"
#include "sim/MotorSetup.h"
#include "util/InputError.h"

namespace loft {

namespace {

// The loaded motors of the stack's stages, each in its own stage's mount (the aft-most stage of
// the whole rocket holds the design's motor).
MassProperties loadedMotors(const Rocket& stack, size_t allStages, const Motor* designMotor,
                            const std::vector<const Motor*>& stageMotors,
                            const std::vector<DesignReferences::SetMotor>* tubeMotors,
                            const std::vector<DesignReferences::SetMotor>* setMotors, bool* any)
{
    MassProperties mass;
    *any = false;
    for (size_t i = 0; i < stack.childCount(); ++i) {
        const Component& stage = *stack.child(i);
        // The motors of the mounts beside the stage's, each in its own tube, and of its pod and
        // booster sets, one in each instance (the stack starts at stage 0, so its index paths
        // are the whole rocket's).
        visitOwnParts(stage, [&](const Component& c) {
            const bool tube = c.type() == ComponentType::InnerTube;
            const std::vector<DesignReferences::SetMotor>* motors = tube ? tubeMotors
                                                                    : isInstanceSet(c.type()) ? setMotors : nullptr;
            if (!motors)
                return;
            const std::vector<int> path = indexPathOf(c);
            for (const DesignReferences::SetMotor& t : *motors) {
                if (t.path != path)
                    continue;
                const MotorMountInfo mount = tube ? mountInfo(c) : setMotorMount(static_cast<const PodSet&>(c));
                if (!mount.found)
                    throw InputError({"", 0, "motor mount"}, "'" + c.name() + "' has no tube to hold its motor");
                mass += motorMassInMount(t.motor, mount, 0);
                *any = true;
            }
        });
        const bool aftMost = i + 1 == allStages;
        const Motor* m = aftMost ? designMotor : i < stageMotors.size() ? stageMotors[i] : nullptr;
        if (!m)
            continue;
        const MotorMountInfo mount = findMotorMount(stage);
        if (!mount.found)
            throw InputError({"", 0, "motor mount"}, "stage '" + stage.name() + "' has no tube to hold its motor");
        mass += motorMassInMount(*m, mount, 0);
        *any = true;
    }
    return mass;
}

} // namespace

std::vector<StackStability> stackStability(const Rocket& rocket, const Motor* designMotor,
                                           const std::vector<const Motor*>& stageMotors, double mach,
                                           double alpha_rad,
                                           const std::vector<DesignReferences::SetMotor>* tubeMotors,
                                           const std::vector<DesignReferences::SetMotor>* setMotors)
{
    std::vector<StackStability> out;
    const size_t n = rocket.childCount();
    if (n == 0) {
        StackStability s;
        try {
            const MotorMountInfo mount = findDesignMotorMount(rocket);
            if (designMotor && mount.found) {
                s.motorMass = motorMassInMount(*designMotor, mount, 0);
                s.hasMotor = true;
            }
            s.report = computeStability(rocket, s.hasMotor ? &s.motorMass : nullptr, mach, alpha_rad);
        } catch (const InputError& e) {
            s.error = e.message();
        }
        out.push_back(std::move(s));
        return out;
    }
    for (size_t count = n; count >= 1; --count) {
        StackStability s;
        s.stageCount = count;
        for (size_t i = 0; i < count; ++i)
            s.name += (i ? " + " : "") + rocket.child(i)->name();
        try {
            const std::unique_ptr<Rocket> stack = rocketOfStages(rocket, 0, count - 1);
            s.motorMass = loadedMotors(*stack, n, designMotor, stageMotors, tubeMotors, setMotors, &s.hasMotor);
            s.report = computeStability(*stack, s.hasMotor ? &s.motorMass : nullptr, mach, alpha_rad);
        } catch (const InputError& e) {
            s.error = e.message();
        }
        out.push_back(std::move(s));
    }
    return out;
}

} // namespace loft
