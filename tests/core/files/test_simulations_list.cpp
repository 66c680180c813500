// A design's simulations list: the .loft format (round trip, older files without a list, errors
// naming file and line), switching the active simulation, choosing one by name or number, and an
// .ork's stored simulations becoming the list with OpenRocket's results.
// References: hand-written .loft text with known values (docs/design-format.md, "Simulations"),
// byte equality of write -> read -> write, and OpenRocket's stored results of the example
// "3D printable nose cone and fins" as ../shared/openrocket/stored-results.csv lists them
// (five simulations, Estes A8-3 / B6-4 / C6-3 / C6-5 / C6-7).
#include "ExpectInputError.h"
#include "files/DesignFiles.h"
#include "io/LoftFile.h"
#include "model/Simulations.h"
#include "sim/FlightSetup.h"
#include "sim/ResolvedDesign.h"
#include "sim/FlightSimulator.h"

#include "NearCompare.h"

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace loft;
using loft::test::expectInputError;
using loft::test::sharedPath;

namespace {

const char* const kFile = "list.loft";

// A file as written before there was a list: conditions and options only.
const char* const kOldFile = R"(<?xml version="1.0"?>
<loft version="1">
  <motor ref="Estes:C6" />
  <conditions><rail_length>2.5</rail_length></conditions>
  <simulation><motor_delay>5</motor_delay></simulation>
</loft>
)";

Design twoSimulations()
{
    Design d;
    d.motorRef = "Estes:C6";
    d.conditions.props.set(LaunchConditions::RailLength, 2.5);
    d.simulations[0].name = "Calm";
    d.simulations[0].openRocket.apogee_m = 243.099;
    SimulationCase windy = captureSimulation(d, "Windy & gusty");
    windy.motorRef = "Estes:B6";
    windy.conditions.props.set(LaunchConditions::WindSpeed, 6.0);
    windy.conditions.windLevels.push_back({100, 8, 0.5});
    windy.options.props.set(SimulationOptions::Rtol, 1e-7);
    windy.options.props.set(SimulationOptions::MotorPlugged, 1);
    d.simulations.push_back(windy);
    return d;
}

} // namespace

class TestSimulationsList : public QObject {
    Q_OBJECT
private slots:
    void olderFileGetsOneSimulationFromItsSettings()
    {
        const Design d = parseLoft(kOldFile, kFile);
        QCOMPARE(int(d.simulations.size()), 1);
        QCOMPARE(d.activeSimulation, 0);
        QCOMPARE(d.simulations[0].name, std::string("Simulation 1"));
        QCOMPARE(d.simulations[0].motorRef, std::string("Estes:C6"));
        QCOMPARE(d.simulations[0].conditions.get(LaunchConditions::RailLength), 2.5);
        QCOMPARE(d.simulations[0].options.get(SimulationOptions::MotorDelay), 5.0);
        QVERIFY(!d.simulations[0].openRocket.any());
    }

    void roundTripKeepsEverySimulation()
    {
        const Design d = twoSimulations();
        const std::string once = serializeLoft(d);
        const Design back = parseLoft(once, kFile);
        QCOMPARE(serializeLoft(back), once);
        QCOMPARE(int(back.simulations.size()), 2);
        QCOMPARE(back.simulations[0].name, std::string("Calm"));
        QCOMPARE(back.simulations[1].name, std::string("Windy & gusty"));
        QCOMPARE(back.simulations[0].openRocket.apogee_m, 243.099);
        QVERIFY(std::isnan(back.simulations[0].openRocket.maxVelocity_mps));
        const SimulationCase& w = back.simulations[1];
        QCOMPARE(w.motorRef, std::string("Estes:B6"));
        QCOMPARE(w.conditions.get(LaunchConditions::WindSpeed), 6.0);
        QCOMPARE(w.conditions.get(LaunchConditions::RailLength), 2.5);
        QCOMPARE(int(w.conditions.windLevels.size()), 1);
        QCOMPARE(w.conditions.windLevels[0].speed_mps, 8.0);
        QCOMPARE(w.options.get(SimulationOptions::Rtol), 1e-7);
        QCOMPARE(w.options.get(SimulationOptions::MotorPlugged), 1.0);
        // The active one's settings are the design's own.
        QCOMPARE(back.motorRef, std::string("Estes:C6"));
        QCOMPARE(back.conditions.get(LaunchConditions::WindSpeed), 0.0);
    }

    void loftResultsAreWrittenAndRead()
    {
        // Loft's last results of each case (docs/design-format.md, "<loft>"), the active one's
        // too: status, inputs digest, message and the summary values by key, back unchanged.
        Design d = twoSimulations();
        d.simulations[0].loft = {SavedFlightResults::Status::Flown, "ab12", "", {{"apogee_m", 238.512},
                                                                            {"max_velocity_mps", 81.903}}};
        d.simulations[1].loft = {SavedFlightResults::Status::Failed, "cd34", "tumbled & \"lost\"", {{"apogee_m", 12.5}}};
        const std::string once = serializeLoft(d);
        QVERIFY(once.find("<loft status=\"flown\" inputs=\"ab12\" apogee_m=\"238.512\" max_velocity_mps=\"81.903\" />")
                != std::string::npos);
        const Design back = parseLoft(once, kFile);
        QCOMPARE(serializeLoft(back), once);
        const SavedFlightResults& a = back.simulations[0].loft;
        QCOMPARE(a.status, SavedFlightResults::Status::Flown);
        QCOMPARE(a.inputs, std::string("ab12"));
        QCOMPARE(a.value("apogee_m"), 238.512);
        QCOMPARE(a.value("max_velocity_mps"), 81.903);
        QVERIFY(std::isnan(a.value("drift_m")));
        const SavedFlightResults& b = back.simulations[1].loft;
        QCOMPARE(b.status, SavedFlightResults::Status::Failed);
        QCOMPARE(b.message, std::string("tumbled & \"lost\""));
        QCOMPARE(b.value("apogee_m"), 12.5);
        // A case never flown writes no <loft>.
        d.simulations[1].loft = {};
        QVERIFY(serializeLoft(d).find("cd34") == std::string::npos);
    }

    // Export as .ork writes every simulation of the list (each its motor configuration, delay
    // and launch conditions), and the list comes back from the file: "A simple model rocket"
    // holds five (../shared/openrocket/stored-results.csv: Estes A8-3, B4-4, C6-3, C6-5, C6-7).
    void orkExportWritesEverySimulation()
    {
        Warnings w;
        Design a = openDesign(sharedPath("openrocket/examples/A simple model rocket.ork"), &w, "2");
        QCOMPARE(int(a.simulations.size()), 5);
        QCOMPARE(a.activeSimulation, 1);
        // A launch condition of a simulation that is not the active one, to see it come back.
        a.simulations[3].conditions.props.set(LaunchConditions::WindSpeed, 6.5);
        QTemporaryDir dir;
        const std::string path = (dir.path() + "/all.ork").toStdString();
        saveDesign(a, path, &w);
        const Design b = openDesign(path, &w);
        QCOMPARE(int(b.simulations.size()), 5);
        // The active simulation's configuration is OpenRocket's default (Loft's .ork reader opens
        // the first simulation unless told which).
        QFile f(QString::fromStdString(path));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QVERIFY(f.readAll().contains("<motorconfiguration configid=\"6c6f6674-0000-4000-8000-000000000002\" default=\"true\">"));
        const double delays[] = {3, 4, 3, 5, 7};
        for (int i = 0; i < 5; ++i) {
            const Design sa = simulationDesign(a, i), sb = simulationDesign(b, i);
            QCOMPARE(b.simulations[static_cast<size_t>(i)].name, a.simulations[static_cast<size_t>(i)].name);
            QVERIFY(sa.motor && sb.motor);
            QCOMPARE(sb.motor->designation, sa.motor->designation);
            QCOMPARE(sb.motor->digest, sa.motor->digest);
            LOFT_COMPARE_ABS(sb.options.get(SimulationOptions::MotorDelay), delays[i], 1e-12);
            LOFT_COMPARE_ABS(sb.conditions.get(LaunchConditions::WindSpeed), sa.conditions.get(LaunchConditions::WindSpeed),
                             1e-12);
        }
        QVERIFY(simulationDesign(b, 0).motor->designation.find("A8") != std::string::npos);
        QVERIFY(simulationDesign(b, 1).motor->designation.find("B4") != std::string::npos);
        LOFT_COMPARE_ABS(simulationDesign(b, 3).conditions.get(LaunchConditions::WindSpeed), 6.5, 1e-12);
    }

    void activeSimulationIsWrittenAndRead()
    {
        Design d = twoSimulations();
        activateSimulation(d, 1);
        QCOMPARE(d.motorRef, std::string("Estes:B6"));
        QCOMPARE(d.conditions.get(LaunchConditions::WindSpeed), 6.0);
        const Design back = parseLoft(serializeLoft(d), kFile);
        QCOMPARE(back.activeSimulation, 1);
        QCOMPARE(back.motorRef, std::string("Estes:B6"));
        // The first keeps its settings while inactive.
        QCOMPARE(back.simulations[0].motorRef, std::string("Estes:C6"));
        QCOMPARE(back.simulations[0].conditions.get(LaunchConditions::WindSpeed), 0.0);
        Design again = back;
        activateSimulation(again, 0);
        QCOMPARE(again.motorRef, std::string("Estes:C6"));
        QCOMPARE(again.simulations[1].conditions.get(LaunchConditions::WindSpeed), 6.0);
    }

    void findByNameOrNumber()
    {
        const Design d = twoSimulations();
        QCOMPARE(findSimulation(d, "Windy & gusty"), 1);
        QCOMPARE(findSimulation(d, "1"), 0);
        QCOMPARE(findSimulation(d, "2"), 1);
        QCOMPARE(findSimulation(d, "3"), -1);
        QCOMPARE(findSimulation(d, "calm"), -1);
        QCOMPARE(describeSimulations(d), std::string("1 'Calm', 2 'Windy & gusty'"));
    }

    void openDesignSelectsALoftSimulation()
    {
        QTemporaryDir dir;
        const std::string path = dir.filePath("two.loft").toStdString();
        writeLoftFile(twoSimulations(), path);
        const Design windy = openDesign(path, nullptr, "Windy & gusty");
        QCOMPARE(windy.activeSimulation, 1);
        QCOMPARE(windy.conditions.get(LaunchConditions::WindSpeed), 6.0);
        QCOMPARE(openDesign(path, nullptr, "2").motorRef, std::string("Estes:B6"));
        const InputError e = expectInputError([&] { openDesign(path, nullptr, "Stormy"); });
        QCOMPARE(e.where().file, path);
        QCOMPARE(e.where().field, std::string("simulation"));
        QVERIFY2(e.message().find("1 'Calm', 2 'Windy & gusty'") != std::string::npos, e.what());
    }

    void badListsNameFileAndLine_data()
    {
        QTest::addColumn<QString>("list");
        QTest::addColumn<QString>("field");
        QTest::newRow("empty") << "<simulations/>" << "simulations";
        QTest::newRow("active out of range") << "<simulations active=\"3\"><case name=\"A\"/></simulations>"
                                             << "simulations/active";
        QTest::newRow("twice the same name")
            << "<simulations><case name=\"A\"/>\n<case name=\"A\"/></simulations>" << "simulations/case 2/name";
        QTest::newRow("no name") << "<simulations><case/></simulations>" << "simulations/case 1/name";
        QTest::newRow("stored result not a number")
            << "<simulations><case name=\"A\"><openrocket apogee=\"high\"/></case></simulations>"
            << "simulations/case 1/openrocket/apogee";
        QTest::newRow("Loft's result not a number")
            << "<simulations><case name=\"A\"><loft status=\"flown\" inputs=\"x\" apogee_m=\"nan\"/></case></simulations>"
            << "simulations/case 1/loft/apogee_m";
        QTest::newRow("Loft's result of no status")
            << "<simulations><case name=\"A\"><loft status=\"done\" inputs=\"x\"/></case></simulations>"
            << "simulations/case 1/loft/status";
    }

    void badListsNameFileAndLine()
    {
        QFETCH(QString, list);
        QFETCH(QString, field);
        const std::string text = "<?xml version=\"1.0\"?>\n<loft version=\"1\">\n" + list.toStdString() + "\n</loft>\n";
        const InputError e = expectInputError([&] { parseLoft(text, kFile); });
        QCOMPARE(e.where().file, std::string(kFile));
        QVERIFY(e.where().line >= 3);
        QCOMPARE(QString::fromStdString(e.where().field), field);
    }

    // Every stored simulation of an .ork becomes an entry with OpenRocket's results (the CSV's
    // numbers), and each entry flies its own motor: Loft's apogee of each is within the 5 % the
    // OpenRocket validation allows (tests/validation/test_openrocket_validation.cpp).
    void orkSimulationsBecomeTheList()
    {
        const std::string path = sharedPath("openrocket/examples/3D printable nose cone and fins.ork");
        Warnings w;
        const Design d = openDesign(path, &w, "2");
        QCOMPARE(int(d.simulations.size()), 5);
        QCOMPARE(d.activeSimulation, 1);
        struct Row { const char* name; double apogee, vmax, tApogee, delay, ground; };
        const Row rows[] = {
            {"Simulation 1", 38.733, 24.764, 3.085, 2.356, 4.691},
            {"Simulation 2", 112.011, 48.501, 4.912, 4.056, 4.696},
            {"Simulation 3 - too short delay", 243.099, 83.142, 5.431, 5.565, 4.814},
            {"Simulation 4", 271.985, 83.16, 7.184, 5.57, 4.76},
            {"Simulation 5", 272.559, 83.143, 7.443, 5.583, 4.665},
        };
        for (int i = 0; i < 5; ++i) {
            const SimulationCase& c = d.simulations[static_cast<size_t>(i)];
            QCOMPARE(c.name, std::string(rows[i].name));
            LOFT_COMPARE_ABS(c.openRocket.apogee_m, rows[i].apogee, 5e-4);
            LOFT_COMPARE_ABS(c.openRocket.maxVelocity_mps, rows[i].vmax, 5e-4);
            LOFT_COMPARE_ABS(c.openRocket.timeToApogee_s, rows[i].tApogee, 5e-4);
            LOFT_COMPARE_ABS(c.openRocket.optimumDelay_s, rows[i].delay, 5e-4);
            LOFT_COMPARE_ABS(c.openRocket.groundHitVelocity_mps, rows[i].ground, 5e-4);
            const Design flown = simulationDesign(d, i);
            const FlightResult r = simulateFlight(makeFlightSetup(resolveDesign(flown)));
            QVERIFY(r.ok());
            QVERIFY2(std::abs(r.apogee_m / rows[i].apogee - 1) < 0.05,
                     qPrintable(QString("%1: Loft %2 m, OpenRocket %3 m").arg(rows[i].name).arg(r.apogee_m).arg(rows[i].apogee)));
        }
    }
};

QTEST_APPLESS_MAIN(TestSimulationsList)
#include "test_simulations_list.moc"
