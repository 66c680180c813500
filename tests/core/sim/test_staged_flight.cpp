// A two-stage rocket whose stages are identical tubes, drag-free under uniform gravity: the
// sustainer's burnout speed is the sum of the two stages' rocket-equation gains (Tsiolkovsky
// with gravity, stage by stage), and the separated booster coasts ballistically to its own top.
// Also the staging plan's times from the stages' rules.
#include "NearCompare.h"
#include "TestRockets.h"
#include "model/PodSet.h"
#include "sim/FlightSimulator.h"
#include "sim/StagingPlan.h"

#include <QtTest>

#include <cmath>

using namespace loft;

namespace {

constexpr double kG = 9.80665;

// A stage of one 0.5 m tube (its own motor mount).
std::unique_ptr<Stage> tubeStage(const std::string& name)
{
    auto stage = std::make_unique<Stage>();
    stage->setName(name);
    auto tube = std::make_unique<BodyTube>();
    tube->setProperty(BodyTube::Length, 0.5);
    tube->setProperty(BodyTube::OuterRadius, 0.027);
    tube->setProperty(BodyTube::Thickness, 0.0015);
    tube->setProperty(BodyTube::MotorMount, 1);
    stage->addChild(std::move(tube));
    return stage;
}

// Every body of the flight drag-free under uniform gravity (the set-ups a separation leads to as
// well; a design's constant C_D must be positive, so it is set on the set-ups).
void uniformGravity(FlightSetup& s)
{
    s.uniformGravity_mps2 = kG;
    s.dragModel = SimulationOptions::DragConstant;
    s.constantCd = 0;
    if (!s.nextSeparation)
        return;
    auto sep = std::make_shared<StageSeparation>(*s.nextSeparation);
    auto upper = std::make_shared<FlightSetup>(*sep->upper);
    auto separated = std::make_shared<FlightSetup>(*sep->separated);
    uniformGravity(*upper);
    uniformGravity(*separated);
    sep->upper = upper;
    sep->separated = separated;
    s.nextSeparation = sep;
}

// The flight set-up of `d` with `motor` as the design's (plugged), tight tolerance, 1 m rail, no
// lift, every body drag-free under uniform gravity.
FlightSetup dragFreeSetup(Design& d, const Motor& motor)
{
    d.options.props.set(SimulationOptions::MotorPlugged, 1);
    d.options.props.set(SimulationOptions::Rtol, 1e-11);
    d.conditions.props.set(LaunchConditions::RailLength, 1.0);
    FlightPerturbation noLift;
    noLift.cnaScale = 0;
    FlightSetup s = makeFlightSetup(resolveDesign(d, &motor), noLift);
    uniformGravity(s);
    return s;
}

const FlightEvent* findEvent(const FlightResult& r, const std::string& type, int nth = 0)
{
    for (const auto& e : r.events)
        if (e.type == type && nth-- == 0)
            return &e;
    return nullptr;
}


// A booster set of `instances` 0.35 m tubes (each its own motor mount) on `tube`, burning `motor`
// and separating at its burnout.
BoosterSet& addBoosters(Component& tube, const std::string& name, const Motor& motor, int instances)
{
    auto set = std::make_unique<BoosterSet>();
    set->setName(name);
    set->mutableProps().set(PodSet::InstanceCountP, instances);
    set->mutableProps().set(BoosterSet::SeparationEventP, static_cast<int>(SeparationEvent::Burnout));
    set->mutableProps().set(BoosterSet::MotorPluggedP, 1);
    set->motor = std::make_shared<const Motor>(motor);
    auto& boosters = static_cast<BoosterSet&>(tube.addChild(std::move(set)));
    auto t = std::make_unique<BodyTube>();
    t->setProperty(BodyTube::Length, 0.35);
    t->setProperty(BodyTube::OuterRadius, 0.02);
    t->setProperty(BodyTube::Thickness, 0.001);
    t->setProperty(BodyTube::MotorMount, 1);
    boosters.addChild(std::move(t));
    return boosters;
}

// One powered phase of duration t with constant mass flow md and exhaust speed ve from speed v
// and height z at mass m0 (drag-free, uniform gravity): Tsiolkovsky's
//   v' = v + ve ln(m0 / m1) - g t,  m1 = m0 - md t,
// and its integral z' = z + v t - g t^2 / 2 + ve (t ln m0 - (m0 (ln m0 - 1) - m1 (ln m1 - 1)) / md).
struct Phase {
    double v, z;
};
Phase powered(Phase p, double m0, double md, double ve, double t)
{
    const double m1 = m0 - md * t;
    return {p.v + ve * std::log(m0 / m1) - kG * t,
            p.z + p.v * t - 0.5 * kG * t * t
                + ve * (t * std::log(m0) - (m0 * (std::log(m0) - 1) - m1 * (std::log(m1) - 1)) / md)};
}

// The height a body reaches coasting from p (drag-free, uniform gravity).
double coastTop(Phase p)
{
    return p.z + p.v * p.v / (2 * kG);
}

// The flight's last burnout is its `n`th (0-based), at time t with speed v.
void lastBurnoutIs(const FlightResult& r, int n, double t, double v)
{
    const FlightEvent* last = findEvent(r, "burnout", n);
    QVERIFY(last && !findEvent(r, "burnout", n + 1));
    LOFT_COMPARE_REL(last->time_s, t, 1e-9);
    LOFT_COMPARE_REL(last->velocity_mps, v, 1e-6);
}

const FlightResult* branchNamed(const FlightResult& r, const std::string& name)
{
    for (const FlightResult& b : r.branches)
        if (b.branchName == name)
            return &b;
    return nullptr;
}
} // namespace

class TestStagedFlight : public QObject {
    Q_OBJECT
private slots:
    // A sustainer with two parallel boosters, drag-free under uniform gravity: all three constant-
    // thrust motors (same thrust T and mass flow mdot) light at launch; the boosters' burn tb, the
    // sustainer's 2 tb; the boosters separate at their burnout. Rocket equation per phase:
    //   v1 = ve ln(m01 / (m01 - 3 mp)) - g tb            (three motors, mass flow 3 mdot)
    //   v2 = v1 + ve ln(m02 / (m02 - mp)) - g tb          (the sustainer alone after separation)
    // and each booster (one instance is its branch) coasts from (z1, v1) to z1 + v1^2 / 2g.
    void parallelBoostersSeparateAndFlyTheirOwnBranch()
    {
        const double T = 300, tb = 1.0, mp = 0.1, mMotor = 0.25;
        const Motor booster = test::constantThrustMotor(T, tb, mp, mMotor);
        const Motor sustainer = test::constantThrustMotor(T, 2 * tb, 2 * mp, mMotor + mp);
        Design d;
        d.rocket->takeChild(0);
        Component& st = d.rocket->addChild(tubeStage("Sustainer"));
        auto set = std::make_unique<BoosterSet>();
        set->setName("Boosters");
        set->mutableProps().set(BoosterSet::SeparationEventP, static_cast<int>(SeparationEvent::Burnout));
        set->mutableProps().set(BoosterSet::MotorPluggedP, 1);
        set->motor = std::make_shared<const Motor>(booster);
        auto& boosters = static_cast<BoosterSet&>(st.child(0)->addChild(std::move(set)));
        auto tube = std::make_unique<BodyTube>();
        tube->setProperty(BodyTube::Length, 0.35);
        tube->setProperty(BodyTube::OuterRadius, 0.02);
        tube->setProperty(BodyTube::Thickness, 0.001);
        tube->setProperty(BodyTube::MotorMount, 1);
        boosters.addChild(std::move(tube));
        FlightSetup s = dragFreeSetup(d, sustainer);
        QCOMPARE(s.motors.size(), size_t(2));  // the sustainer's and the boosters', one copy per instance
        QCOMPARE(s.motors.back().copies(), 2);
        QCOMPARE(s.thrustMoment(0.5 * tb).y_m, 0.0);  // two like boosters opposite: no moment
        QCOMPARE(s.thrustMoment(0.5 * tb).z_m, 0.0);
        QVERIFY(s.nextSeparation);
        QCOMPARE(s.nextSeparation->stage, std::string("Boosters"));
        QCOMPARE(s.nextSeparation->time_s, tb);
        const FlightSetup& upper = *s.nextSeparation->upper;
        const FlightSetup& one = *s.nextSeparation->separated;
        QCOMPARE(upper.motors.size(), size_t(1));
        QCOMPARE(one.motors.size(), size_t(1));
        QCOMPARE(one.branchName, std::string("Boosters"));
        // Mass is conserved: the stack plus both instances (the branch flies one of them).
        LOFT_COMPARE_REL(upper.massAt(tb).mass_kg + 2 * one.massAt(tb).mass_kg, s.massAt(tb).mass_kg, 1e-12);
        LOFT_COMPARE_REL(s.thrust(0.5 * tb), 3 * T, 1e-12);

        const FlightResult r = simulateFlight(s);
        QVERIFY2(r.ok(), r.failureMessage.c_str());
        QCOMPARE(r.branches.size(), size_t(1));
        QCOMPARE(r.branches[0].branchName, std::string("Boosters"));
        const double mdot = mp / tb, ve = T / mdot;
        const double m01 = s.massAt(0).mass_kg, m02 = upper.massAt(tb).mass_kg, M = 3 * mp, md = 3 * mdot;
        const double v1 = ve * std::log(m01 / (m01 - M)) - kG * tb;
        const double v2 = v1 + ve * std::log(m02 / (m02 - mp)) - kG * tb;
        const double z1 = ve * (tb * std::log(m01) + ((m01 - M) * std::log(m01 - M) - (m01 - M)
                                                      - m01 * std::log(m01) + m01) / md)
                          - 0.5 * kG * tb * tb;
        const FlightEvent* sep = findEvent(r, "separation");
        QVERIFY(sep);
        QCOMPARE(sep->name, std::string("Boosters"));
        LOFT_COMPARE_REL(sep->velocity_mps, v1, 1e-6);
        const FlightEvent* last = findEvent(r, "burnout", 1);  // the boosters' (one for the set), then the sustainer's
        QVERIFY(last && !findEvent(r, "burnout", 2));
        LOFT_COMPARE_REL(last->time_s, 2 * tb, 1e-9);
        LOFT_COMPARE_REL(last->velocity_mps, v2, 1e-6);
        LOFT_COMPARE_REL(r.branches[0].apogee_m, z1 + v1 * v1 / (2 * kG), 1e-6);
    }

    void burnoutVelocityIsTheSumOfTheStages()
    {
        const double T = 300, tb = 1.5, mp = 0.12, mMotor = 0.3;
        const Motor motor = test::constantThrustMotor(T, tb, mp, mMotor);
        Design d;
        d.rocket->takeChild(0);
        d.rocket->addChild(tubeStage("Sustainer"));
        Component& booster = d.rocket->addChild(tubeStage("Booster"));
        auto& sustainer = static_cast<Stage&>(*d.rocket->child(0));
        sustainer.motor = std::make_shared<const Motor>(motor);
        sustainer.mutableProps().set(Stage::IgnitionEventP, static_cast<int>(IgnitionEvent::LowerBurnout));
        sustainer.mutableProps().set(Stage::MotorPluggedP, 1);
        booster.mutableProps().set(Stage::SeparationEventP, static_cast<int>(SeparationEvent::Burnout));
        FlightSetup s = dragFreeSetup(d, motor);
        QVERIFY(s.nextSeparation);
        const FlightSetup& upper = *s.nextSeparation->upper;
        const FlightSetup& dropped = *s.nextSeparation->separated;
        QCOMPARE(s.nextSeparation->time_s, tb);
        // Mass is conserved at the separation (both motors, the booster's spent).
        LOFT_COMPARE_REL(upper.massAt(tb).mass_kg + dropped.massAt(tb).mass_kg, s.massAt(tb).mass_kg, 1e-12);

        const FlightResult r = simulateFlight(s);
        QVERIFY2(r.ok(), r.failureMessage.c_str());
        QCOMPARE(r.branches.size(), size_t(1));
        QCOMPARE(r.branchName, std::string("Sustainer"));
        QCOMPARE(r.branches[0].branchName, std::string("Booster"));

        // Stage by stage, constant mass flow mdot = mp / tb and exhaust speed ve = T / mdot:
        //   dv_k = ve ln(m0_k / (m0_k - mp)) - g tb
        const double mdot = mp / tb, ve = T / mdot;
        const double m01 = s.massAt(0).mass_kg, m02 = upper.massAt(tb).mass_kg;
        const double v1 = ve * std::log(m01 / (m01 - mp)) - kG * tb;
        const double v2 = v1 + ve * std::log(m02 / (m02 - mp)) - kG * tb;
        const double z1 = ve * (tb * std::log(m01) + ((m01 - mp) * std::log(m01 - mp) - (m01 - mp)
                                                      - m01 * std::log(m01) + m01) / mdot)
                          - 0.5 * kG * tb * tb;
        const FlightEvent* sep = findEvent(r, "separation");
        const FlightEvent* ign = findEvent(r, "ignition");
        const FlightEvent* bo2 = findEvent(r, "burnout", 1);
        QVERIFY(sep && ign && bo2);
        QCOMPARE(sep->name, std::string("Booster"));
        QCOMPARE(ign->name, std::string("Sustainer"));
        LOFT_COMPARE_REL(sep->velocity_mps, v1, 1e-6);
        LOFT_COMPARE_REL(bo2->time_s, 2 * tb, 1e-9);
        LOFT_COMPARE_REL(bo2->velocity_mps, v2, 1e-6);
        // The booster coasts from (z1, v1) to z1 + v1^2 / 2g.
        LOFT_COMPARE_REL(r.branches[0].apogee_m, z1 + v1 * v1 / (2 * kG), 1e-6);
        LOFT_COMPARE_REL(r.branches[0].timeToApogee_s, tb + v1 / kG, 1e-6);
    }

    // Two booster sets on the sustainer, each separating at its own burnout: A (2 instances)
    // burns tb, B (2 instances) 2 tb, the sustainer 3 tb; every motor the same thrust T and mass
    // flow mdot (ve = T / mdot). Rocket equation per phase (Phase: powered):
    //   0..tb    5 motors, from the pad         -> (v1, z1); A leaves
    //   tb..2tb  3 motors, from m02 = stack at tb -> (v2, z2); B leaves
    //   2tb..3tb the sustainer alone, from m03  -> v3
    // and each set's branch (one instance) coasts from its separation to z + v^2 / 2g.
    void twoBoosterSetsSeparateEachByItsOwnRule()
    {
        const double T = 300, tb = 0.8, mp = 0.08, mMotor = 0.2;
        const Motor a = test::constantThrustMotor(T, tb, mp, mMotor);
        const Motor b = test::constantThrustMotor(T, 2 * tb, 2 * mp, mMotor + mp);
        const Motor sustainer = test::constantThrustMotor(T, 3 * tb, 3 * mp, mMotor + 2 * mp);
        Design d;
        d.rocket->takeChild(0);
        Component& st = d.rocket->addChild(tubeStage("Sustainer"));
        addBoosters(*st.child(0), "Boosters A", a, 2);
        addBoosters(*st.child(0), "Boosters B", b, 2).mutableProps().set(PodSet::AngleOffsetP, M_PI / 2);
        FlightSetup s = dragFreeSetup(d, sustainer);
        QCOMPARE(s.motors.size(), size_t(3));  // each set's motor flies once, one copy per instance
        QCOMPARE(s.motors[1].copies() + s.motors[2].copies(), 4);
        QVERIFY(s.nextSeparation);
        QCOMPARE(s.nextSeparation->stage, std::string("Boosters A"));
        QCOMPARE(s.nextSeparation->time_s, tb);
        const FlightSetup& afterA = *s.nextSeparation->upper;
        QCOMPARE(afterA.motors.size(), size_t(2));
        QVERIFY(afterA.nextSeparation);
        QCOMPARE(afterA.nextSeparation->stage, std::string("Boosters B"));
        QCOMPARE(afterA.nextSeparation->time_s, 2 * tb);
        const FlightSetup& afterB = *afterA.nextSeparation->upper;
        QCOMPARE(afterB.motors.size(), size_t(1));
        QVERIFY(!afterB.nextSeparation);
        // Mass is conserved at each separation (the branch flies one of the two instances).
        LOFT_COMPARE_REL(afterA.massAt(tb).mass_kg + 2 * s.nextSeparation->separated->massAt(tb).mass_kg,
                         s.massAt(tb).mass_kg, 1e-12);
        LOFT_COMPARE_REL(afterB.massAt(2 * tb).mass_kg + 2 * afterA.nextSeparation->separated->massAt(2 * tb).mass_kg,
                         afterA.massAt(2 * tb).mass_kg, 1e-12);

        const FlightResult r = simulateFlight(s);
        QVERIFY2(r.ok(), r.failureMessage.c_str());
        QCOMPARE(r.branches.size(), size_t(2));
        const FlightResult* ba = branchNamed(r, "Boosters A");
        const FlightResult* bb = branchNamed(r, "Boosters B");
        QVERIFY(ba && bb);
        const double mdot = mp / tb, ve = T / mdot;
        const Phase p1 = powered({0, 0}, s.massAt(0).mass_kg, 5 * mdot, ve, tb);
        const Phase p2 = powered(p1, afterA.massAt(tb).mass_kg, 3 * mdot, ve, tb);
        const Phase p3 = powered(p2, afterB.massAt(2 * tb).mass_kg, mdot, ve, tb);
        const FlightEvent* sepA = findEvent(r, "separation", 0);
        const FlightEvent* sepB = findEvent(r, "separation", 1);
        QVERIFY(sepA && sepB);
        QCOMPARE(sepA->name, std::string("Boosters A"));
        QCOMPARE(sepB->name, std::string("Boosters B"));
        LOFT_COMPARE_REL(sepA->velocity_mps, p1.v, 1e-6);
        LOFT_COMPARE_REL(sepB->time_s, 2 * tb, 1e-9);
        LOFT_COMPARE_REL(sepB->velocity_mps, p2.v, 1e-6);
        lastBurnoutIs(r, 2, 3 * tb, p3.v);  // A's, B's (one event per set), then the sustainer's
        LOFT_COMPARE_REL(ba->apogee_m, coastTop(p1), 1e-6);
        LOFT_COMPARE_REL(bb->apogee_m, coastTop(p2), 1e-6);
    }

    // A booster set on the upper of two stages: lit at launch, it leaves the whole stack at its
    // burnout tb; the booster stage burns 2 tb and separates at its burnout, where the sustainer
    // lights (lower burnout) and burns tb. Phases: 3 motors, then the booster stage's alone,
    // then the sustainer's; the strap-on's and the booster stage's branches coast from their
    // separations.
    void boosterSetOnAnUpperStageSeparates()
    {
        const double T = 300, tb = 0.8, mp = 0.08, mMotor = 0.2;
        const Motor strapOn = test::constantThrustMotor(T, tb, mp, mMotor);
        const Motor bottom = test::constantThrustMotor(T, 2 * tb, 2 * mp, mMotor + mp);
        Design d;
        d.rocket->takeChild(0);
        Component& st = d.rocket->addChild(tubeStage("Sustainer"));
        Component& booster = d.rocket->addChild(tubeStage("Booster"));
        auto& sustainer = static_cast<Stage&>(st);
        sustainer.motor = std::make_shared<const Motor>(strapOn);
        sustainer.mutableProps().set(Stage::IgnitionEventP, static_cast<int>(IgnitionEvent::LowerBurnout));
        sustainer.mutableProps().set(Stage::MotorPluggedP, 1);
        booster.mutableProps().set(Stage::SeparationEventP, static_cast<int>(SeparationEvent::Burnout));
        addBoosters(*st.child(0), "Strap-ons", strapOn, 2);
        FlightSetup s = dragFreeSetup(d, bottom);
        QVERIFY(s.nextSeparation);
        QCOMPARE(s.nextSeparation->stage, std::string("Strap-ons"));
        QCOMPARE(s.nextSeparation->time_s, tb);
        const FlightSetup& stack = *s.nextSeparation->upper;
        QVERIFY(stack.nextSeparation);
        QCOMPARE(stack.nextSeparation->stage, std::string("Booster"));
        QCOMPARE(stack.nextSeparation->time_s, 2 * tb);
        const FlightSetup& top = *stack.nextSeparation->upper;

        const FlightResult r = simulateFlight(s);
        QVERIFY2(r.ok(), r.failureMessage.c_str());
        QCOMPARE(r.branches.size(), size_t(2));
        const FlightResult* straps = branchNamed(r, "Strap-ons");
        const FlightResult* bs = branchNamed(r, "Booster");
        QVERIFY(straps && bs);
        const double mdot = mp / tb, ve = T / mdot;
        const Phase p1 = powered({0, 0}, s.massAt(0).mass_kg, 3 * mdot, ve, tb);
        const Phase p2 = powered(p1, stack.massAt(tb).mass_kg, mdot, ve, tb);
        const Phase p3 = powered(p2, top.massAt(2 * tb).mass_kg, mdot, ve, tb);
        LOFT_COMPARE_REL(findEvent(r, "separation", 0)->velocity_mps, p1.v, 1e-6);
        lastBurnoutIs(r, 2, 3 * tb, p3.v);  // the strap-ons' (one event for the set), the booster's, the sustainer's
        LOFT_COMPARE_REL(straps->apogee_m, coastTop(p1), 1e-6);
        LOFT_COMPARE_REL(bs->apogee_m, coastTop(p2), 1e-6);
    }

    void planFollowsTheRules()
    {
        // Booster (aft): burns 0..2 s, ejection 3 s later, separates at its burnout + 0.5 s.
        // Sustainer: automatic = the booster's ejection (5 s) + 1 s delay.
        StageRules sustainer{static_cast<int>(IgnitionEvent::Automatic), 1.0, 0, 0, true, 3.0, true, 4.0};
        StageRules booster{0, 0, static_cast<int>(SeparationEvent::Burnout), 0.5, true, 2.0, true, 3.0};
        std::vector<StageTimes> t = planStaging({sustainer, booster});
        QCOMPARE(t[1].ignition_s, 0.0);
        QCOMPARE(t[1].separation_s, 2.5);
        // The booster left at 2.5 s: its ejection at 5 s is not seen by the sustainer.
        QVERIFY(std::isinf(t[0].ignition_s));
        // Separating at the ignition of the stage above instead: it is seen.
        booster.separation = static_cast<int>(SeparationEvent::UpperIgnition);
        t = planStaging({sustainer, booster});
        QCOMPARE(t[0].ignition_s, 6.0);
        QCOMPARE(t[1].separation_s, 6.5);
        QCOMPARE(t[0].burnout_s, 9.0);
        QCOMPARE(t[0].ejection_s, 13.0);
        QVERIFY(std::isinf(t[0].separation_s));
    }
};

QTEST_APPLESS_MAIN(TestStagedFlight)
#include "test_staged_flight.moc"
