// loft-cli weather (issue 13): the JSON contract (keys, levels bottom up, coverage), the
// default and given surface elevation, CSV, and the errors for a site or time outside the file.
// The numbers themselves are tested against ncdump and RocketPy in tests/core/weather.
#include "CliRun.h"
#include <QFile>
#include <QJsonArray>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

namespace {
using loft::test::cli;
using loft::test::parseObject;

const QString kBella = QString(LOFT_SHARED_DIR) + "/validation-inputs/weather/bella_lui_weather_data_ERA5.nc";
const QStringList kSite{"--lat", "47.213476", "--lon", "9.003336", "--time", "2020-02-22T13:00:00Z"};
const char* kRowKeys[] = {"altitude_m", "temperature_K", "pressure_Pa", "density_kgm3", "wind_speed_mps",
                          "wind_from_deg"};
const QString kEuroc = QString(LOFT_SHARED_DIR) + "/validation-inputs/weather/euroc_2023_all_windows.nc";

// The bundled L2 example moved to EuRoC's site (Ponte de Sor, 39.389 N 8.288 W, 160 m) in a
// temporary folder; with `weather` the design holds the file and a launch time.
QString eurocDesign(const QTemporaryDir& dir, const QString& name, bool weather)
{
    QFile in(QString(LOFT_RESOURCES_DIR) + "/examples/l2-dual-deploy.loft");
    if (!in.open(QIODevice::ReadOnly))
        qFatal("cannot read the L2 example");
    QString text = QString::fromUtf8(in.readAll());
    text.replace("<site_elevation>330</site_elevation>", "<site_elevation>160</site_elevation>");
    text.replace("<latitude>40.8</latitude>", "<latitude>39.389</latitude>");
    text.replace("<longitude>-87.1</longitude>", "<longitude>-8.288</longitude>");
    if (weather)
        text.replace("</conditions>", "<weather_file>" + kEuroc +
                                          "</weather_file><launch_time_utc>2023-10-13T13:00:00Z</launch_time_utc>"
                                          "</conditions>");
    const QString path = dir.filePath(name);
    QFile out(path);
    if (!out.open(QIODevice::WriteOnly))
        qFatal("cannot write %s", qPrintable(path));
    out.write(text.toUtf8());
    return path;
}

double apogeeOf(const QStringList& args)
{
    const auto r = cli(QStringList{"simulate"} + args + QStringList{"--json"});
    if (r.exitCode != 0)
        qWarning() << r.err;
    return parseObject(r.out)["apogee_m"].toDouble(NAN);
}

} // namespace

class TestCliWeather : public QObject {
    Q_OBJECT
private slots:
    void jsonHasTheContractKeys()
    {
        const auto r = cli(QStringList{"weather", kBella} + kSite + QStringList{"--elevation", "407", "--json"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = parseObject(r.out);
        QCOMPARE(o.keys(), (QStringList{"coverage", "levels", "surface", "time_utc"}));
        QCOMPARE(o["time_utc"].toString(), QString("2020-02-22T13:00:00Z"));
        const QJsonObject s = o["surface"].toObject();
        QCOMPARE(s.size(), 6);
        for (const char* k : kRowKeys)
            QVERIFY2(s[k].isDouble(), k);
        QCOMPARE(s["altitude_m"].toDouble(), 407.0);
        // RocketPy's notebook prints 980.43 hPa for this site and time (see test_weather_file).
        QVERIFY(std::fabs(s["pressure_Pa"].toDouble() - 98043) < 15);
        const QJsonArray levels = o["levels"].toArray();
        QCOMPARE(levels.size(), 14);
        for (int i = 0; i < levels.size(); ++i) {
            const QJsonObject l = levels[i].toObject();
            QCOMPARE(l.size(), 6);
            for (const char* k : kRowKeys)
                QVERIFY2(l[k].isDouble(), k);
            if (i > 0)
                QVERIFY(l["altitude_m"].toDouble() > levels[i - 1].toObject()["altitude_m"].toDouble());
        }
        QCOMPARE(levels[0].toObject()["pressure_Pa"].toDouble(), 100000.0);
        const QJsonObject c = o["coverage"].toObject();
        QCOMPARE(c.keys(), (QStringList{"latitude_deg", "longitude_deg", "times_utc"}));
        QCOMPARE(c["times_utc"].toArray().size(), 5);
        QCOMPARE(c["times_utc"].toArray()[0].toString(), QString("2020-02-22T00:00:00Z"));
        QCOMPARE(c["latitude_deg"].toArray(), (QJsonArray{46.0, 48.0}));
        QCOMPARE(c["longitude_deg"].toArray(), (QJsonArray{8.0, 10.0}));
    }

    // Without --elevation the surface is the lowest level.
    void surfaceDefaultsToTheLowestLevel()
    {
        const QJsonObject o = parseObject(cli(QStringList{"weather", kBella} + kSite + QStringList{"--json"}).out);
        const QJsonObject s = o["surface"].toObject(), low = o["levels"].toArray()[0].toObject();
        for (const char* k : kRowKeys)
            QVERIFY2(std::fabs(s[k].toDouble() - low[k].toDouble()) <= 1e-6 * std::fabs(low[k].toDouble()), k);
    }

    void csvAndTable()
    {
        const auto csv = cli(QStringList{"weather", kBella} + kSite + QStringList{"--csv"});
        QCOMPARE(csv.exitCode, 0);
        const QList<QByteArray> lines = csv.out.trimmed().split('\n');
        QCOMPARE(lines[0], QByteArray("altitude_m,temperature_K,pressure_Pa,density_kgm3,wind_speed_mps,wind_from_deg"));
        QCOMPARE(lines.size(), 15);
        const auto table = cli(QStringList{"weather", kBella} + kSite);
        QCOMPARE(table.exitCode, 0);
        QVERIFY(table.out.contains("2020-02-22T00:00:00Z .. 2020-02-22T18:00:00Z"));
        QCOMPARE(cli({"weather", "--help"}).exitCode, 0);
    }

    void outsideTheFileIsBadInput()
    {
        auto r = cli({"weather", kBella, "--lat", "50", "--lon", "9", "--time", "2020-02-22T13:00:00Z"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains(kBella.toUtf8()));
        QVERIFY(r.err.contains("latitude"));
        r = cli({"weather", kBella, "--lat", "47", "--lon", "9", "--time", "2020-02-23T13:00:00Z"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("outside the file's times"));
        r = cli({"weather", kBella, "--lat", "47", "--lon", "9"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("--time"));
        r = cli({"weather", kBella, "--lat", "47", "--lon", "9", "--time", "13:00"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("--time"));
    }

    // simulate --weather FILE --time T flies what a design holding that file and time flies;
    // --weather none flies without it; another hour is another flight.
    void simulateFliesTheDaysWeather()
    {
        QTemporaryDir dir;
        const QString plain = eurocDesign(dir, "plain.loft", false), held = eurocDesign(dir, "held.loft", true);
        const double flags = apogeeOf({plain, "--weather", kEuroc, "--time", "2023-10-13T13:00:00Z"});
        QVERIFY(std::isfinite(flags));
        QCOMPARE(apogeeOf({held}), flags);
        QCOMPARE(apogeeOf({held, "--weather", "none"}), apogeeOf({plain}));
        QVERIFY(apogeeOf({plain}) != flags);
        QVERIFY(apogeeOf({held, "--time", "2023-10-13T08:00:00Z"}) != flags);
        QVERIFY(cli({"simulate", "--help"}).out.contains("--weather FILE"));
    }

    void simulateWeatherErrorsNameTheField()
    {
        QTemporaryDir dir;
        const QString held = eurocDesign(dir, "held.loft", true);
        auto r = cli({"simulate", held, "--time", "2023-10-20T12:00:00Z"});  // the file ends on the 15th
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("held.loft") && r.err.contains("launch_time_utc") && r.err.contains("outside"), r.err);
        r = cli({"simulate", held, "--time", "noon"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("--time"), r.err);
        r = cli({"simulate", held, "--weather", dir.filePath("none.nc")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("weather_file") && r.err.contains("none.nc"), r.err);
    }

    // montecarlo --time-window: the launch time is an input of the runs, uniform in the window.
    void monteCarloTimeWindow()
    {
        QTemporaryDir dir;
        const QString held = eurocDesign(dir, "held.loft", true);
        const auto r = cli({"montecarlo", held, "--runs", "4", "--seed", "3", "--threads", "1", "--json",
                            "--time-window", "2023-10-13T09:00:00Z/2023-10-13T15:00:00Z"});
        QCOMPARE(r.exitCode, 0);
        bool found = false;
        for (const QJsonValue& v : parseObject(r.out)["inputs"].toArray()) {
            const QJsonObject in = v.toObject();
            if (in["key"].toString() == "conditions/launch_time") {
                found = true;
                QCOMPARE(in["distribution"].toString(), QString("uniform"));
            }
        }
        QVERIFY(found);
        QCOMPARE(cli({"montecarlo", held, "--runs", "2", "--time-window", "2023-10-13T09:00:00Z"}).exitCode, 2);
        QCOMPARE(cli({"montecarlo", eurocDesign(dir, "plain.loft", false), "--runs", "2", "--time-window",
                      "2023-10-13T09:00:00Z/2023-10-13T15:00:00Z"}).exitCode, 2);
    }
};

QTEST_GUILESS_MAIN(TestCliWeather)
#include "test_cli_weather.moc"
