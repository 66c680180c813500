// Single-flight XML report: well formed (pugixml), the documented schema, values read back
// equal to the flight's, deterministic, and the reader rejects what is not a report.
#include "NearCompare.h"
#include "io/LoftFile.h"
#include "report/ReportXml.h"
#include "sim/FlightSimulator.h"
#include "util/Angles.h"
#include "util/UtcTime.h"

#include <QtTest>

#include <pugixml.hpp>

#include <cmath>
#include <sstream>

using namespace loft;

namespace {

struct Flown {
    Design design;
    FlightSetup setup;
    FlightResult result;
};

Flown flyExample()
{
    Flown f;
    f.design = readLoftFile(std::string(LOFT_RESOURCES_DIR) + "/examples/l2-dual-deploy.loft");
    f.setup = makeFlightSetup(resolveDesign(f.design));
    f.result = simulateFlight(f.setup);
    return f;
}

std::string reportOf(const Flown& f)
{
    std::ostringstream s;
    writeFlightReportXml(f.design, f.setup, f.result, s);
    return s.str();
}

} // namespace

class TestReportXml : public QObject {
    Q_OBJECT
private slots:
    void wellFormedWithSchema()
    {
        const Flown f = flyExample();
        QVERIFY(f.result.ok());
        const std::string xml = reportOf(f);
        pugi::xml_document doc;
        QVERIFY(doc.load_string(xml.c_str()));
        const pugi::xml_node root = doc.document_element();
        QCOMPARE(std::string(root.name()), std::string("loft_report"));
        QCOMPARE(root.attribute("version").as_int(), kReportFormatVersion);
        QCOMPARE(std::string(root.attribute("kind").value()), std::string("flight"));
        for (const char* section : {"design", "conditions", "simulation", "dispersion", "motor", "rocket", "flight"})
            QVERIFY2(root.child(section), section);
        QCOMPARE(std::string(root.child("motor").attribute("id").value()), std::string("AeroTech:K550W"));
        QVERIFY(root.child("design").child("components").child("component"));
        QVERIFY(xml.find("nan") == std::string::npos && xml.find("inf\"") == std::string::npos);
    }

    void readsBackTheFlight()
    {
        const Flown f = flyExample();
        const ReportReadBack r = readReportXml(reportOf(f));
        QCOMPARE(r.kind, std::string("flight"));
        QCOMPARE(r.version, 1);
        // 15 significant digits: equal to 1e-14 relative.
        LOFT_COMPARE_REL(r.number("flight/summary/value[apogee_m]"), f.result.apogee_m, 1e-14);
        LOFT_COMPARE_REL(r.number("flight/summary/value[landing_east_m]"), f.result.landingEast_m, 1e-14);
        LOFT_COMPARE_REL(r.number("flight/summary/value[flight_time_s]"), f.result.flightTime_s, 1e-14);
        LOFT_COMPARE_REL(r.number("flight/summary/value[rail_exit_velocity_mps]"), f.result.railExitVelocity_mps, 1e-14);
        LOFT_COMPARE_REL(r.number("motor@total_impulse_ns"), f.setup.liftoffMotor().totalImpulse_ns(), 1e-14);
        LOFT_COMPARE_REL(r.number("rocket@dry_mass_kg"), f.setup.dry.mass_kg, 1e-14);
        QCOMPARE(r.texts.at("flight@ok"), std::string("true"));
        QCOMPARE(r.texts.at("flight/events/event[0]@type"), std::string("launch"));
        const size_t last = f.result.events.size() - 1;
        QCOMPARE(r.texts.at("flight/events/event[" + std::to_string(last) + "]@type"), std::string("ground_hit"));
        QCOMPARE(r.texts.at("flight/deployments/deployment[1]@name"), f.result.deployments.at(1).name);
        // Conditions in file units: the example's rail leans 5 deg toward 90 deg.
        LOFT_COMPARE_ABS(r.number("conditions/property[rail_angle]@value"), 5.0, 1e-12);
        QCOMPARE(r.texts.at("conditions/property[rail_angle]@unit"), std::string("deg"));
        LOFT_COMPARE_ABS(r.number("conditions/property[rail_azimuth]@value"), 90.0, 1e-12);
        LOFT_COMPARE_ABS(r.number("conditions/wind_levels/level[3]@from_deg"), 280.0, 1e-12);
        QCOMPARE(r.texts.at("simulation/property[drag_model]@value"), std::string("buildup"));
        QCOMPARE(r.texts.at("dispersion/property[enabled]@value"), std::string("true"));
        LOFT_COMPARE_ABS(r.number("dispersion/property[rail_azimuth]@value"), 5.0, 1e-12);
        QCOMPARE(r.texts.at("design@motor_ref"), std::string("AeroTech:K550W"));
        QCOMPARE(r.texts.at("design/components/component[0]@type"), std::string("rocket"));
    }

    // Issue 13: the report says which weather file, instant and site the flight flew.
    void weatherFileTimeAndSiteRecorded()
    {
        Flown f = flyExample();
        QVERIFY(!readReportXml(reportOf(f)).texts.count("conditions/weather_file@path"));
        f.design.conditions.weatherFile = "weather/day.nc";
        f.design.conditions.launchTime_s = parseUtcTime("2020-02-22T13:00:00Z", "t");
        f.design.conditions.launchWindowStart_s = parseUtcTime("2020-02-22T10:00:00Z", "t");
        f.design.conditions.launchWindowEnd_s = parseUtcTime("2020-02-22T16:00:00Z", "t");
        f.design.conditions.props.set(LaunchConditions::Latitude, degToRad(47.213476));
        f.design.conditions.props.set(LaunchConditions::Longitude, degToRad(9.003336));
        f.design.conditions.props.set(LaunchConditions::SiteElevation, 407.0);
        const ReportReadBack r = readReportXml(reportOf(f));
        QCOMPARE(r.texts.at("conditions/weather_file@path"), std::string("weather/day.nc"));
        QCOMPARE(r.texts.at("conditions/launch_time@utc"), std::string("2020-02-22T13:00:00Z"));
        QCOMPARE(r.texts.at("conditions/launch_time_window@start_utc"), std::string("2020-02-22T10:00:00Z"));
        QCOMPARE(r.texts.at("conditions/launch_time_window@end_utc"), std::string("2020-02-22T16:00:00Z"));
        LOFT_COMPARE_ABS(r.number("conditions/property[latitude]@value"), 47.213476, 1e-9);
        LOFT_COMPARE_ABS(r.number("conditions/property[longitude]@value"), 9.003336, 1e-9);
        LOFT_COMPARE_ABS(r.number("conditions/property[site_elevation]@value"), 407.0, 1e-12);
    }

    void dispersedValuesListedWithSigma()
    {
        Flown f = flyExample();
        Component* tube = f.design.rocket->child(0)->child(1);
        tube->setSigma(tube->props().indexOf("length"), 0.002);
        const ReportReadBack r = readReportXml(reportOf(f));
        // Components are listed in visit order with their index; find the tube by name.
        std::string path;
        for (int i = 0; i < 40 && path.empty(); ++i) {
            const std::string p = "design/components/component[" + std::to_string(i) + "]";
            if (r.texts.count(p + "@name") && r.texts.at(p + "@name") == tube->name())
                path = p;
        }
        QVERIFY(!path.empty());
        LOFT_COMPARE_ABS(r.number(path + "/property[length]@sigma"), 0.002, 1e-15);
        LOFT_COMPARE_ABS(r.number(path + "/property[length]@value"), tube->prop(tube->props().indexOf("length")), 1e-15);
    }

    void deterministicBytes()
    {
        const Flown f = flyExample();
        QCOMPARE(reportOf(f), reportOf(f));
    }

    // Never NaN in a report: a non-finite value is left out, and the reader rejects one.
    void nonFiniteNeverWritten()
    {
        Flown f = flyExample();
        f.result.apogee_m = NAN;
        f.result.maxMach = INFINITY;
        const ReportReadBack r = readReportXml(reportOf(f));
        QVERIFY(!r.has("flight/summary/value[apogee_m]"));
        QVERIFY(!r.has("flight/summary/value[max_mach]"));
        QVERIFY(r.has("flight/summary/value[flight_time_s]"));
        const std::string bad = "<loft_report version=\"1\" kind=\"flight\"><design/><conditions/><simulation/>"
                                "<dispersion/><flight><summary><value key=\"apogee_m\">nan</value></summary>"
                                "</flight></loft_report>";
        QVERIFY_EXCEPTION_THROWN(readReportXml(bad), InputError);
    }

    void failedFlightReport()
    {
        Flown f = flyExample();
        f.result.failure = FlightFailure::NeverLeftRail;
        f.result.failureMessage = "the rocket never left the rail";
        const ReportReadBack r = readReportXml(reportOf(f));
        QCOMPARE(r.texts.at("flight@ok"), std::string("false"));
        QCOMPARE(r.texts.at("flight@failure"), std::string("never_left_rail"));
        QCOMPARE(r.texts.at("flight@message"), f.result.failureMessage);
    }

    // A separated part whose flight failed says so in its <branch>; one that flew has no failure.
    void failedBranchReport()
    {
        Flown f = flyExample();
        FlightResult booster;
        booster.branchName = "Booster";
        booster.failure = FlightFailure::Timeout;
        booster.failureMessage = "the flight had not ended after 0.1 s";
        f.result.branches = {booster};
        const ReportReadBack r = readReportXml(reportOf(f));
        QCOMPARE(r.texts.at("flight@ok"), std::string("true"));
        QVERIFY(!r.texts.count("flight/branches/branch[0]@failure"));
        QCOMPARE(r.texts.at("flight/branches/branch[1]@name"), std::string("Booster"));
        QCOMPARE(r.texts.at("flight/branches/branch[1]@failure"), std::string("timeout"));
        QCOMPARE(r.texts.at("flight/branches/branch[1]@message"), booster.failureMessage);
    }

    void readerRejects_data()
    {
        QTest::addColumn<QString>("xml");
        QTest::addColumn<int>("line");
        QTest::newRow("malformed") << QString("<loft_report version=\"1\" kind=\"flight\">\n<design>\n</loft_report>") << 3;
        QTest::newRow("wrong root") << QString("<loft version=\"1\"/>") << 1;
        QTest::newRow("newer version") << QString("<loft_report version=\"2\" kind=\"flight\"/>") << 1;
        QTest::newRow("no version") << QString("<loft_report kind=\"flight\"/>") << 1;
        QTest::newRow("unknown kind") << QString("<loft_report version=\"1\" kind=\"x\"/>") << 1;
        QTest::newRow("missing section")
            << QString("<loft_report version=\"1\" kind=\"flight\">\n<design/><conditions/><simulation/>"
                       "<dispersion/>\n</loft_report>")
            << 1;
        QTest::newRow("duplicate path")
            << QString("<loft_report version=\"1\" kind=\"flight\"><design/><conditions/><simulation/><dispersion/>"
                       "<flight><summary>\n<value key=\"a\">1</value>\n<value key=\"a\">2</value></summary></flight>"
                       "</loft_report>")
            << 3;
    }
    void readerRejects()
    {
        QFETCH(QString, xml);
        QFETCH(int, line);
        try {
            readReportXml(xml.toStdString(), "r.xml");
            QFAIL("no error");
        } catch (const InputError& e) {
            QCOMPARE(e.where().file, std::string("r.xml"));
            QCOMPARE(e.where().line, line);
        }
    }
};

QTEST_APPLESS_MAIN(TestReportXml)
#include "test_report_xml.moc"
