// loft-cli and named motor configurations: --config NAME on simulate, stability and montecarlo
// flies the chosen simulation with that configuration (the same flight, stability and Monte Carlo
// statistics as the rocket made by hand), a case's own configuration in the file flies with --sim, and an unknown name is exit 2 with the list of the configurations there are.
// Reference: the example two-stage rocket with the booster switched off is, by hand, the file
// with the booster's <stage> cut out of its text and the J350W as its motor; both are flown by
// loft-cli and their JSON must agree to the digit.
#include "CliRun.h"
#include "FileText.h"
#include "io/LoftFile.h"
#include "model/Simulations.h"

#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <fstream>

namespace {

using Run = loft::test::CliRun;
using loft::test::cli;
using loft::test::parseObject;

const std::string kExample = std::string(LOFT_RESOURCES_DIR) + "/examples/two-stage-hpr.loft";

// The example with the configuration "Sustainer only" (the booster off) and a second case,
// "Upper", that flies it on the J350W; the active case is the example's own, as built.
std::string configuredText()
{
    loft::Design d = loft::parseLoft(loft::test::readText(kExample), kExample);
    d.configurations.push_back({"Sustainer only", {"Booster"}});
    loft::SimulationCase upper = loft::captureSimulation(d, "Upper");
    upper.motorRef = "AeroTech:J350W";
    upper.configuration = "Sustainer only";
    d.simulations.push_back(upper);
    return loft::serializeLoft(d);
}

// By hand: the booster's stage lines cut from the example, the J350W as the design's motor.
std::string oneStageText()
{
    std::string text = loft::test::readText(kExample);
    const auto b = text.rfind('\n', text.find("<stage name=\"Booster\">")) + 1;
    const auto e = text.find('\n', text.find("</stage>", b)) + 1;
    text.erase(b, e - b);
    const std::string motor = "<motor ref=\"AeroTech:K550W\" />";
    return text.replace(text.find(motor), motor.size(), "<motor ref=\"AeroTech:J350W\" />");
}

QString write(const QTemporaryDir& dir, const char* name, const std::string& text)
{
    const QString path = dir.filePath(name);
    std::ofstream(path.toStdString(), std::ios::binary) << text;
    return path;
}

} // namespace

class TestCliConfigurations : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString configured_, oneStage_;

private slots:
    void initTestCase()
    {
        QVERIFY(dir_.isValid());
        configured_ = write(dir_, "two-stage-configs.loft", configuredText());
        oneStage_ = write(dir_, "sustainer-by-hand.loft", oneStageText());
    }

    void simulateConfigFliesTheRocketByHand()
    {
        const Run byHand = cli({"simulate", oneStage_, "--json"});
        QCOMPARE(byHand.exitCode, 0);
        const double want = parseObject(byHand.out).value("apogee_m").toDouble();
        QVERIFY(want > 100);
        // The active case (the K550W) with the configuration and the J350W given here.
        const Run config = cli({"simulate", configured_, "--config", "Sustainer only", "--motor",
                                "AeroTech:J350W", "--json"});
        QCOMPARE(config.exitCode, 0);
        QCOMPARE(parseObject(config.out).value("apogee_m").toDouble(), want);
        // The case "Upper" flies that configuration on its own.
        const Run upper = cli({"simulate", configured_, "--sim", "Upper", "--json"});
        QCOMPARE(upper.exitCode, 0);
        QCOMPARE(parseObject(upper.out).value("apogee_m").toDouble(), want);
        // Without --config the active case flies as built: both stages, much higher.
        const Run asBuilt = cli({"simulate", configured_, "--json"});
        QCOMPARE(asBuilt.exitCode, 0);
        QVERIFY(parseObject(asBuilt.out).value("apogee_m").toDouble() > 1.5 * want);
    }

    void stabilityConfigIsTheRocketByHandAndSaysSo()
    {
        const Run byHand = cli({"stability", oneStage_, "--json"});
        QCOMPARE(byHand.exitCode, 0);
        const QJsonObject want = parseObject(byHand.out);
        const Run config = cli({"stability", configured_, "--config", "Sustainer only", "--motor",
                                "AeroTech:J350W", "--json"});
        QCOMPARE(config.exitCode, 0);
        const QJsonObject got = parseObject(config.out);
        QCOMPARE(got.value("configuration").toString(), QString("Sustainer only"));
        for (const char* key : {"mass_kg", "cg_m", "cp_m", "cn_alpha", "margin_cal"})
            QCOMPARE(got.value(key).toDouble(), want.value(key).toDouble());
        const Run table = cli({"stability", configured_, "--config", "Sustainer only"});
        QCOMPARE(table.exitCode, 0);
        QVERIFY2(table.out.contains("Configuration: 'Sustainer only'"), table.out.constData());
        const Run asBuilt = cli({"stability", configured_});
        QVERIFY2(asBuilt.out.contains("Configuration: as built"), asBuilt.out.constData());
    }

    // Each run's draws depend on the seed and the run only, so the same seed flies the same
    // dispersed rockets: the statistics agree too.
    void montecarloConfigIsTheRocketByHand()
    {
        const QStringList runs{"--runs", "10", "--seed", "3", "--threads", "1", "--json"};
        const Run byHand = cli(QStringList{"montecarlo", oneStage_} + runs);
        QCOMPARE(byHand.exitCode, 0);
        const Run config = cli(QStringList{"montecarlo", configured_, "--config", "Sustainer only",
                                           "--motor", "AeroTech:J350W"} + runs);
        QCOMPARE(config.exitCode, 0);
        const QJsonObject got = parseObject(config.out), want = parseObject(byHand.out);
        QCOMPARE(got.value("runs").toInt(), 10);
        for (const char* key : {"apogee_mean_m", "apogee_std_m"})
            QCOMPARE(got.value(key).toDouble(), want.value(key).toDouble());
        QVERIFY(got.value("apogee_std_m").toDouble() > 0);  // the runs were dispersed
    }

    void unknownConfigIsExitTwoListingThem()
    {
        for (const char* cmd : {"simulate", "stability", "montecarlo"}) {
            const Run r = cli({cmd, configured_, "--config", "Booster only"});
            QCOMPARE(r.exitCode, 2);
            QVERIFY2(r.err.contains("no motor configuration named 'Booster only'"), r.err.constData());
            QVERIFY2(r.err.contains("(it has 'Sustainer only')"), r.err.constData());
        }
        const Run none = cli({"simulate", oneStage_, "--config", "Sustainer only"});
        QCOMPARE(none.exitCode, 2);
        QVERIFY2(none.err.contains("(it has none)"), none.err.constData());
    }

    void helpListsConfig()
    {
        for (const char* cmd : {"simulate", "stability", "montecarlo"})
            QVERIFY2(cli({cmd, "--help"}).out.contains("--config NAME"), cmd);
    }
};

QTEST_APPLESS_MAIN(TestCliConfigurations)
#include "test_cli_configurations.moc"
