#pragma once
// The root of the design tree and its stages. Both may override the total mass, CG and
// inertia of everything below them: flyers weigh and balance the built rocket, and those
// measured numbers should win over the computed ones (RocketPy takes exactly these).
#include "model/Component.h"
#include "model/MotorConfiguration.h"
#include "model/MotorSettings.h"
#include "model/StagingEvents.h"

#include <functional>
#include <map>
#include <memory>

namespace loft {

class Motor;

class AssemblyOverrides : public Component {
public:
    enum Property { OverrideMassP = 0, MassP, OverrideCgP, CgP, OverrideInertiaP, IxxP, IyyP,
                    OverrideCdP, CdP, Count };
    // Applies this component's overrides to the computed properties of its subtree
    // (cg measured from the nose tip).
    MassProperties applyOverrides(MassProperties computed) const;
    MassProperties massProperties() const override { return {}; }
    // Its C_D override (always of everything in it, as OpenRocket's assemblies).
    bool overridesCd() const { return prop(OverrideCdP) != 0.0; }

protected:
    AssemblyOverrides(ComponentType t, const std::vector<PropertySpec>* specs, std::string name);
};


// A stage: its parts, and how it fires and separates. The rocket's stages are its children, fore
// (uppermost, the sustainer) to aft. The motor of the aft-most stage, the first to burn, is the
// design's motor (Design::motorRef, motorSettings, SimulationOptions' motor_delay and
// motor_plugged: what the simulations list switches); every stage above it names its own here
// (motorRef, motorSettings, motor_delay, motor_plugged), flown in that stage's motor mount
// (findMotorMount of the stage). A stage above with no motor flies unpowered. The aft-most
// stage's own motor fields are not used (its ignition is launch). Other inner tubes of a stage
// may hold motors of their own beside the stage's (InnerTube::motor, model/InnerParts.h).
class Stage : public AssemblyOverrides {
public:
    enum Property { SeparationEventP = AssemblyOverrides::Count, SeparationDelayP, IgnitionEventP,
                    IgnitionDelayP, MotorDelayP, MotorPluggedP, Count };
    Stage();
    double length() const override;  // sum of its body components
    bool isBodyComponent() const override { return false; }

    SeparationEvent separationEvent() const
    {
        return static_cast<SeparationEvent>(static_cast<int>(prop(SeparationEventP)));
    }
    double separationDelay_s() const { return prop(SeparationDelayP); }
    IgnitionEvent ignitionEvent() const
    {
        return static_cast<IgnitionEvent>(static_cast<int>(prop(IgnitionEventP)));
    }
    double ignitionDelay_s() const { return prop(IgnitionDelayP); }

    // This stage's motor (stages above the aft-most only): a reference as Design::motorRef
    // (empty: none), the design's numbers for it, and, when a reference cannot name it (an
    // OpenRocket configuration's digest-matched curve, a cluster folded into one motor), the
    // exact curve (not written to .loft files; immutable, shared between copies).
    std::string motorRef;
    MotorSettings motorSettings;
    std::shared_ptr<const Motor> motor;
    // Its motor in each named configuration that gives it one (model/MotorConfiguration.h), by
    // configuration name; a configuration without an entry flies the fields above.
    std::map<std::string, MountMotor> configurationMotors;
    // Its separation rule in each named configuration that gives it another, by configuration
    // name; a configuration without an entry separates it by separation_event / separation_delay.
    std::map<std::string, SeparationRule> configurationSeparations;

protected:
    std::unique_ptr<Component> cloneSelf() const override { return std::make_unique<Stage>(); }
    void copyExtraFrom(const Component& o) override;
};

class Rocket : public AssemblyOverrides {
public:
    using Listener = std::function<void(Component& changed, unsigned flags)>;

    Rocket();
    double length() const override;  // sum of its stages
    // Called by every component of this tree when it changes; forwards to the listener.
    void componentChanged(Component& c, unsigned flags);
    void setListener(Listener l) { listener_ = std::move(l); }
    std::unique_ptr<Rocket> cloneRocket() const;

    // Design-level text fields.
    std::string designer;
    std::string comment;

protected:
    std::unique_ptr<Component> cloneSelf() const override { return std::make_unique<Rocket>(); }
    void copyExtraFrom(const Component& o) override;

private:
    Listener listener_;
};

// The rocket of its stages first..last only (indexes fore to aft): a copy whose positions start
// at stage `first`'s fore end (a body's own frame; from the nose tip when first = 0). What the
// flight flies after each separation and what the stability of each stack is computed on.
std::unique_ptr<Rocket> rocketOfStages(const Rocket& rocket, size_t first, size_t last);

// The stage holding `c` (itself for a stage); null for the rocket, a null `c` or a part outside
// any stage (a detached one).
const Stage* stageOf(const Component* c);
Stage* stageOf(Component* c);

} // namespace loft
