// docs/design-format.md against the code: every property key of every element is in its table,
// the annotated example is a valid file that means what its comments say, and the shipped
// examples name motors that exist in the reference library (../shared/motors/library).
#include "FileText.h"
#include "io/LoftFile.h"
#include "model/Assembly.h"
#include "model/Component.h"
#include "model/InnerParts.h"
#include "model/PodSet.h"
#include "model/RecoveryDevice.h"
#include "model/Rocket.h"

#include "NearCompare.h"

#include <QDir>

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

using namespace loft;
using loft::test::readText;

namespace {

std::string docText()
{
    return readText(std::string(LOFT_SOURCE_DIR) + "/docs/design-format.md");
}

// The text from the heading starting with `heading` to the next heading of level 2 or 3.
std::string section(const std::string& doc, const std::string& heading)
{
    const auto b = doc.find("\n" + heading);
    if (b == std::string::npos)
        return {};
    auto e = doc.find("\n### ", b + 1);
    const auto e2 = doc.find("\n## ", b + 1);
    if (e == std::string::npos || (e2 != std::string::npos && e2 < e))
        e = e2;
    return doc.substr(b, e == std::string::npos ? std::string::npos : e - b);
}

// The first ```xml block of a section.
std::string xmlBlock(const std::string& section)
{
    const auto b = section.find("```xml\n");
    if (b == std::string::npos)
        return {};
    const auto e = section.find("```", b + 7);
    return e == std::string::npos ? std::string() : section.substr(b + 7, e - b - 7);
}

// The first ```xml block of the section `heading`, read into `d`: false (with the reason
// printed) when there is none or it reads with a warning.
bool parseExample(const std::string& heading, Design* d)
{
    const std::string xml = xmlBlock(section(docText(), heading));
    if (xml.empty()) {
        qWarning("no xml block under %s", heading.c_str());
        return false;
    }
    Warnings w;
    *d = parseLoft(xml, "example.loft", &w);
    for (const Warning& x : w)
        qWarning("%s", x.text().c_str());
    return w.empty();
}

void checkKeysListed(const std::string& doc, const std::string& heading,
                     const std::vector<PropertySpec>& specs, size_t from,
                     size_t to = static_cast<size_t>(-1))
{
    to = std::min(to, specs.size());
    const std::string s = section(doc, heading);
    QVERIFY2(!s.empty(), heading.c_str());
    for (size_t i = from; i < to; ++i) {
        const std::string row = "| `" + specs[i].key + "` |";
        QVERIFY2(s.find(row) != std::string::npos, (heading + " lacks " + specs[i].key).c_str());
    }
}

} // namespace

class TestLoftFormatDoc : public QObject {
    Q_OBJECT

private slots:
    void everyKeyIsDocumented();
    void annotatedExampleIsValid();
    void configurationsExampleIsValid();
    void mountMotorsExampleIsValid();
    void examplesUseLibraryMotors();
};

void TestLoftFormatDoc::everyKeyIsDocumented()
{
    const std::string doc = docText();
    QVERIFY(!doc.empty());
    const auto common = createComponent(ComponentType::BodyTube);
    checkKeysListed(doc, "### Common properties", common->props().specs(), 0,
                    Component::CommonCount);
    for (int t = 0; t <= static_cast<int>(ComponentType::TubeFinSet); ++t) {
        const auto type = static_cast<ComponentType>(t);
        const auto c = createComponent(type);
        const bool part = type != ComponentType::Rocket && type != ComponentType::Stage;
        const auto& specs = c->props().specs();
        if (part) {
            // The common block is the same for every part (only defaults differ).
            for (size_t i = 0; i < Component::CommonCount; ++i)
                QCOMPARE(specs[i].key, common->props().specs()[i].key);
        }
        checkKeysListed(doc, std::string("### `") + typeKey(type) + "`", specs,
                        part ? Component::CommonCount : 0);
    }
    checkKeysListed(doc, "### `conditions`", LaunchConditions::specs(), 0);
    checkKeysListed(doc, "### `simulation`", SimulationOptions::specs(), 0);
    checkKeysListed(doc, "### `dispersion`", DispersionSettings::specs(), 0);
}

void TestLoftFormatDoc::annotatedExampleIsValid()
{
    const std::string doc = docText();
    const std::string xml = xmlBlock(section(doc, "## Complete annotated example"));
    QVERIFY(!xml.empty());
    Warnings w;
    const Design d = parseLoft(xml, "example.loft", &w);
    QVERIFY2(w.empty(), w.empty() ? "" : w.front().text().c_str());
    // What the comments state.
    const double deg = M_PI / 180;
    QCOMPARE(d.rocket->name(), std::string("Sport 24"));
    QCOMPARE(d.rocket->designer, std::string("A. Flyer"));
    const Component& stage = *d.rocket->child(0);
    QCOMPARE(stage.childCount(), size_t(2));
    const Component& nose = *stage.child(0);
    QCOMPARE(nose.props().get("base_radius"), 0.0124);
    const Component& weight = *nose.child(0);
    QCOMPARE(weight.props().get("component_mass"), 0.005);
    QCOMPARE(weight.props().sigma(weight.props().indexOf("component_mass")), 0.0005);
    const Component& body = *stage.child(1);
    QCOMPARE(body.childCount(), size_t(5));
    QCOMPARE(body.child(4)->type(), ComponentType::Parachute);
    QCOMPARE(body.child(4)->props().get("deploy_event"), 2.0);  // ejection
    QCOMPARE(d.motorRef, std::string("Estes:C6"));
    LOFT_COMPARE_REL(d.conditions.get(LaunchConditions::RailAngle), 3 * deg, 1e-15);
    LOFT_COMPARE_REL(d.conditions.props.sigma(LaunchConditions::RailAngle), 1 * deg, 1e-15);
    LOFT_COMPARE_REL(d.conditions.get(LaunchConditions::RailAzimuth), 270 * deg, 1e-15);
    QCOMPARE(d.conditions.windLevels.size(), size_t(2));
    QCOMPARE(d.options.get(SimulationOptions::MotorDelay), 5.0);
    QCOMPARE(d.dispersion.get(DispersionSettings::Runs), 500.0);
    // Left-out properties have their defaults.
    QCOMPARE(d.options.get(SimulationOptions::Rtol), SimulationOptions::specs()[SimulationOptions::Rtol].defaultValue);
    // The motor sits in the flagged mount, 5 mm behind the 0.305 m long body.
    const MotorMountInfo mm = findMotorMount(*d.rocket);
    QCOMPARE(mm.name, std::string("Motor mount"));
    LOFT_COMPARE_ABS(mm.aftX_m, 0.09 + 0.215 + 0.005, 1e-12);
    // Saving it gives a canonical file that reads back the same.
    const std::string canonical = serializeLoft(d);
    QCOMPARE(serializeLoft(parseLoft(canonical, "example.loft")), canonical);
}

// "Motor configurations": the example is a valid file that means what its comments say.
void TestLoftFormatDoc::configurationsExampleIsValid()
{
    Design d;
    QVERIFY(parseExample("## Motor configurations", &d));
    QCOMPARE(d.configurations.size(), size_t(3));
    QCOMPARE(d.configuration, std::string("Long burn"));
    QCOMPARE(d.configurations[1].inactiveStages, std::vector<std::string>{"Booster"});
    QCOMPARE(d.configurations[2].inactiveStages, std::vector<std::string>{"Strap-ons"});
    // The booster separates at burnout + 0.2 s in "Long burn", the main opens at 300 m in it.
    const auto& booster = static_cast<const Stage&>(*d.rocket->child(1));
    QCOMPARE(booster.separationEvent(), SeparationEvent::Ejection);
    QCOMPARE(booster.configurationSeparations.at("Long burn").event, SeparationEvent::Burnout);
    QCOMPARE(booster.configurationSeparations.at("Long burn").delay_s, 0.2);
    const auto& main = static_cast<const RecoveryDevice&>(*d.rocket->child(0)->child(1)->child(0));
    QCOMPARE(main.deployEvent(), DeployEvent::Apogee);
    QCOMPARE(main.configurationDeployments.at("Long burn").event, DeployEvent::Altitude);
    QCOMPARE(main.configurationDeployments.at("Long burn").altitude_m, 300.0);
    const auto& sustainer = static_cast<const Stage&>(*d.rocket->child(0));
    const MountMotor& longBurn = sustainer.configurationMotors.at("Long burn");
    QCOMPARE(longBurn.motorRef, std::string("AeroTech:J90W"));
    QCOMPARE(longBurn.ignitionDelay_s, 0.5);
    QVERIFY(longBurn.plugged);
    const Component& boosterBody = *d.rocket->child(1)->child(0);
    const auto& strapOns = static_cast<const PodSet&>(*boosterBody.child(0));
    QVERIFY(strapOns.configurationMotors.at("Long burn").empty());
    QCOMPARE(d.simulations[1].configuration, std::string("Sustainer only"));
    QCOMPARE(d.simulations[1].motorRef, std::string("AeroTech:J350W"));
    const std::string canonical = serializeLoft(d);
    QCOMPARE(serializeLoft(parseLoft(canonical, "example.loft")), canonical);
}

// "Several motor mounts in a stage": the example is a valid file that means what its comments say.
void TestLoftFormatDoc::mountMotorsExampleIsValid()
{
    Design d;
    QVERIFY(parseExample("### Several motor mounts in a stage", &d));
    const Component& body = *d.rocket->child(0)->child(1);
    const auto& core = static_cast<const InnerTube&>(*body.child(0));
    const auto& air = static_cast<const InnerTube&>(*body.child(1));
    QVERIFY(!core.hasOwnMotor());  // the stage's mount: the design's motor burns there
    QCOMPARE(findMotorMount(*d.rocket->child(0)).tube, &core);
    QCOMPARE(air.motor.motorRef, std::string("AeroTech:I211W"));
    QCOMPARE(air.motor.ignitionEvent, IgnitionEvent::Automatic);
    QCOMPARE(air.motor.ignitionDelay_s, 2.0);
    QVERIFY(air.motor.plugged);
    QCOMPARE(air.configurationMotors.at("Late").ignitionDelay_s, 4.0);
    QCOMPARE(air.clusterOffsets().size(), size_t(3));
    const std::string canonical = serializeLoft(d);
    QCOMPARE(serializeLoft(parseLoft(canonical, "example.loft")), canonical);
}

void TestLoftFormatDoc::examplesUseLibraryMotors()
{
    // Library file names are <MFR>_<designation>_<digest>.eng (shared/motors/README.md).
    const std::pair<const char*, const char*> prefixes[] = {
        {"Estes", "ES"}, {"AeroTech", "AT"}, {"Cesaroni", "CTI"}};
    const QDir lib(QString(LOFT_SHARED_DIR) + "/motors/library");
    QVERIFY(lib.exists());
    const QStringList files = lib.entryList({"*.eng"}, QDir::Files);
    const char* examples[] = {"estes-alpha-c6.loft", "l2-dual-deploy.loft", "supersonic-m.loft"};
    for (const char* name : examples) {
        const Design d = readLoftFile(std::string(LOFT_RESOURCES_DIR) + "/examples/" + name);
        const auto colon = d.motorRef.find(':');
        QVERIFY2(colon != std::string::npos, name);
        const std::string maker = d.motorRef.substr(0, colon);
        const std::string designation = d.motorRef.substr(colon + 1);
        const char* prefix = nullptr;
        for (const auto& p : prefixes)
            if (maker == p.first)
                prefix = p.second;
        QVERIFY2(prefix, maker.c_str());
        bool found = false;
        for (const QString& f : files) {
            const QStringList parts = f.split('_');
            found = found
                    || (parts.size() >= 3 && parts.front() == prefix
                        && parts[1].contains(QString::fromStdString(designation)));
        }
        QVERIFY2(found, d.motorRef.c_str());
        // Every example flies on a flagged mount and comes down under a recovery device.
        QVERIFY(findMotorMount(*d.rocket).found);
        QVERIFY(!recoveryDevices(*d.rocket).empty());
    }
}

QTEST_APPLESS_MAIN(TestLoftFormatDoc)
#include "test_loft_format_doc.moc"
