// loft-cli compare and calibrate (issue 13 §2): the JSON keys of the contract, the text output,
// --out writing a calibrated design that reads back, and the exit status for bad input. The
// numbers are tested in tests/core/calibration (synthetic logs) and tests/validation
// (test_flight_logs, the real logs).
#include "CliRun.h"

#include <QJsonArray>
#include <QTemporaryDir>
#include <QtTest>

#include <fstream>

namespace {
using loft::test::cli;
using loft::test::parseObject;

const QString kBellaDesign = QString(LOFT_SOURCE_DIR) + "/tests/validation/flights/bella_lui.loft";
const QString kBellaLog = QString(LOFT_SHARED_DIR) + "/validation-inputs/flight-logs/bella_lui.csv";
} // namespace

class TestCliCompare : public QObject {
    Q_OBJECT
private slots:
    void compareJsonHasTheContractKeys()
    {
        const auto r = cli({"compare", kBellaDesign, kBellaLog, "--json"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = parseObject(r.out);
        for (const char* k : {"measured_apogee_m", "simulated_apogee_m", "apogee_error_pct", "time_to_apogee_error_s",
                              "ascent_rms_m"})
            QVERIFY2(o[k].isDouble(), k);
        QVERIFY(o["descent_rates"].isArray());
        // Bella Lui's log peaks at 458.971 m (its file, line 179).
        QCOMPARE(o["measured_apogee_m"].toDouble(), 458.971);
        const double sim = o["simulated_apogee_m"].toDouble();
        QVERIFY(std::abs(o["apogee_error_pct"].toDouble() - 100 * (sim - 458.971) / 458.971) < 1e-6);
        QVERIFY(o["notes"].toArray().size() > 0);
    }

    void compareDescentRatesOfADesignWithParachutes()
    {
        // The L2 example against a log with a descent: each device is listed with both rates.
        QTemporaryDir dir;
        const QString log = dir.filePath("descent.csv");
        std::ofstream(log.toStdString()) << "time,altitude\n0,0\n1,60\n5,600\n10,1000\n20,1500\n30,1200\n"
                                            "60,600\n100,250\n140,100\n170,0\n";
        const auto r = cli({"compare", QString(LOFT_SOURCE_DIR) + "/resources/examples/l2-dual-deploy.loft", log,
                            "--json"});
        QCOMPARE(r.exitCode, 0);
        const QJsonArray rates = parseObject(r.out)["descent_rates"].toArray();
        QCOMPARE(rates.size(), 2);
        for (const auto& v : rates) {
            const QJsonObject d = v.toObject();
            QVERIFY(d["device"].isString());
            QVERIFY(d["simulated_mps"].isDouble());
            QVERIFY(d.contains("measured_mps"));
        }
    }

    void compareText()
    {
        const auto r = cli({"compare", kBellaDesign, kBellaLog});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.out.contains("Apogee (m)"));
        QVERIFY(r.out.contains("Ascent RMS altitude difference"));
        QVERIFY(r.out.contains("time(not s)"));  // the reader's notes
    }

    void calibrateWritesTheDesign()
    {
        QTemporaryDir dir;
        // Beside the design's own files, so its relative references still resolve.
        const QString out = QString(LOFT_SOURCE_DIR) + "/tests/validation/flights/calibrated-test-output.loft";
        const auto r = cli({"calibrate", kBellaDesign, kBellaLog, "--out", out, "--json"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = parseObject(r.out);
        const QJsonArray f = o["factors"].toArray();
        QCOMPARE(f.size(), 1);
        QCOMPARE(f[0].toObject()["name"].toString(), QString("cd_scale"));
        const double k = f[0].toObject()["value"].toDouble();
        const QJsonArray ci = f[0].toObject()["interval_95"].toArray();
        QVERIFY(ci[0].toDouble() < k && k < ci[1].toDouble());
        QVERIFY(o["ascent_rms_m"].toDouble() <= o["ascent_rms_before_m"].toDouble());
        // The written design flies to what the fit says: compare it again.
        const auto again = cli({"compare", out, kBellaLog, "--json"});
        QFile::remove(out);
        QCOMPARE(again.exitCode, 0);
        QVERIFY(std::abs(parseObject(again.out)["ascent_rms_m"].toDouble() - o["ascent_rms_m"].toDouble()) < 0.5);
    }

    // Issue 13: --out in another folder rebases the design's relative paths (motor file, drag
    // tables, weather file), so the written design flies from there as it does beside the design.
    void calibrateOutElsewhereFliesTheSame()
    {
        QTemporaryDir dir;
        const QString beside = QString(LOFT_SOURCE_DIR) + "/tests/validation/flights/calibrated-test-beside.loft";
        const QString elsewhere = dir.filePath("sub/calibrated.loft");
        QVERIFY(QDir(dir.path()).mkpath("sub"));
        QCOMPARE(cli({"calibrate", kBellaDesign, kBellaLog, "--out", beside}).exitCode, 0);
        const auto r = cli({"calibrate", kBellaDesign, kBellaLog, "--out", elsewhere});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(!r.err.contains("not rebased"), r.err.constData());
        const auto here = cli({"simulate", beside, "--json"});
        const auto there = cli({"simulate", elsewhere, "--json"});
        QFile::remove(beside);
        QCOMPARE(here.exitCode, 0);
        QVERIFY2(there.exitCode == 0, there.err.constData());
        const double a = parseObject(here.out)["apogee_m"].toDouble();
        QVERIFY(a > 100);
        QCOMPARE(parseObject(there.out)["apogee_m"].toDouble(), a);
        QCOMPARE(parseObject(there.out)["flight_time_s"].toDouble(), parseObject(here.out)["flight_time_s"].toDouble());
        // The weather file is named from the new folder, not as the design wrote it.
        QFile f(elsewhere);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray text = f.readAll();
        QVERIFY(text.contains("shared/validation-inputs/weather/bella_lui_weather_data_ERA5.nc"));
        QVERIFY(!text.contains("<weather_file>../../../../shared/"));
    }

    void badInput()
    {
        QTemporaryDir dir;
        const QString log = dir.filePath("bad.csv");
        std::ofstream(log.toStdString()) << "time,altitude\n0,0\n0.1,x\n";
        const auto r = cli({"compare", kBellaDesign, log});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains((log + ":3: altitude").toUtf8()), r.err.constData());
        QCOMPARE(cli({"calibrate", kBellaDesign, kBellaLog, "--fit", "mass"}).exitCode, 2);
        QCOMPARE(cli({"compare", kBellaDesign}).exitCode, 2);
    }
};

QTEST_GUILESS_MAIN(TestCliCompare)
#include "test_cli_compare.moc"
