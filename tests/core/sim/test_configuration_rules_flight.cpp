// A configuration's separation and deployment rules fly (model/MotorConfigurations.h
// configuredDesign): a two-stage rocket, G80T booster and F50T sustainer (the curves of
// ../shared/motors/openrocket-examples), the sustainer lit 1 s after the booster's burnout.
// Configuration "Burnout" separates the booster at its burnout, "Ignition" at the sustainer's
// ignition, so the separation events are at the booster's burn time t_b and at t_b + 1 s; t_b
// is the last time of the motor file's curve (RASP: the last point is burnout), read here from
// the file's text. In "Burnout" the sustainer's parachute opens at 150 m on the way down
// instead of at apogee (as built): its deployment event is at that altitude.
#include "NearCompare.h"
#include "TestRockets.h"
#include "model/MotorConfigurations.h"
#include "sim/FlightSimulator.h"
#include "sim/ResolvedDesign.h"

#include <QtTest>

#include <fstream>
#include <sstream>

using namespace loft;

namespace {

const std::string kMotors = std::string(LOFT_SHARED_DIR) + "/motors/openrocket-examples/";
const std::string kBooster = kMotors + "AT_G80T_bc77ef06.eng";
const std::string kSustainer = kMotors + "AT_F50T_01916416.eng";

// The time of the last "time thrust" line of a single-motor RASP file (comments ';', one
// header line of 7 fields first).
double lastCurveTime(const std::string& path)
{
    std::ifstream in(path);
    std::string line;
    bool header = false;
    double last = -1;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == ';')
            continue;
        if (!header) {
            header = true;
            continue;
        }
        std::istringstream fields(line);
        double t = 0, f = 0;
        if (fields >> t >> f)
            last = t;
    }
    return last;
}

// The two-stage design; "Burnout" and "Ignition" as above, the booster's own rule (as built)
// its ejection charge (plugged here: it never separates as built).
Design twoStageDesign()
{
    Design d = test::simpleRocket(true);
    auto& sustainer = static_cast<Stage&>(*d.rocket->child(0));
    sustainer.setName("Sustainer");
    sustainer.motorRef = kSustainer;
    sustainer.mutableProps().set(Stage::IgnitionEventP, static_cast<int>(IgnitionEvent::LowerBurnout));
    sustainer.mutableProps().set(Stage::IgnitionDelayP, 1.0);
    sustainer.mutableProps().set(Stage::MotorPluggedP, 1);
    auto& b = static_cast<Stage&>(d.rocket->addChild(test::boosterStage()));
    d.motorRef = kBooster;
    d.options.props.set(SimulationOptions::MotorPlugged, 1);
    d.configurations = {{"Burnout", {}}, {"Ignition", {}}};
    b.configurationSeparations["Burnout"] = {SeparationEvent::Burnout, 0};
    b.configurationSeparations["Ignition"] = {SeparationEvent::UpperIgnition, 0};
    d.rocket->visitMutable([](Component& c) {
        if (auto* r = dynamic_cast<RecoveryDevice*>(&c))
            r->configurationDeployments["Burnout"] = {DeployEvent::Altitude, 150, 0};
    });
    return d;
}

FlightResult fly(Design d, const std::string& configuration)
{
    d.configuration = configuration;
    Warnings w;
    return simulateFlight(makeFlightSetup(resolveDesign(d, nullptr, &w), {}, &w));
}

const FlightEvent* findEvent(const FlightResult& r, const std::string& type)
{
    for (const auto& e : r.events)
        if (e.type == type)
            return &e;
    return nullptr;
}

} // namespace

class TestConfigurationRulesFlight : public QObject {
    Q_OBJECT
private slots:
    void separationFollowsTheConfiguration()
    {
        const double tb = lastCurveTime(kBooster);
        QVERIFY(tb > 0);
        qInfo("booster burn time from %s: %.6g s", kBooster.c_str(), tb);
        const Design d = twoStageDesign();
        const FlightResult burnout = fly(d, "Burnout");
        QVERIFY2(burnout.ok(), burnout.failureMessage.c_str());
        const FlightEvent* sep = findEvent(burnout, "separation");
        QVERIFY(sep);
        QCOMPARE(sep->name, std::string("Booster"));
        qInfo("Burnout: separation at %.12g s", sep->time_s);
        LOFT_COMPARE_ABS(sep->time_s, tb, 1e-9);
        const FlightResult ignition = fly(d, "Ignition");
        QVERIFY2(ignition.ok(), ignition.failureMessage.c_str());
        const FlightEvent* sep2 = findEvent(ignition, "separation");
        const FlightEvent* lit = findEvent(ignition, "ignition");
        QVERIFY(sep2 && lit);
        qInfo("Ignition: sustainer ignition at %.12g s, separation at %.12g s", lit->time_s, sep2->time_s);
        LOFT_COMPARE_ABS(sep2->time_s, tb + 1.0, 1e-9);
        LOFT_COMPARE_ABS(lit->time_s, tb + 1.0, 1e-9);
        // As built the booster separates at its ejection charge, and its motor is plugged.
        QVERIFY(!findEvent(fly(d, ""), "separation"));
    }

    void deploymentFollowsTheConfiguration()
    {
        const Design d = twoStageDesign();
        const FlightResult burnout = fly(d, "Burnout");
        QVERIFY2(burnout.ok(), burnout.failureMessage.c_str());
        QVERIFY(burnout.apogee_m > 150);  // the 150 m is reached on the way down
        const FlightEvent* open = findEvent(burnout, "deployment");
        QVERIFY(open);
        qInfo("Burnout: apogee %.6g m, deployment at %.9g m, %.6g s", burnout.apogee_m, open->altitude_m, open->time_s);
        QVERIFY(open->time_s > burnout.timeToApogee_s);
        // The event is located on the integrator's dense output: to well under a millimetre.
        LOFT_COMPARE_ABS(open->altitude_m, 150.0, 1e-3);
        // In "Ignition" (no entry) it opens at apogee, as built.
        const FlightResult ignition = fly(d, "Ignition");
        const FlightEvent* atApogee = findEvent(ignition, "deployment");
        QVERIFY(atApogee);
        LOFT_COMPARE_ABS(atApogee->time_s, ignition.timeToApogee_s, 1e-6);
    }
};

QTEST_GUILESS_MAIN(TestConfigurationRulesFlight)
#include "test_configuration_rules_flight.moc"
