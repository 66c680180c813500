// Named motor configurations in the model (model/MotorConfigurations.h): the rocket a
// configuration flies (stages switched off removed, each mount's entry in place, everything else
// as built), renaming and removing a configuration across mounts and simulations, and the errors.
// References: the rules of model/MotorConfiguration.h, checked on a hand-built three-stage
// rocket with a booster set whose every field is known.
#include "ExpectInputError.h"
#include "model/BodyTube.h"
#include "model/Design.h"
#include "model/MotorConfigurations.h"
#include "model/PodSet.h"
#include "model/RecoveryDevice.h"
#include "model/Simulations.h"

#include <QtTest>

using namespace loft;
using loft::test::expectInputError;

namespace {

Stage& addStage(Rocket& r, const std::string& name)
{
    auto s = std::make_unique<Stage>();
    s->setName(name);
    auto tube = std::make_unique<BodyTube>();
    s->addChild(std::move(tube));
    return static_cast<Stage&>(r.addChild(std::move(s)));
}

// Sustainer, Middle, Booster (fore to aft); a booster set on the Booster stage's tube.
Design threeStages()
{
    Design d;
    Rocket& r = *d.rocket;
    while (!r.children().empty())
        r.takeChild(0);
    Stage& sustainer = addStage(r, "Sustainer");
    sustainer.motorRef = "Estes:C6";
    addStage(r, "Middle").motorRef = "Estes:B6";
    Stage& booster = addStage(r, "Booster");
    auto set = std::make_unique<BoosterSet>();
    set->setName("Strap-ons");
    set->motorRef = "Estes:A8";
    booster.children().front()->addChild(std::move(set));  // on the stage's body tube
    auto chute = std::make_unique<Parachute>();
    chute->setName("Main");
    sustainer.children().front()->addChild(std::move(chute));  // at apogee, as built
    d.motorRef = "Estes:D12";
    return d;
}

const Stage& stageNamed(const Design& d, const std::string& name)
{
    for (const auto& c : d.rocket->children())
        if (c->name() == name)
            return static_cast<const Stage&>(*c);
    throw std::runtime_error("no stage " + name);
}

RecoveryDevice& mainChute(Design& d)
{
    return static_cast<RecoveryDevice&>(*d.rocket->child(0)->child(0)->child(0));
}

BoosterSet& strapOns(Design& d)
{
    return static_cast<BoosterSet&>(*d.rocket->child(2)->child(0)->child(0));
}

const PodSet* setNamed(const Design& d, const std::string& name)
{
    const PodSet* found = nullptr;
    d.rocket->visit([&](const Component& c) {
        if (isInstanceSet(c.type()) && c.name() == name)
            found = &static_cast<const PodSet&>(c);
    });
    return found;
}

} // namespace

class TestMotorConfigurations : public QObject {
    Q_OBJECT
private slots:
    void asBuiltIsTheDesignItself()
    {
        const Design d = threeStages();
        const Design flown = configuredDesign(d);
        QCOMPARE(flown.rocket->children().size(), size_t(3));
        QCOMPARE(stageNamed(flown, "Sustainer").motorRef, std::string("Estes:C6"));
        QCOMPARE(flown.motorRef, std::string("Estes:D12"));
    }

    void entriesReplaceTheMountsMotorsAndNothingElse()
    {
        Design d = threeStages();
        d.configurations.push_back({"Big", {}});
        MountMotor m;
        m.motorRef = "AeroTech:F20";
        m.ejectionDelay_s = 7;
        m.plugged = true;
        m.ignitionEvent = IgnitionEvent::LowerBurnout;
        m.ignitionDelay_s = 0.5;
        const_cast<Stage&>(stageNamed(d, "Sustainer")).configurationMotors["Big"] = m;
        MountMotor strap;  // empty: the set flies without its motor in "Big"
        const_cast<PodSet*>(setNamed(d, "Strap-ons"))->configurationMotors["Big"] = strap;
        d.configuration = "Big";

        const Design flown = configuredDesign(d);
        const Stage& s = stageNamed(flown, "Sustainer");
        QCOMPARE(s.motorRef, std::string("AeroTech:F20"));
        QCOMPARE(s.prop(Stage::MotorDelayP), 7.0);
        QCOMPARE(s.prop(Stage::MotorPluggedP), 1.0);
        QCOMPARE(s.ignitionEvent(), IgnitionEvent::LowerBurnout);
        QCOMPARE(s.ignitionDelay_s(), 0.5);
        QCOMPARE(stageNamed(flown, "Middle").motorRef, std::string("Estes:B6"));  // no entry: as built
        QVERIFY(!setNamed(flown, "Strap-ons")->hasMotor());
        QCOMPARE(flown.motorRef, std::string("Estes:D12"));  // the simulation's, aft-most stage
        // The flown copy is "as built" and holds no entries; the original is untouched.
        QVERIFY(flown.configuration.empty());
        QVERIFY(s.configurationMotors.empty());
        QCOMPARE(stageNamed(d, "Sustainer").motorRef, std::string("Estes:C6"));
    }

    void switchedOffStagesAreRemoved()
    {
        Design d = threeStages();
        d.configurations.push_back({"Upper two", {"Booster"}});
        d.configuration = "Upper two";
        const Design flown = configuredDesign(d);
        QCOMPARE(flown.rocket->children().size(), size_t(2));
        QCOMPARE(flown.rocket->children().back()->name(), std::string("Middle"));
        QVERIFY(!setNamed(flown, "Strap-ons"));  // it went with its stage
        // The simulation's motor now burns in the Middle stage, the aft-most that flies.
        QCOMPARE(flown.motorRef, std::string("Estes:D12"));
    }

    void rulesReplaceThePartsOwn()
    {
        // "Late": the Middle stage separates at its burnout + 0.3 s, the strap-ons never, the
        // main opens at 120 m; the Booster stage has no entry and keeps its own rule.
        Design d = threeStages();
        d.configurations.push_back({"Late", {}});
        const_cast<Stage&>(stageNamed(d, "Middle")).configurationSeparations["Late"] = {SeparationEvent::Burnout, 0.3};
        strapOns(d).configurationSeparations["Late"] = {SeparationEvent::Never, 0};
        mainChute(d).configurationDeployments["Late"] = {DeployEvent::Altitude, 120, 0};
        QCOMPARE(separationRule(stageNamed(d, "Middle"), "Late").delay_s, 0.3);
        QCOMPARE(separationRule(stageNamed(d, "Middle"), "").event, SeparationEvent::Ejection);
        QCOMPARE(deploymentOf(mainChute(d), "Other").event, DeployEvent::Apogee);
        d.configuration = "Late";
        Design flown = configuredDesign(d);
        const Stage& middle = stageNamed(flown, "Middle");
        QCOMPARE(middle.separationEvent(), SeparationEvent::Burnout);
        QCOMPARE(middle.separationDelay_s(), 0.3);
        QCOMPARE(stageNamed(flown, "Booster").separationEvent(), SeparationEvent::Ejection);
        QCOMPARE(static_cast<SeparationEvent>(strapOns(flown).separationEvent()), SeparationEvent::Never);
        QCOMPARE(mainChute(flown).deployEvent(), DeployEvent::Altitude);
        QCOMPARE(mainChute(flown).deployAltitude_m(), 120.0);
        // The flown copy holds no entries; the original keeps its own rules.
        QVERIFY(middle.configurationSeparations.empty() && mainChute(flown).configurationDeployments.empty());
        QCOMPARE(mainChute(d).deployEvent(), DeployEvent::Apogee);
    }

    void switchedOffBoosterSetIsRemoved()
    {
        Design d = threeStages();
        d.configurations.push_back({"No strap-ons", {"Strap-ons"}});
        d.configuration = "No strap-ons";
        const Design flown = configuredDesign(d);
        QCOMPARE(flown.rocket->children().size(), size_t(3));  // every stage flies
        QVERIFY(!setNamed(flown, "Strap-ons"));
        QVERIFY(setNamed(d, "Strap-ons"));
        // Renamed, it stays switched off.
        renameStage(d, strapOns(d), "Side boosters");
        QCOMPARE(d.configurations[0].inactiveStages, std::vector<std::string>{"Side boosters"});
        QVERIFY(!setNamed(configuredDesign(d), "Side boosters"));
    }

    void errorsNameTheConfiguration()
    {
        Design d = threeStages();
        d.configuration = "Missing";
        InputError e = expectInputError([&] { configuredDesign(d); });
        QCOMPARE(e.where().field, std::string("configuration"));
        QVERIFY(e.message().find("Missing") != std::string::npos);
        d.configurations.push_back({"None", {"Sustainer", "Middle", "Booster"}});
        d.configuration = "None";
        e = expectInputError([&] { configuredDesign(d); });
        QCOMPARE(e.where().field, std::string("configuration"));
        QVERIFY(e.message().find("every stage") != std::string::npos);
    }

    void renameAndRemoveReachEveryMountAndSimulation()
    {
        Design d = threeStages();
        d.configurations.push_back({"A", {}});
        d.configurations.push_back({"B", {}});
        MountMotor m;
        m.motorRef = "Estes:C6";
        const_cast<Stage&>(stageNamed(d, "Middle")).configurationMotors["A"] = m;
        const_cast<PodSet*>(setNamed(d, "Strap-ons"))->configurationMotors["A"] = m;
        const_cast<Stage&>(stageNamed(d, "Middle")).configurationSeparations["A"] = {SeparationEvent::Never, 0};
        strapOns(d).configurationSeparations["A"] = {SeparationEvent::Launch, 1};
        mainChute(d).configurationDeployments["A"] = {DeployEvent::Launch, 200, 2};
        d.configuration = "A";
        storeActiveSimulation(d);
        d.simulations.push_back(captureSimulation(d, "Second"));

        QVERIFY(!renameConfiguration(d, "A", "B"));  // taken
        QVERIFY(!renameConfiguration(d, "A", ""));
        QVERIFY(!renameConfiguration(d, "Z", "Y"));
        QVERIFY(renameConfiguration(d, "A", "Alpha"));
        QCOMPARE(d.configuration, std::string("Alpha"));
        QCOMPARE(d.simulations[1].configuration, std::string("Alpha"));
        QCOMPARE(stageNamed(d, "Middle").configurationMotors.count("Alpha"), size_t(1));
        QCOMPARE(setNamed(d, "Strap-ons")->configurationMotors.count("Alpha"), size_t(1));
        QCOMPARE(stageNamed(d, "Middle").configurationSeparations.count("Alpha"), size_t(1));
        QCOMPARE(strapOns(d).configurationSeparations.count("Alpha"), size_t(1));
        QCOMPARE(mainChute(d).configurationDeployments.count("Alpha"), size_t(1));
        QCOMPARE(mainChute(d).configurationDeployments.count("A"), size_t(0));

        QVERIFY(removeConfiguration(d, "Alpha"));
        QVERIFY(!removeConfiguration(d, "Alpha"));
        QCOMPARE(d.configurations.size(), size_t(1));
        QVERIFY(d.configuration.empty());
        QVERIFY(d.simulations[1].configuration.empty());
        QVERIFY(stageNamed(d, "Middle").configurationMotors.empty());
        QVERIFY(setNamed(d, "Strap-ons")->configurationMotors.empty());
        QVERIFY(stageNamed(d, "Middle").configurationSeparations.empty());
        QVERIFY(strapOns(d).configurationSeparations.empty());
        QVERIFY(mainChute(d).configurationDeployments.empty());
    }

    void renamingAStageKeepsItSwitchedOff()
    {
        Design d = threeStages();
        d.configurations.push_back({"Upper two", {"Booster"}});
        renameStage(d, const_cast<Stage&>(stageNamed(d, "Booster")), "First stage");
        QCOMPARE(d.configurations[0].inactiveStages, std::vector<std::string>{"First stage"});
        d.configuration = "Upper two";
        QCOMPARE(configuredDesign(d).rocket->children().size(), size_t(2));
    }

    void simulationsCarryTheirConfiguration()
    {
        Design d = threeStages();
        d.configurations.push_back({"Upper two", {"Booster"}});
        storeActiveSimulation(d);
        SimulationCase c = captureSimulation(d, "Upper");
        c.configuration = "Upper two";
        d.simulations.push_back(c);
        QVERIFY(d.configuration.empty());
        activateSimulation(d, 1);
        QCOMPARE(d.configuration, std::string("Upper two"));
        QCOMPARE(configuredDesign(simulationDesign(d, 0)).rocket->children().size(), size_t(3));
        QCOMPARE(configuredDesign(d).rocket->children().size(), size_t(2));
    }
};

QTEST_APPLESS_MAIN(TestMotorConfigurations)
#include "test_motor_configurations.moc"
