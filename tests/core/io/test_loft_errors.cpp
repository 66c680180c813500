// .loft reading errors and warnings: every invalid value is an InputError naming the file, the
// line and the field; unknown elements only warn. The expected line of each case is found in the
// test's own XML text (the line holding a marker), independently of the reader's line map.
#include "io/LoftFile.h"
#include "TextLines.h"

#include <QtTest>

#include <string>

using namespace loft;
using loft::test::lineOf;

namespace {

const std::string kFile = "rocket.loft";

// Wraps body parts into a complete file; `parts` go inside the body tube named "Body".
std::string withParts(const std::string& stageParts)
{
    return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
           "<loft version=\"1\">\n"
           "  <rocket name=\"R\">\n"
           "    <stage name=\"S\">\n"
           "      <nosecone name=\"Nose\"><length>0.3</length></nosecone>\n"
           + stageParts
           + "    </stage>\n"
             "  </rocket>\n"
             "  <motor ref=\"Estes:C6\"/>\n"
             "</loft>\n";
}

std::string inBody(const std::string& bodyContent)
{
    return withParts("      <bodytube name=\"Body\">\n" + bodyContent + "      </bodytube>\n");
}

} // namespace

class TestLoftErrors : public QObject {
    Q_OBJECT

private slots:
    void invalidValueNamesFileLineField_data();
    void invalidValueNamesFileLineField();
    void badXmlGivesLine();
    void unknownThingsWarn();
    void lineNumbersWithBomAndCrLf();
};

void TestLoftErrors::invalidValueNamesFileLineField_data()
{
    QTest::addColumn<QString>("xml");
    QTest::addColumn<QString>("marker");   // text on the line the error must name
    QTest::addColumn<QString>("field");    // expected SourceLocation::field
    QTest::addColumn<QString>("message");  // part of the expected message

    auto row = [](const char* name, const std::string& xml, const char* marker, const char* field,
                  const char* message) {
        QTest::newRow(name) << QString::fromStdString(xml) << marker << field << message;
    };
    row("negative length", inBody("        <length>-0.1</length>\n"), "<length>-0.1", "Body/length",
        "must be greater than 0 m");
    row("zero diameter", inBody("        <outer_radius>0</outer_radius>\n"), "<outer_radius>0<",
        "Body/outer_radius", "must be greater than 0 m");
    row("fins without span",
        inBody("        <trapezoidfinset name=\"Fins\">\n"
               "          <span>0</span>\n"
               "        </trapezoidfinset>\n"),
        "<span>0<", "Fins/span", "must be greater than 0 m");
    row("freeform fins without span",
        inBody("        <freeformfinset name=\"Flat\">\n"
               "          <points><point x=\"0\" y=\"0\"/><point x=\"0.05\" y=\"0\"/>"
               "<point x=\"0.1\" y=\"0\"/></points>\n"
               "        </freeformfinset>\n"),
        "<points>", "Flat/points", "no span");
    row("freeform fins without points",
        inBody("        <freeformfinset name=\"Flat\">\n"
               "          <count>3</count>\n"
               "        </freeformfinset>\n"),
        "<freeformfinset", "Flat/points", "needs its <points>");
    row("freeform point not a number",
        inBody("        <freeformfinset name=\"Flat\">\n"
               "          <points>\n"
               "            <point x=\"0\" y=\"0\"/>\n"
               "            <point x=\"0.05\" y=\"high\"/>\n"
               "            <point x=\"0.1\" y=\"0\"/>\n"
               "          </points>\n"
               "        </freeformfinset>\n"),
        "y=\"high\"", "Flat/points", "'high' is not a number");
    row("lift-slope table Mach not increasing",
        inBody("        <trapezoidfinset name=\"Fins\">\n"
               "          <lift_slope_table>\n"
               "            <point mach=\"0.5\" slope=\"6\"/>\n"
               "            <point mach=\"0.3\" slope=\"6.2\"/>\n"
               "          </lift_slope_table>\n"
               "        </trapezoidfinset>\n"),
        "<lift_slope_table", "Fins/lift_slope_table", "must be 0 or more and increase");
    row("lift-slope table slope missing",
        inBody("        <trapezoidfinset name=\"Fins\">\n"
               "          <lift_slope_table>\n"
               "            <point mach=\"0.5\"/>\n"
               "          </lift_slope_table>\n"
               "        </trapezoidfinset>\n"),
        "<point mach=\"0.5\"/>", "Fins/lift_slope_table", "slope is missing");
    row("not a number", inBody("        <length>long</length>\n"), "<length>long", "Body/length",
        "'long' is not a number (in m)");
    row("decimal comma", inBody("        <length>0,5</length>\n"), "<length>0,5", "Body/length",
        "is not a number");
    row("unknown choice",
        withParts("      <transition name=\"Tail\">\n"
                  "        <shape>pointy</shape>\n"
                  "      </transition>\n"),
        "<shape>pointy", "Tail/shape", "'pointy' is not one of: conical, ogive");
    row("bad flag", inBody("        <motor_mount>yes</motor_mount>\n"), "<motor_mount>yes",
        "Body/motor_mount", "is not true or false");
    row("fractional count",
        inBody("        <trapezoidfinset name=\"Fins\">\n"
               "          <count>2.5</count>\n"
               "        </trapezoidfinset>\n"),
        "<count>2.5", "Fins/count", "whole number");
    // Angles are checked in degrees: the rail may lean at most 45 deg.
    row("angle out of range in degrees",
        "<loft version=\"1\">\n<conditions>\n  <rail_angle>60</rail_angle>\n"
        "</conditions>\n</loft>\n",
        "<rail_angle>60", "conditions/rail_angle", "must be at most 45 deg");
    row("negative sigma", inBody("        <length sigma=\"-0.01\">0.5</length>\n"),
        "sigma=\"-0.01\"", "Body/length", "sigma '-0.01' is not a number >= 0");
    row("sigma on a choice", inBody("        <finish sigma=\"1\">smooth</finish>\n"),
        "<finish sigma", "Body/finish", "cannot have a standard deviation");
    row("misplaced component",
        withParts("      <trapezoidfinset name=\"Loose fins\"/>\n"), "<trapezoidfinset",
        "S/trapezoidfinset", "a Trapezoidal fin set cannot be placed in a Stage");
    row("launch lug on a nose cone",
        "<loft version=\"1\">\n<rocket>\n<stage>\n<nosecone name=\"Nose\">\n"
        "<launchlug/>\n</nosecone>\n</stage>\n</rocket>\n</loft>\n",
        "<launchlug", "Nose/launchlug", "cannot be placed in a Nose cone");
    row("component outside rocket", "<loft version=\"1\">\n  <stage/>\n</loft>\n", "<stage",
        "stage", "must be inside <rocket>");
    row("wall thicker than radius",
        inBody("        <outer_radius>0.02</outer_radius>\n"
               "        <thickness>0.03</thickness>\n"),
        "<thickness>0.03", "Body/thickness", "larger than the outer radius");
    row("ring inner radius too big",
        inBody("        <centeringring name=\"Ring\">\n"
               "          <outer_radius>0.02</outer_radius>\n"
               "          <inner_radius>0.02</inner_radius>\n"
               "        </centeringring>\n"),
        "<inner_radius>0.02", "Ring/inner_radius", "not smaller than the outer radius");
    row("wind level speed",
        "<loft version=\"1\">\n<conditions>\n<wind_levels>\n"
        "<level altitude=\"0\" speed=\"3\" from=\"90\"/>\n"
        "<level altitude=\"500\" speed=\"-2\" from=\"90\"/>\n"
        "</wind_levels>\n</conditions>\n</loft>\n",
        "speed=\"-2\"", "conditions/wind_levels/speed", "between 0 and 200 m/s");
    row("wind level repeated",
        "<loft version=\"1\">\n<conditions>\n<wind_levels>\n"
        "<level altitude=\"100\" speed=\"3\" from=\"90\"/>\n"
        "<level altitude=\"100\" speed=\"4\" from=\"90\"/>\n"
        "</wind_levels>\n</conditions>\n</loft>\n",
        "speed=\"4\"", "conditions/wind_levels/altitude", "given twice");
    row("wind level missing attribute",
        "<loft version=\"1\">\n<conditions>\n<wind_levels>\n"
        "<level altitude=\"100\" speed=\"3\"/>\n"
        "</wind_levels>\n</conditions>\n</loft>\n",
        "<level", "conditions/wind_levels/from", "from is missing");
    row("launch time not UTC",
        "<loft version=\"1\">\n<conditions>\n  <launch_time_utc>2023-10-13T12:00:00+02:00</launch_time_utc>\n"
        "</conditions>\n</loft>\n",
        "<launch_time_utc>", "conditions/launch_time_utc", "UTC");
    row("launch time not a time",
        "<loft version=\"1\">\n<conditions>\n  <launch_time_utc>noon</launch_time_utc>\n"
        "</conditions>\n</loft>\n",
        "<launch_time_utc>", "conditions/launch_time_utc", "noon");
    row("launch window reversed",
        "<loft version=\"1\">\n<conditions>\n"
        "  <launch_time_window start=\"2023-10-13T15:00:00Z\" end=\"2023-10-13T12:00:00Z\"/>\n"
        "</conditions>\n</loft>\n",
        "<launch_time_window", "conditions/launch_time_window", "before start");
    row("launch window without end",
        "<loft version=\"1\">\n<conditions>\n"
        "  <launch_time_window start=\"2023-10-13T15:00:00Z\"/>\n"
        "</conditions>\n</loft>\n",
        "<launch_time_window", "conditions/launch_time_window", "needs both start and end");
    row("simulation value",
        "<loft version=\"1\">\n<simulation>\n  <rtol>0.5</rtol>\n</simulation>\n</loft>\n",
        "<rtol>", "simulation/rtol", "must be at most 0.01");
    row("dispersion value",
        "<loft version=\"1\">\n<dispersion>\n  <runs>0</runs>\n</dispersion>\n</loft>\n",
        "<runs>", "dispersion/runs", "must be at least 1");
    row("not a loft file", "<?xml version=\"1.0\"?>\n<openrocket version=\"1.9\"/>\n",
        "<openrocket", "loft", "not a Loft design file");
    row("missing version", "<?xml version=\"1.0\"?>\n\n<loft>\n</loft>\n", "<loft>",
        "loft/version", "needs a format version");
    row("newer version", "<?xml version=\"1.0\"?>\n<loft version=\"3\">\n</loft>\n",
        "<loft version", "loft/version", "written by a newer Loft");
}

void TestLoftErrors::invalidValueNamesFileLineField()
{
    QFETCH(QString, xml);
    QFETCH(QString, marker);
    QFETCH(QString, field);
    QFETCH(QString, message);
    const std::string text = xml.toStdString();
    const std::string mark = marker.toStdString();
    const std::string fieldS = field.toStdString();
    const std::string msg = message.toStdString();
    const int line = lineOf(text, mark);
    QVERIFY2(line > 0, mark.c_str());
    try {
        parseLoft(text, kFile);
        QFAIL("expected InputError");
    } catch (const InputError& e) {
        const std::string what = e.what();
        QCOMPARE(e.where().file, kFile);
        QCOMPARE(e.where().line, line);
        QCOMPARE(e.where().field, fieldS);
        const std::string prefix = kFile + ":" + std::to_string(line) + ": " + fieldS + ": ";
        QVERIFY2(what.rfind(prefix, 0) == 0, what.c_str());
        QVERIFY2(what.find(msg) != std::string::npos, what.c_str());
    }
}

void TestLoftErrors::badXmlGivesLine()
{
    const std::string text = inBody("        <length>0.5</lenth>\n");
    const int line = lineOf(text, "</lenth>");
    try {
        parseLoft(text, kFile);
        QFAIL("expected InputError");
    } catch (const InputError& e) {
        QCOMPARE(e.where().line, line);
        const std::string what = e.what();
        QVERIFY2(what.rfind(kFile + ":" + std::to_string(line) + ": XML: not well-formed", 0) == 0,
                 what.c_str());
    }
    try {
        parseLoft("", kFile);
        QFAIL("expected InputError");
    } catch (const InputError& e) {
        QCOMPARE(e.where().file, kFile);
    }
}

void TestLoftErrors::unknownThingsWarn()
{
    const std::string withExtras =
        "<loft version=\"1\">\n"
        "  <rocket name=\"R\">\n"
        "    <stage name=\"S\">\n"
        "      <nosecone name=\"Nose\"><length>0.3</length></nosecone>\n"
        "      <bodytube name=\"Body\" colour=\"blue\">\n"
        "        <length>0.4</length>\n"
        "        <wobble>3</wobble>\n"
        "        <length>0.5</length>\n"
        "        <decal colour=\"red\"/>\n"
        "      </bodytube>\n"
        "    </stage>\n"
        "  </rocket>\n"
        "  <launchpad size=\"big\"/>\n"
        "  <motor ref=\"Estes:C6\"/>\n"
        "</loft>\n"
        "<!-- trailing comment -->\n";
    Warnings w;
    const Design d = parseLoft(withExtras, kFile, &w);
    const Component& body = *d.rocket->child(0)->child(1);
    QCOMPARE(body.props().get("length"), 0.5);  // the last of two wins
    QCOMPARE(d.motorRef, std::string("Estes:C6"));

    struct Expect { const char* marker; const char* field; const char* message; };
    const Expect expect[] = {
        {"colour=\"blue\"", "Body", "unknown attribute 'colour'"},
        {"<wobble>", "Body/wobble", "unknown element in <bodytube> ignored"},
        {"<length>0.5", "Body/length", "given twice"},
        {"<decal", "Body/decal", "unknown element"},
        {"<launchpad", "launchpad", "unknown element in <loft> ignored"},
    };
    QCOMPARE(w.size(), std::size(expect));
    for (size_t i = 0; i < w.size(); ++i) {
        QCOMPARE(w[i].where.file, kFile);
        QCOMPARE(w[i].where.line, lineOf(withExtras, expect[i].marker));
        QCOMPARE(w[i].where.field, std::string(expect[i].field));
        QVERIFY2(w[i].message.find(expect[i].message) != std::string::npos, w[i].text().c_str());
        const std::string prefix = kFile + ":" + std::to_string(w[i].where.line) + ": ";
        QVERIFY(w[i].text().rfind(prefix, 0) == 0);
    }
    // Without a warning list, reading still succeeds.
    QCOMPARE(parseLoft(withExtras, kFile).rocket->child(0)->childCount(), size_t(2));
}

void TestLoftErrors::lineNumbersWithBomAndCrLf()
{
    std::string text = inBody("        <length>-1</length>\n");
    const int line = lineOf(text, "<length>-1");
    std::string crlf;
    for (char c : text) {
        if (c == '\n')
            crlf += '\r';
        crlf += c;
    }
    const std::string variants[] = {"\xEF\xBB\xBF" + text, crlf, "\xEF\xBB\xBF" + crlf};
    for (const std::string& v : variants) {
        try {
            parseLoft(v, kFile);
            QFAIL("expected InputError");
        } catch (const InputError& e) {
            QCOMPARE(e.where().line, line);
            QCOMPARE(e.where().field, std::string("Body/length"));
        }
    }
}

QTEST_APPLESS_MAIN(TestLoftErrors)
#include "test_loft_errors.moc"
