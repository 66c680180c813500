#pragma once
// Small designs built in code for tests (so a test does not depend on an example file).
#include "model/BodyTube.h"
#include "model/Design.h"
#include "model/FinSet.h"
#include "model/InnerParts.h"
#include "model/NoseCone.h"
#include "model/RecoveryDevice.h"
#include "motor/Motor.h"

#include <memory>

namespace loft::test {

// A 54 mm rocket: 0.3 m ogive nose, 1.0 m body tube with a motor-mount inner tube, three
// trapezoidal fins, optionally a parachute deployed at apogee.
inline Design simpleRocket(bool withParachute = true, double chuteDiameter_m = 0.9)
{
    Design d;
    Component& stage = *d.rocket->child(0);
    auto nose = std::make_unique<NoseCone>();
    nose->setProperty(NoseCone::Length, 0.3);
    nose->setProperty(NoseCone::BaseRadius, 0.027);
    nose->setProperty(NoseCone::ShoulderRadius, 0.026);
    stage.addChild(std::move(nose));
    auto tube = std::make_unique<BodyTube>();
    tube->setProperty(BodyTube::Length, 1.0);
    tube->setProperty(BodyTube::OuterRadius, 0.027);
    tube->setProperty(BodyTube::Thickness, 0.0015);
    Component& body = stage.addChild(std::move(tube));
    auto fins = std::make_unique<TrapezoidalFinSet>();
    fins->setProperty(TrapezoidalFinSet::RootChord, 0.15);
    fins->setProperty(TrapezoidalFinSet::TipChord, 0.06);
    fins->setProperty(TrapezoidalFinSet::Span, 0.08);
    fins->setProperty(TrapezoidalFinSet::Sweep, 0.08);
    fins->setProperty(TrapezoidalFinSet::Thickness, 0.004);
    fins->setProperty(Component::DensityP, 630);
    body.addChild(std::move(fins));
    auto mmt = std::make_unique<InnerTube>();
    mmt->setProperty(InnerTube::Length, 0.35);
    mmt->setProperty(InnerTube::OuterRadius, 0.0155);
    mmt->setProperty(InnerTube::Thickness, 0.001);
    mmt->setProperty(InnerTube::MotorMount, 1);
    body.addChild(std::move(mmt));
    if (withParachute) {
        auto chute = std::make_unique<Parachute>();
        chute->setProperty(Parachute::Diameter, chuteDiameter_m);
        chute->setProperty(Parachute::Cd, 0.8);
        chute->setProperty(Component::AxialOffset, 0.1);
        body.addChild(std::move(chute));
    }
    return d;
}

// A booster stage named "Booster": one 0.5 m, 54 mm tube (its own motor mount) with three fins.
inline std::unique_ptr<Stage> boosterStage()
{
    auto stage = std::make_unique<Stage>();
    stage->setName("Booster");
    auto tube = std::make_unique<BodyTube>();
    tube->setProperty(BodyTube::Length, 0.5);
    tube->setProperty(BodyTube::OuterRadius, 0.027);
    tube->setProperty(BodyTube::Thickness, 0.0015);
    tube->setProperty(BodyTube::MotorMount, 1);
    auto fins = std::make_unique<TrapezoidalFinSet>();
    fins->setProperty(TrapezoidalFinSet::RootChord, 0.12);
    fins->setProperty(TrapezoidalFinSet::TipChord, 0.05);
    fins->setProperty(TrapezoidalFinSet::Span, 0.07);
    fins->setProperty(TrapezoidalFinSet::Thickness, 0.004);
    tube->addChild(std::move(fins));
    stage->addChild(std::move(tube));
    return stage;
}

// A motor of constant thrust `thrust_n` for `burn_s`, 38 mm x 0.3 m, with the given masses.
inline Motor constantThrustMotor(double thrust_n, double burn_s, double propellant_kg, double total_kg)
{
    Motor m;
    m.manufacturer = "Test";
    m.designation = "CONST";
    m.diameter_m = 0.029;
    m.length_m = 0.3;
    m.propellantMass_kg = propellant_kg;
    m.totalMass_kg = total_kg;
    m.time_s = {0.0, burn_s};
    m.thrust_n = {thrust_n, thrust_n};
    m.sourceFile = "constant-thrust-test";
    m.finalize();
    return m;
}

} // namespace loft::test
