// resolveDesign (sim/ResolvedDesign.h): every reference of a design read once, by one set of
// rules, relative to the design file's folder; makeFlightSetup(ResolvedDesign) opens no file.
// The references are real files written beside a design in a temporary folder; the motors come
// from ../shared (a multi-motor RASAero file, OpenRocket's K550W curve).
#include "ExpectInputError.h"
#include "TestRockets.h"
#include "sim/FlightSimulator.h"
#include "sim/ResolvedDesign.h"
#include "util/Angles.h"
#include "util/UtcTime.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

using namespace loft;
using namespace loft::test;

namespace {

const char* kDragTable = "mach,cd\n0,0.45\n0.5,0.44\n0.9,0.52\n1.1,0.70\n2,0.55\n";
const char* kSounding = "altitude_m,temperature_C,pressure_hPa\n0,20.0,1000.0\n1500,9.0,845.0\n3000,-1.0,700.0\n";

QString q(const std::string& s) { return QString::fromStdString(s); }

// A design "rocket.loft" in `dir` (the file itself is not needed: only its folder counts) naming
// a motor file, a drag table and a sounding table beside it.
Design designIn(const QTemporaryDir& dir)
{
    Design d = simpleRocket();
    d.sourcePath = dir.filePath("rocket.loft").toStdString();
    QFile::copy(q(sharedPath("motors/openrocket-examples/AT_K550W_822e1d4e.eng")), dir.filePath("k550.eng"));
    d.motorRef = "k550.eng";
    writeFile(dir, "cd.csv", kDragTable);
    writeFile(dir, "sounding.csv", kSounding);
    d.options.props.set(SimulationOptions::DragModel, SimulationOptions::DragTable);
    d.options.dragTablePowerOff = "cd.csv";
    d.conditions.atmosphereTable = "sounding.csv";
    return d;
}

// The Bella Lui launch (RocketPy's bella_lui_flight_sim.ipynb: Environment(latitude=47.213476,
// longitude=9.003336, date=(2020, 2, 22, 13), elevation=407) with this ERA5 file) with the
// ERA5 file beside the design, and the sounding table and site values too, so that precedence
// shows.
Design bellaLuiIn(const QTemporaryDir& dir)
{
    Design d = designIn(dir);
    if (!QFile::copy(q(sharedPath("validation-inputs/weather/bella_lui_weather_data_ERA5.nc")), dir.filePath("era5.nc")))
        qFatal("cannot copy the Bella Lui ERA5 file");
    LaunchConditions& c = d.conditions;
    c.props.set(LaunchConditions::SiteElevation, 407);
    c.props.set(LaunchConditions::Latitude, degToRad(47.213476));
    c.props.set(LaunchConditions::Longitude, degToRad(9.003336));
    c.props.set(LaunchConditions::UseSiteAtmosphere, 1);
    c.props.set(LaunchConditions::SiteTemperature, 250);
    c.props.set(LaunchConditions::SitePressure, 96000);
    c.props.set(LaunchConditions::WindSpeed, 10);
    c.props.set(LaunchConditions::WindFrom, 0);
    c.weatherFile = "era5.nc";
    c.launchTime_s = parseUtcTime("2020-02-22T13:00:00Z");
    return d;
}

double surfaceTemperature(const Design& d)
{
    const FlightSetup s = makeFlightSetup(resolveDesign(d));
    return s.atmosphere.at(s.siteElevation_m).temperature_K;
}

} // namespace

class TestResolvedDesign : public QObject {
    Q_OBJECT
private slots:
    // Every reference is read, from the design's folder.
    void readsEveryReferenceBesideTheDesign()
    {
        QTemporaryDir dir;
        const ResolvedDesign r = resolveDesign(designIn(dir));
        QVERIFY(r.refs->motor);
        QCOMPARE(q(r.refs->motor->digest), QString("822e1d4ed7924f9dea7a62b5f5ff2823"));  // the file's curve
        QVERIFY(r.refs->dragPowerOff);
        QCOMPARE(r.refs->dragPowerOff->at(0.5), 0.44);  // a row of the table written above
        QVERIFY(!r.refs->dragPowerOn);
        QVERIFY(r.refs->atmosphereTable && r.refs->atmosphereTable->isTable());
    }

    // "file.eng#DESIGNATION" beside the design: the motor the stability panel shows
    // (resolveDesignMotor) is the one the flight flies.
    void oneMotorOfAMultiMotorFile()
    {
        QTemporaryDir dir;
        Design d = simpleRocket();
        d.sourcePath = dir.filePath("rocket.loft").toStdString();
        QVERIFY(QFile::copy(q(sharedPath("motors/RASAero_Motors.eng")), dir.filePath("rasaero.eng")));
        d.motorRef = "rasaero.eng#D13W";
        const std::optional<Motor> shown = resolveDesignMotor(d);
        QVERIFY(shown);
        QCOMPARE(q(shown->designation), QString("D13W"));
        QCOMPARE(q(resolveDesign(d).refs->motor->id()), q(shown->id()));
        const FlightSetup s = makeFlightSetup(resolveDesign(d));
        QCOMPARE(q(s.liftoffMotor().id()), q(shown->id()));
    }

    // A motor file in the current folder but not beside the design is not found: the error
    // names the design file, the field and the path looked for.
    void noCurrentFolderFallback()
    {
        QTemporaryDir designDir, cwdDir;
        QVERIFY(QFile::copy(q(sharedPath("motors/openrocket-examples/AT_K550W_822e1d4e.eng")), cwdDir.filePath("k550.eng")));
        const QString before = QDir::currentPath();
        QDir::setCurrent(cwdDir.path());
        Design d = simpleRocket();
        d.sourcePath = designDir.filePath("rocket.loft").toStdString();
        d.motorRef = "k550.eng";
        const InputError e = expectInputError([&] { resolveDesign(d); });
        const InputError shown = expectInputError([&] { resolveDesignMotor(d); });
        QDir::setCurrent(before);
        QCOMPARE(q(e.where().file), q(d.sourcePath));
        QCOMPARE(q(e.where().field), QString("motor"));
        QVERIFY2(q(e.message()).contains(designDir.filePath("k550.eng")), e.what());
        QCOMPARE(q(shown.what()), q(e.what()));
    }

    // A library id is a library id wherever the design is.
    void libraryId()
    {
        QTemporaryDir dir;
        Design d = simpleRocket();
        d.sourcePath = dir.filePath("rocket.loft").toStdString();
        d.motorRef = "AeroTech:K550W";
        QCOMPARE(q(resolveDesign(d).refs->motor->id()), QString("AeroTech:K550W"));
        d.motorRef = "AeroTech:K55OW";  // letter O: no such motor
        const InputError e = expectInputError([&] { resolveDesign(d); });
        QCOMPARE(q(e.where().file), q(d.sourcePath));
        QVERIFY2(q(e.message()).contains("K550W"), e.what());  // offered as a close match
    }

    // A missing table: the error names the table file; the design file is named when nothing
    // deeper did.
    void missingTableNamesTheFile()
    {
        QTemporaryDir dir;
        Design d = designIn(dir);
        d.options.dragTablePowerOff = "no-such-table.csv";
        const InputError e = expectInputError([&] { resolveDesign(d); });
        QVERIFY2(q(e.where().file).endsWith("no-such-table.csv"), e.what());
        d.options.dragTablePowerOff.clear();
        const InputError none = expectInputError([&] { resolveDesign(d); });
        QCOMPARE(q(none.where().file), q(d.sourcePath));
        QCOMPARE(q(none.where().field), QString("drag table"));
    }

    // makeFlightSetup reads no file: with every referenced file deleted after resolveDesign, the
    // flight is the one flown while they existed (and resolving again now fails, so the files
    // were needed).
    void setupOpensNoFile()
    {
        QTemporaryDir dir;
        const Design d = designIn(dir);
        const ResolvedDesign r = resolveDesign(d);
        const FlightResult before = simulateFlight(makeFlightSetup(r));
        QVERIFY(before.ok());
        for (const char* f : {"k550.eng", "cd.csv", "sounding.csv"})
            QVERIFY(QFile::remove(dir.filePath(f)));
        QVERIFY_THROWS_EXCEPTION(InputError, resolveDesign(d));
        const FlightResult after = simulateFlight(makeFlightSetup(r));
        QCOMPARE(after.apogee_m, before.apogee_m);
        QCOMPARE(after.flightTime_s, before.flightTime_s);
    }

    // Precedence of the air: weather file > atmosphere table > site values > ISA. References:
    // the weather file's surface values are those RocketPy's notebook prints for the same file,
    // site and time (env.info(): "Surface Temperature: 286.63 K"; surface wind 1.26 m/s from
    // 213.21 deg, bella_lui.loft's comment); the table's are its own rows, linear in altitude:
    // 20 C - 11 K * 407 / 1500 = 290.165 K; the site value is the design's 250 K.
    void weatherFileThenTableThenSite()
    {
        QTemporaryDir dir;
        Design d = bellaLuiIn(dir);
        const FlightSetup s = makeFlightSetup(resolveDesign(d));
        QVERIFY(std::fabs(s.atmosphere.at(407).temperature_K - 286.63) < 0.05);
        const WindSample w = s.wind.meanVelocityAt(0);
        QVERIFY(std::fabs(std::hypot(w.east_mps, w.north_mps) - 1.26) < 0.01);
        QVERIFY(std::fabs(fromDirectionOf(w) - 213.21) < 1.0);
        d.conditions.weatherFile.clear();
        QVERIFY(std::fabs(surfaceTemperature(d) - (293.15 - 11.0 * 407 / 1500)) < 1e-9);
        const FlightSetup noWeather = makeFlightSetup(resolveDesign(d));
        QVERIFY(std::fabs(noWeather.wind.meanSpeedAt(0) - 10.0) < 1e-12);  // the design's own wind
        d.conditions.atmosphereTable.clear();
        QVERIFY(std::fabs(surfaceTemperature(d) - 250.0) < 1e-9);
    }

    // The weather's errors name the design file and the design's field.
    void weatherErrorsNameTheDesignField_data()
    {
        QTest::addColumn<QString>("what");
        QTest::addColumn<QString>("field");
        QTest::newRow("missing file") << "missing" << "weather_file";
        QTest::newRow("no launch time") << "no time" << "launch_time_utc";
        QTest::newRow("time outside the file") << "late" << "launch_time_utc";
        QTest::newRow("window outside the file") << "window" << "launch_time_window";
        QTest::newRow("site outside the grid") << "far" << "latitude";
    }
    void weatherErrorsNameTheDesignField()
    {
        QFETCH(QString, what);
        QFETCH(QString, field);
        QTemporaryDir dir;
        Design d = bellaLuiIn(dir);
        LaunchConditions& c = d.conditions;
        if (what == "missing")
            c.weatherFile = "none.nc";
        else if (what == "no time")
            c.launchTime_s = NAN;
        else if (what == "late")
            c.launchTime_s = parseUtcTime("2020-02-23T12:00:00Z");  // the file ends 2020-02-22T18:00
        else if (what == "far")
            c.props.set(LaunchConditions::Latitude, degToRad(40.0));  // the grid is 46..48 N
        if (what == "window") {
            c.launchWindowStart_s = parseUtcTime("2020-02-22T12:00:00Z");
            c.launchWindowEnd_s = parseUtcTime("2020-02-22T20:00:00Z");
        }
        const InputError e = expectInputError([&] { resolveDesign(d); });
        QCOMPARE(q(e.where().file), q(d.sourcePath));
        QCOMPARE(q(e.where().field), field);
    }

    // A setup built for a reference the resolved design does not hold (a design changed after
    // resolving) is an InputError, not a silent default.
    void referencesMustMatch()
    {
        ResolvedDesign r = resolveDesign(simpleRocket());
        r.design.options.props.set(SimulationOptions::DragModel, SimulationOptions::DragTable);
        r.design.options.dragTablePowerOff = "cd.csv";
        const InputError e = expectInputError([&] { makeFlightSetup(r); });
        QCOMPARE(q(e.where().field), QString("drag table"));
    }
};

QTEST_GUILESS_MAIN(TestResolvedDesign)
#include "test_resolved_design.moc"
