// loft-cli as a user and other tools see it: the JSON keys of the contract, exit codes
// (0 ok, 1 flight failed, 2 bad usage or input with file/line/field), --help everywhere, and the
// CSV time series with units in its header.
#include "CliRun.h"
#include <QJsonArray>
#include <cmath>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

namespace {

using Run = loft::test::CliRun;
using loft::test::cli;
using loft::test::parseObject;

QString example(const char* name)
{
    return QString(LOFT_RESOURCES_DIR) + "/examples/" + name;
}

} // namespace

class TestCli : public QObject {
    Q_OBJECT
private slots:
    void simulateJsonHasTheContractKeys()
    {
        const Run r = cli({"simulate", example("l2-dual-deploy.loft"), "--json"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = parseObject(r.out);
        for (const char* key : {"apogee_m", "apogee_msl_m", "time_to_apogee_s", "max_velocity_mps", "max_mach",
                                "max_acceleration_mps2", "rail_exit_velocity_mps",
                                "stability_margin_rail_exit_cal", "min_stability_margin_cal",
                                "ground_hit_velocity_mps", "landing_east_m", "landing_north_m", "drift_m",
                                "flight_time_s"}) {
            QVERIFY2(o.contains(key), key);
            QVERIFY2(o.value(key).isDouble(), key);
        }
        QVERIFY(o.value("apogee_m").toDouble() > 100);
        QVERIFY(o.value("apogee_msl_m").toDouble() > o.value("apogee_m").toDouble());
        // Burnout to apogee, and of the K550W's listed 6-10-14-18 s the longest that fires first.
        const double optimum = o.value("optimum_delay_s").toDouble();
        QVERIFY(std::abs(optimum - (o.value("time_to_apogee_s").toDouble() - o.value("burnout_time_s").toDouble())) < 1e-6);
        // Golden values from Loft's own output, not from a reference: the bracket 14..18 s holds
        // Loft's optimum for this design (15.49 s at fb37f40, K550W burnout 3.5 s, apogee at
        // 18.99 s); the recommended 14.0 then follows from the rule above. They catch a change,
        // not an error of the physics (that is tested against OpenRocket in tests/validation).
        QVERIFY(optimum > 14 && optimum < 18);
        QCOMPARE(o.value("recommended_delay_s").toDouble(), 14.0);
        const QJsonArray events = o.value("events").toArray();
        QVERIFY(events.size() >= 5);
        QStringList types;
        for (const auto& e : events) {
            const QJsonObject ev = e.toObject();
            QVERIFY(ev.contains("type") && ev.contains("time_s") && ev.contains("altitude_m"));
            types << ev.value("type").toString();
        }
        for (const char* t : {"launch", "rail_exit", "burnout", "apogee", "deployment", "ground_hit"})
            QVERIFY2(types.contains(t), t);
    }

    void overridesChangeTheFlight()
    {
        const QJsonObject calm = parseObject(cli({"simulate", example("l2-dual-deploy.loft"), "--json", "--wind", "0@0"}).out);
        const QJsonObject west = parseObject(cli({"simulate", example("l2-dual-deploy.loft"), "--json", "--wind", "8@270"}).out);
        QVERIFY(west.value("landing_east_m").toDouble() > calm.value("landing_east_m").toDouble() + 100);
        const QJsonObject high = parseObject(cli({"simulate", example("l2-dual-deploy.loft"), "--json",
                                                  "--site-elevation", "1500"}).out);
        QVERIFY(high.value("apogee_m").toDouble() > calm.value("apogee_m").toDouble());
        const Run motor = cli({"simulate", example("l2-dual-deploy.loft"), "--json", "--motor", "AeroTech:J570W"});
        QCOMPARE(motor.exitCode, 0);
        QVERIFY(parseObject(motor.out).value("apogee_m").toDouble() != calm.value("apogee_m").toDouble());
    }

    void simulateSimOfALoftFile()
    {
        // The example with two more simulations of its motor: no wind, and a constant 15 m/s.
        QFile f(example("l2-dual-deploy.loft"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QString text = QString::fromUtf8(f.readAll());
        const QRegularExpressionMatch ref = QRegularExpression("<motor ref=\"([^\"]+)\"").match(text);
        QVERIFY(ref.hasMatch());
        auto withWind = [&](const char* name, const char* speed) {
            return QString("    <case name=\"%1\">\n      <motor ref=\"%2\" />\n"
                           "      <conditions><wind_speed>%3</wind_speed></conditions>\n    </case>\n")
                .arg(name, ref.captured(1), speed);
        };
        // The example's own list (its one simulation) is replaced by three.
        text.replace(QRegularExpression("  <simulations.*</simulations>\\n", QRegularExpression::DotMatchesEverythingOption), "");
        text.replace("</loft>", "  <simulations active=\"1\">\n    <case name=\"Nominal\" />\n" + withWind("Calm", "0")
                                    + withWind("Windy", "15") + "  </simulations>\n</loft>");
        QTemporaryDir dir;
        const QString path = dir.filePath("three.loft");
        QFile out(path);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(text.toUtf8());
        out.close();

        const Run plain = cli({"simulate", path, "--json"});
        const Run first = cli({"simulate", path, "--json", "--sim", "1"});
        const Run calm = cli({"simulate", path, "--json", "--sim", "2"});
        const Run windy = cli({"simulate", path, "--json", "--sim", "Windy"});
        for (const Run* r : {&plain, &first, &calm, &windy})
            QVERIFY2(r->exitCode == 0, r->err.constData());
        const QJsonObject p = parseObject(plain.out), o1 = parseObject(first.out);
        const QJsonObject oc = parseObject(calm.out), ow = parseObject(windy.out);
        QCOMPARE(o1.value("drift_m").toDouble(), p.value("drift_m").toDouble());
        QCOMPARE(o1.value("apogee_m").toDouble(), p.value("apogee_m").toDouble());
        // A vertical rail and no wind: the rocket comes down beside the pad; in a 15 m/s wind
        // it drifts with it under the canopies for the whole descent.
        const double calmDrift = oc.value("drift_m").toDouble(), windyDrift = ow.value("drift_m").toDouble();
        QVERIFY2(calmDrift < 20, qPrintable(QString::number(calmDrift)));
        QVERIFY2(windyDrift > 500, qPrintable(QString::number(windyDrift)));

        const Run unknown = cli({"simulate", path, "--sim", "4"});
        QCOMPARE(unknown.exitCode, 2);
        QVERIFY2(unknown.err.contains("1 'Nominal', 2 'Calm', 3 'Windy'"), unknown.err.constData());
        QVERIFY2(unknown.err.contains("three.loft"), unknown.err.constData());
    }

    void readableTableByDefault()
    {
        const Run r = cli({"simulate", example("estes-alpha-c6.loft")});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.out.contains("Apogee"));
        QVERIFY(r.out.contains("Events"));
    }

    void csvTimeSeriesWithUnits()
    {
        QTemporaryDir dir;
        const QString csv = dir.filePath("flight.csv");
        const Run r = cli({"simulate", example("l2-dual-deploy.loft"), "--csv", csv, "--interval", "0.5"});
        QCOMPARE(r.exitCode, 0);
        QFile f(csv);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = f.readAll().split('\n');
        QVERIFY(lines[0].startsWith("time (s),altitude (m)"));
        for (const char* col : {"mach", "angle_of_attack (deg)", "thrust (N)", "mass (kg)", "cg (m)", "cp (m)",
                                "stability_margin (cal)", "cd", "drag_force (N)", "east (m)", "north (m)", "wind_speed (m/s)"})
            QVERIFY2(lines[0].contains(col), col);
        QVERIFY(lines.size() > 200);
        QCOMPARE(lines[2].split(',').first().toDouble(), 0.5);
    }

    void stabilityJson()
    {
        const Run r = cli({"stability", example("l2-dual-deploy.loft"), "--json", "--mach", "0.5"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = parseObject(r.out);
        for (const char* key : {"mass_kg", "cg_m", "cp_m", "cn_alpha", "margin_cal", "margin_percent"})
            QVERIFY2(o.value(key).isDouble(), key);
        QVERIFY(o.value("components").toArray().size() >= 3);
        // A plausibility band, not a reference value (Loft's own margin for this design lies in it).
        const double margin = o.value("margin_cal").toDouble();
        QVERIFY(margin > 1 && margin < 4);
    }

    void dragJsonAndCsv()
    {
        QTemporaryDir dir;
        const QString csv = dir.filePath("cd.csv");
        const Run r = cli({"drag", example("l2-dual-deploy.loft"), "--mach-max", "1.2", "--step", "0.1", "--json",
                           "--csv", csv});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = parseObject(r.out);
        QCOMPARE(o.value("model").toString(), QString("buildup"));
        QCOMPARE(o.value("motor_burning").toBool(), false);
        const QJsonArray pts = o.value("points").toArray();
        QCOMPARE(pts.size(), 12);  // Mach 0.1 ... 1.2
        for (const QJsonValue& v : pts) {
            const QJsonObject p = v.toObject();
            const double sum = p.value("friction").toDouble() + p.value("pressure").toDouble()
                               + p.value("parasitic").toDouble() + p.value("base").toDouble();
            QVERIFY(std::abs(sum - p.value("cd").toDouble()) < 1e-9);
        }
        QCOMPARE(pts.last().toObject().value("mach").toDouble(), 1.2);
        QFile f(csv);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = f.readAll().trimmed().split('\n');
        QCOMPARE(lines.size(), 13);
        QCOMPARE(lines[0], QByteArray("mach,cd_total,cd_friction,cd_pressure,cd_parasitic,cd_base"));
        QVERIFY(lines[1].startsWith("0.1,"));
        QCOMPARE(cli({"drag", example("l2-dual-deploy.loft"), "--step", "0"}).exitCode, 2);
        QCOMPARE(cli({"drag", example("l2-dual-deploy.loft"), "--mach-max", "20"}).exitCode, 2);
    }

    void motorJson()
    {
        const Run r = cli({"motor", "AeroTech:K550W", "--json"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = parseObject(r.out);
        for (const char* key : {"total_impulse_ns", "average_thrust_n", "max_thrust_n", "burn_time_s",
                                "propellant_mass_kg", "total_mass_kg", "diameter_mm", "length_mm"})
            QVERIFY2(o.value(key).isDouble(), key);
        QCOMPARE(o.value("class").toString(), QString("K"));
        QVERIFY(o.value("manufacturer").toString().contains("AeroTech"));
    }

    void montecarloJson()
    {
        QTemporaryDir dir;
        const QString samples = dir.filePath("samples.csv"), report = dir.filePath("report.xml");
        const Run r = cli({"montecarlo", example("l2-dual-deploy.loft"), "--runs", "60", "--seed", "7",
                           "--threads", "2", "--samples-csv", samples, "--report-xml", report, "--json"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = parseObject(r.out);
        QCOMPARE(o.value("runs").toInt(), 60);
        QCOMPARE(o.value("seed").toInt(), 7);
        QVERIFY(o.value("failures").isObject());
        for (const char* key : {"apogee_mean_m", "apogee_std_m", "apogee_p5_m", "apogee_p95_m",
                                "landing_mean_east_m", "landing_mean_north_m", "elapsed_s"})
            QVERIFY2(o.value(key).isDouble(), key);
        QVERIFY(o.value("apogee_p5_m").toDouble() < o.value("apogee_mean_m").toDouble());
        QVERIFY(o.value("apogee_p95_m").toDouble() > o.value("apogee_mean_m").toDouble());
        const QJsonArray ellipses = o.value("landing_ellipses").toArray();
        QCOMPARE(ellipses.size(), 3);
        for (int k = 0; k < 3; ++k) {
            const QJsonObject e = ellipses[k].toObject();
            QCOMPARE(e.value("sigma").toInt(), k + 1);
            QVERIFY(e.value("semi_major_m").toDouble() >= e.value("semi_minor_m").toDouble());
            QVERIFY(e.contains("angle_deg"));
        }
        QFile csv(samples);
        QVERIFY(csv.open(QIODevice::ReadOnly));
        int rows = 0;  // '#' lines carry what a merge needs; then the header and one row per run
        for (const QByteArray& line : csv.readAll().split('\n'))
            rows += !line.isEmpty() && !line.startsWith('#');
        QCOMPARE(rows, 61);
        QVERIFY(QFile::exists(report));
        // Same seed, other thread count: the same numbers.
        const QJsonObject one = parseObject(cli({"montecarlo", example("l2-dual-deploy.loft"), "--runs", "60",
                                                 "--seed", "7", "--threads", "1", "--json"}).out);
        QCOMPARE(one.value("apogee_mean_m").toDouble(), o.value("apogee_mean_m").toDouble());
    }

    // Four shards (--first-run) merged give what one run over all their runs prints, to the last
    // digit, apart from the timing and the thread count; the merged XML report likewise. The
    // design is the two-stage example: the booster's landing zone goes through the shards too.
    void montecarloShardsMergeIntoTheOneRun()
    {
        QTemporaryDir dir;
        const QString design = example("two-stage-hpr.loft");
        const QString singleXml = dir.filePath("single.xml");
        const Run single = cli({"montecarlo", design, "--runs", "48", "--seed", "11", "--threads", "2", "--json",
                                "--report-xml", singleXml});
        QCOMPARE(single.exitCode, 0);
        QStringList parts;
        for (int k = 0; k < 4; ++k) {
            parts << dir.filePath(QString("part%1.csv").arg(k));
            // Shards flown out of order and with different thread counts.
            const int shard = (k * 3) % 4;
            const Run r = cli({"montecarlo", design, "--runs", "12", "--first-run", QString::number(12 * shard),
                               "--seed", "11", "--threads", QString::number(1 + k % 2), "--samples-csv",
                               parts.last()});
            QCOMPARE(r.exitCode, 0);
        }
        const QString mergedXml = dir.filePath("merged.xml");
        const Run merged = cli(QStringList{"montecarlo-merge"} + parts + QStringList{"--json", "--report-xml", mergedXml});
        QCOMPARE(merged.exitCode, 0);
        QVERIFY2(!merged.err.contains("no shard"), merged.err.constData());
        const auto withoutTiming = [](QByteArray text) {
            for (const char* pattern : {"\"elapsed_s\": *[-0-9.e+]+", "\"threads\": *[0-9]+",
                                        " elapsed_s=\"[^\"]*\"", " threads=\"[^\"]*\""})
                text = QString::fromUtf8(text).remove(QRegularExpression(pattern)).toUtf8();
            return text;
        };
        QVERIFY(single.out.contains("\"sensitivity\""));
        // One branch object per separated stage, its ellipses in the main branch's shape.
        const QJsonObject o = parseObject(single.out);
        const QJsonArray branches = o.value("branches").toArray();
        QCOMPARE(branches.size(), 1);
        const QJsonObject booster = branches[0].toObject();
        QCOMPARE(booster.value("name").toString(), QString("Booster"));
        QCOMPARE(booster.value("landed_runs").toInt(), 48);
        QVERIFY(booster.value("landing_mean_east_m").isDouble() && booster.value("landing_mean_north_m").isDouble());
        QVERIFY(booster.value("landing_mean_east_m").toDouble() != o.value("landing_mean_east_m").toDouble());
        const QJsonArray boosterEllipses = booster.value("landing_ellipses").toArray();
        QCOMPARE(boosterEllipses.size(), 3);
        QCOMPARE(boosterEllipses[1].toObject().keys(), o.value("landing_ellipses").toArray()[1].toObject().keys());
        QCOMPARE(boosterEllipses[0].toObject().value("center_east_m").toDouble(),
                 booster.value("landing_mean_east_m").toDouble());
        QCOMPARE(withoutTiming(merged.out), withoutTiming(single.out));
        QFile a(singleXml), b(mergedXml);
        QVERIFY(a.open(QIODevice::ReadOnly));
        QVERIFY(b.open(QIODevice::ReadOnly));
        const QByteArray xml = a.readAll();
        QVERIFY(xml.contains("<components>"));
        QVERIFY(xml.contains("<branch name=\"Booster\" landed=\"48\""));
        QCOMPARE(withoutTiming(b.readAll()), withoutTiming(xml));

        // Overlapping shards and shards of another seed are refused, naming the file.
        const Run overlap = cli({"montecarlo-merge", parts[0], parts[0]});
        QCOMPARE(overlap.exitCode, 2);
        QVERIFY2(overlap.err.contains("part0.csv") && overlap.err.contains("overlap"), overlap.err.constData());
        const QString other = dir.filePath("other.csv");
        QCOMPARE(cli({"montecarlo", design, "--runs", "2", "--first-run", "48", "--seed", "12", "--samples-csv",
                      other}).exitCode, 0);
        const Run seed = cli({"montecarlo-merge", parts[0], other});
        QCOMPARE(seed.exitCode, 2);
        QVERIFY2(seed.err.contains("other.csv:3") && seed.err.contains("seed"), seed.err.constData());
    }

    void simulateReportXml()
    {
        QTemporaryDir dir;
        const QString report = dir.filePath("flight.xml");
        QCOMPARE(cli({"simulate", example("estes-alpha-c6.loft"), "--report-xml", report}).exitCode, 0);
        QFile f(report);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray xml = f.readAll();
        QVERIFY(xml.startsWith("<?xml"));
        QVERIFY(xml.contains("apogee"));
    }

    void helpEverywhere()
    {
        QCOMPARE(cli({"--help"}).exitCode, 0);
        for (const char* cmd : {"simulate", "stability", "motor", "montecarlo", "montecarlo-merge", "drag", "ork-compare"}) {
            const Run r = cli({cmd, "--help"});
            QCOMPARE(r.exitCode, 0);
            QVERIFY2(r.out.contains("Usage"), cmd);
        }
    }

    // 03.Three-stage.ork lights nothing in its bottom stage (its J315R waits for the burnout of a
    // stage below it has not) and the middle stage's J90W at launch: ork-compare flies it, and its
    // apogee is within the validation's 5 % of the 1603.1 m OpenRocket stored.
    void orkCompareFliesABottomStageThatLightsNothing()
    {
        const Run r = cli({"ork-compare", QString(LOFT_SHARED_DIR) + "/openrocket/test-files/03.Three-stage.ork", "--json"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject sim = parseObject(r.out)["simulations"].toArray().at(0).toObject();
        QVERIFY2(sim["ok"].toBool(), qPrintable(sim["failure"].toString()));
        QVERIFY(sim["fully_modelled"].toBool());
        QCOMPARE(sim["loft_motor"].toString(), QString("AeroTech:J90W"));
        const QJsonObject apogee = sim["metrics"].toObject()["apogee_m"].toObject();
        QCOMPARE(apogee["openrocket"].toDouble(), 1603.054);
        QVERIFY(std::abs(apogee["rel_diff"].toDouble()) <= 0.05);
    }

    // Pods--powered with recovery deployment.ork, Simulation 1: its two pods push off the axis,
    // which OpenRocket does not model (openrocket PR #3122). With --axial-thrust both commands fly
    // every thrust on the axis and the apogee is within 2 % of the 342.565 m OpenRocket stored;
    // the separated booster, tumbling while its pods burn, flies to the ground either way
    // (events "tumble" and "ground_hit", no "failure" key in its branch object).
    void axialThrustFliesAsOpenRocket()
    {
        const QString pods = QString(LOFT_SHARED_DIR) + "/openrocket/examples/Pods--powered with recovery deployment.ork";
        const Run compare = cli({"ork-compare", pods, "--sim", "1", "--axial-thrust", "--json"});
        QCOMPARE(compare.exitCode, 0);
        const QJsonObject sim = parseObject(compare.out)["simulations"].toArray().at(0).toObject();
        QVERIFY(sim["branch_failures"].toArray().isEmpty());
        const QJsonObject apogee = sim["metrics"].toObject()["apogee_m"].toObject();
        QCOMPARE(apogee["openrocket"].toDouble(), 342.565);
        QVERIFY2(std::abs(apogee["rel_diff"].toDouble()) <= 0.02, qPrintable(QString::number(apogee["rel_diff"].toDouble())));

        const Run axial = cli({"simulate", pods, "--sim", "1", "--axial-thrust", "--json"});
        QCOMPARE(axial.exitCode, 0);
        const QJsonObject o = parseObject(axial.out);
        QCOMPARE(o["apogee_m"].toDouble(), apogee["loft"].toDouble());
        const QJsonArray branches = o["branches"].toArray();
        QCOMPARE(branches.size(), 2);
        const QJsonObject booster = branches.at(1).toObject();
        QCOMPARE(booster["name"].toString(), QString("Booster"));
        QVERIFY(!booster.contains("failure"));
        QStringList types;
        for (const auto& e : booster["events"].toArray())
            types << e.toObject()["type"].toString();
        QVERIFY2(types.contains("tumble") && types.last() == "ground_hit", qPrintable(types.join(",")));
        QVERIFY(booster["apogee_m"].toDouble() > 25);

        for (const char* cmd : {"simulate", "ork-compare"})
            QVERIFY2(QString::fromUtf8(cli({cmd, "--help"}).out).contains(QRegularExpression("--axial-thrust +fly every motor's thrust along the rocket's axis")), cmd);
    }

    void badUsageIsExitTwo()
    {
        QCOMPARE(cli({}).exitCode, 2);
        QCOMPARE(cli({"fly"}).exitCode, 2);
        QCOMPARE(cli({"simulate"}).exitCode, 2);
        QCOMPARE(cli({"simulate", example("l2-dual-deploy.loft"), "--bogus"}).exitCode, 2);
        QCOMPARE(cli({"simulate", example("l2-dual-deploy.loft"), "--wind", "fast"}).exitCode, 2);
        QCOMPARE(cli({"simulate", example("l2-dual-deploy.loft"), "--rail-length", "-3"}).exitCode, 2);
        QCOMPARE(cli({"simulate", example("l2-dual-deploy.loft"), "--motor", "Nobody:Z9"}).exitCode, 2);
        QCOMPARE(cli({"simulate", "/nonexistent/rocket.loft"}).exitCode, 2);
    }

    void badFileNamesFileLineAndField()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("broken.loft");
        QFile src(example("estes-alpha-c6.loft"));
        QVERIFY(src.open(QIODevice::ReadOnly));
        QByteArray text = src.readAll();
        // Make the first span negative; find its line.
        const int at = text.indexOf("<span>");
        QVERIFY(at > 0);
        const int end = text.indexOf("</span>", at);
        text.replace(at, end - at, "<span>-0.01");
        const int line = text.left(at).count('\n') + 1;
        QFile out(path);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(text);
        out.close();
        const Run r = cli({"simulate", path});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(QString("broken.loft:%1").arg(line).toUtf8()), r.err.constData());
        QVERIFY2(r.err.contains("span"), r.err.constData());
    }

    void unflyableIsExitOne()
    {
        // A C6 cannot lift the 5 kg high-power rocket off the rail.
        const Run r = cli({"simulate", example("l2-dual-deploy.loft"), "--motor", "Estes:C6", "--json"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.err.contains("never left the rail"));
        QCOMPARE(parseObject(r.out).value("failure").toString(), QString("never_left_rail"));
    }
};

QTEST_GUILESS_MAIN(TestCli)
#include "test_cli.moc"
