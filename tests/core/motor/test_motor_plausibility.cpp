// Motors no real motor resembles are refused where they are read (issue 15, section 1): the
// fuzzing found a RASP file with a thrust of 1e308 N that was accepted and made the mass flow
// overflow. Limits are MotorLimits (MotorPlausibility.h, where their reasons are cited); the
// texts below put one value beyond them and expect file, line and field. The bundled library and
// the shared motor files must all stay readable (no real motor is refused).
#include "ExpectInputError.h"
#include "NearCompare.h"
#include "motor/MotorFile.h"
#include "motor/MotorLibrary.h"
#include "motor/MotorPlausibility.h"

#include <QtTest>

#include <cmath>
#include <filesystem>

using namespace loft;
using loft::test::verifyInputErrorAt;

class TestMotorPlausibility : public QObject {
    Q_OBJECT
private slots:
    void hugeThrustInEngIsRefused();
    void hugeMassInEngHeaderIsRefused();
    void hugeTimeInThrustCsvIsRefused();
    void hugeImpulseIsRefused();
    void hugeRseMassColumnIsRefused();
    void hugeRseDiameterIsRefused();
    void massFlowDoesNotOverflow();
    void everySharedMotorStaysReadable();
};

void TestMotorPlausibility::hugeThrustInEngIsRefused()
{
    QTemporaryDir dir;
    const std::string path = loft::test::writeFile(dir, "huge.eng",
                                                   "; thrust beyond any motor\n"
                                                   "H1 29 100 P 0.1 0.2 XX\n"
                                                   "0.1 100\n"
                                                   "0.5 1e308\n"
                                                   "1.0 0\n");
    verifyInputErrorAt([&] { readMotorFile(path); }, path, 4, "thrust");
}

void TestMotorPlausibility::hugeMassInEngHeaderIsRefused()
{
    QTemporaryDir dir;
    // 1e6 kg of propellant in a 29 mm case.
    const std::string path = loft::test::writeFile(dir, "heavy.eng",
                                                   "H1 29 100 P 1e6 2e6 XX\n"
                                                   "0.1 100\n"
                                                   "1.0 0\n");
    verifyInputErrorAt([&] { readMotorFile(path); }, path, 1, "propellant mass");
}

void TestMotorPlausibility::hugeTimeInThrustCsvIsRefused()
{
    QTemporaryDir dir;
    const std::string path = loft::test::writeFile(dir, "slow.csv",
                                                   "time,thrust\n"
                                                   "0,0\n"
                                                   "0.1,50\n"
                                                   "1e9,0\n");
    verifyInputErrorAt([&] { readMotorFile(path); }, path, 4, "time");
}

void TestMotorPlausibility::hugeImpulseIsRefused()
{
    QTemporaryDir dir;
    // 9e5 N (under the thrust limit) for 100 s: 9e7 N s, beyond the 1e7 N s limit.
    const std::string path = loft::test::writeFile(dir, "long.eng",
                                                   "; a header on line 2\n"
                                                   "Z1 29 100 P 0.1 0.2 XX\n"
                                                   "0.001 900000\n"
                                                   "100 900000\n"
                                                   "100.001 0\n");
    verifyInputErrorAt([&] { readMotorFile(path); }, path, 2, "thrust");
}

void TestMotorPlausibility::hugeRseMassColumnIsRefused()
{
    QTemporaryDir dir;
    // m is in grams: 1e10 g = 1e7 kg.
    const std::string path = loft::test::writeFile(
        dir, "heavy.rse",
        "<engine-database><engine-list>\n"
        "<engine mfg=\"X\" code=\"H1\" dia=\"29\" len=\"100\" initWt=\"200\" propWt=\"100\" delays=\"P\">\n"
        "<data>\n"
        "<eng-data t=\"0\" f=\"0\" m=\"100\" cg=\"50\"/>\n"
        "<eng-data t=\"0.5\" f=\"100\" m=\"1e10\" cg=\"50\"/>\n"
        "<eng-data t=\"1\" f=\"0\" m=\"0\" cg=\"50\"/>\n"
        "</data></engine></engine-list></engine-database>\n");
    verifyInputErrorAt([&] { readMotorFile(path); }, path, 5, "mass");
}

void TestMotorPlausibility::hugeRseDiameterIsRefused()
{
    QTemporaryDir dir;
    // dia is in millimetres: 1e5 mm = 100 m.
    const std::string path = loft::test::writeFile(
        dir, "wide.rse",
        "<engine-database><engine-list>\n"
        "<engine mfg=\"X\" code=\"H1\" dia=\"1e5\" len=\"100\" initWt=\"200\" propWt=\"100\" delays=\"P\">\n"
        "<data>\n"
        "<eng-data t=\"0\" f=\"0\"/>\n"
        "<eng-data t=\"0.5\" f=\"100\"/>\n"
        "<eng-data t=\"1\" f=\"0\"/>\n"
        "</data></engine></engine-list></engine-database>\n");
    verifyInputErrorAt([&] { readMotorFile(path); }, path, 2, "diameter");
}

void TestMotorPlausibility::massFlowDoesNotOverflow()
{
    // A motor built in code (the reader limits do not apply): constant 1e300 N for 1 s with
    // 1e10 kg of propellant, so propellant * thrust (1e310) is beyond double range. With a
    // constant exhaust velocity the propellant burns at a constant rate (Motor.h mass model):
    // 1e10 kg / 1 s.
    Motor m;
    m.designation = "test";
    m.time_s = {0, 1};
    m.thrust_n = {1e300, 1e300};
    m.propellantMass_kg = 1e10;
    m.totalMass_kg = 2e10;
    m.finalize();
    LOFT_COMPARE_REL(m.massFlow_kgps(0.5), 1e10, 1e-12);
}

void TestMotorPlausibility::everySharedMotorStaysReadable()
{
    // Every file of the bundled library (resources/motors) and the shared RASP/RockSim collections is a real
    // motor; the lenient reader skips entries that are broken for other reasons (listed in the
    // shared README), but none may be skipped for being beyond the limits.
    std::size_t files = 0;
    const std::filesystem::path shared(LOFT_SHARED_DIR);
    for (const std::filesystem::path& root : {shared / "motors/library", shared / "motors/rse", shared / "motors/more",
                                              std::filesystem::path(LOFT_RESOURCES_DIR) / "motors"}) {
        if (!std::filesystem::exists(root))
            continue;
        for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
            const std::string ext = entry.path().extension().string();
            if (!entry.is_regular_file() || (ext != ".eng" && ext != ".rse"))
                continue;
            Warnings warnings;
            try {
                readMotorFile(entry.path().string(), warnings);
            } catch (const InputError& e) {
                QVERIFY2(e.message().find("beyond any real motor") == std::string::npos, e.what());
            }
            for (const Warning& w : warnings)
                QVERIFY2(w.message.find("beyond any real motor") == std::string::npos, w.text().c_str());
            ++files;
        }
    }
    QVERIFY(files > 100);
}

QTEST_GUILESS_MAIN(TestMotorPlausibility)
#include "test_motor_plausibility.moc"
