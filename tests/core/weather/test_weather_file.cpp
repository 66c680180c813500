// Weather model files (weather/WeatherFile.h) against the references the issue names:
//  - ncdump of the same file (netcdf-bin, run at test time): at a grid point and a file time the
//    profile must hold exactly the file's values, unpacked by hand (raw * scale_factor +
//    add_offset, CF 1.6 section 8.1), with the altitude from the geopotential by the closed
//    forms H = Phi / g0 (g0 = 9.80665, WMO) and Z = r0 H / (r0 - H) (r0 = 6356766 m, USSA 1976
//    eq. 18); between grid points and times, bilinear and linear interpolation of those values;
//  - the surface values RocketPy's example notebooks print for the same files, site, time and
//    elevation (RocketPy-Team/RocketPy, docs/examples/bella_lui_flight_sim.ipynb, the env.info()
//    cell after "Visualize the Environment object"; docs/examples/hedy_flight_sim.ipynb, the
//    cell after "Environments Initialization"), and the time and grid ranges they print;
//  - small files written with ncgen for the hand-calculated cases and the broken ones.
#include "atmosphere/Atmosphere.h"
#include "atmosphere/Wind.h"
#include "util/UtcTime.h"
#include "weather/WeatherFile.h"
#include "weather/WeatherProfile.h"

#include "ExpectInputError.h"
#include "NcTools.h"
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <fstream>

using namespace loft;
using loft::test::expectInputError;
using loft::test::sharedPath;

namespace {
constexpr double kG0 = 9.80665;
constexpr double kR0 = 6356766.0;
double geometricFromGeopotentialMetres(double phi)
{
    const double h = phi / kG0;
    return kR0 * h / (kR0 - h);
}
std::string weather(const char* file) { return sharedPath((std::string("validation-inputs/weather/") + file).c_str()); }

// The level of `profile` at pressure p (Pa); fails the test when absent.
size_t levelAt(const SoundingData& profile, double p)
{
    for (size_t i = 0; i < profile.pressure_Pa.size(); ++i)
        if (profile.pressure_Pa[i] == p)
            return i;
    qFatal("no level at %g Pa", p);
}

// A 2 x 2 grid, 2 levels, 2 times; temperature packed as shorts (scale 0.5, offset 250);
// longitudes 0..360; time in days since 2020-01-01. Values chosen for hand calculation.
const char* kSmallCdl = R"(netcdf small {
dimensions:
    time = 2 ; level = 2 ; lat = 2 ; lon = 2 ;
variables:
    double time(time) ; time:units = "days since 2020-01-01" ;
    float level(level) ; level:units = "hPa" ;
    float lat(lat) ; float lon(lon) ;
    float z(time, level, lat, lon) ;
    short t(time, level, lat, lon) ; t:scale_factor = 0.5 ; t:add_offset = 250. ;
    float u(time, level, lat, lon) ; float v(time, level, lat, lon) ;
data:
    time = 0, 0.25 ;
    level = 1000, 900 ;
    lat = 10, 11 ;
    lon = 350, 351 ;
    z = 1000, 1000, 1000, 1000,   10000, 10000, 10000, 10000,
        2000, 2000, 2000, 2000,   12000, 12000, 12000, 12000 ;
    t = 60, 62, 64, 66,   40, 40, 40, 40,
        80, 82, 84, 86,   40, 40, 40, 40 ;
    u = 3, 3, 3, 3,  0, 0, 0, 0,   3, 3, 3, 3,  0, 0, 0, 0 ;
    v = 4, 4, 4, 4,  -5, -5, -5, -5,   4, 4, 4, 4,  -5, -5, -5, -5 ;
}
)";

} // namespace

class TestWeatherFile : public QObject {
    Q_OBJECT

private slots:
    void gridPointMatchesNcdump_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<double>("lat");
        QTest::addColumn<double>("lon");
        QTest::addColumn<QString>("time");
        QTest::addColumn<int>("ti");
        QTest::addColumn<int>("yi");
        QTest::addColumn<int>("xi");
        QTest::addColumn<QString>("levelVar");
        // Indices read off `ncdump -c`: Bella Lui time 1053157 h since 1900 = 2020-02-22 13:00.
        QTest::newRow("bella lui, classic, packed shorts, hours since 1900")
            << "bella_lui_weather_data_ERA5.nc" << 47.25 << 9.0 << "2020-02-22T13:00:00Z" << 3 << 3 << 4 << "level";
        QTest::newRow("euroc 2022, HDF5, floats, valid_time seconds since 1970")
            << "euroc_2022_all_windows.nc" << 39.5 << -8.25 << "2022-10-14T12:00:00Z" << 10 << 2 << 3
            << "pressure_level";
        // The longitude asked in the 0..360 convention of a -180..180 file.
        QTest::newRow("euroc 2023, classic, longitude 351.25 = -8.75")
            << "euroc_2023_all_windows.nc" << 39.25 << 351.25 << "2023-10-13T12:00:00Z" << 15 << 3 << 1 << "level";
        QTest::newRow("hedy 2025, HDF5, 17 levels")
            << "hedy_euroc_2025_weather_data.nc" << 39.5 << -8.25 << "2025-10-12T16:00:00Z" << 1 << 10 << 7
            << "pressure_level";
        QTest::newRow("ndrt 2020, classic, west longitudes")
            << "ndrt_2020_weather_data_ERA5.nc" << 41.75 << -86.5 << "2020-02-23T16:00:00Z" << 3 << 5 << 6 << "level";
    }
    void gridPointMatchesNcdump()
    {
        QFETCH(QString, file);
        QFETCH(double, lat);
        QFETCH(double, lon);
        QFETCH(QString, time);
        QFETCH(int, ti);
        QFETCH(int, yi);
        QFETCH(int, xi);
        QFETCH(QString, levelVar);
        const std::string path = weather(file.toUtf8().constData());
        const SoundingData p = WeatherFile::open(path).profileAt(lat, lon, parseUtcTime(time.toStdString()));
        const auto z = test::ncdump(path, "z"), t = test::ncdump(path, "t"), u = test::ncdump(path, "u"),
                   v = test::ncdump(path, "v"), levels = test::ncdump(path, levelVar.toUtf8().constData());
        QCOMPARE(p.pressure_Pa.size(), levels.raw.size());
        for (const auto& [index, hPa] : levels.raw) {
            const std::vector<int> at{ti, index[0], yi, xi};
            const size_t k = levelAt(p, hPa * 100.0);
            // Tolerances: ncdump prints floats to 9 significant digits (within 3e-7 K of the
            // stored float); packed shorts are exact integers.
            QVERIFY2(std::fabs(p.temperature_K[k] - t.unpacked(at)) < 1e-5, qPrintable(QString::number(hPa)));
            QVERIFY(std::fabs(p.altitude_m[k] - geometricFromGeopotentialMetres(z.unpacked(at))) < 1e-3);
            const double east = u.unpacked(at), north = v.unpacked(at);
            QVERIFY(std::fabs(p.windSpeed_mps[k] - std::hypot(east, north)) < 1e-5);
            // The wind blows FROM the direction opposite to (east, north).
            const WindSample back = windFromDirection(p.windSpeed_mps[k], p.windFrom_deg[k]);
            QVERIFY(std::fabs(back.east_mps - east) < 1e-5 && std::fabs(back.north_mps - north) < 1e-5);
        }
        for (size_t k = 1; k < p.altitude_m.size(); ++k)
            QVERIFY(p.altitude_m[k] > p.altitude_m[k - 1] && p.pressure_Pa[k] < p.pressure_Pa[k - 1]);
    }

    // Between grid points and times: bilinear in latitude/longitude and linear in time of the
    // ncdump values of the eight neighbours, written out here independently.
    void interpolatesBetweenGridPointsAndTimes()
    {
        const std::string path = weather("bella_lui_weather_data_ERA5.nc");
        // Latitudes 47.25 (index 3) and 47.0 (4): 47.2 is 0.2 of the way; longitudes 9.0 (4)
        // and 9.25 (5): 9.1 is 0.4; times 12:00 (2) and 13:00 (3): 12:15 is 0.25.
        const SoundingData p = WeatherFile::open(path).profileAt(47.2, 9.1, parseUtcTime("2020-02-22T12:15:00Z"));
        const auto t = test::ncdump(path, "t"), u = test::ncdump(path, "u");
        const double fy = 0.2, fx = 0.4, ft = 0.25;
        for (int level : {13, 7, 0}) { // 1000, 850 and 600 hPa
            auto field = [&](const test::NcDump& d) {
                double sum = 0;
                for (int dt = 0; dt < 2; ++dt)
                    for (int dy = 0; dy < 2; ++dy)
                        for (int dx = 0; dx < 2; ++dx)
                            sum += (dt ? ft : 1 - ft) * (dy ? fy : 1 - fy) * (dx ? fx : 1 - fx) *
                                   d.unpacked({2 + dt, level, 3 + dy, 4 + dx});
                return sum;
            };
            const double hPa = std::vector<double>{600, 650, 700, 750, 775, 800, 825, 850, 875, 900, 925, 950, 975, 1000}[level];
            const size_t k = levelAt(p, hPa * 100);
            QVERIFY(std::fabs(p.temperature_K[k] - field(t)) < 1e-9);
            const WindSample w = windFromDirection(p.windSpeed_mps[k], p.windFrom_deg[k]);
            QVERIFY(std::fabs(w.east_mps - field(u)) < 1e-9);
        }
    }

    // A small file with round numbers, computed by hand: site in the middle of the cell, a
    // quarter of the way between the two times (days since 2020-01-01: 0 and 0.25 = 06:00).
    void handCalculatedSmallFile()
    {
        QTemporaryDir dir;
        const std::string path = test::ncgen(dir.path(), "small", kSmallCdl);
        const WeatherFile f = WeatherFile::open(path);
        QCOMPARE(f.coverage().times_s.size(), size_t(2));
        QCOMPARE(QString::fromStdString(formatUtcTime(f.coverage().times_s[1])), QString("2020-01-01T06:00:00Z"));
        QCOMPARE(f.coverage().longitudeMin_deg, 350.0);
        // -9.5 deg east is 350.5 in the file's 0..360 convention: the middle of the cell.
        const SoundingData p = f.profileAt(10.5, -9.5, parseUtcTime("2020-01-01T01:30:00Z"));
        QCOMPARE(p.pressure_Pa, (std::vector<double>{100000.0, 90000.0}));
        // 1000 hPa: raw t at time 0 averages (60+62+64+66)/4 = 63 -> 281.5 K; at time 1, 83 ->
        // 291.5 K; a quarter of the way: 284 K. z: 1000 and 2000 m2/s2 -> 1250 m2/s2.
        QVERIFY(std::fabs(p.temperature_K[0] - 284.0) < 1e-12);
        QVERIFY(std::fabs(p.altitude_m[0] - geometricFromGeopotentialMetres(1250.0)) < 1e-9);
        // u = 3, v = 4: 5 m/s toward north-east-ish, from 216.87 deg (atan2(-3, -4)).
        QVERIFY(std::fabs(p.windSpeed_mps[0] - 5.0) < 1e-12);
        QVERIFY(std::fabs(p.windFrom_deg[0] - (180.0 + std::atan2(3.0, 4.0) * 180.0 / M_PI)) < 1e-9);
        // 900 hPa: raw 40 -> 270 K; v = -5: a north wind, from 0 deg.
        QVERIFY(std::fabs(p.temperature_K[1] - 270.0) < 1e-12);
        QVERIFY(std::fabs(p.windFrom_deg[1]) < 1e-9);
        // Exactly on a grid corner the corner's own values.
        const SoundingData c = f.profileAt(11.0, 351.0, parseUtcTime("2020-01-01T00:00:00Z"));
        QVERIFY(std::fabs(c.temperature_K[0] - (250.0 + 66 * 0.5)) < 1e-12);
    }

    // RocketPy's printed surface values: the notebooks' env.info() for the same file, site,
    // time and elevation. RocketPy interpolates pressure linearly in height between levels
    // (Loft: ln p, exact for an isothermal layer); between the 1000 and 975 hPa levels, about
    // 210 m apart, the two differ by less than 0.1 hPa, and the 2-decimal print adds 0.005.
    // Tolerances: 0.15 hPa, 0.05 K, 0.002 kg/m3, 0.05 m/s (speed of sound).
    void surfaceMatchesRocketPy_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<double>("lat");
        QTest::addColumn<double>("lon");
        QTest::addColumn<QString>("time");
        QTest::addColumn<double>("elevation");
        QTest::addColumn<double>("pressure_hPa");
        QTest::addColumn<double>("temperature_K");
        QTest::addColumn<double>("density");
        QTest::addColumn<double>("speedOfSound");
        QTest::newRow("bella lui 2020-02-22 13:00 UTC, 407 m") << "bella_lui_weather_data_ERA5.nc" << 47.213476
                                                               << 9.003336 << "2020-02-22T13:00:00Z" << 407.0
                                                               << 980.43 << 286.63 << 1.192 << 339.39;
        QTest::newRow("hedy 2025-10-12 16:00 UTC, 160 m") << "hedy_euroc_2025_weather_data.nc" << 39.39046096801758
                                                          << -8.288534164428711 << "2025-10-12T16:00:00Z" << 160.0
                                                          << 996.64 << 298.82 << 1.162 << 346.54;
    }
    void surfaceMatchesRocketPy()
    {
        QFETCH(QString, file);
        QFETCH(double, lat);
        QFETCH(double, lon);
        QFETCH(QString, time);
        QFETCH(double, elevation);
        QFETCH(double, pressure_hPa);
        QFETCH(double, temperature_K);
        QFETCH(double, density);
        QFETCH(double, speedOfSound);
        const SoundingData p = WeatherFile::open(weather(file.toUtf8().constData()))
                                   .profileAt(lat, lon, parseUtcTime(time.toStdString()));
        const AirState s = Atmosphere::fromSounding(p).at(elevation);
        const QString got = QString("p %1 hPa, T %2 K, rho %3, c %4")
                                .arg(s.pressure_Pa / 100, 0, 'f', 3)
                                .arg(s.temperature_K, 0, 'f', 3)
                                .arg(s.density_kgm3, 0, 'f', 4)
                                .arg(s.speedOfSound_mps, 0, 'f', 3);
        QVERIFY2(std::fabs(s.pressure_Pa / 100 - pressure_hPa) < 0.15, qPrintable(got));
        QVERIFY2(std::fabs(s.temperature_K - temperature_K) < 0.05, qPrintable(got));
        QVERIFY2(std::fabs(s.density_kgm3 - density) < 0.002, qPrintable(got));
        QVERIFY2(std::fabs(s.speedOfSound_mps - speedOfSound) < 0.05, qPrintable(got));
    }

    // The surface wind the notebooks print. Hedy: "Surface Wind Speed: 2.23 m/s", "Direction:
    // 67.67°". Bella Lui's cell (an older RocketPy) prints the three wind lines with their labels
    // rotated: "Wind Speed: 213.21 m/s" is the direction, "Wind Direction: 33.21°" the heading
    // (213.21 - 180) and "Wind Heading: 1.26°" the speed; read that way: 1.26 m/s from 213.21°.
    // Tolerances: 0.05 m/s and 1 deg (the notebooks interpolate speed and direction linearly in
    // height, Loft the east and north components).
    void surfaceWindMatchesRocketPy_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<double>("lat");
        QTest::addColumn<double>("lon");
        QTest::addColumn<QString>("time");
        QTest::addColumn<double>("elevation");
        QTest::addColumn<double>("speed");
        QTest::addColumn<double>("from");
        QTest::newRow("hedy") << "hedy_euroc_2025_weather_data.nc" << 39.39046096801758 << -8.288534164428711
                              << "2025-10-12T16:00:00Z" << 160.0 << 2.23 << 67.67;
        QTest::newRow("bella lui") << "bella_lui_weather_data_ERA5.nc" << 47.213476 << 9.003336
                                   << "2020-02-22T13:00:00Z" << 407.0 << 1.26 << 213.21;
    }
    void surfaceWindMatchesRocketPy()
    {
        QFETCH(QString, file);
        QFETCH(double, lat);
        QFETCH(double, lon);
        QFETCH(QString, time);
        QFETCH(double, elevation);
        QFETCH(double, speed);
        QFETCH(double, from);
        const SoundingData p = WeatherFile::open(weather(file.toUtf8().constData()))
                                   .profileAt(lat, lon, parseUtcTime(time.toStdString()));
        const WindSample w = WindModel::fromSounding(p, elevation).meanVelocityAt(0.0);
        const QString got = QString("%1 m/s from %2").arg(std::hypot(w.east_mps, w.north_mps)).arg(fromDirectionOf(w));
        QVERIFY2(std::fabs(std::hypot(w.east_mps, w.north_mps) - speed) < 0.05, qPrintable(got));
        QVERIFY2(std::fabs(fromDirectionOf(w) - from) < 1.0, qPrintable(got));
    }

    // What the file covers, as the notebooks print it ("Reanalysis Time Period", "Latitude
    // Range", "Longitude Range").
    void coverageMatchesRocketPy()
    {
        const WeatherCoverage b = WeatherFile::open(weather("bella_lui_weather_data_ERA5.nc")).coverage();
        QCOMPARE(QString::fromStdString(formatUtcTime(b.times_s.front())), QString("2020-02-22T00:00:00Z"));
        QCOMPARE(QString::fromStdString(formatUtcTime(b.times_s.back())), QString("2020-02-22T18:00:00Z"));
        QCOMPARE(b.latitudeMin_deg, 46.0);
        QCOMPARE(b.latitudeMax_deg, 48.0);
        QCOMPARE(b.longitudeMin_deg, 8.0);
        QCOMPARE(b.longitudeMax_deg, 10.0);
        const WeatherCoverage h = WeatherFile::open(weather("hedy_euroc_2025_weather_data.nc")).coverage();
        QCOMPARE(QString::fromStdString(formatUtcTime(h.times_s.front())), QString("2025-10-12T15:00:00Z"));
        QCOMPARE(QString::fromStdString(formatUtcTime(h.times_s.back())), QString("2025-10-12T20:00:00Z"));
        QCOMPARE(h.latitudeMin_deg, 36.0);
        QCOMPARE(h.latitudeMax_deg, 42.0);
        QCOMPARE(h.longitudeMin_deg, -10.0);
        QCOMPARE(h.longitudeMax_deg, -6.0);
    }

    void siteOrTimeOutsideIsAnError()
    {
        const std::string path = weather("bella_lui_weather_data_ERA5.nc");
        const WeatherFile f = WeatherFile::open(path);
        const double t = parseUtcTime("2020-02-22T13:00:00Z");
        InputError e = expectInputError([&] { f.profileAt(48.5, 9.0, t); });
        QCOMPARE(QString::fromStdString(e.where().file), QString::fromStdString(path));
        QCOMPARE(QString::fromStdString(e.where().field), QString("latitude"));
        QVERIFY(QString(e.what()).contains("46 .. 48"));
        e = expectInputError([&] { f.profileAt(47.0, 7.9, t); });
        QCOMPARE(QString::fromStdString(e.where().field), QString("longitude"));
        e = expectInputError([&] { f.profileAt(47.0, 9.0, parseUtcTime("2020-02-22T18:00:01Z")); });
        QCOMPARE(QString::fromStdString(e.where().field), QString("time"));
        QVERIFY(QString(e.what()).contains("2020-02-22T00:00:00Z .. 2020-02-22T18:00:00Z"));
        e = expectInputError([&] { f.profileAt(NAN, 9.0, t); });
        QCOMPARE(QString::fromStdString(e.where().field), QString("latitude"));
    }

    // EuRoC 2023 holds 08:00..18:00 of each day: 01:00 is 7 h from the nearest time.
    void longTimeGapWarns()
    {
        const std::string path = weather("euroc_2023_all_windows.nc");
        Warnings w;
        WeatherFile::open(path).profileAt(39.4, -8.3, parseUtcTime("2023-10-13T01:00:00Z"), &w);
        QCOMPARE(w.size(), size_t(1));
        QCOMPARE(QString::fromStdString(w[0].where.field), QString("time"));
        QVERIFY(QString::fromStdString(w[0].message).contains("7 h"));
        w.clear();
        WeatherFile::open(path).profileAt(39.4, -8.3, parseUtcTime("2023-10-13T12:30:00Z"), &w);
        QVERIFY(w.empty());
    }

    // Each row edits the small file's CDL (pairs of text to replace) and names the field the
    // error must give.
    void badFilesNameFileAndVariable_data()
    {
        QTest::addColumn<QStringList>("edits");
        QTest::addColumn<QString>("field");
        QTest::newRow("no temperature")
            << QStringList{"short t(", "short tx(", "t:scale", "tx:scale", "t:add", "tx:add", "    t = ", "    tx = "}
            << "temperature";
        QTest::newRow("fill value where needed") << QStringList{"t:add_offset = 250. ;", "t:add_offset = 250. ; t:_FillValue = 60s ;"} << "t";
        QTest::newRow("unknown level unit") << QStringList{"level:units = \"hPa\"", "level:units = \"furlongs\""} << "level";
        QTest::newRow("time units not CF") << QStringList{"\"days since 2020-01-01\"", "\"days from the launch\""} << "time";
        QTest::newRow("no longitude") << QStringList{"float lon(lon) ;", "float lonx(lon) ;", "    lon = ", "    lonx = "}
                                      << "longitude";
        // 1000 hPa at 0.75 * 90000 + 0.25 * 2000 m2/s2, above the 900 hPa level's 10500.
        QTest::newRow("geopotential falling") << QStringList{"z = 1000, 1000, 1000, 1000,", "z = 90000, 90000, 90000, 90000,"} << "z";
    }
    void badFilesNameFileAndVariable()
    {
        QFETCH(QStringList, edits);
        QFETCH(QString, field);
        QTemporaryDir dir;
        std::string cdl = kSmallCdl;
        for (int i = 0; i + 1 < edits.size(); i += 2) {
            const size_t at = cdl.find(edits[i].toStdString());
            QVERIFY2(at != std::string::npos, qPrintable(edits[i]));
            cdl.replace(at, static_cast<size_t>(edits[i].toStdString().size()), edits[i + 1].toStdString());
        }
        const std::string path = test::ncgen(dir.path(), "bad", cdl, "nc4");
        const InputError e = expectInputError([&] {
            WeatherFile::open(path).profileAt(10.5, 350.5, parseUtcTime("2020-01-01T01:30:00Z"));
        });
        QCOMPARE(QString::fromStdString(e.where().file), QString::fromStdString(path));
        QCOMPARE(QString::fromStdString(e.where().field), field);
    }

    void notNetcdfIsAnInputError()
    {
        QTemporaryDir dir;
        const std::string path = dir.filePath("x.nc").toStdString();
        { std::ofstream(path) << "CDF\x01 but then nothing useful"; }
        const InputError e = expectInputError([&] { WeatherFile::open(path); });
        QCOMPARE(QString::fromStdString(e.where().file), QString::fromStdString(path));
        const InputError missing = expectInputError([&] { WeatherFile::open(dir.filePath("none.nc").toStdString()); });
        QVERIFY(!missing.where().file.empty());
    }

    // The file kinds by content, and the one entry readWeatherProfile.
    void detectsTheSourceByContent()
    {
        QCOMPARE(detectWeatherSource(weather("bella_lui_weather_data_ERA5.nc")), WeatherSourceKind::ModelGrid);
        QCOMPARE(detectWeatherSource(weather("hedy_euroc_2025_weather_data.nc")), WeatherSourceKind::ModelGrid);
        const WeatherProfile p = readWeatherProfile(weather("hedy_euroc_2025_weather_data.nc"), 39.4, -8.3,
                                                    parseUtcTime("2025-10-12T16:30:00Z"));
        QCOMPARE(p.levels.pressure_Pa.size(), size_t(17));
        QCOMPARE(p.coverage.times_s.size(), size_t(6));
    }

    void utcTimes()
    {
        // 2023-10-13T12:00:00Z = 1697198400 (date -u -d 2023-10-13T12:00:00Z +%s).
        QCOMPARE(parseUtcTime("2023-10-13T12:00:00Z"), 1697198400.0);
        QCOMPARE(parseUtcTime("2023-10-13 12:00"), 1697198400.0);
        QCOMPARE(parseUtcTime("2023-10-13T12:00:00+00:00"), 1697198400.0);
        QCOMPARE(parseUtcTime("1970-01-01"), 0.0);
        // 1900-01-01 is 25567 days before 1970 (70 years, 17 leap days).
        QCOMPARE(daysFromCivil(1900, 1, 1), -25567LL);
        QCOMPARE(QString::fromStdString(formatUtcTime(951782400.0)), QString("2000-02-29T00:00:00Z"));
        for (const char* bad : {"2023-13-01T00:00:00Z", "2023-10-13T12:00:00+02:00", "noon", "2023-10-13T25:00Z"}) {
            const InputError e = expectInputError([&] { parseUtcTime(bad, "--time"); });
            QCOMPARE(QString::fromStdString(e.where().field), QString("--time"));
        }
        double scale = 0, epoch = 0;
        QVERIFY(parseCfTimeUnits("hours since 1900-01-01 00:00:00.0", scale, epoch));
        QCOMPARE(scale, 3600.0);
        QCOMPARE(epoch, -25567.0 * 86400);
        QVERIFY(parseCfTimeUnits("seconds since 1970-01-01", scale, epoch));
        QCOMPARE(epoch, 0.0);
        QVERIFY(!parseCfTimeUnits("hours since launch", scale, epoch));
    }
};

QTEST_GUILESS_MAIN(TestWeatherFile)
#include "test_weather_file.moc"
