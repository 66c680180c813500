// Several motor mounts in one stage (issue 11; model/InnerParts.h InnerTube::motor): a .loft
// whose stage holds the design's motor in its mount and a motor of its own in a second inner
// tube, checked against hand calculations written next to each check:
// - two constant-thrust motors (A: 100 N from 0.01 s to 2.0 s, 0.2 kg of which 0.1 kg
//   propellant, 300 mm long; B: 60 N from 0.01 s to 1.0 s, 0.15 kg of which 0.05 kg propellant,
//   200 mm long), B in a row cluster of two tubes, so the thrust is F_A + 2 F_B;
// - each mount's tubes sit symmetric about the axis, so the thrust moment sum of r x F =
//   (0, z F, -y F) over the copies is exactly zero, while each copy of B sits at y = +-R (row of
//   2, tube radius r = 12 mm, spacing 2.5 diameters: R = 2.5 * 2 r / 2 = 30 mm) and adds its
//   Steiner term m R^2 / 2 to the transverse inertia (a pair on the y axis: (m R^2 + 0) / 2 each
//   for the average of Iyy and Izz that Loft keeps, model/ClusterPattern.h);
// - mass at t = 0: dry + m_A + 2 m_B = dry + 0.5 kg, the CG from each motor's middle (Motor.h:
//   the file-only motor's CG): A's tube ends at the body's aft end, x = 1.3 m, so A spans
//   1.0 .. 1.3 m (CG 1.15 m); B's tubes end there too, B spans 1.1 .. 1.3 m (CG 1.2 m);
// - an air start (B lit 2 s after launch): no B thrust before 2 s, B's curve shifted by 2 s after.
// The stack's stability carries both motors loaded. And the file form: the round trip keeps the bytes, bad numbers are errors naming file, line
// and field, a motor of its own in the stage's own mount is refused when flying.
#include "ExpectInputError.h"
#include "NearCompare.h"
#include "io/LoftFile.h"
#include "model/InnerParts.h"
#include "model/MotorConfigurations.h"
#include "sim/FlightSetup.h"
#include "sim/FlightSimulator.h"
#include "sim/MotorSetup.h"
#include "sim/StackStability.h"

#include <QTemporaryDir>
#include <QtTest>

#include <fstream>

using namespace loft;
using loft::test::expectInputError;

namespace {

const char* const kMotorA = "A100 29 300 P 0.1 0.2 Test\n   0.01 100\n   2.0 100\n   2.01 0\n;\n";
const char* const kMotorB = "B60 22 200 P 0.05 0.15 Test\n   0.01 60\n   1.0 60\n   1.01 0\n;\n";

// The design: `sideMotor` is the <motor> element of the second inner tube ("Side"), `extra` more
// elements after the rocket.
std::string design(const std::string& sideMotor, const std::string& extra = "")
{
    return "<loft version=\"2\">\n"
           "  <rocket name=\"Two mounts\">\n"
           "    <stage name=\"Sustainer\">\n"
           "      <nosecone name=\"Nose\"><length>0.3</length><base_radius>0.05</base_radius></nosecone>\n"
           "      <bodytube name=\"Body\">\n"
           "        <length>1</length><outer_radius>0.05</outer_radius>\n"
           "        <innertube name=\"Core\"><motor_mount>true</motor_mount><length>0.35</length>"
           "<outer_radius>0.0155</outer_radius><thickness>0.001</thickness></innertube>\n"
           "        <innertube name=\"Side\"><length>0.25</length><outer_radius>0.012</outer_radius>"
           "<thickness>0.0005</thickness><cluster_count>2</cluster_count><cluster_arrangement>row</cluster_arrangement>"
           "<cluster_scale>2.5</cluster_scale>\n" + sideMotor + "        </innertube>\n"
           "        <parachute name=\"Main\"><diameter>0.9</diameter></parachute>\n"
           "      </bodytube>\n"
           "    </stage>\n"
           "  </rocket>\n"
           "  <motor ref=\"A.eng\" />\n" + extra + "</loft>\n";
}

std::string sideMotor(const std::string& numbers)
{
    return "          <motor ref=\"B.eng\">" + numbers + "</motor>\n";
}

const std::string kLitAtLaunch = sideMotor("<ignition_event>automatic</ignition_event><ignition_delay>0</ignition_delay>");
const std::string kAirStart = sideMotor("<ignition_event>automatic</ignition_event><ignition_delay>2</ignition_delay>");

struct Folder {
    QTemporaryDir dir;
    std::string write(const char* name, const std::string& text) const
    {
        const std::string path = dir.filePath(name).toStdString();
        std::ofstream(path, std::ios::binary) << text;
        return path;
    }
    Folder()
    {
        write("A.eng", kMotorA);
        write("B.eng", kMotorB);
    }
};

FlightSetup setupOf(const Folder& f, const std::string& text)
{
    const Design d = readLoftFile(f.write("design.loft", text));
    return makeFlightSetup(resolveDesign(d));
}

} // namespace

class TestMountMotors : public QObject {
    Q_OBJECT
private slots:
    void twoUnlikeMotorsInTwoMounts()
    {
        const Folder f;
        const FlightSetup s = setupOf(f, design(kLitAtLaunch));
        QCOMPARE(s.motors.size(), size_t(2));
        QCOMPARE(QString::fromStdString(s.motors[1].stage), QString("Side"));  // its events name the tube
        QCOMPARE(s.motors[1].copies(), 2);
        // Thrust: 100 + 2 * 60 = 220 N at 0.5 s; 100 N at 1.5 s (B burnt out at 1.01 s).
        LOFT_COMPARE_ABS(s.thrust(0.5), 220.0, 1e-9);
        LOFT_COMPARE_ABS(s.thrust(1.5), 100.0, 1e-9);
        // Moment: A on the axis, B's copies at y = +-30 mm: -(0.03 * 60 - 0.03 * 60) = 0 exactly.
        QCOMPARE(s.thrustMoment(0.5).y_m, 0.0);
        QCOMPARE(s.thrustMoment(0.5).z_m, 0.0);
        LOFT_COMPARE_ABS(s.motors[1].instances[0].y_m, -0.030, 1e-12);
        LOFT_COMPARE_ABS(s.motors[1].instances[1].y_m, 0.030, 1e-12);
        // Mass at t = 0: dry + 0.2 + 2 * 0.15 kg; CG (dry m x + 0.2 * 1.15 + 0.3 * 1.2) / total.
        const MassProperties m0 = s.massAt(0);
        LOFT_COMPARE_ABS(m0.mass_kg, s.dry.mass_kg + 0.5, 1e-12);
        const double cg = (s.dry.mass_kg * s.dry.cg_m + 0.2 * 1.15 + 0.3 * 1.2) / (s.dry.mass_kg + 0.5);
        LOFT_COMPARE_ABS(m0.cg_m, cg, 1e-9);
        // B's copies at +-30 mm: their Steiner term about the axis in the roll inertia,
        // 2 * 0.15 * 0.03^2 = 2.7e-4 kg m^2, over the same two copies on the axis.
        MountedMotor onAxis = s.motors[1];
        onAxis.setInstances({{0, 0}, {0, 0}});
        FlightSetup axial = s;
        axial.motors[1] = onAxis;
        LOFT_COMPARE_ABS(s.massAt(0).ixx_kgm2 - axial.massAt(0).ixx_kgm2, 2.7e-4, 1e-12);
        // After both burnouts: dry + 0.1 + 2 * 0.1 kg.
        LOFT_COMPARE_ABS(s.massAt(3).mass_kg, s.dry.mass_kg + 0.3, 1e-12);
        // The stability of the stack carries both loaded, as the flight: 0.2 + 2 * 0.15 kg.
        const ResolvedDesign r = resolveDesign(readLoftFile(f.write("design.loft", design(kLitAtLaunch))));
        const std::vector<DesignReferences::SetMotor> tubes = resolveTubeMotors(r.design);
        const std::vector<StackStability> stacks = stackStability(*r.design.rocket, &*r.refs->motor, {}, 0.3, 0, &tubes);
        QCOMPARE(stacks.size(), size_t(1));
        QVERIFY2(stacks[0].error.empty(), stacks[0].error.c_str());
        LOFT_COMPARE_ABS(stacks[0].motorMass.mass_kg, 0.5, 1e-12);
        LOFT_COMPARE_ABS(stacks[0].motorMass.cg_m, (0.2 * 1.15 + 0.3 * 1.2) / 0.5, 1e-9);
    }

    void airStartedMountIsShiftedByItsDelay()
    {
        const Folder f;
        const FlightSetup s = setupOf(f, design(kAirStart));
        const MountedMotor& b = s.motors[1];
        QCOMPARE(b.ignition_s, 2.0);
        // Before 2 s only A: 100 N at 0.5 s and 1.99 s; B gives nothing.
        for (double t : {0.0, 0.5, 1.0, 1.999})
            QCOMPARE(s.copyThrust(b, t), 0.0);
        LOFT_COMPARE_ABS(s.thrust(1.99), 100.0, 1e-9);
        // After: B's curve 2 s later, A burnt out at 2.01 s: 2 * 60 N at 2.5 s and 2.99 s, 0 at 3.5 s.
        LOFT_COMPARE_ABS(s.thrust(2.5), 120.0, 1e-9);
        LOFT_COMPARE_ABS(s.thrust(2.99), 120.0, 1e-9);
        QCOMPARE(s.thrust(3.5), 0.0);
        // B is carried loaded until it lights: mass at 1.5 s = dry + A at 1.5 s + 2 * 0.15 kg.
        LOFT_COMPARE_ABS(s.massAt(1.5).mass_kg,
                         s.dry.mass_kg + motorMassAboutNose(s.motors[0].motor, s.motors[0].foreX_m, 1.5).mass_kg + 0.3,
                         1e-12);
        // The flight lights it at 2 s: an "ignition" event of "Side".
        const FlightResult r = simulateFlight(s);
        QVERIFY2(r.ok(), r.failureMessage.c_str());
        bool lit = false;
        for (const FlightEvent& e : r.events)
            if (e.type == "ignition" && e.name == "Side") {
                LOFT_COMPARE_ABS(e.time_s, 2.0, 1e-6);
                lit = true;
            }
        QVERIFY(lit);
    }

    void aConfigurationGivesTheMountAnotherMotor()
    {
        // "Late" lights B 4 s after launch: the configured design's tube carries that motor.
        const Folder f;
        const std::string late = "          <motor configuration=\"Late\" ref=\"B.eng\"><ignition_event>launch</ignition_event>"
                                 "<ignition_delay>4</ignition_delay></motor>\n";
        Design d = readLoftFile(f.write("design.loft", design(kAirStart + late,
                                "  <configurations active=\"Late\"><configuration name=\"Late\" /></configurations>\n")));
        QCOMPARE(makeFlightSetup(resolveDesign(d)).motors[1].ignition_s, 4.0);
        d.configuration.clear();
        QCOMPARE(makeFlightSetup(resolveDesign(d)).motors[1].ignition_s, 2.0);
    }

    void formatRoundTripKeepsBytes()
    {
        const Folder f;
        const std::string text = design(kAirStart);
        const Design d = parseLoft(text, "two.loft");
        const auto& side = static_cast<const InnerTube&>(*d.rocket->child(0)->child(1)->child(1));
        QCOMPARE(side.motor.motorRef, std::string("B.eng"));
        QCOMPARE(side.motor.ignitionDelay_s, 2.0);
        QVERIFY(side.motor.plugged == false);  // motor_plugged left out: its default
        const std::string canonical = serializeLoft(d);
        QVERIFY(canonical.find("<ignition_delay>2</ignition_delay>") != std::string::npos);
        QCOMPARE(serializeLoft(parseLoft(canonical, "two.loft")), canonical);
        // A tube without a motor of its own writes none.
        const std::string none = serializeLoft(parseLoft(design(""), "none.loft"));
        QCOMPARE(none.find("B.eng"), std::string::npos);
        QCOMPARE(serializeLoft(parseLoft(none, "none.loft")), none);
    }

    void badInputNamesFileLineAndField()
    {
        const InputError negative = expectInputError([] {
            parseLoft(design(sideMotor("<ignition_delay>-1</ignition_delay>")), "bad.loft");
        });
        QCOMPARE(QString::fromStdString(negative.where().file), QString("bad.loft"));
        QCOMPARE(negative.where().line, 9);
        QCOMPARE(QString::fromStdString(negative.where().field), QString("Side/motor/ignition_delay"));
        const InputError noRef = expectInputError([] {
            parseLoft(design("          <motor><ignition_delay>1</ignition_delay></motor>\n"), "bad.loft");
        });
        QCOMPARE(QString::fromStdString(noRef.where().field), QString("Side/motor/ref"));
        QCOMPARE(noRef.where().line, 9);
        const InputError event = expectInputError([] {
            parseLoft(design(sideMotor("<ignition_event>later</ignition_event>")), "bad.loft");
        });
        QCOMPARE(QString::fromStdString(event.where().field), QString("Side/motor/ignition_event"));
        // A motor of its own in the stage's own mount: that mount burns the design's motor.
        const Folder f;
        std::string own = design("");
        own.replace(own.find("<motor_mount>true</motor_mount>"), 31,
                    "<motor_mount>true</motor_mount><motor ref=\"B.eng\" />");
        const std::string path = f.write("own.loft", own);
        const InputError e = expectInputError([&] { makeFlightSetup(resolveDesign(readLoftFile(path))); });
        QCOMPARE(QString::fromStdString(e.where().field), QString("Core/motor"));
        QCOMPARE(QString::fromStdString(e.where().file), QString::fromStdString(path));
    }
};

QTEST_GUILESS_MAIN(TestMountMotors)
#include "test_mount_motors.moc"
