// Named motor configurations in the .loft file (io/LoftConfigurations.h, docs/design-format.md
// "Motor configurations"): a hand-written file reads into the values it states, write -> read ->
// write gives the same bytes, a design without configurations writes none of it, and every
// invalid reference is an InputError naming the file, the line (found in the test's own text by
// a marker, independently of the reader's line map) and the field.
#include "io/LoftFile.h"
#include "ExpectInputError.h"
#include "TextLines.h"
#include "model/PodSet.h"
#include "model/RecoveryDevice.h"
#include "model/Rocket.h"

#include <QtTest>

#include <string>

using namespace loft;
using loft::test::lineOf;

namespace {

const std::string kFile = "configs.loft";

// Two stages; the sustainer's entry for "Big" gives it another motor and other numbers, the pod
// set on the booster is empty in "Big", the booster set flies another motor in it; "Sustainer
// only" switches the booster off (and the booster set by name); the active case flies "Big", the
// second "Sustainer only". In "Big" the booster separates at burnout + 1.5 s and the sustainer's
// parachute opens at 150 m; in "Sustainer only" the booster set never separates (its delay left
// out: the default 0).
const std::string kDesign = R"(<?xml version="1.0" encoding="UTF-8"?>
<loft version="2">
  <rocket name="R">
    <stage name="Sustainer">
      <motor ref="Estes:C6" />
      <motor configuration="Big" ref="AeroTech:F20">
        <ignition_event>lower_burnout</ignition_event>
        <ignition_delay>0.5</ignition_delay>
        <motor_delay>7</motor_delay>
        <motor_plugged>true</motor_plugged>
        <dry_mass>0.05</dry_mass>
      </motor>
      <bodytube name="Upper">
        <parachute name="Main">
          <deployment configuration="Big">
            <deploy_event>altitude</deploy_event>
            <deploy_delay>0</deploy_delay>
            <deploy_altitude>150</deploy_altitude>
          </deployment>
        </parachute>
      </bodytube>
    </stage>
    <stage name="Booster">
      <separation configuration="Big">
        <separation_event>burnout</separation_event>
        <separation_delay>1.5</separation_delay>
      </separation>
      <bodytube name="Lower">
        <podset name="Pods">
          <motor ref="Estes:A8" />
          <motor configuration="Big" />
          <bodytube name="Pod body" />
        </podset>
        <boosterset name="Strap-ons">
          <motor ref="Estes:B6" />
          <motor configuration="Big" ref="Estes:D12">
            <motor_delay>3</motor_delay>
          </motor>
          <separation configuration="Sustainer only">
            <separation_event>never</separation_event>
          </separation>
          <bodytube name="Strap-on body" />
        </boosterset>
      </bodytube>
    </stage>
  </rocket>
  <motor ref="Estes:D12" />
  <configurations active="Big">
    <configuration name="Big" />
    <configuration name="Sustainer only">
      <inactive_stage>Booster</inactive_stage>
      <inactive_stage>Strap-ons</inactive_stage>
    </configuration>
  </configurations>
  <simulations active="1">
    <case name="Nominal" />
    <case name="Upper" configuration="Sustainer only">
      <motor ref="Estes:C6" />
    </case>
  </simulations>
</loft>
)";

// kDesign with `from` replaced by `to` (which must occur).
std::string edited(const std::string& from, const std::string& to)
{
    std::string s = kDesign;
    const auto pos = s.find(from);
    if (pos == std::string::npos)
        qFatal("test text lacks %s", from.c_str());
    return s.replace(pos, from.size(), to);
}

const Stage& stage(const Design& d, size_t i)
{
    return static_cast<const Stage&>(*d.rocket->child(i));
}

const PodSet& setNamed(const Design& d, const std::string& name)
{
    const PodSet* found = nullptr;
    d.rocket->visit([&](const Component& c) {
        if (isInstanceSet(c.type()) && c.name() == name)
            found = &static_cast<const PodSet&>(c);
    });
    if (!found)
        qFatal("no set %s", name.c_str());
    return *found;
}

void checkAsWritten(const Design& d)
{
    QCOMPARE(d.configurations.size(), size_t(2));
    QCOMPARE(d.configurations[0].name, std::string("Big"));
    QVERIFY(d.configurations[0].inactiveStages.empty());
    QCOMPARE(d.configurations[1].name, std::string("Sustainer only"));
    QCOMPARE(d.configurations[1].inactiveStages, (std::vector<std::string>{"Booster", "Strap-ons"}));
    QCOMPARE(d.configuration, std::string("Big"));
    // The sustainer: its own motor, and its entry for "Big" with every number of the file.
    const Stage& s = stage(d, 0);
    QCOMPARE(s.motorRef, std::string("Estes:C6"));
    QCOMPARE(s.configurationMotors.size(), size_t(1));
    const MountMotor& big = s.configurationMotors.at("Big");
    QCOMPARE(big.motorRef, std::string("AeroTech:F20"));
    QCOMPARE(big.ignitionEvent, IgnitionEvent::LowerBurnout);
    QCOMPARE(big.ignitionDelay_s, 0.5);
    QCOMPARE(big.ejectionDelay_s, 7.0);
    QVERIFY(big.plugged);
    QCOMPARE(*big.motorSettings.dryMass_kg, 0.05);
    // The pod set is empty in "Big"; the booster set flies a D12 with a 3 s delay, not plugged
    // (left out: its default).
    const PodSet& pods = setNamed(d, "Pods");
    QCOMPARE(pods.motorRef, std::string("Estes:A8"));
    QVERIFY(pods.configurationMotors.at("Big").empty());
    const MountMotor& strap = setNamed(d, "Strap-ons").configurationMotors.at("Big");
    QCOMPARE(strap.motorRef, std::string("Estes:D12"));
    QCOMPARE(strap.ejectionDelay_s, 3.0);
    QVERIFY(!strap.plugged);
    // The separation and deployment entries, each on its part.
    QCOMPARE(stage(d, 0).configurationSeparations.size(), size_t(0));
    const Stage& booster = stage(d, 1);
    QCOMPARE(booster.configurationSeparations.size(), size_t(1));
    QCOMPARE(booster.configurationSeparations.at("Big").event, SeparationEvent::Burnout);
    QCOMPARE(booster.configurationSeparations.at("Big").delay_s, 1.5);
    const auto& strapOns = static_cast<const BoosterSet&>(setNamed(d, "Strap-ons"));
    QCOMPARE(strapOns.configurationSeparations.size(), size_t(1));
    QCOMPARE(strapOns.configurationSeparations.at("Sustainer only").event, SeparationEvent::Never);
    QCOMPARE(strapOns.configurationSeparations.at("Sustainer only").delay_s, 0.0);
    const auto& main = static_cast<const RecoveryDevice&>(*stage(d, 0).child(0)->child(0));
    QCOMPARE(main.configurationDeployments.size(), size_t(1));
    const Deployment& at150 = main.configurationDeployments.at("Big");
    QCOMPARE(at150.event, DeployEvent::Altitude);
    QCOMPARE(at150.altitude_m, 150.0);
    QCOMPARE(at150.delay_s, 0.0);
    // The cases: the active one flies the design's configuration, the other its own.
    QCOMPARE(d.simulations.size(), size_t(2));
    QCOMPARE(d.simulations[0].configuration, std::string("Big"));
    QCOMPARE(d.simulations[1].configuration, std::string("Sustainer only"));
}

} // namespace

class TestLoftConfigurations : public QObject {
    Q_OBJECT

private slots:
    void readsAsHandWritten()
    {
        Warnings w;
        const Design d = parseLoft(kDesign, kFile, &w);
        QVERIFY2(w.empty(), w.empty() ? "" : w.front().text().c_str());
        checkAsWritten(d);
    }

    void roundTripIsByteIdentical()
    {
        const std::string once = serializeLoft(parseLoft(kDesign, kFile));
        Warnings w;
        const Design again = parseLoft(once, kFile, &w);
        QVERIFY2(w.empty(), w.empty() ? "" : w.front().text().c_str());
        checkAsWritten(again);
        QCOMPARE(serializeLoft(again), once);
        // The forms docs/design-format.md shows: the entry's configuration before its ref, an
        // empty mount as a bare element, the active case's configuration on the list only.
        QVERIFY(once.find("<motor configuration=\"Big\" ref=\"AeroTech:F20\">") != std::string::npos);
        QVERIFY(once.find("<motor configuration=\"Big\" />") != std::string::npos);
        QVERIFY(once.find("<separation configuration=\"Big\">") != std::string::npos);
        QVERIFY(once.find("<deployment configuration=\"Big\">") != std::string::npos);
        QVERIFY(once.find("<configurations active=\"Big\">") != std::string::npos);
        QVERIFY(once.find("<case name=\"Nominal\" />") != std::string::npos);
        QVERIFY(once.find("<case name=\"Upper\" configuration=\"Sustainer only\">") != std::string::npos);
    }

    void switchingTheActiveCaseMovesItsConfiguration()
    {
        Design d = parseLoft(kDesign, kFile);
        d.activeSimulation = 1;
        d.configuration = d.simulations[1].configuration;
        d.motorRef = d.simulations[1].motorRef;
        const Design back = parseLoft(serializeLoft(d), kFile);
        QCOMPARE(back.configuration, std::string("Sustainer only"));
        QCOMPARE(back.simulations[0].configuration, std::string("Big"));
    }

    void designWithoutConfigurationsWritesNone()
    {
        Design d = parseLoft(kDesign, kFile);
        d.configurations.clear();
        d.configuration.clear();
        for (SimulationCase& c : d.simulations)
            c.configuration.clear();
        d.rocket->visitMutable([](Component& c) {
            if (c.type() == ComponentType::Stage)
                static_cast<Stage&>(c).configurationMotors.clear();
            else if (isInstanceSet(c.type()))
                static_cast<PodSet&>(c).configurationMotors.clear();
            if (c.type() == ComponentType::Stage)
                static_cast<Stage&>(c).configurationSeparations.clear();
            else if (c.type() == ComponentType::BoosterSet)
                static_cast<BoosterSet&>(c).configurationSeparations.clear();
            else if (auto* r = dynamic_cast<RecoveryDevice*>(&c))
                r->configurationDeployments.clear();
        });
        const std::string text = serializeLoft(d);
        QVERIFY(text.find("configuration") == std::string::npos);
    }

    void errorsNameFileLineField_data()
    {
        QTest::addColumn<QString>("xml");
        QTest::addColumn<QString>("marker");   // text on the line the error must name
        QTest::addColumn<QString>("field");
        QTest::addColumn<QString>("message");  // part of the expected message
        auto row = [](const char* name, const std::string& xml, const char* marker,
                      const char* field, const char* message) {
            QTest::newRow(name) << QString::fromStdString(xml) << marker << field << message;
        };
        row("empty name", edited("<configuration name=\"Big\" />", "<configuration name=\"\" />"),
            "<configuration name=\"\"", "configurations/configuration 1/name", "needs a name");
        row("repeated name", edited("<configuration name=\"Sustainer only\">", "<configuration name=\"Big\">"),
            "<configuration name=\"Big\">", "configurations/configuration 2/name",
            "'Big' is given twice");
        row("stage entry names no configuration",
            edited("<motor configuration=\"Big\" ref=\"AeroTech:F20\">",
                   "<motor configuration=\"Huge\" ref=\"AeroTech:F20\">"),
            "configuration=\"Huge\"", "Sustainer/motor/configuration",
            "no motor configuration named 'Huge' in <configurations> (it holds 'Big', 'Sustainer only')");
        row("pod set entry names no configuration",
            edited("<motor configuration=\"Big\" />", "<motor configuration=\"Small\" />"),
            "configuration=\"Small\"", "Pods/motor/configuration", "named 'Small'");
        row("entry with an empty name",
            edited("<motor configuration=\"Big\" />", "<motor configuration=\"\" />"),
            "configuration=\"\"", "Pods/motor/configuration", "names no motor configuration");
        row("case names no configuration",
            edited("<case name=\"Upper\" configuration=\"Sustainer only\">",
                   "<case name=\"Upper\" configuration=\"Booster only\">"),
            "configuration=\"Booster only\"", "simulations/case 2/configuration",
            "no motor configuration named 'Booster only'");
        row("active names no configuration",
            edited("<configurations active=\"Big\">", "<configurations active=\"Bigger\">"),
            "<configurations active", "configurations/active", "named 'Bigger'");
        row("inactive stage names no stage",
            edited("<inactive_stage>Booster</inactive_stage>", "<inactive_stage>Middle</inactive_stage>"),
            "<inactive_stage>Middle", "configurations/configuration 2/inactive_stage",
            "no stage or booster set named 'Middle' in the rocket (its stages and booster sets: "
            "'Sustainer', 'Booster', 'Strap-ons')");
        row("separation names no configuration",
            edited("<separation configuration=\"Big\">", "<separation configuration=\"Huge\">"),
            "<separation configuration=\"Huge\"", "Booster/separation/configuration",
            "no motor configuration named 'Huge'");
        row("separation without a configuration",
            edited("<separation configuration=\"Big\">", "<separation>"),
            "<separation>", "Booster/separation/configuration", "names the motor configuration");
        row("separation event unknown",
            edited("<separation_event>burnout</separation_event>", "<separation_event>later</separation_event>"),
            "<separation_event>later", "Booster/separation[Big]/separation_event", "'later' is not one of");
        row("separation delay negative",
            edited("<separation_delay>1.5</separation_delay>", "<separation_delay>-1</separation_delay>"),
            "<separation_delay>-1", "Booster/separation[Big]/separation_delay", "must be at least 0 s");
        row("deployment names no configuration",
            edited("<deployment configuration=\"Big\">", "<deployment configuration=\"Small\">"),
            "<deployment configuration=\"Small\"", "Main/deployment/configuration", "named 'Small'");
        row("deployment event unknown",
            edited("<deploy_event>altitude</deploy_event>", "<deploy_event>soon</deploy_event>"),
            "<deploy_event>soon", "Main/deployment[Big]/deploy_event", "'soon' is not one of");
        row("deployment delay negative",
            edited("<deploy_delay>0</deploy_delay>", "<deploy_delay>-2</deploy_delay>"),
            "<deploy_delay>-2", "Main/deployment[Big]/deploy_delay", "must be at least 0 s");
        row("entry number out of range",
            edited("<motor_delay>7</motor_delay>", "<motor_delay>-1</motor_delay>"),
            "<motor_delay>-1", "Sustainer/motor[Big]/motor_delay", "must be at least 0 s");
        row("entry choice unknown",
            edited("<ignition_event>lower_burnout</ignition_event>", "<ignition_event>later</ignition_event>"),
            "<ignition_event>later", "Sustainer/motor[Big]/ignition_event", "'later' is not one of");
        // A file without a list: every reference to a configuration is one to none.
        std::string noList = kDesign;
        noList.erase(noList.find("  <configurations"),
                     noList.find("</configurations>\n") + 18 - noList.find("  <configurations"));
        row("entry without a list", noList, "configuration=\"Big\" ref=\"AeroTech:F20\"",
            "Sustainer/motor/configuration", "(the design has none)");
    }

    void errorsNameFileLineField()
    {
        QFETCH(QString, xml);
        QFETCH(QString, marker);
        QFETCH(QString, field);
        QFETCH(QString, message);
        const std::string text = xml.toStdString();
        const int line = lineOf(text, marker.toStdString());
        QVERIFY2(line > 0, qPrintable(marker));
        const InputError e = loft::test::expectInputError([&] { parseLoft(text, kFile); });
        const std::string what = e.what();
        const std::string prefix = kFile + ":" + std::to_string(line) + ": " + field.toStdString() + ": ";
        QVERIFY2(what.rfind(prefix, 0) == 0, what.c_str());  // file, line and field, in that order
        QCOMPARE(e.where().line, line);
        QCOMPARE(QString::fromStdString(e.where().field), field);
        QVERIFY2(what.find(message.toStdString()) != std::string::npos, what.c_str());
    }

    void activeCaseConfigurationWarns()
    {
        Warnings w;
        const std::string text = edited("<case name=\"Nominal\" />",
                                        "<case name=\"Nominal\" configuration=\"Sustainer only\" />");
        const Design d = parseLoft(text, kFile, &w);
        QCOMPARE(w.size(), size_t(1));
        QCOMPARE(w[0].where.line, lineOf(text, "<case name=\"Nominal\""));
        QCOMPARE(w[0].where.field, std::string("simulations/case 1/configuration"));
        QCOMPARE(d.configuration, std::string("Big"));  // the list's, one home
    }
};

QTEST_APPLESS_MAIN(TestLoftConfigurations)
#include "test_loft_configurations.moc"
