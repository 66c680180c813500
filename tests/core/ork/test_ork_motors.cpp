// Motors of OpenRocket configurations: the stored <digest> picks, among the bundled curves of a
// designation, the exact curve the examples fly (../shared/motors/openrocket-examples holds
// those curves, examples_motor_map.json maps each digest to its file); clusters and motors lit
// later fold into one motor with the summed thrust, mass and CG.
#include "NearCompare.h"
#include "model/Assembly.h"
#include "motor/MotorFile.h"
#include "motor/MotorLibrary.h"
#include "model/InnerParts.h"
#include "ork/OrkFile.h"
#include "sim/FlightSetup.h"
#include "ork/OrkMotors.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QtTest>

using namespace loft;

namespace {

const QString kShared = QStringLiteral(LOFT_SHARED_DIR);

Motor referenceCurve(const QString& engFile)
{
    const QString path = kShared + "/motors/openrocket-examples/" + QFileInfo(engFile).fileName();
    return readMotorFile(path.toStdString()).front();
}

// Impulse of the polyline by the trapezoid rule, computed here from the points.
double trapezoidImpulse(const Motor& m)
{
    double I = 0;
    for (std::size_t i = 1; i < m.time_s.size(); ++i)
        I += 0.5 * (m.time_s[i] - m.time_s[i - 1]) * (m.thrust_n[i] + m.thrust_n[i - 1]);
    return I;
}

bool sameCurve(const Motor& a, const Motor& b)
{
    if (a.time_s.size() != b.time_s.size())
        return false;
    for (std::size_t i = 0; i < a.time_s.size(); ++i)
        if (std::abs(a.time_s[i] - b.time_s[i]) > 1e-12 || std::abs(a.thrust_n[i] - b.thrust_n[i]) > 1e-9)
            return false;
    return true;
}

} // namespace

class TestOrkMotors : public QObject {
    Q_OBJECT
private slots:
    void digestPicksTheExamplesCurve_data();
    void digestPicksTheExamplesCurve();
    void digestDecidesBetweenCurvesOfOneDesignation();
    void unknownDigestOrDesignation();
    void clusterIsNTimesOneMotor();
    void laterIgnitionsAddUp();
    void configurationsFlyTheirMotors();
};

void TestOrkMotors::digestPicksTheExamplesCurve_data()
{
    QTest::addColumn<QString>("manufacturer");
    QTest::addColumn<QString>("designation");
    QTest::addColumn<QString>("digest");
    QTest::addColumn<QString>("engFile");
    QFile f(kShared + "/motors/openrocket-examples/examples_motor_map.json");
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QJsonArray map = QJsonDocument::fromJson(f.readAll()).array();
    QVERIFY(map.size() >= 29);
    for (const auto& v : map) {
        const QJsonObject o = v.toObject();
        QTest::newRow(qPrintable(o["manufacturer"].toString() + " " + o["designation"].toString() + " "
                                 + o["digest"].toString().left(8)))
            << o["manufacturer"].toString() << o["designation"].toString() << o["digest"].toString()
            << o["eng_file"].toString();
    }
}

void TestOrkMotors::digestPicksTheExamplesCurve()
{
    QFETCH(QString, manufacturer);
    QFETCH(QString, designation);
    QFETCH(QString, digest);
    QFETCH(QString, engFile);
    OrkMotorRef ref;
    ref.manufacturer = manufacturer.toStdString();
    ref.designation = designation.toStdString();
    ref.digest = digest.toStdString();
    const OrkMotorMatch m = matchOrkMotor(ref, MotorLibrary::bundled());
    QVERIFY2(m.motor, m.note.c_str());
    QVERIFY(m.byDigest);
    QVERIFY(m.note.empty());
    QVERIFY(sameCurve(*m.motor, referenceCurve(engFile)));
}

void TestOrkMotors::digestDecidesBetweenCurvesOfOneDesignation()
{
    // Two Estes A8 curves are bundled; "Pods--airframes and winglets.ork" flies f3a785e1, "A
    // simple model rocket.ork" 22aec012 (examples_motor_map.json).
    const MotorLibrary& lib = MotorLibrary::bundled();
    QVERIFY(lib.findAll("Estes:A8").size() >= 2);
    OrkMotorRef ref;
    ref.manufacturer = "Estes";
    ref.designation = "A8";
    ref.digest = "f3a785e1523935caf239c7366cf81fee";
    const OrkMotorMatch pods = matchOrkMotor(ref, lib);
    QVERIFY(pods.motor && pods.byDigest && pods.candidates >= 2);
    QVERIFY(sameCurve(*pods.motor, referenceCurve("ES_A8_f3a785e1.eng")));
    ref.digest = "22aec01287ea1e3b8c6f66b26fe5fea6";
    const OrkMotorMatch simple = matchOrkMotor(ref, lib);
    QVERIFY(simple.motor && simple.motor != pods.motor);
    QVERIFY(sameCurve(*simple.motor, referenceCurve("ES_A8_22aec012.eng")));

    Warnings w;
    const OrkFlight f = readOrkFlight((kShared + "/openrocket/examples/Pods--airframes and winglets.ork").toStdString(), "1", &w);
    QVERIFY(f.motor && f.libraryMotor == pods.motor);
    QVERIFY(sameCurve(*f.motor, referenceCurve("ES_A8_f3a785e1.eng")));
}

void TestOrkMotors::unknownDigestOrDesignation()
{
    const MotorLibrary& lib = MotorLibrary::bundled();
    OrkMotorRef ref;
    ref.manufacturer = "Estes";
    ref.designation = "A8";
    ref.digest = "c049499ca03fd69115352e5d4be72de7";  // OpenRocket 1.1's digest (simplerocket.ork)
    const OrkMotorMatch old = matchOrkMotor(ref, lib);
    QVERIFY(old.motor && !old.byDigest);
    QCOMPARE(old.motor, lib.findAll("Estes:A8").front());
    QVERIFY(old.note.find("c049499c") != std::string::npos);

    // The digest identifies the HyperTEK curve by itself.
    ref.manufacturer = "HyperTEK";
    ref.designation = "no such name";
    ref.digest = "08bbc968cab39e437cf3721ae4fac3f1";
    const OrkMotorMatch byDigest = matchOrkMotor(ref, lib);
    QVERIFY(byDigest.motor && byDigest.byDigest);
    QCOMPARE(QString::fromStdString(byDigest.motor->commonName), QString("L540"));

    ref.designation = "Z99999";
    ref.digest.clear();
    const OrkMotorMatch none = matchOrkMotor(ref, lib);
    QVERIFY(!none.motor && !none.note.empty());
}

void TestOrkMotors::clusterIsNTimesOneMotor()
{
    // "Clustered motors.ork" mounts a 4-ring cluster of Estes A8 (22aec012) in simulation 1. The
    // flight's motor is one A8, flown once in each of the cluster's 4 tubes (the tube keeps its
    // cluster_count; tests/core/files/test_ork_clusters.cpp checks the 4 copies' thrust and
    // places): four burns of one motor, not one motor of four times the thrust.
    Warnings w;
    const OrkFlight f = readOrkFlight((kShared + "/openrocket/examples/Clustered motors.ork").toStdString(), "1", &w);
    QVERIFY(f.motor);
    QCOMPARE(f.burnCount, 4);
    const Motor one = referenceCurve("ES_A8_22aec012.eng");
    LOFT_COMPARE_REL(f.motor->totalImpulse_ns(), trapezoidImpulse(one), 1e-9);
    LOFT_COMPARE_REL(f.motor->massState(0).mass_kg, one.totalMass_kg, 1e-12);
    LOFT_COMPARE_REL(f.motor->massState(10).mass_kg, one.totalMass_kg - one.propellantMass_kg, 1e-9);
    LOFT_COMPARE_REL(f.motor->thrust(0.2), one.thrust(0.2), 1e-12);
}

void TestOrkMotors::laterIgnitionsAddUp()
{
    const MotorLibrary& lib = MotorLibrary::bundled();
    const Motor* k = lib.findByDigest("822e1d4e");  // AeroTech K550W of "Airstart timing.ork"
    const Motor* i = lib.findByDigest("6f055ac9");  // AeroTech I211W
    QVERIFY(k && i);
    const double delay = 2.0;
    // The K550W's fore end at 1.0 m, the cluster of three I211W 0.1 m further aft.
    const Motor m = combineBurns({{k, 1, 0.0, 1.0}, {i, 3, delay, 1.1}});
    for (double t : {0.0, 0.5, 1.9, 2.0005, 2.3, 3.0, 4.5}) {
        const double expected = k->thrust(t) + 3 * i->thrust(t - delay);
        LOFT_COMPARE_ABS(m.thrust(t), expected, 1e-6 * std::max(1.0, expected) + 1e-3);
    }
    LOFT_COMPARE_REL(m.totalImpulse_ns(), k->totalImpulse_ns() + 3 * i->totalImpulse_ns(), 1e-6);
    const double m0 = k->massState(0).mass_kg + 3 * i->massState(0).mass_kg;
    LOFT_COMPARE_REL(m.massState(0).mass_kg, m0, 1e-12);
    const double cg0 = (k->massState(0).mass_kg * (0.0 + k->massState(0).cg_m)
                        + 3 * i->massState(0).mass_kg * (0.1 + i->massState(0).cg_m)) / m0;
    LOFT_COMPARE_ABS(m.massState(0).cg_m, cg0, 1e-12);
    const double mEnd = k->massState(100).mass_kg + 3 * i->massState(100).mass_kg;
    LOFT_COMPARE_REL(m.massState(100).mass_kg, mEnd, 1e-9);
    LOFT_COMPARE_ABS(m.length_m, k->length_m, 0);
}

void TestOrkMotors::configurationsFlyTheirMotors()
{
    // Airstart timing.ork: every configuration lights the K550W at launch in "54mm center" (the
    // design's motor) and three I211W in the 3-tube cluster "38mm airstart", its own motor (no
    // fold): lit at launch after the configuration's delay, read by hand from the file's
    // <ignitionconfiguration>s of each simulation's configid: 0, 1, 2, 4 and 6 s. The flight
    // burns K550W + 3 x I211W.
    const std::string path = (kShared + "/openrocket/examples/Airstart timing.ork").toStdString();
    const MotorLibrary& lib = MotorLibrary::bundled();
    const Motor& k550 = *lib.findByDigest("822e1d4e");
    const Motor& i211 = *lib.findByDigest("6f055ac9");
    const double delays[] = {0, 1, 2, 4, 6};
    for (int sim = 1; sim <= 5; ++sim) {
        Warnings w;
        const OrkFlight f = readOrkFlight(path, std::to_string(sim), &w);
        QVERIFY(f.motor);
        QCOMPARE(f.burnCount, 1);
        QCOMPARE(f.motor->digest, k550.digest);
        QVERIFY(f.fullyModelled());
        for (const Warning& x : w)
            QVERIFY2(x.message.find("combined motor") == std::string::npos, x.text().c_str());
        const InnerTube* air = nullptr;
        f.design.rocket->visit([&](const Component& c) {
            if (c.name() == "38mm airstart")
                air = static_cast<const InnerTube*>(&c);
        });
        QVERIFY(air && air->hasOwnMotor());
        QCOMPARE(air->motor.motor->digest, i211.digest);
        QCOMPARE(air->motor.ignitionDelay_s, delays[sim - 1]);
        QVERIFY(air->motor.plugged);  // delay "none"
        Design d = f.design;
        d.motor = std::make_shared<const Motor>(*f.motor);
        const FlightSetup s = makeFlightSetup(resolveDesign(d));
        QCOMPARE(s.motors.size(), size_t(2));
        QCOMPARE(s.motors[1].copies(), 3);
        QCOMPARE(s.motors[1].ignition_s, delays[sim - 1]);
        LOFT_COMPARE_REL(s.motors[0].motor.totalImpulse_ns() + 3 * s.motors[1].motor.totalImpulse_ns(),
                         k550.totalImpulse_ns() + 3 * i211.totalImpulse_ns(), 1e-12);
    }
    // The two-stage HP rocket: the booster's motor is the design's, the sustainer's is its
    // stage's, lit at the booster's burnout; the booster separates at its burnout (Simulation 1's
    // configuration).
    Warnings w;
    const OrkFlight two = readOrkFlight((kShared + "/openrocket/examples/Two stage high power rocket.ork").toStdString(), "1", &w);
    QCOMPARE(two.activeStages, 2);
    QCOMPARE(two.burnCount, 1);
    QVERIFY(two.fullyModelled());
    const auto& sustainer = static_cast<const Stage&>(*two.design.rocket->child(0));
    const auto& booster = static_cast<const Stage&>(*two.design.rocket->child(1));
    QVERIFY(sustainer.motor);
    QCOMPARE(sustainer.motor->designation, std::string("H148R"));
    QCOMPARE(sustainer.ignitionEvent(), IgnitionEvent::LowerBurnout);
    QCOMPARE(booster.separationEvent(), SeparationEvent::Burnout);
}

QTEST_APPLESS_MAIN(TestOrkMotors)
#include "test_ork_motors.moc"
