// Named motor configurations read from a .loft file fly as the rocket they describe, by hand:
//  - the example two-stage rocket with "Sustainer only" (the booster switched off) flies exactly
//    as the one-stage design made by cutting the booster's <stage> out of the file's text, the
//    simulation's motor (the J350W) burning in the sustainer (model/MotorConfiguration.h: the
//    simulation's motor is the aft-most flying stage's);
//  - a configuration that gives the sustainer another motor and another ignition delay flies
//    exactly as the file edited by hand to carry them.
// Both designs pass through serializeLoft -> parseLoft, so the file form is what flies. "Exactly"
// is 1e-9 relative: the same rocket, the same arithmetic.
#include "FileText.h"
#include "io/LoftFile.h"
#include "model/Rocket.h"
#include "sim/FlightSetup.h"
#include "sim/FlightSimulator.h"
#include "sim/ResolvedDesign.h"

#include <QtTest>

#include <cmath>

using namespace loft;

namespace {

const std::string kExample = std::string(LOFT_RESOURCES_DIR) + "/examples/two-stage-hpr.loft";

// `text` with the first `from` replaced by `to`; fails the test if it is not there.
std::string replaced(std::string text, const std::string& from, const std::string& to)
{
    const auto pos = text.find(from);
    if (pos == std::string::npos)
        qFatal("text lacks %s", from.c_str());
    return text.replace(pos, from.size(), to);
}

// `text` without the lines from the one holding `begin` to the one holding the next `end`.
std::string cutLines(std::string text, const std::string& begin, const std::string& end)
{
    const auto b = text.find(begin);
    const auto e = text.find(end, b);
    if (b == std::string::npos || e == std::string::npos)
        qFatal("text lacks %s ... %s", begin.c_str(), end.c_str());
    const auto lineStart = text.rfind('\n', b) + 1;
    const auto lineEnd = text.find('\n', e) + 1;
    return text.erase(lineStart, lineEnd - lineStart);
}

// The design through its file form: written, read back.
Design throughFile(const Design& d)
{
    return parseLoft(serializeLoft(d), kExample);
}

FlightResult fly(const Design& d)
{
    const FlightResult r = simulateFlight(makeFlightSetup(resolveDesign(d)));
    if (!r.ok())
        qWarning("flight failed: %s", r.failureMessage.c_str());
    return r;
}

void compareFlights(const FlightResult& got, const FlightResult& want)
{
    QVERIFY(got.ok() && want.ok());
    qInfo("apogee %.12g m, by hand %.12g m; flight time %.12g s, by hand %.12g s", got.apogee_m,
          want.apogee_m, got.flightTime_s, want.flightTime_s);
    QVERIFY2(std::abs(got.apogee_m / want.apogee_m - 1) < 1e-9,
             qPrintable(QString("apogee %1 m, by hand %2 m").arg(got.apogee_m, 0, 'g', 15).arg(want.apogee_m, 0, 'g', 15)));
    QVERIFY(std::abs(got.maxVelocity_mps / want.maxVelocity_mps - 1) < 1e-9);
    QVERIFY(std::abs(got.flightTime_s / want.flightTime_s - 1) < 1e-9);
    QCOMPARE(got.events.size(), want.events.size());
    QCOMPARE(got.branches.size(), want.branches.size());
    for (size_t i = 0; i < got.branches.size(); ++i)
        QVERIFY(std::abs(got.branches[i].apogee_m / want.branches[i].apogee_m - 1) < 1e-9);
}

} // namespace

class TestConfigurationFlights : public QObject {
    Q_OBJECT

private slots:
    void sustainerOnlyFliesAsTheOneStageDesign()
    {
        const std::string text = loft::test::readText(kExample);
        QVERIFY(!text.empty());
        Design d = parseLoft(text, kExample);
        QCOMPARE(d.rocket->children().size(), size_t(2));
        const FlightResult asBuilt = fly(d);

        d.configurations.push_back({"Sustainer only", {"Booster"}});
        d.configuration = "Sustainer only";
        d.motorRef = "AeroTech:J350W";  // the simulation's motor: the sustainer's now
        const Design configured = throughFile(d);
        QCOMPARE(configured.configuration, std::string("Sustainer only"));

        // By hand: the booster's stage cut from the file, the J350W as the design's motor.
        std::string oneStage = cutLines(text, "<stage name=\"Booster\">", "</stage>");
        oneStage = replaced(oneStage, "<motor ref=\"AeroTech:K550W\" />", "<motor ref=\"AeroTech:J350W\" />");
        const Design byHand = parseLoft(oneStage, kExample);
        QCOMPARE(byHand.rocket->children().size(), size_t(1));

        const FlightResult got = fly(configured);
        compareFlights(got, fly(byHand));
        QVERIFY(got.branches.empty());  // nothing separates from a one-stage rocket
        // Not the rocket as built: the staged flight climbs far higher.
        qInfo("as built (two stages): apogee %.12g m", asBuilt.apogee_m);
        QVERIFY(asBuilt.ok() && asBuilt.apogee_m > 1.5 * got.apogee_m);
    }

    void anotherSustainerMotorFliesAsTheDesignEditedByHand()
    {
        const std::string text = loft::test::readText(kExample);
        Design d = parseLoft(text, kExample);
        const FlightResult asBuilt = fly(d);

        d.configurations.push_back({"Big sustainer", {}});
        MountMotor big;
        big.motorRef = "AeroTech:J570W";
        big.ignitionEvent = IgnitionEvent::LowerBurnout;
        big.ignitionDelay_s = 2;
        big.ejectionDelay_s = 0;
        big.plugged = true;
        static_cast<Stage&>(*d.rocket->child(0)).configurationMotors["Big sustainer"] = big;
        d.configuration = "Big sustainer";
        const Design configured = throughFile(d);

        // By hand: the sustainer's own motor and ignition delay edited in the file's text.
        std::string edited = replaced(text, "<motor ref=\"AeroTech:J350W\" />", "<motor ref=\"AeroTech:J570W\" />");
        edited = replaced(edited, "<ignition_delay sigma=\"0.1\">1</ignition_delay>",
                          "<ignition_delay sigma=\"0.1\">2</ignition_delay>");
        const Design byHand = parseLoft(edited, kExample);

        const FlightResult got = fly(configured);
        compareFlights(got, fly(byHand));
        QCOMPARE(got.branches.size(), size_t(1));  // the booster still separates
        qInfo("as built (J350W): apogee %.12g m", asBuilt.apogee_m);
        QVERIFY(std::abs(got.apogee_m - asBuilt.apogee_m) > 10);
    }
};

QTEST_APPLESS_MAIN(TestConfigurationFlights)
#include "test_configuration_flights.moc"
