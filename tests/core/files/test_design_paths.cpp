// Saving a design in another folder (issue 13: calibrate --out, Save As): every file the design
// names by a relative path still names the same file from the new folder (motor file with its
// designation, propellant-mass curve, drag tables, atmosphere table, weather file; of the design,
// each upper stage and each simulation), while library ids and absolute paths stay as written.
// Saving as .ork keeps what OpenRocket holds of a weather file: its wind levels over the site and
// the site's air, checked against the weather file's own profile (WeatherFile::profileAt, tested
// against ncdump in tests/core/weather).
#include "NearCompare.h"
#include "files/DesignFiles.h"
#include "files/DesignPaths.h"
#include "io/LoftFile.h"
#include "model/BodyTube.h"
#include "model/PodSet.h"
#include "sim/ResolvedDesign.h"
#include "util/Angles.h"
#include "weather/WeatherFile.h"

#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <filesystem>

using namespace loft;
namespace fs = std::filesystem;

namespace {

const std::string kBella = std::string(LOFT_SOURCE_DIR) + "/tests/validation/flights/bella_lui.loft";

std::string canonicalOf(const Design& d, const std::string& p)
{
    return fs::weakly_canonical(fs::absolute(d.resolvePath(p))).string();
}

std::string motorFile(const std::string& ref)
{
    return ref.substr(0, ref.find('#'));
}

// The first body tube of the design's aft-most stage (where a test puts its pod and booster sets).
Component* bottomStageTube(Design& d)
{
    Component* bottom = d.rocket->child(d.rocket->childCount() - 1);
    for (size_t i = 0; i < bottom->childCount(); ++i)
        if (dynamic_cast<BodyTube*>(bottom->child(i)))
            return bottom->child(i);
    return nullptr;
}

} // namespace

class TestDesignPaths : public QObject {
    Q_OBJECT
private slots:
    void savedElsewhereNamesTheSameFiles()
    {
        const Design d = openDesign(kBella);
        QVERIFY(!d.conditions.weatherFile.empty() && !d.options.dragTablePowerOff.empty());
        QTemporaryDir dir;
        QVERIFY(QDir(dir.path()).mkpath("deeper/still"));
        const std::string moved = dir.filePath("deeper/still/moved.loft").toStdString();
        saveDesign(d, moved);
        const Design back = openDesign(moved);
        // The same files, named from the new folder.
        QVERIFY(back.conditions.weatherFile != d.conditions.weatherFile);
        QCOMPARE(canonicalOf(back, back.conditions.weatherFile), canonicalOf(d, d.conditions.weatherFile));
        QCOMPARE(canonicalOf(back, back.options.dragTablePowerOff), canonicalOf(d, d.options.dragTablePowerOff));
        QCOMPARE(canonicalOf(back, motorFile(back.motorRef)), canonicalOf(d, motorFile(d.motorRef)));
        QVERIFY(fs::is_regular_file(back.resolvePath(back.conditions.weatherFile)));
        // And the moved design reads every one of them, as a flight does.
        const ResolvedDesign r = resolveDesign(back);
        QVERIFY(r.refs->motor.has_value());
        QVERIFY(r.refs->weather.has_value());
        QVERIFY(r.refs->dragPowerOff.has_value());
        // The design itself is not changed by saving.
        QCOMPARE(serializeLoft(openDesign(kBella)), serializeLoft(d));
    }

    void everyPathIsRebasedAndOnlyPaths()
    {
        Design d;
        d.sourcePath = "/work/a/b/design.loft";
        d.motorRef = "motors/all.eng#K550W";  // a missing file is still a file reference
        d.motorSettings.propellantMassCurve = "curve.csv";
        d.conditions.weatherFile = "../weather/day.nc";
        d.conditions.atmosphereTable = "/data/sounding.csv";  // absolute: kept
        d.options.dragTablePowerOff = "./cd.csv";
        d.options.dragTablePowerOn = "";
        d.simulations.at(0).motorRef = "AeroTech:K550W";  // a library id: kept
        d.simulations.at(0).conditions.weatherFile = "w.nc";
        Design moved = d;
        rebaseDesignPaths(moved, "/work/a/c/out.loft");
        QCOMPARE(moved.sourcePath, std::string("/work/a/c/out.loft"));
        QCOMPARE(moved.motorRef, std::string("../b/motors/all.eng#K550W"));
        QCOMPARE(moved.motorSettings.propellantMassCurve, std::string("../b/curve.csv"));
        QCOMPARE(moved.conditions.weatherFile, std::string("../weather/day.nc"));
        QCOMPARE(moved.conditions.atmosphereTable, std::string("/data/sounding.csv"));
        QCOMPARE(moved.options.dragTablePowerOff, std::string("../b/cd.csv"));
        QCOMPARE(moved.options.dragTablePowerOn, std::string());
        QCOMPARE(moved.simulations.at(0).motorRef, std::string("AeroTech:K550W"));
        QCOMPARE(moved.simulations.at(0).conditions.weatherFile, std::string("../b/w.nc"));

        // Into a folder below: the paths go down.
        Design down = d;
        rebaseDesignPaths(down, "/work/out.loft");
        QCOMPARE(down.motorRef, std::string("a/b/motors/all.eng#K550W"));
        QCOMPARE(down.conditions.weatherFile, std::string("a/weather/day.nc"));

        // The same folder, or a design never read from a file: only the source path changes.
        Design same = d;
        rebaseDesignPaths(same, "/work/a/b/other.loft");
        QCOMPARE(same.options.dragTablePowerOff, std::string("./cd.csv"));
        QCOMPARE(same.motorRef, d.motorRef);
        Design unsaved = d;
        unsaved.sourcePath.clear();
        rebaseDesignPaths(unsaved, "/elsewhere/x.loft");
        QCOMPARE(unsaved.conditions.weatherFile, d.conditions.weatherFile);
        QCOMPARE(unsaved.sourcePath, std::string("/elsewhere/x.loft"));
    }

    void upperStageMotorsAreRebased()
    {
        Design d = readLoftFile(std::string(LOFT_RESOURCES_DIR) + "/examples/two-stage-hpr.loft");
        QVERIFY(d.rocket->childCount() >= 2);
        auto* upper = dynamic_cast<Stage*>(d.rocket->child(0));
        QVERIFY(upper);
        d.sourcePath = "/work/a/design.loft";
        upper->motorRef = "sustainer.rse";
        rebaseDesignPaths(d, "/work/b/design.loft");
        QCOMPARE(upper->motorRef, std::string("../a/sustainer.rse"));
    }

    void podAndBoosterSetMotorsAreRebased()
    {
        Design d = readLoftFile(std::string(LOFT_RESOURCES_DIR) + "/examples/two-stage-hpr.loft");
        Component* tube = bottomStageTube(d);
        QVERIFY(tube);
        auto& boosters = static_cast<BoosterSet&>(tube->addChild(std::make_unique<BoosterSet>()));
        boosters.motorRef = "motors/booster.eng#H128W";
        auto& pods = static_cast<PodSet&>(tube->addChild(std::make_unique<PodSet>()));
        pods.motorRef = "pod.rse";
        d.sourcePath = "/work/a/design.loft";
        rebaseDesignPaths(d, "/work/b/c/design.loft");
        QCOMPARE(boosters.motorRef, std::string("../../a/motors/booster.eng#H128W"));
        QCOMPARE(pods.motorRef, std::string("../../a/pod.rse"));
    }

    void configurationMotorsAreRebased()
    {
        Design d = readLoftFile(std::string(LOFT_RESOURCES_DIR) + "/examples/two-stage-hpr.loft");
        d.configurations.push_back({"Test", {}});
        auto& upper = static_cast<Stage&>(*d.rocket->child(0));
        MountMotor stageMotor;
        stageMotor.motorRef = "motors/other.eng#J90";
        stageMotor.motorSettings.propellantMassCurve = "curve.csv";
        upper.configurationMotors["Test"] = stageMotor;
        Component* tube = bottomStageTube(d);
        QVERIFY(tube);
        auto& pods = static_cast<PodSet&>(tube->addChild(std::make_unique<PodSet>()));
        MountMotor podMotor;
        podMotor.motorRef = "pod.rse";
        pods.configurationMotors["Test"] = podMotor;
        MountMotor library;  // a library id is no path
        library.motorRef = "AeroTech:J350W";
        pods.configurationMotors["Library"] = library;
        d.sourcePath = "/work/a/design.loft";
        rebaseDesignPaths(d, "/work/b/c/design.loft");
        QCOMPARE(upper.configurationMotors["Test"].motorRef, std::string("../../a/motors/other.eng#J90"));
        QCOMPARE(upper.configurationMotors["Test"].motorSettings.propellantMassCurve,
                 std::string("../../a/curve.csv"));
        QCOMPARE(pods.configurationMotors["Test"].motorRef, std::string("../../a/pod.rse"));
        QCOMPARE(pods.configurationMotors["Library"].motorRef, std::string("AeroTech:J350W"));
    }

    void orkExportKeepsTheWeatherAsWindAndSiteAir()
    {
        const Design d = openDesign(kBella);
        QTemporaryDir dir;
        const std::string path = dir.filePath("bella.ork").toStdString();
        Warnings w;
        saveDesign(d, path, &w);
        bool said = false;
        for (const Warning& x : w)
            said = said || (x.where.field == "weather_file" && x.message.find("wind levels") != std::string::npos);
        QVERIFY(said);

        const Design back = openDesign(path);
        const LaunchConditions& c = back.conditions;
        QVERIFY(c.weatherFile.empty());
        QCOMPARE(c.get(LaunchConditions::UseSiteAtmosphere), 1.0);
        const double elevation = d.conditions.get(LaunchConditions::SiteElevation);
        const SoundingData levels = WeatherFile::open(d.resolvePath(d.conditions.weatherFile))
                                        .profileAt(radToDeg(d.conditions.get(LaunchConditions::Latitude)),
                                                   radToDeg(d.conditions.get(LaunchConditions::Longitude)),
                                                   d.conditions.launchTime_s);
        // The site's temperature lies between those of the two levels around the site.
        size_t above = 0;
        while (above < levels.altitude_m.size() && levels.altitude_m[above] <= elevation)
            ++above;
        QVERIFY(above > 0 && above < levels.altitude_m.size());
        const double t0 = levels.temperature_K[above - 1], t1 = levels.temperature_K[above];
        const double T = c.get(LaunchConditions::SiteTemperature);
        QVERIFY2(T >= std::min(t0, t1) - 1e-9 && T <= std::max(t0, t1) + 1e-9, qPrintable(QString::number(T)));
        const double p0 = levels.pressure_Pa[above - 1], p1 = levels.pressure_Pa[above];
        const double P = c.get(LaunchConditions::SitePressure);
        QVERIFY(P <= p0 && P >= p1);
        // One level at the ground, then every level of the file above the site, as the file has it.
        QCOMPARE(c.windLevels.size(), 1 + levels.altitude_m.size() - above);
        QCOMPARE(c.windLevels.front().altitude_m, 0.0);
        for (size_t i = above; i < levels.altitude_m.size(); ++i) {
            const auto& l = c.windLevels[1 + i - above];
            LOFT_COMPARE_ABS(l.altitude_m, levels.altitude_m[i] - elevation, 1e-6);
            LOFT_COMPARE_ABS(l.speed_mps, levels.windSpeed_mps[i], 1e-9);
            LOFT_COMPARE_ABS(std::remainder(l.from_rad - degToRad(levels.windFrom_deg[i]), 2 * M_PI), 0.0, 1e-9);
        }
    }
};

QTEST_GUILESS_MAIN(TestDesignPaths)
#include "test_design_paths.moc"
