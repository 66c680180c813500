// Motors of pod and booster sets survive a .loft: OpenRocket's example designs whose booster set
// and pods carry motors (../shared/openrocket/examples), imported, saved as .loft and opened
// again give the same flight as the import flown by its motor references (the same motors in
// the same mounts: apogee, flight time, every branch and event), and the saved file holds each
// set's <motor>. The stability of each stack (the live stability panel's) carries the sets'
// motors loaded as the flight does.
#include "NearCompare.h"
#include "files/DesignFiles.h"
#include "model/Assembly.h"
#include "model/PodSet.h"
#include "sim/FlightSetup.h"
#include "sim/FlightSimulator.h"
#include "sim/MotorSetup.h"
#include "sim/StackStability.h"

#include <QTemporaryDir>
#include <QtTest>

#include <fstream>
#include <sstream>

using namespace loft;

namespace {

std::string example(const char* name)
{
    return std::string(LOFT_SHARED_DIR) + "/openrocket/examples/" + name;
}

int setMotorCount(const Design& d)
{
    int n = 0;
    d.rocket->visit([&](const Component& c) {
        n += isInstanceSet(c.type()) && static_cast<const PodSet&>(c).hasMotor();
    });
    return n;
}

// The design as a .loft names its motors: by reference only, without the importer's exact
// curves (which a .loft does not hold, Design::motor).
Design byReference(Design d)
{
    d.motor.reset();
    d.rocket->visitMutable([](Component& c) {
        if (c.type() == ComponentType::Stage)
            static_cast<Stage&>(c).motor.reset();
        if (isInstanceSet(c.type()))
            static_cast<PodSet&>(c).motor.reset();
    });
    return d;
}

FlightResult fly(const Design& d, double* liftoffThrust)
{
    const FlightSetup s = makeFlightSetup(resolveDesign(d));
    *liftoffThrust = s.thrust(0.05);
    return simulateFlight(s);
}

void checkRoundTrip(const char* file, const char* simulation, const char* setElement)
{
    const Design d = openDesign(example(file), nullptr, simulation);
    QVERIFY2(setMotorCount(d) > 0, file);
    double thrust = 0, thrustBack = 0;
    const FlightResult imported = fly(d, &thrust);
    QVERIFY2(imported.ok(), imported.failureMessage.c_str());
    const FlightResult a = fly(byReference(d), &thrust);
    // The library curve a reference names and OpenRocket's digest-matched one: the same flight
    // to 1e-4 (measured: apogee 1e-7, flight time 3e-5).
    LOFT_COMPARE_REL(a.apogee_m, imported.apogee_m, 1e-4);
    LOFT_COMPARE_REL(a.flightTime_s, imported.flightTime_s, 1e-4);

    QTemporaryDir dir;
    const std::string path = dir.filePath("design.loft").toStdString();
    saveDesign(d, path);
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    const std::string loft = text.str();
    const auto set = loft.find(std::string("<") + setElement + " ");
    QVERIFY2(set != std::string::npos, setElement);
    const auto end = loft.find(std::string("</") + setElement + ">", set);
    QVERIFY2(loft.substr(set, end - set).find("<motor ref=\"") != std::string::npos, setElement);

    const Design back = openDesign(path);
    QCOMPARE(setMotorCount(back), setMotorCount(d));
    const FlightResult b = fly(back, &thrustBack);
    QVERIFY(thrust > 0);
    LOFT_COMPARE_REL(thrustBack, thrust, 1e-12);
    // Not bit for bit: the .loft writes 15 significant digits in file units, so the set-ups read
    // back differ in their last bits (Parallel booster's stack after the separation: dry mass
    // 0.52752678380666107 against ...129 kg), and these flights amplify last-bit differences of
    // any input to the integrator's tolerance and beyond: measured at the default rtol 1e-4, the
    // round trip moves Parallel booster's apogee 8e-5, its flight time 1.0e-4, its
    // booster's branch apogee 1.6e-4, and the pods' flight time 1.1e-3 (13.858 against
    // 13.842 s); the flight of the imported design alone, its dry mass multiplied by 1 + 1e-14
    // (no round trip), moves them as much: 1.3e-5, 7.5e-5, 2.6e-4 and 1.1e-3 (issue 11, pods
    // branch). The pods' flight time is the most sensitive: its parachutes open 5.35 s after an
    // apogee near zero airspeed, falling at 31.8 m/s, and 70 mm of altitude there is 14 ms
    // under the canopy. So the .loft loses no datum; the bounds are what a last-bit change of
    // the set-up gives, 2e-3 (Two stage high power rocket.ork, no set motors: 1.8e-5 apogee for
    // the same 1e-14 perturbation).
    LOFT_COMPARE_REL(b.apogee_m, a.apogee_m, 2e-3);
    LOFT_COMPARE_REL(b.flightTime_s, a.flightTime_s, 2e-3);
    QCOMPARE(b.events.size(), a.events.size());
    QCOMPARE(b.branches.size(), a.branches.size());
    for (size_t i = 0; i < a.branches.size(); ++i) {
        QCOMPARE(b.branches[i].branchName, a.branches[i].branchName);
        LOFT_COMPARE_REL(b.branches[i].apogee_m, a.branches[i].apogee_m, 2e-3);  // measured 1.6e-4 (above)
    }
}

// The full stack's loaded motors (sim/StackStability.h, what the live stability panel shows) are
// the flight set-up's at launch, mass and CG (FlightSetup::loadedMotorMass, what `loft-cli
// stability` shows); leaving the sets' motors out takes away each set's motor at its loaded
// mass once per instance and per tube of the instance's mount (by hand from the motor files).
void checkStackCarriesSetMotors(const char* file, const char* simulation)
{
    const ResolvedDesign r = resolveDesign(openDesign(example(file), nullptr, simulation));
    const MassProperties flight = makeFlightSetup(r).loadedMotorMass();
    std::vector<const Motor*> upper;
    for (const std::optional<Motor>& m : r.refs->stageMotors)
        upper.push_back(m ? &*m : nullptr);
    const Motor* aft = r.refs->motor ? &*r.refs->motor : nullptr;
    const Rocket& rocket = *r.design.rocket;
    const auto stacks = stackStability(rocket, aft, upper, 0.3, 0, &r.refs->tubeMotors, &r.refs->setMotors);
    QVERIFY2(stacks[0].error.empty(), stacks[0].error.c_str());
    LOFT_COMPARE_REL(stacks[0].motorMass.mass_kg, flight.mass_kg, 1e-12);
    LOFT_COMPARE_ABS(stacks[0].motorMass.cg_m, flight.cg_m, 1e-12);

    double setsLoaded = 0;
    visitOwnParts(rocket, [&](const Component& c) {
        if (!isInstanceSet(c.type()))
            return;
        if (const Motor* m = r.refs->setMotor(indexPathOf(c))) {
            const auto& set = static_cast<const PodSet&>(c);
            const size_t tubes = std::max<size_t>(1, findMotorMount(set).instances.size());
            setsLoaded += set.instanceCount() * tubes * motorMassAboutNose(*m, 0, 0).mass_kg;
        }
    });
    QVERIFY(setsLoaded > 0);
    const auto without = stackStability(rocket, aft, upper, 0.3, 0, &r.refs->tubeMotors, nullptr);
    LOFT_COMPARE_REL(stacks[0].motorMass.mass_kg - without[0].motorMass.mass_kg, setsLoaded, 1e-9);
    LOFT_COMPARE_REL(stacks[0].report.mass_kg - without[0].report.mass_kg, setsLoaded, 1e-9);
}

} // namespace

class TestSetMotorRoundTrip : public QObject {
    Q_OBJECT
private slots:
    void boosterSetMotors() { checkRoundTrip("Parallel booster staging.ork", "Simulation 1", "boosterset"); }
    // The pods' two A10-3 beside the booster's B6-4.
    void podMotors() { checkRoundTrip("Pods--powered with recovery deployment.ork", "BoosterOnly [Turn off Sustainer]", "podset"); }
    void stackStabilityCarriesBoosterSetMotors() { checkStackCarriesSetMotors("Parallel booster staging.ork", "Simulation 1"); }
    void stackStabilityCarriesPodMotors()
    {
        checkStackCarriesSetMotors("Pods--powered with recovery deployment.ork", "Powered Pods with Recovery Devices");
    }
};

QTEST_APPLESS_MAIN(TestSetMotorRoundTrip)
#include "test_set_motor_roundtrip.moc"
