// The stability of each stack of a two-stage rocket (core/sim/StackStability.h): the full stack
// carries both motors loaded, the stack above the separation is the sustainer alone with its own
// motor. References: the masses by hand (dry parts + the motors' loaded masses), and the upper
// stack against a one-stage rocket built of the sustainer's parts only.
#include "NearCompare.h"
#include "TestRockets.h"
#include "model/Assembly.h"
#include "sim/MotorSetup.h"
#include "sim/StackStability.h"

#include <QtTest>

using namespace loft;


class TestStackStability : public QObject {
    Q_OBJECT
private slots:
    void eachStackCarriesItsOwnStagesAndMotors()
    {
        const Motor sustainerMotor = test::constantThrustMotor(200, 1.5, 0.1, 0.25);
        const Motor boosterMotor = test::constantThrustMotor(300, 1.5, 0.15, 0.4);
        Design sustainerOnly = test::simpleRocket(false);
        sustainerOnly.rocket->child(0)->setName("Sustainer");
        Design two = test::simpleRocket(false);
        two.rocket->child(0)->setName("Sustainer");
        two.rocket->addChild(test::boosterStage());

        const auto stacks = stackStability(*two.rocket, &boosterMotor, {&sustainerMotor}, 0.3, 0);
        QCOMPARE(stacks.size(), size_t(2));
        QCOMPARE(stacks[0].name, std::string("Sustainer + Booster"));
        QCOMPARE(stacks[1].name, std::string("Sustainer"));
        QCOMPARE(stacks[0].stageCount, size_t(2));
        QCOMPARE(stacks[1].stageCount, size_t(1));
        QVERIFY2(stacks[0].error.empty(), stacks[0].error.c_str());
        QVERIFY2(stacks[1].error.empty(), stacks[1].error.c_str());

        // On the pad: every dry part and both motors loaded.
        const double dryAll = dryMass(*two.rocket).mass_kg, drySustainer = dryMass(*sustainerOnly.rocket).mass_kg;
        LOFT_COMPARE_REL(stacks[0].report.mass_kg, dryAll + 0.25 + 0.4, 1e-12);
        // Above the separation: the sustainer's parts and its own motor only.
        LOFT_COMPARE_REL(stacks[1].report.mass_kg, drySustainer + 0.25, 1e-12);

        // The upper stack is the one-stage rocket of the sustainer's parts with that motor.
        const MotorMountInfo mount = findDesignMotorMount(*sustainerOnly.rocket);
        const MassProperties motor = motorMassAboutNose(sustainerMotor, motorForeX(mount, sustainerMotor), 0);
        const StabilityReport alone = computeStability(*sustainerOnly.rocket, &motor, 0.3, 0);
        LOFT_COMPARE_REL(stacks[1].report.cg_m, alone.cg_m, 1e-12);
        LOFT_COMPARE_REL(stacks[1].report.cp_m, alone.cp_m, 1e-12);
        LOFT_COMPARE_REL(stacks[1].report.margin_cal, alone.margin_cal, 1e-12);
        // The booster's fins pull the full stack's CP aft of the sustainer's.
        QVERIFY(stacks[0].report.cp_m > stacks[1].report.cp_m + 0.1);
    }

    void aMotorWithoutMountIsReportedNotGuessed()
    {
        const Motor m = test::constantThrustMotor(200, 1.5, 0.1, 0.25);
        Design d = test::simpleRocket(false);
        d.rocket->addChild(std::make_unique<Stage>());  // an empty aft stage: no tube for its motor
        const auto stacks = stackStability(*d.rocket, &m, {}, 0.3, 0);
        QCOMPARE(stacks.size(), size_t(2));
        QVERIFY(!stacks[0].error.empty());
        QVERIFY2(stacks[1].error.empty(), stacks[1].error.c_str());
        QVERIFY(!stacks[1].hasMotor);
    }
};

QTEST_GUILESS_MAIN(TestStackStability)
#include "test_stack_stability.moc"
