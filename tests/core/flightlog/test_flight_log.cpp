// The flight-log reader (core/flightlog/FlightLog.h) on every log in
// ../shared/validation-inputs/flight-logs/ and on small broken files.
// Expected apogees and their times are read off the raw files by hand (awk over the altitude
// column, times as the file gives them, feet times 0.3048); the liftoff sample is the one the
// header's rule names, found by reading the first rows of each file.
#include "flightlog/FlightLog.h"

#include "ExpectInputError.h"
#include "FileText.h"

#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace loft;
using loft::test::expectInputError;
using loft::test::sharedPath;

namespace {

bool anyNoteContains(const FlightLog& log, const char* text)
{
    for (const std::string& n : log.notes)
        if (n.find(text) != std::string::npos)
            return true;
    return false;
}

void requireFinite(const std::vector<double>& v)
{
    for (double x : v)
        QVERIFY(std::isfinite(x));
}

} // namespace

class TestFlightLog : public QObject {
    Q_OBJECT
private slots:
    void realLogs_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<double>("liftoffInFile_s");
        QTest::addColumn<double>("apogee_m");
        QTest::addColumn<double>("apogeeTimeInFile_s");
        QTest::addColumn<bool>("velocity");
        QTest::addColumn<QString>("note");
        // Bella Lui: the first two rows hold 0.201 m (the pad level); the rise starts at 0.15 s.
        QTest::newRow("bella_lui") << "bella_lui.csv" << 0.06 << 458.971 << 10.53 << true << "time(not s)";
        // Cavour starts at liftoff (0 m at t = 0).
        QTest::newRow("cavour") << "cavour.csv" << 0.0 << 2789.0 << 23.8 << true << "taken as AGL";
        // Genesis: the filtered acceleration jumps from 0.11 to 21.1 m/s2 at -0.05 s.
        QTest::newRow("genesis") << "genesis.csv" << -0.05 << 2916.691650390625 << 24.18 << false << "exceeds its pad value";
        // Halcyon: acceleration 10.48 m/s2 at -0.13 s, the first more than 1 g above its pad value
        // (-0.23 m/s2); three samples of a filter glitch at 27.76 s jump 30-50 m in 0.01 s.
        QTest::newRow("halcyon") << "halcyon_altimeter.csv" << -0.13 << 3470.8251953125 << 28.83 << false << "exceeds its pad value";
        // Juno III: the ignition dip to -8.5 m, back to 0 at 0.50 s, then the rise; two corrupt
        // last rows (10700 m, -2490 m).
        QTest::newRow("juno3") << "juno3.csv" << 0.50 << 3213.375 << 26.30 << true << "2 samples dropped";
        // NDRT 2020: feet AGL; -0.0252 ft at 0.295 s is the last sample at the pad level (1.10 ft).
        QTest::newRow("ndrt_2020") << "ndrt_2020.csv" << 0.295 << 4331.88 * 0.3048 << 17.095 << false << "own clock";
    }

    void realLogs()
    {
        QFETCH(QString, file);
        QFETCH(double, liftoffInFile_s);
        QFETCH(double, apogee_m);
        QFETCH(double, apogeeTimeInFile_s);
        QFETCH(bool, velocity);
        QFETCH(QString, note);
        const std::string path = sharedPath("validation-inputs/flight-logs/") + file.toStdString();
        const FlightLog log = readFlightLog(path);
        for (const std::string& n : log.notes)
            qInfo("%s", n.c_str());
        QCOMPARE(log.liftoffTimeInFile_s, liftoffInFile_s);
        QCOMPARE(log.time_s.front(), 0.0);
        QVERIFY(log.hasAltitude());
        QCOMPARE(log.hasVelocity(), velocity);
        const size_t a = log.apogeeIndex();
        qInfo("apogee %.3f m at %.3f s from liftoff", log.altitude_m[a], log.time_s[a]);
        QVERIFY(std::abs(log.altitude_m[a] - apogee_m) < 1e-6 * apogee_m);
        QVERIFY(std::abs(log.time_s[a] - (apogeeTimeInFile_s - liftoffInFile_s)) < 1e-9);
        for (size_t i = 1; i < log.time_s.size(); ++i)
            QVERIFY(log.time_s[i] > log.time_s[i - 1]);
        requireFinite(log.altitude_m);
        requireFinite(log.velocity_mps);
        QVERIFY2(anyNoteContains(log, note.toUtf8().constData()), qPrintable(note));
    }

    void gnssTrackKeepsItsTimeZero()
    {
        const FlightLog log = readFlightLog(sharedPath("validation-inputs/flight-logs/halcyon_gnss.csv"));
        QVERIFY(!log.hasAltitude());
        QCOMPARE(log.time_s.front(), -0.69);
        QCOMPARE(log.latitude_deg.front(), 39.38979721069336);
        QCOMPARE(log.longitude_deg.size(), log.time_s.size());
        QVERIFY(anyNoteContains(log, "GNSS track"));
    }

    // Hand-made: MSL in feet with milliseconds, a site elevation given.
    void mslFeetMilliseconds()
    {
        QTemporaryDir dir;
        const std::string path = test::writeFile(dir, "msl.csv",
                                                 "Time [ms],Altitude (ft MSL)\n"
                                                 "0,1000\n100,1000\n200,1010\n300,1100\n400,1200\n");
        FlightLogOptions o;
        o.siteElevation_m = 1000 * 0.3048 - 1.0;
        const FlightLog log = readFlightLog(path, o);
        QCOMPARE(log.liftoffTimeInFile_s, 0.1);
        QCOMPARE(log.time_s.size(), size_t(4));
        QVERIFY(std::abs(log.time_s[3] - 0.3) < 1e-12);
        QVERIFY(std::abs(log.altitude_m[0] - 1.0) < 1e-9);
        QVERIFY(std::abs(log.altitude_m[3] - (200 * 0.3048 + 1.0)) < 1e-9);
        QVERIFY(anyNoteContains(log, "site elevation"));
    }

    // No reference stated and a pad level far from 0: MSL, the pad level subtracted.
    void unstatedFarFromZeroIsMsl()
    {
        QTemporaryDir dir;
        const std::string path = test::writeFile(dir, "alt.csv", "time,altitude\n0,480\n1,480\n2,500\n3,600\n");
        const FlightLog log = readFlightLog(path);
        QCOMPARE(log.altitude_m.front(), 0.0);
        QCOMPARE(log.altitude_m.back(), 120.0);
        QVERIFY(anyNoteContains(log, "taken as MSL"));
    }

    void badFiles_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<int>("line");
        QTest::addColumn<QString>("field");
        QTest::newRow("no header") << "0,0\n1,20\n" << 1 << "";
        QTest::newRow("no time column") << "altitude\n0\n20\n" << 1 << "time";
        QTest::newRow("no altitude column") << "time,pressure\n0,1000\n" << 1 << "altitude";
        QTest::newRow("unknown altitude unit") << "time,altitude (km)\n0,0\n" << 1 << "altitude (km)";
        QTest::newRow("not a number") << "time,altitude\n0,0\n0.1,abc\n" << 3 << "altitude";
        QTest::newRow("nan") << "time,altitude\n0,0\n0.1,nan\n" << 3 << "altitude";
        QTest::newRow("missing field") << "time,v,altitude\n0,0,0\n0.1,3\n" << 3 << "altitude";
        QTest::newRow("empty field") << "time,altitude,v\n0,,1\n" << 2 << "altitude";
        QTest::newRow("no flight") << "time,altitude\n0,0\n1,2\n2,1\n" << 0 << "altitude";
        QTest::newRow("one sample") << "time,altitude\n0,0\n" << 0 << "time";
        QTest::newRow("header only") << "time,altitude\n" << 0 << "time";
        QTest::newRow("huge time span") << "time,altitude\n-1e308,0\n1e308,20\n" << 3 << "time";
    }

    void badFiles()
    {
        QFETCH(QString, text);
        QFETCH(int, line);
        QFETCH(QString, field);
        QTemporaryDir dir;
        const std::string path = test::writeFile(dir, "bad.csv", text.toStdString());
        const InputError e = expectInputError([&] { readFlightLog(path); });
        qInfo("%s", e.what());
        QCOMPARE(QString::fromStdString(e.where().file), QString::fromStdString(path));
        QCOMPARE(e.where().line, line);
        QCOMPARE(QString::fromStdString(e.where().field), field);
    }

    void missingFileNamesIt()
    {
        const InputError e = expectInputError([] { readFlightLog("/nonexistent/log.csv"); });
        QCOMPARE(QString::fromStdString(e.where().file), QString("/nonexistent/log.csv"));
    }
};

QTEST_GUILESS_MAIN(TestFlightLog)
#include "test_flight_log.moc"
