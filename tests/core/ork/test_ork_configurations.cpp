// OpenRocket's flight configurations in the whole-design import (readOrkFile, ork/OrkFile.h):
// the configurations it lists and names, each mount's motor per configuration, and each
// simulation flying its configuration. The reference is the single-configuration import
// (readOrkFlight), the one docs/validation.md holds against OpenRocket's stored flights: case N
// of readOrkFile's design, flown, must be readOrkFlight(N)'s flight.
#include "NearCompare.h"
#include "io/LoftFile.h"
#include "ork/OrkContainer.h"
#include "model/MotorConfigurations.h"
#include "model/PodSet.h"
#include "model/RecoveryDevice.h"
#include "model/Simulations.h"
#include "ork/OrkFile.h"
#include "ork/OrkWriter.h"
#include "sim/FlightSimulator.h"
#include "sim/ResolvedDesign.h"

#include <QDir>
#include <QTemporaryDir>
#include <QtTest>

#include <map>
#include <set>

using namespace loft;

namespace {

const QString kOr = QStringLiteral(LOFT_SHARED_DIR) + "/openrocket";

// readOrkFile(path) once per file, with its warnings.
const std::pair<Design, Warnings>& wholeDesign(const QString& path)
{
    static std::map<QString, std::pair<Design, Warnings>> cache;
    auto it = cache.find(path);
    if (it == cache.end()) {
        Warnings w;
        Design d = readOrkFile(path.toStdString(), &w);
        it = cache.emplace(path, std::make_pair(std::move(d), std::move(w))).first;
    }
    return it->second;
}

// `xml` as the file `name` in `dir`; its path.
std::string writeOrk(const QTemporaryDir& dir, const QString& name, const std::string& xml)
{
    const QString path = dir.path() + "/" + name;
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(xml.data(), static_cast<qint64>(xml.size())) != static_cast<qint64>(xml.size()))
        return {};
    return path.toStdString();
}

// Every OpenRocket file with more than one motor configuration or more than one stage.
QStringList multiConfigurationFiles()
{
    QStringList out;
    for (const QString& dir : {kOr + "/examples", kOr + "/test-files"})
        for (const QString& f : QDir(dir).entryList({"*.ork"}, QDir::Files, QDir::Name)) {
            const QString path = dir + "/" + f;
            const Design& d = wholeDesign(path).first;
            if (d.configurations.size() > 1 || d.rocket->childCount() > 1)
                out << path;
        }
    return out;
}

bool sameFlight(const FlightResult& a, const FlightResult& b, double tol, QString* why)
{
    auto near = [&](const char* what, double x, double y) {
        if (test::nearRel(x, y, tol))
            return true;
        *why = test::describe(what, x, y, tol);
        return false;
    };
    if (a.ok() != b.ok()) {
        *why = "one flight failed";
        return false;
    }
    if (!near("apogee", a.apogee_m, b.apogee_m) || !near("time to apogee", a.timeToApogee_s, b.timeToApogee_s))
        return false;
    if (a.branches.size() != b.branches.size()) {
        *why = QString("%1 branches against %2").arg(a.branches.size()).arg(b.branches.size());
        return false;
    }
    for (std::size_t i = 0; i < a.branches.size(); ++i)
        if (!near("branch apogee", a.branches[i].apogee_m, b.branches[i].apogee_m))
            return false;
    return true;
}

FlightResult fly(const Design& d, const Motor* motor)
{
    Warnings w;
    return simulateFlight(makeFlightSetup(resolveDesign(d, motor, &w), {}, &w));
}

const MotorConfiguration* byName(const Design& d, const std::string& name)
{
    return findConfiguration(d, name);
}

} // namespace

class TestOrkConfigurations : public QObject {
    Q_OBJECT
private slots:
    void everySimulationFliesItsConfiguration_data();
    void everySimulationFliesItsConfiguration();
    void configurationsAreNamedAsOpenRocketShowsThem();
    void upperStageMotorsPerConfiguration();
    void switchedOffStagesAreTheConfigurations();
    void switchedOffBoosterFliesTheStagesAbove();
    void rulesPerConfiguration();
    void switchedOffBoosterSetIsLeftOut();
    void rulesSurviveOrkLoftOrk();
    void orkToLoftRoundTrip_data();
    void orkToLoftRoundTrip();
    void exportKeepsConfigurationsAndFlights_data();
    void exportKeepsConfigurationsAndFlights();
};

void TestOrkConfigurations::everySimulationFliesItsConfiguration_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<int>("sim");
    for (const QString& f : multiConfigurationFiles()) {
        const int n = static_cast<int>(listOrkSimulations(f.toStdString(), nullptr).size());
        for (int i = 1; i <= n; ++i)
            QTest::newRow(qPrintable(QFileInfo(f).fileName() + " #" + QString::number(i))) << f << i;
    }
}

void TestOrkConfigurations::everySimulationFliesItsConfiguration()
{
    QFETCH(QString, file);
    QFETCH(int, sim);
    const std::string path = file.toStdString();
    Warnings w;
    const OrkFlight one = readOrkFlight(path, std::to_string(sim), &w);
    const FlightResult expected = fly(one.design, one.motor ? &*one.motor : nullptr);
    QVERIFY(expected.ok());
    qInfo("readOrkFlight: apogee %.9g m at %.9g s, %zu branches", expected.apogee_m, expected.timeToApogee_s,
          expected.branches.size());
    QString why;
    // The design read with this simulation selected: its tree is built for this configuration.
    const Design selected = readOrkFile(path, nullptr, std::to_string(sim));
    QCOMPARE(selected.activeSimulation, sim - 1);
    const FlightResult own = fly(simulationDesign(selected, sim - 1), nullptr);
    QVERIFY2(sameFlight(own, expected, 1e-9, &why), qPrintable(why));
    // The design read as the app opens it (the first simulation selected): case N flies its
    // configuration through configuredDesign.
    const auto& [whole, designWarnings] = wholeDesign(file);
    QVERIFY(sim <= static_cast<int>(whole.simulations.size()));
    const FlightResult cased = fly(simulationDesign(whole, sim - 1), nullptr);
    qInfo("readOrkFile case: apogee %.9g m at %.9g s, %zu branches", cased.apogee_m, cased.timeToApogee_s,
          cased.branches.size());
    // Each configuration's separation and deployment rules are its own (the parts' entries), so
    // the import has nothing to warn about them.
    for (const Warning& x : designWarnings)
        QVERIFY2(x.where.field != "configuration", x.text().c_str());
    QVERIFY2(sameFlight(cased, expected, 1e-9, &why), qPrintable(why));
}

void TestOrkConfigurations::switchedOffBoosterFliesTheStagesAbove()
{
    // Three stage low power rocket.ork with its third configuration's (Simulation 3's) bottom
    // stage switched off: the two stages above fly, the middle one on the simulation's motor
    // (the aft-most flying stage's: its C6-0). Its two lower stages share the name "Booster
    // stage": the design names the second "Booster stage (2)", which the configuration switches off.
    const std::string source = (kOr + "/examples/Three stage low power rocket.ork").toStdString();
    std::string xml = readOrkContainer(source).xml;
    const std::string third = "<motorconfiguration configid=\"b13e8ca2-f54d-4ca8-9b23-06c6c9eb237a\">";
    const std::size_t at = xml.find(third);
    QVERIFY(at != std::string::npos);
    const std::string on = "<stage number=\"2\" active=\"true\"/>";
    const std::size_t stage = xml.find(on, at);
    QVERIFY(stage != std::string::npos);
    xml.replace(stage, on.size(), "<stage number=\"2\" active=\"false\"/>");
    QTemporaryDir dir;
    const std::string path = writeOrk(dir, "switched off.ork", xml);
    QVERIFY(!path.empty());
    Warnings w;
    const Design d = readOrkFile(path, &w);
    QCOMPARE(d.rocket->childCount(), std::size_t(3));  // every stage is in the design
    QCOMPARE(QString::fromStdString(d.rocket->children()[2]->name()), QString("Booster stage (2)"));
    QCOMPARE(d.simulations.size(), std::size_t(3));
    const SimulationCase& c = d.simulations[2];
    const MotorConfiguration* off = findConfiguration(d, c.configuration);
    QVERIFY(off);
    QCOMPARE(QString::fromStdString(off->name), QString("[C6-7; C6-0]"));  // the flying stages' motors
    QCOMPARE(off->inactiveStages, std::vector<std::string>{"Booster stage (2)"});
    QVERIFY(c.motor);
    QCOMPARE(QString::fromStdString(c.motor->designation), QString("C6"));
    QCOMPARE(c.options.get(SimulationOptions::MotorPlugged), 0.0);
    LOFT_COMPARE_ABS(c.options.get(SimulationOptions::MotorDelay), 0.0, 0);
    const OrkFlight one = readOrkFlight(path, "3", &w);
    QCOMPARE(one.activeStages, 2);
    const FlightResult expected = fly(one.design, one.motor ? &*one.motor : nullptr);
    const FlightResult actual = fly(simulationDesign(d, 2), nullptr);
    qInfo("two stages: apogee %.9g / %.9g m, %zu / %zu branches", actual.apogee_m, expected.apogee_m,
          actual.branches.size(), expected.branches.size());
    QString why;
    QVERIFY2(sameFlight(actual, expected, 1e-9, &why), qPrintable(why));
    QCOMPARE(actual.branches.size(), std::size_t(1));
    // The other simulations still fly all three stages.
    for (int sim : {1, 2}) {
        const OrkFlight all = readOrkFlight(path, std::to_string(sim), &w);
        const FlightResult r = fly(simulationDesign(d, sim - 1), nullptr);
        QVERIFY2(sameFlight(r, fly(all.design, all.motor ? &*all.motor : nullptr), 1e-9, &why), qPrintable(why));
        QCOMPARE(r.branches.size(), std::size_t(2));
    }
    // Exported, the switched-off stage stays switched off and the middle stage burns the
    // simulation's motor in that configuration.
    const std::string exported = writeOrk(dir, "exported.ork", serializeOrk(d, &w));
    QVERIFY(!exported.empty());
    const Design back = readOrkFile(exported, &w);
    const MotorConfiguration* backOff = findConfiguration(back, c.configuration);
    QVERIFY(backOff);
    QCOMPARE(backOff->inactiveStages, off->inactiveStages);
    QVERIFY2(sameFlight(fly(simulationDesign(back, 2), nullptr), actual, 1e-9, &why), qPrintable(why));
}

void TestOrkConfigurations::rulesPerConfiguration()
{
    // Pods--powered with recovery deployment.ork, read by hand: the booster stage separates at
    // "burnout" in configurations a35cf276 (Simulation 1's: the design as built here) and
    // 797c5e3c, "never" in 98b9db2a and 5f878145. So the booster separates at burnout as built
    // and holds entries ("never") for the last two only.
    const QString file = kOr + "/examples/Pods--powered with recovery deployment.ork";
    const Design& d = wholeDesign(file).first;
    const Stage* booster = nullptr;
    for (const auto& c : d.rocket->children())
        if (c->name() == "Booster")
            booster = static_cast<const Stage*>(c.get());
    QVERIFY(booster);
    QCOMPARE(booster->separationEvent(), SeparationEvent::Burnout);
    QCOMPARE(booster->configurationSeparations.size(), std::size_t(2));
    QCOMPARE(d.simulations.size(), std::size_t(4));
    for (int sim : {2, 3})
        QVERIFY(booster->configurationSeparations.count(d.simulations[static_cast<std::size_t>(sim)].configuration));
    for (const auto& [name, rule] : booster->configurationSeparations) {
        QCOMPARE(rule.event, SeparationEvent::Never);
        LOFT_COMPARE_ABS(rule.delay_s, 0.0, 0);
        QVERIFY2(findConfiguration(d, name), name.c_str());
    }
    // Some recovery device deploys otherwise in some configuration (the pods' parachutes:
    // launch + 5.35 s or never), each entry naming a configuration of the design.
    std::size_t deployments = 0;
    d.rocket->visit([&](const Component& c) {
        if (const auto* r = dynamic_cast<const RecoveryDevice*>(&c))
            for (const auto& [name, dep] : r->configurationDeployments) {
                ++deployments;
                QVERIFY2(findConfiguration(d, name), name.c_str());
                QVERIFY(dep != deploymentOf(*r, {}));
            }
    });
    QVERIFY(deployments > 0);
}

void TestOrkConfigurations::switchedOffBoosterSetIsLeftOut()
{
    // Parallel booster staging.ork with its second configuration (Simulation 2's) switching the
    // booster set (OpenRocket's stage 1, a parallel stage) off: readOrkFlight leaves it out with
    // everything in it, as OpenRocket skips an inactive stage; the design keeps it and the
    // configuration names it.
    const std::string source = (kOr + "/examples/Parallel booster staging.ork").toStdString();
    std::string xml = readOrkContainer(source).xml;
    const std::string second = "<motorconfiguration configid=\"61807321-6072-430e-87cd-91fd258cb161\" default=\"true\">";
    const std::size_t at = xml.find(second);
    QVERIFY(at != std::string::npos);
    const std::string on = "<stage number=\"1\" active=\"true\"/>";
    const std::size_t stage = xml.find(on, at);
    QVERIFY(stage != std::string::npos);
    xml.replace(stage, on.size(), "<stage number=\"1\" active=\"false\"/>");
    QTemporaryDir dir;
    const std::string path = writeOrk(dir, "boosters off.ork", xml);
    QVERIFY(!path.empty());
    Warnings w;
    const Design d = readOrkFile(path, &w);
    std::size_t sets = 0;
    d.rocket->visit([&](const Component& c) { sets += c.type() == ComponentType::BoosterSet; });
    QCOMPARE(sets, std::size_t(1));  // in the design
    QCOMPARE(d.simulations.size(), std::size_t(2));
    const MotorConfiguration* off = findConfiguration(d, d.simulations[1].configuration);
    QVERIFY(off);
    QCOMPARE(off->inactiveStages, std::vector<std::string>{"Booster Set"});
    const Design flown = configuredDesign(simulationDesign(d, 1));
    sets = 0;
    flown.rocket->visit([&](const Component& c) { sets += c.type() == ComponentType::BoosterSet; });
    QCOMPARE(sets, std::size_t(0));  // not in the rocket that flies
    QString why;
    for (int sim : {1, 2}) {
        const OrkFlight one = readOrkFlight(path, std::to_string(sim), &w);
        const FlightResult expected = fly(one.design, one.motor ? &*one.motor : nullptr);
        const FlightResult actual = fly(simulationDesign(d, sim - 1), nullptr);
        qInfo("#%d: apogee %.9g / %.9g m, %zu / %zu branches", sim, actual.apogee_m, expected.apogee_m,
              actual.branches.size(), expected.branches.size());
        QVERIFY2(sameFlight(actual, expected, 1e-9, &why), qPrintable(why));
    }
    // Exported, the set stays switched off in that configuration and on in the other.
    const std::string exported = writeOrk(dir, "exported.ork", serializeOrk(d, &w));
    QVERIFY(!exported.empty());
    const Design back = readOrkFile(exported, &w);
    const MotorConfiguration* backOff = findConfiguration(back, off->name);
    QVERIFY(backOff);
    QCOMPARE(backOff->inactiveStages, off->inactiveStages);
    QVERIFY(findConfiguration(back, d.simulations[0].configuration)->inactiveStages.empty());
    for (int i : {0, 1})
        QVERIFY2(sameFlight(fly(simulationDesign(back, i), nullptr), fly(simulationDesign(d, i), nullptr), 1e-9, &why),
                 qPrintable(why));
}

void TestOrkConfigurations::rulesSurviveOrkLoftOrk()
{
    // Pods--powered with recovery deployment.ork -> .loft -> .ork: every part's separation and
    // deployment in every configuration comes back, by configuration name.
    const QString file = kOr + "/examples/Pods--powered with recovery deployment.ork";
    const Design& d = wholeDesign(file).first;
    QTemporaryDir dir;
    const std::string loft = (dir.path() + "/pods.loft").toStdString();
    writeLoftFile(d, loft);
    Warnings w;
    const Design viaLoft = readLoftFile(loft, &w);

    const std::string ork = writeOrk(dir, "pods.ork", serializeOrk(viaLoft, &w));
    QVERIFY(!ork.empty());
    const Design back = readOrkFile(ork, &w);
    // The rules of every part in every configuration, as the parts carry them.
    auto rules = [](const Design& x) {
        std::map<std::string, std::vector<double>> out;  // "configuration / part" -> rule
        x.rocket->visit([&](const Component& c) {
            for (const MotorConfiguration& mc : x.configurations) {
                const std::string key = mc.name + " / " + c.name();
                if (c.type() == ComponentType::Stage) {
                    const SeparationRule r = separationRule(static_cast<const Stage&>(c), mc.name);
                    out[key] = {double(int(r.event)), r.delay_s};
                } else if (c.type() == ComponentType::BoosterSet) {
                    const SeparationRule r = separationRule(static_cast<const BoosterSet&>(c), mc.name);
                    out[key] = {double(int(r.event)), r.delay_s};
                } else if (const auto* rd = dynamic_cast<const RecoveryDevice*>(&c)) {
                    const Deployment dep = deploymentOf(*rd, mc.name);
                    out[key] = {double(int(dep.event)), dep.altitude_m, dep.delay_s};
                }
            }
        });
        return out;
    };
    const auto want = rules(d);
    QCOMPARE(rules(viaLoft), want);
    QCOMPARE(rules(back), want);
    // The .ork written from the .loft design flies it as it is (the export's own bound, as
    // exportKeepsConfigurationsAndFlights). (The .loft hop itself moves this file's apogees by up
    // to 2.2e-4 with every rule the same, measured: not of the rules, so not checked here.)
    QCOMPARE(back.simulations.size(), d.simulations.size());
    QString why;
    for (std::size_t i = 0; i < d.simulations.size(); ++i) {
        const int n = static_cast<int>(i);
        QCOMPARE(back.simulations[i].configuration, d.simulations[i].configuration);
        QVERIFY2(sameFlight(fly(simulationDesign(back, n), nullptr), fly(simulationDesign(viaLoft, n), nullptr), 1e-9, &why),
                 qPrintable(QString("#%1: ").arg(n + 1) + why));
    }
}

void TestOrkConfigurations::configurationsAreNamedAsOpenRocketShowsThem()
{
    Warnings w;
    // <name> as stored.
    const Design air = readOrkFile((kOr + "/examples/Airstart timing.ork").toStdString(), &w);
    QVERIFY(byName(air, "Airstart @2s") && byName(air, "airstart @6s"));
    // No <name>: the motors fore to aft with their delays, read by hand from this file's
    // <motor> elements (sustainer, middle stage, bottom stage of each configid).
    const Design three = readOrkFile((kOr + "/examples/Three stage low power rocket.ork").toStdString(), &w);
    QCOMPARE(three.configurations.size(), std::size_t(3));
    QCOMPARE(three.configurations[0].name, std::string("[A8-5; B6-0; B6-0]"));
    QCOMPARE(three.configurations[1].name, std::string("[C6-5; B6-0; B6-0]"));
    QCOMPARE(three.configurations[2].name, std::string("[C6-7; C6-0; C6-0]"));
    // A plugged motor (delay "none") is "-P", as in the names OpenRocket stores: 03.Three-stage.ork
    // without its <name> "[J315R-P; J90W-P]" is named after its three stages' motors, all
    // plugged. (Its stored name lists two of the three; Two stage high power rocket.ork's
    // "[H148R-0; H148R-0]" shows OpenRocket names each stage's motor, so all three are.)
    std::string xml = readOrkContainer((kOr + "/test-files/03.Three-stage.ork").toStdString()).xml;
    const std::string stored = "<name>[J315R-P; J90W-P]</name>";
    const std::size_t at = xml.find(stored);
    QVERIFY(at != std::string::npos);
    xml.erase(at, stored.size());
    QTemporaryDir dir;
    const std::string path = writeOrk(dir, "unnamed.ork", xml);
    QVERIFY(!path.empty());
    const Design unnamed = readOrkFile(path, &w);
    QCOMPARE(unnamed.configurations.size(), std::size_t(1));
    QCOMPARE(unnamed.configurations[0].name, std::string("[J315R-P; J90W-P; J315R-P]"));
    QCOMPARE(unnamed.simulations.front().configuration, unnamed.configurations[0].name);
}

void TestOrkConfigurations::upperStageMotorsPerConfiguration()
{
    // Two stage high power rocket.ork: "[H148R-0; H148R-0]" and "[I59WN-P; I357T-14]" (its
    // <name>s): the sustainer holds an H148R with delay 0 in the first, an I59WN plugged in the
    // second; the booster's motor is each simulation's own.
    Warnings w;
    const Design d = readOrkFile((kOr + "/examples/Two stage high power rocket.ork").toStdString(), &w);
    QCOMPARE(d.rocket->childCount(), std::size_t(2));
    const auto& sustainer = static_cast<const Stage&>(*d.rocket->children().front());
    const auto h = sustainer.configurationMotors.find("[H148R-0; H148R-0]");
    const auto i = sustainer.configurationMotors.find("[I59WN-P; I357T-14]");
    QVERIFY(h != sustainer.configurationMotors.end() && i != sustainer.configurationMotors.end());
    QVERIFY(h->second.motor && i->second.motor);
    QCOMPARE(QString::fromStdString(h->second.motor->designation), QString("H148R"));
    QVERIFY(!h->second.plugged);
    LOFT_COMPARE_ABS(h->second.ejectionDelay_s, 0.0, 0);
    QCOMPARE(QString::fromStdString(i->second.motor->designation), QString("I59WN"));
    QVERIFY(i->second.plugged);
    const auto& booster = static_cast<const Stage&>(*d.rocket->children().back());
    QVERIFY(booster.configurationMotors.empty());
    // Each simulation names one of them, and its own motor is its booster's.
    for (const SimulationCase& c : d.simulations) {
        QVERIFY2(byName(d, c.configuration), c.configuration.c_str());
        QVERIFY(c.motor);
        const std::string want = c.configuration == "[H148R-0; H148R-0]" ? "H148R" : "I357T";
        QCOMPARE(QString::fromStdString(c.motor->designation), QString::fromStdString(want));
    }
}

void TestOrkConfigurations::switchedOffStagesAreTheConfigurations()
{
    // Every configuration's switched-off stages are stages of the design, by name; and every
    // simulation of a staged file names a configuration of the design.
    for (const QString& f : multiConfigurationFiles()) {
        Warnings w;
        const Design d = readOrkFile(f.toStdString(), &w);
        std::set<std::string> stages;
        for (const auto& c : d.rocket->children())
            stages.insert(c->name());
        QCOMPARE(stages.size(), d.rocket->childCount());
        for (const MotorConfiguration& c : d.configurations)
            for (const std::string& s : c.inactiveStages)
                QVERIFY2(stages.count(s), qPrintable(QFileInfo(f).fileName() + ": " + QString::fromStdString(s)));
        for (const SimulationCase& c : d.simulations)
            QVERIFY2(c.configuration.empty() || byName(d, c.configuration), c.configuration.c_str());
    }
}

void TestOrkConfigurations::orkToLoftRoundTrip_data()
{
    QTest::addColumn<QString>("file");
    QTest::newRow("Two stage high power rocket") << kOr + "/examples/Two stage high power rocket.ork";
    // Its stage's second mount holds a motor of its own (air start) in each configuration.
    QTest::newRow("Airstart timing") << kOr + "/examples/Airstart timing.ork";
}

void TestOrkConfigurations::orkToLoftRoundTrip()
{
    QFETCH(QString, file);
    const std::string path = file.toStdString();
    Warnings w;
    const Design d = readOrkFile(path, &w);
    QTemporaryDir dir;
    const std::string loft = (dir.path() + "/two.loft").toStdString();
    writeLoftFile(d, loft);
    const Design back = readLoftFile(loft, &w);
    QVERIFY(d.configurations.size() >= 2);  // its two simulations fly two configurations
    QCOMPARE(back.configurations.size(), d.configurations.size());
    for (std::size_t i = 0; i < d.configurations.size(); ++i) {
        QCOMPARE(back.configurations[i].name, d.configurations[i].name);
        QCOMPARE(back.configurations[i].inactiveStages, d.configurations[i].inactiveStages);
    }
    QCOMPARE(back.simulations.size(), d.simulations.size());
    for (std::size_t i = 0; i < d.simulations.size(); ++i) {
        QCOMPARE(back.simulations[i].configuration, d.simulations[i].configuration);
        // Each simulation flies as the imported design's: the .loft's 15 digits change the last
        // bits of the set-up only, and this staged flight amplifies a last-bit change to about
        // 1e-5 (test_set_motor_roundtrip: its dry mass times 1 + 1e-14 moves its apogee 1.8e-5;
        // measured here 6.2e-6), so the bound is 1e-4, not the 1e-9 of the in-memory comparisons.
        QString why;
        const int n = static_cast<int>(i);
        QVERIFY2(sameFlight(fly(simulationDesign(back, n), nullptr), fly(simulationDesign(d, n), nullptr), 1e-4, &why),
                 qPrintable(why));
    }
}

void TestOrkConfigurations::exportKeepsConfigurationsAndFlights_data()
{
    QTest::addColumn<QString>("file");
    for (const QString& f : multiConfigurationFiles())
        QTest::newRow(qPrintable(QFileInfo(f).fileName())) << f;
}

void TestOrkConfigurations::exportKeepsConfigurationsAndFlights()
{
    // Written as .ork (OrkWriter) and read back: the same configurations (names, switched-off
    // stages), each simulation on the same one, and each simulation's flight.
    QFETCH(QString, file);
    const Design& d = wholeDesign(file).first;
    Warnings w;
    QTemporaryDir dir;
    const std::string path = writeOrk(dir, "export.ork", serializeOrk(d, &w));
    QVERIFY(!path.empty());
    const Design back = readOrkFile(path, &w);
    QCOMPARE(back.configurations.size(), d.configurations.size());
    for (const MotorConfiguration& c : d.configurations) {
        const MotorConfiguration* b = findConfiguration(back, c.name);
        QVERIFY2(b, c.name.c_str());
        QCOMPARE(b->inactiveStages, c.inactiveStages);
    }
    QCOMPARE(back.simulations.size(), d.simulations.size());
    for (std::size_t i = 0; i < d.simulations.size(); ++i) {
        QCOMPARE(back.simulations[i].configuration, d.simulations[i].configuration);
        const FlightResult a = fly(simulationDesign(d, static_cast<int>(i)), nullptr);
        const FlightResult b = fly(simulationDesign(back, static_cast<int>(i)), nullptr);
        qInfo("#%zu: apogee %.12g / %.12g m, %zu / %zu branches", i + 1, b.apogee_m, a.apogee_m, b.branches.size(),
              a.branches.size());
        QString why;
        QVERIFY2(sameFlight(b, a, 1e-9, &why), qPrintable(QString("#%1: ").arg(i + 1) + why));
    }
}

QTEST_GUILESS_MAIN(TestOrkConfigurations)
#include "test_ork_configurations.moc"
