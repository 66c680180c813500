// Export as .ork: a design read from an OpenRocket file, written and read back, is the same
// design (parts, sizes, masses, motor, conditions); and the writer uses only elements that
// OpenRocket's own files in ../shared/openrocket use, so OpenRocket knows every one of them.
#include "NearCompare.h"
#include "model/Assembly.h"
#include "ork/OrkContainer.h"
#include "ork/OrkFile.h"
#include "ork/OrkWriter.h"

#include <QDir>
#include <QTemporaryDir>
#include <QtTest>

#include <pugixml.hpp>

#include <functional>
#include <map>
#include <set>

using namespace loft;

namespace {

const QString kOr = QStringLiteral(LOFT_SHARED_DIR) + "/openrocket";

std::map<ComponentType, int> counts(const Rocket& r)
{
    std::map<ComponentType, int> m;
    r.visit([&](const Component& c) { ++m[c.type()]; });
    return m;
}

void collectNames(const pugi::xml_node& n, std::set<std::string>& out)
{
    for (const pugi::xml_node& c : n.children())
        if (c.type() == pugi::node_element) {
            out.insert(c.name());
            collectNames(c, out);
        }
}

} // namespace

class TestOrkWriter : public QObject {
    Q_OBJECT
private slots:
    void roundTripKeepsTheDesign_data();
    void roundTripKeepsTheDesign();
    void writesOnlyElementsOpenRocketUses();
    void unwritablePathIsAnInputError();
    void aftGuideRailIsWrittenAsTheRodTravel();
    void launchDeploymentRoundTrips();
};

void TestOrkWriter::roundTripKeepsTheDesign_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("sim");
    QTest::newRow("simple") << kOr + "/examples/A simple model rocket.ork" << "4";
    QTest::newRow("dual deploy") << kOr + "/examples/Dual parachute deployment.ork" << "3";
    QTest::newRow("two stage") << kOr + "/test-files/02.Two-stage.ork" << "1";
    QTest::newRow("free-form fins") << kOr + "/examples/Three stage low power rocket.ork" << "2";
    QTest::newRow("pods") << kOr + "/examples/Pods--airframes and winglets.ork" << "2";
    QTest::newRow("tube fins") << kOr + "/examples/Tube fin rocket.ork" << "";
}

void TestOrkWriter::roundTripKeepsTheDesign()
{
    QFETCH(QString, file);
    QFETCH(QString, sim);
    Warnings w;
    const OrkFlight a = readOrkFlight(file.toStdString(), sim.toStdString(), &w);
    QTemporaryDir dir;
    const std::string path = (dir.path() + "/out.ork").toStdString();
    writeOrkFile(a.design, path, &w, a.libraryMotor);
    const OrkFlight b = readOrkFlight(path, "", &w);
    QCOMPARE(b.container, OrkContainerType::PlainXml);
    QVERIFY(counts(*a.design.rocket) == counts(*b.design.rocket));
    const MassProperties ma = dryMass(*a.design.rocket), mb = dryMass(*b.design.rocket);
    LOFT_COMPARE_REL(mb.mass_kg, ma.mass_kg, 1e-9);
    LOFT_COMPARE_ABS(mb.cg_m, ma.cg_m, 1e-9);
    LOFT_COMPARE_REL(b.design.rocket->length(), a.design.rocket->length(), 1e-12);
    const RocketGeometry ga = buildGeometry(*a.design.rocket), gb = buildGeometry(*b.design.rocket);
    QCOMPARE(gb.body.size(), ga.body.size());
    for (std::size_t i = 0; i < ga.body.size(); ++i) {
        LOFT_COMPARE_ABS(gb.body[i].x0_m, ga.body[i].x0_m, 1e-12);
        LOFT_COMPARE_ABS(gb.body[i].foreRadius_m, ga.body[i].foreRadius_m, 1e-12);
        LOFT_COMPARE_ABS(gb.body[i].aftRadius_m, ga.body[i].aftRadius_m, 1e-12);
    }
    QCOMPARE(gb.fins.size(), ga.fins.size());
    for (std::size_t i = 0; i < ga.fins.size(); ++i) {
        LOFT_COMPARE_ABS(gb.fins[i].xRootLeadingEdge_m, ga.fins[i].xRootLeadingEdge_m, 1e-12);
        LOFT_COMPARE_REL(gb.fins[i].planform.area_m2, ga.fins[i].planform.area_m2, 1e-9);
    }
    QCOMPARE(gb.pods.size(), ga.pods.size());
    for (std::size_t i = 0; i < ga.pods.size(); ++i) {
        QCOMPARE(gb.pods[i].instances, ga.pods[i].instances);
        LOFT_COMPARE_ABS(gb.pods[i].radialDistance_m, ga.pods[i].radialDistance_m, 1e-12);
        QCOMPARE(gb.pods[i].body.size(), ga.pods[i].body.size());
        QCOMPARE(gb.pods[i].fins.size(), ga.pods[i].fins.size());
    }
    QCOMPARE(gb.tubeFins.size(), ga.tubeFins.size());
    for (std::size_t i = 0; i < ga.tubeFins.size(); ++i) {
        LOFT_COMPARE_ABS(gb.tubeFins[i].x_m, ga.tubeFins[i].x_m, 1e-12);
        LOFT_COMPARE_REL(gb.tubeFins[i].outerRadius_m, ga.tubeFins[i].outerRadius_m, 1e-12);
        QCOMPARE(gb.tubeFins[i].count, ga.tubeFins[i].count);
    }
    // The motor comes back by its digest; the delay and the conditions are kept.
    QCOMPARE(b.libraryMotor, a.libraryMotor);
    LOFT_COMPARE_ABS(b.design.options.get(SimulationOptions::MotorDelay), a.design.options.get(SimulationOptions::MotorDelay), 1e-12);
    for (int p = 0; p < LaunchConditions::Count; ++p) {
        if (p == LaunchConditions::TurbulenceSeed || p == LaunchConditions::UseSiteAtmosphere
            || p == LaunchConditions::SiteTemperature || p == LaunchConditions::SitePressure)
            continue;
        LOFT_COMPARE_ABS(b.design.conditions.props.get(p), a.design.conditions.props.get(p), 1e-9);
    }
}

void TestOrkWriter::writesOnlyElementsOpenRocketUses()
{
    std::set<std::string> known;
    for (const QString& sub : {QString("/examples"), QString("/test-files")})
        for (const QString& f : QDir(kOr + sub).entryList({"*.ork"}, QDir::Files)) {
            const OrkXmlText t = readOrkContainer((kOr + sub + "/" + f).toStdString());
            pugi::xml_document doc;
            QVERIFY(doc.load_buffer(t.xml.data(), t.xml.size()));
            collectNames(doc, known);
        }
    QVERIFY(known.count("trapezoidfinset") && known.count("windlevel"));
    for (const QString& f : {kOr + "/examples/A simple model rocket.ork", kOr + "/examples/Dual parachute deployment.ork",
                             kOr + "/examples/3D printable nose cone and fins.ork", kOr + "/examples/Airstart timing.ork",
                             kOr + "/examples/Parallel booster staging.ork", kOr + "/examples/Tube fin rocket.ork"}) {
        Warnings w;
        const std::string xml = serializeOrk(readOrkFlight(f.toStdString(), "", &w).design, &w);
        pugi::xml_document doc;
        QVERIFY(doc.load_string(xml.c_str()));
        std::set<std::string> used;
        collectNames(doc, used);
        for (const std::string& n : used)
            QVERIFY2(known.count(n), qPrintable(QString::fromStdString("<" + n + "> is not used by OpenRocket's files")));
    }
}

void TestOrkWriter::unwritablePathIsAnInputError()
{
    Warnings w;
    const Design d = readOrkFlight((kOr + "/test-files/asimple.ork").toStdString(), "", &w).design;
    try {
        writeOrkFile(d, "/nonexistent-dir/x.ork", &w);
        QFAIL("no error");
    } catch (const InputError& e) {
        QCOMPARE(e.where().file, std::string("/nonexistent-dir/x.ork"));
    }
}

void TestOrkWriter::aftGuideRailIsWrittenAsTheRodTravel()
{
    // Under Loft's aft-guide rule a 1 m rail guides the rocket over 1 m less its aft guide's
    // distance from the aft end; OpenRocket's rod guides it over its whole length, so that
    // distance is the rod length written, and the file reads back under OpenRocket's rule.
    Warnings w;
    OrkFlight a = readOrkFlight((kOr + "/examples/A simple model rocket.ork").toStdString(), "4", &w);
    a.design.conditions.props.set(LaunchConditions::RailExit, LaunchConditions::RailExitAftGuide);
    a.design.conditions.props.set(LaunchConditions::RailLength, 1.0);
    for (auto& sim : a.design.simulations) {
        sim.conditions.props.set(LaunchConditions::RailExit, LaunchConditions::RailExitAftGuide);
        sim.conditions.props.set(LaunchConditions::RailLength, 1.0);
    }
    const RocketGeometry g = buildGeometry(*a.design.rocket);
    QVERIFY(g.length_m - g.aftGuideX_m > 0.05);  // the lug sits well ahead of the aft end
    QTemporaryDir dir;
    const std::string path = (dir.path() + "/out.ork").toStdString();
    writeOrkFile(a.design, path, &w, a.libraryMotor);
    const OrkFlight b = readOrkFlight(path, "", &w);
    QCOMPARE(b.design.conditions.get(LaunchConditions::RailExit), double(LaunchConditions::RailExitTravel));
    LOFT_COMPARE_ABS(b.design.conditions.get(LaunchConditions::RailLength), 1.0 - (g.length_m - g.aftGuideX_m), 1e-9);
}

void TestOrkWriter::launchDeploymentRoundTrips()
{
    // OpenRocket's BoosterOnly flight of this file opens its two pods' parachutes at "launch" +
    // 5.35 s (the pods' <deploymentconfiguration>): read as Loft's launch event, with no warning,
    // and written back as "launch".
    Warnings w;
    const OrkFlight a = readOrkFlight((kOr + "/examples/Pods--powered with recovery deployment.ork").toStdString(),
                                      "BoosterOnly [Turn off Sustainer]", &w);
    for (const Warning& x : w)
        QVERIFY2(x.message.find("'launch'") == std::string::npos, x.message.c_str());
    const auto launched = [](const Rocket& r) {
        std::vector<RecoveryInfo> out;
        for (const RecoveryInfo& d : recoveryDevices(r))
            if (d.event == DeployEvent::Launch)
                out.push_back(d);
        return out;
    };
    const std::vector<RecoveryInfo> before = launched(*a.design.rocket);
    QCOMPARE(before.size(), size_t(2));
    QTemporaryDir dir;
    const std::string path = (dir.path() + "/out.ork").toStdString();
    writeOrkFile(a.design, path, &w, a.libraryMotor);
    const OrkXmlText t = readOrkContainer(path);
    QVERIFY(t.xml.find("<deployevent>launch</deployevent>") != std::string::npos);
    const OrkFlight b = readOrkFlight(path, "", &w);
    const std::vector<RecoveryInfo> after = launched(*b.design.rocket);
    QCOMPARE(after.size(), before.size());
    for (const RecoveryInfo& d : after)
        LOFT_COMPARE_ABS(d.delay_s, 5.35, 1e-12);
}

QTEST_APPLESS_MAIN(TestOrkWriter)
#include "test_ork_writer.moc"
