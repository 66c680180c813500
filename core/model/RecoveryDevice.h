#pragma once
// Parachutes and streamers. Each deploys at one event: apogee (+ delay), a given altitude above
// ground on the way down (the main of a dual deployment), motor ejection (burnout + the motor's
// delay), a separation, or launch (+ delay). Packed, each is a cylinder of packed length and radius for mass and inertia.
#include "model/Component.h"

#include <map>
#include <string>

namespace loft {

// Separation: when the device's own stage separates from the stage above; LowerSeparation: when
// the stage below separates from the device's stage (each + delay). Launch: at the flight's time
// 0 + delay (OpenRocket's "launch"), in a separated part too: its clock is the flight's. Never:
// it stays packed for the whole flight (OpenRocket's "never"; a device whose ejection charge is
// plugged), its packed mass aboard. The numbers are stored in files: a new event goes at the end.
enum class DeployEvent { Apogee = 0, Altitude, Ejection, Separation, LowerSeparation, Launch, Never };

// How a recovery device deploys in one named configuration (RecoveryDevice::
// configurationDeployments, model/MotorConfiguration.h): overrides its own deploy_event,
// deploy_altitude and deploy_delay.
struct Deployment {
    DeployEvent event = DeployEvent::Apogee;
    double altitude_m = 200;
    double delay_s = 0;
    bool operator==(const Deployment& o) const
    {
        return event == o.event && altitude_m == o.altitude_m && delay_s == o.delay_s;
    }
    bool operator!=(const Deployment& o) const { return !(*this == o); }
};

class RecoveryDevice : public Component {
public:
    enum Property { Cd = CommonCount, DeployEventP, DeployDelay, DeployAltitude, PackedLength,
                    PackedRadius, FirstOwn };
    double cd() const { return prop(Cd); }
    DeployEvent deployEvent() const
    {
        return static_cast<DeployEvent>(static_cast<int>(prop(DeployEventP)));
    }
    double deployDelay_s() const { return prop(DeployDelay); }
    double deployAltitude_m() const { return prop(DeployAltitude); }
    double length() const override { return prop(PackedLength); }
    // Area the drag coefficient refers to, m^2.
    virtual double referenceArea() const = 0;
    MassProperties computedMass() const override;
    // Mass of the deployed material (canopy/strip and lines), kg.
    virtual double materialMass() const = 0;
    // Its deployment in each named configuration that gives it another (by configuration name;
    // model/MotorConfigurations.h deploymentOf); a configuration without an entry deploys it by
    // the properties above.
    std::map<std::string, Deployment> configurationDeployments;

protected:
    using Component::Component;
    void copyExtraFrom(const Component& o) override
    {
        configurationDeployments = static_cast<const RecoveryDevice&>(o).configurationDeployments;
    }
};

std::vector<PropertySpec> recoverySpecs(double cd, double surfaceDensity, std::vector<PropertySpec> own);

class Parachute : public RecoveryDevice {
public:
    enum Property { Diameter = FirstOwn, LineCount, LineLength, LineDensity };
    Parachute();
    double diameter() const { return prop(Diameter); }
    double referenceArea() const override;
    double materialMass() const override;

protected:
    std::unique_ptr<Component> cloneSelf() const override { return std::make_unique<Parachute>(); }
};

class Streamer : public RecoveryDevice {
public:
    enum Property { StripLength = FirstOwn, StripWidth };
    Streamer();
    double referenceArea() const override { return prop(StripLength) * prop(StripWidth); }
    double materialMass() const override { return referenceArea() * prop(DensityP); }

protected:
    std::unique_ptr<Component> cloneSelf() const override { return std::make_unique<Streamer>(); }
};

} // namespace loft
