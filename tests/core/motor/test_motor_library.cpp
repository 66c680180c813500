// The bundled motor library: it loads (fast), holds the 1401 motors of ../shared/motors/library,
// answers the queries of MotorLibrary.h, agrees with OpenRocket's total impulses for the curves
// its example designs use (examples_motor_map.json), and with the impulse in ThrustCurve
// designations ("1109J440" = 1109 N*s). resolveMotor() for files and library ids.
#include "ExpectInputError.h"
#include "NearCompare.h"
#include "ThreadCpuClock.h"
#include "motor/Manufacturers.h"
#include "motor/MotorLibrary.h"

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QtTest>

using namespace loft;
using loft::test::expectInputError;
using loft::test::sharedPath;

namespace {

const QString kShared = QStringLiteral(LOFT_SHARED_DIR);

QString q(const std::string& s) { return QString::fromStdString(s); }

} // namespace

class TestMotorLibrary : public QObject {
    Q_OBJECT
private slots:
    void bundledLoadsQuickly();
    void holdsTheSharedLibrary();
    void findByManufacturerAndDesignation_data();
    void findByManufacturerAndDesignation();
    void findAllReturnsEveryCurve();
    void noMatch();
    void manufacturerAliases();
    void openRocketImpulses();
    void designationImpulse_data();
    void designationImpulse();
    void resolveFromFileAndLibrary();
};

void TestMotorLibrary::bundledLoadsQuickly()
{
    // The first call parses resources/motors/thrustcurve-library.eng (1 MB, 1401 motors).
    // Target well under 100 ms in a release build; the bound here leaves room for debug builds
    // and a busy machine, the measured time is printed.
    // CPU time of this thread (the load is single-threaded), so a busy machine cannot fail it.
    loft::testsupport::ThreadCpuClock timer;
    const MotorLibrary& lib = MotorLibrary::bundled();
    const double ms = timer.elapsedMs();
    qInfo("MotorLibrary::bundled(): %d motors in %.0f ms of CPU from %s", int(lib.motors().size()), ms,
          lib.sourcePath().c_str());
    QVERIFY2(ms < 500, qPrintable(QString("took %1 ms").arg(ms)));
    QVERIFY(&MotorLibrary::bundled() == &lib);
    QVERIFY2(lib.warnings().empty(), lib.warnings().empty() ? "" : lib.warnings().front().text().c_str());
}

void TestMotorLibrary::holdsTheSharedLibrary()
{
    const int files = int(QDir(kShared + "/motors/library").entryList({"*.eng"}, QDir::Files).size());
    QCOMPARE(files, 1401);
    const MotorLibrary& lib = MotorLibrary::bundled();
    QCOMPARE(int(lib.motors().size()), files);
    int withDigest = 0;
    for (const Motor& m : lib.motors())
        withDigest += m.digest.size() == 32 ? 1 : 0;
    QCOMPARE(withDigest, files);
}

void TestMotorLibrary::findByManufacturerAndDesignation_data()
{
    QTest::addColumn<QString>("query");
    QTest::addColumn<QString>("manufacturer");
    QTest::addColumn<QString>("designation");
    QTest::newRow("full") << "AeroTech:K550W" << "AeroTech" << "K550W";
    QTest::newRow("code") << "AT:K550W" << "AeroTech" << "K550W";
    QTest::newRow("lower case") << "aerotech:k550w" << "AeroTech" << "K550W";
    QTest::newRow("blank separated") << "Aerotech K550W" << "AeroTech" << "K550W";
    QTest::newRow("designation only") << "K550W" << "AeroTech" << "K550W";
    QTest::newRow("delay suffix") << "K550W-14" << "AeroTech" << "K550W";
    QTest::newRow("delay list suffix") << "AT:K550W-6-10-14" << "AeroTech" << "K550W";
    QTest::newRow("common name") << "Cesaroni:M1670" << "Cesaroni Technology Inc." << "6026M1670-P";
    QTest::newRow("CTI code") << "CTI:M1670" << "Cesaroni Technology Inc." << "6026M1670-P";
    QTest::newRow("CTI full name") << "Cesaroni Technology Inc.:6026M1670-P" << "Cesaroni Technology Inc." << "6026M1670-P";
    QTest::newRow("without plugged suffix") << "Cesaroni:6026M1670" << "Cesaroni Technology Inc." << "6026M1670-P";
    QTest::newRow("CTI delay in designation") << "CTI:1281K360" << "Cesaroni Technology Inc." << "1281K360-13A";
    QTest::newRow("Estes code") << "ES:A8" << "Estes" << "A8";
    QTest::newRow("AMW") << "AMW:K475" << "Animal Motor Works" << "K475";
    QTest::newRow("Animal Motor Works") << "Animal Motor Works:K475" << "Animal Motor Works" << "K475";
    QTest::newRow("Loki") << "Loki:L930" << "Loki Research" << "L930-LW";
    QTest::newRow("HyperTEK") << "HT:2800CC172L-L540" << "HyperTEK" << "2800CC172L-L540";
}

void TestMotorLibrary::findByManufacturerAndDesignation()
{
    QFETCH(QString, query);
    QFETCH(QString, manufacturer);
    QFETCH(QString, designation);
    const Motor* m = MotorLibrary::bundled().find(query.toStdString());
    QVERIFY2(m, qPrintable(query));
    QCOMPARE(q(m->manufacturer), manufacturer);
    QCOMPARE(q(m->designation), designation);
}

void TestMotorLibrary::findAllReturnsEveryCurve()
{
    // Two K550W files in the shared library (AT_K550W_0fb5b069, AT_K550W_822e1d4e), two Estes A8.
    const MotorLibrary& lib = MotorLibrary::bundled();
    const int k550 = int(QDir(kShared + "/motors/library").entryList({"AT_K550W_*.eng"}, QDir::Files).size());
    QCOMPARE(int(lib.findAll("AeroTech:K550W").size()), k550);
    QCOMPARE(int(lib.findAll("Estes:A8").size()),
             int(QDir(kShared + "/motors/library").entryList({"ES_A8_*.eng"}, QDir::Files).size()));
    QCOMPARE(lib.find("AT:K550W"), lib.findAll("AeroTech:K550W").front());
    // The same curve listed under two makers (shared digest 0c78169d...): both found by digest.
    QCOMPARE(int(lib.findAllByDigest("0c78169d").size()), 2);
}

void TestMotorLibrary::noMatch()
{
    const MotorLibrary& lib = MotorLibrary::bundled();
    QVERIFY(lib.find("Estes:K550W") == nullptr);  // right designation, wrong maker
    QVERIFY(lib.find("ZZ:Q99999") == nullptr);
    QVERIFY(lib.find("") == nullptr);
    QVERIFY(lib.findByDigest("ffffffffffff") == nullptr);
    QVERIFY(lib.findByDigest("822") == nullptr);  // too short to be meaningful
    const auto near = lib.closest("AT:K55OW");  // letter O for zero
    QVERIFY(!near.empty());
    QCOMPARE(q(near.front()->designation), QString("K550W"));
}

void TestMotorLibrary::manufacturerAliases()
{
    QVERIFY(sameManufacturer("AT", "AeroTech"));
    QVERIFY(sameManufacturer("Aerotech", "AT-RMS"));
    QVERIFY(sameManufacturer("CTI", "Cesaroni Technology Inc."));
    QVERIFY(sameManufacturer("Cesaroni", "CTI"));
    QVERIFY(sameManufacturer("ES", "Estes Industries, Inc."));
    QVERIFY(sameManufacturer("Loki", "LR"));
    QVERIFY(sameManufacturer("AMW", "Animal Motor Works"));
    QVERIFY(!sameManufacturer("AT", "CTI"));
    QVERIFY(!sameManufacturer("AeroTech", "Kosdon by AeroTech"));
    QVERIFY(sameManufacturer("Acme Rockets", "acme"));  // unknown names: prefix rule
    QCOMPARE(q(canonicalManufacturer("AT")), QString("AeroTech"));
    QCOMPARE(q(canonicalManufacturer(" ASTG ")), QString("ASTG"));
}

void TestMotorLibrary::openRocketImpulses()
{
    // OpenRocket's own total impulse for each curve its example designs use.
    QFile f(kShared + "/motors/openrocket-examples/examples_motor_map.json");
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QJsonArray entries = QJsonDocument::fromJson(f.readAll()).array();
    QVERIFY(entries.size() >= 20);
    const MotorLibrary& lib = MotorLibrary::bundled();
    for (const QJsonValue& v : entries) {
        const QJsonObject e = v.toObject();
        const std::string digest = e["digest"].toString().toStdString();
        const std::string id = e["manufacturer"].toString().toStdString() + ":" + e["designation"].toString().toStdString();
        // A digest identifies a curve, and one curve may be filed under two names (G80T, G78G/L).
        bool digestKnown = false;
        for (const Motor* m : lib.findAllByDigest(digest))
            digestKnown = digestKnown || m->designation == e["designation"].toString().toStdString();
        QVERIFY2(digestKnown, id.c_str());
        const Motor* m = lib.find(id, digest);
        QVERIFY2(m, id.c_str());
        QCOMPARE(q(m->digest), e["digest"].toString());
        QVERIFY2(sameManufacturer(e["manufacturer"].toString().toStdString(), m->manufacturer), m->id().c_str());
        QCOMPARE(q(m->designation), e["designation"].toString());
        LOFT_COMPARE_REL(m->totalImpulse_ns(), e["totalImpulse_Ns"].toDouble(), 1e-5);
    }
}

void TestMotorLibrary::designationImpulse_data()
{
    // ThrustCurve designations start with the total impulse in N*s.
    QTest::addColumn<QString>("digest");
    QTest::addColumn<double>("impulse");
    QTest::newRow("AMW-ProX 1109J440-P") << "97628226" << 1109.0;
    QTest::newRow("CTI 6026M1670-P") << "18c5d185" << 6026.0;
    QTest::newRow("CTI 1281K360-13A") << "d2cffcff" << 1281.0;
    QTest::newRow("CTI 2772L640-P") << "fa60a8c6" << 2772.0;
    QTest::newRow("AMW-ProX 2551K1130-P") << "1393fd6c" << 2551.0;
}

void TestMotorLibrary::designationImpulse()
{
    QFETCH(QString, digest);
    QFETCH(double, impulse);
    const Motor* m = MotorLibrary::bundled().findByDigest(digest.toStdString());
    QVERIFY(m);
    LOFT_COMPARE_REL(m->totalImpulse_ns(), impulse, 0.02);
}

void TestMotorLibrary::resolveFromFileAndLibrary()
{
    const std::string file = (kShared + "/motors/openrocket-examples/AT_K550W_822e1d4e.eng").toStdString();
    const Motor fromFile = resolveMotor(file);
    QCOMPARE(q(fromFile.designation), QString("K550W"));
    QCOMPARE(q(fromFile.digest), QString("822e1d4ed7924f9dea7a62b5f5ff2823"));
    const Motor fromId = resolveMotor("AT:K550W");
    QCOMPARE(q(fromId.id()), QString("AeroTech:K550W"));

    const InputError unknown = expectInputError([] { resolveMotor("AeroTech:K55OW"); });
    QCOMPARE(q(unknown.where().field), QString("motor designation"));
    QVERIFY2(QString(unknown.what()).contains("K550W"), unknown.what());  // offered as a close match

    const std::string missing = (kShared + "/motors/no-such-file.eng").toStdString();
    const InputError absent = expectInputError([&] { resolveMotor(missing); });
    QCOMPARE(q(absent.where().file), q(missing));
    QCOMPARE(q(absent.where().field), QString("file"));

    // Several different motors in one file: the caller must pick one.
    const std::string rasaero = (kShared + "/motors/RASAero_Motors.eng").toStdString();
    const InputError several = expectInputError([&] { resolveMotor(rasaero); });
    QVERIFY2(QString(several.what()).contains("#DESIGNATION"), several.what());
    const Motor picked = resolveMotor(rasaero + "#D13W");
    QCOMPARE(q(picked.designation), QString("D13W"));
    QCOMPARE(picked.delays_s, (std::vector<double>{4, 7, 10}));  // "D13W 18 70 4-7-10 ..."
}

QTEST_APPLESS_MAIN(TestMotorLibrary)
#include "test_motor_library.moc"
