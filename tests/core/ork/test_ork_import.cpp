// OpenRocket import: the components of "A simple model rocket.ork" equal its XML; every .ork of
// ../shared/openrocket opens and lists what Loft does not model; the imported launch mass and CG
// equal the ones OpenRocket stored in its flight data; the stored summaries equal
// stored-results.csv; and small hand-written designs check positions, overrides, deployment
// overrides, launch conditions and old-format automatic radii against hand calculations.
#include "ComponentNamed.h"
#include "NearCompare.h"
#include "io/LoftFile.h"
#include "model/Assembly.h"
#include "model/BodyTube.h"
#include "model/FinSet.h"
#include "model/InnerParts.h"
#include "model/MassComponent.h"
#include "model/NoseCone.h"
#include "model/PodSet.h"
#include "model/Protuberances.h"
#include "model/RecoveryDevice.h"
#include "model/Transition.h"
#include "motor/Motor.h"
#include "ork/OrkContainer.h"
#include "model/TubeFinSet.h"
#include "ork/OrkFile.h"
#include "sim/FlightSetup.h"
#include "sim/FlightSimulator.h"
#include "sim/ResolvedDesign.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <fstream>
#include <functional>
#include <map>

using namespace loft;
using loft::test::componentNamed;

namespace {

const QString kOr = QStringLiteral(LOFT_SHARED_DIR) + "/openrocket";

QStringList allOrkFiles()
{
    QStringList out;
    for (const QString& sub : {QString("/examples"), QString("/test-files")})
        for (const QString& f : QDir(kOr + sub).entryList({"*.ork"}, QDir::Files, QDir::Name))
            out << kOr + sub + "/" + f;
    return out;
}

std::vector<const Component*> ofType(const Component& root, ComponentType t)
{
    std::vector<const Component*> out;
    root.visit([&](const Component& c) {
        if (c.type() == t)
            out.push_back(&c);
    });
    return out;
}

// Mass of c and its subtree about the nose tip.
MassProperties subtree(const Component& c)
{
    MassProperties m;
    c.visit([&](const Component& p) { m += p.massProperties().shifted(p.absoluteX()); });
    return m;
}

double tubeMassOf(double ro, double ri, double L, double rho) { return rho * M_PI * (ro * ro - ri * ri) * L; }

// A one-stage design around `bodyParts` (inside a 0.5 m body tube behind a 0.1 m cone).
std::string design(const std::string& bodyParts, const std::string& simulations = "",
                   const std::string& version = "1.10", const std::string& bodyExtra = "",
                   const std::string& rocketExtra = "")
{
    return "<?xml version='1.0' encoding='utf-8'?>\n<openrocket version=\"" + version + "\" creator=\"test\">\n"
           "<rocket><name>T</name>\n"
           "<motorconfiguration configid=\"c1\" default=\"true\"><stage number=\"0\" active=\"true\"/></motorconfiguration>\n"
           "<motorconfiguration configid=\"c2\"><stage number=\"0\" active=\"true\"/></motorconfiguration>\n"
           "<motorconfiguration configid=\"c3\"><stage number=\"0\" active=\"true\"/></motorconfiguration>\n"
           + rocketExtra
           + "<subcomponents><stage><name>S</name><subcomponents>\n"
             "<nosecone><name>N</name><length>0.1</length><thickness>0.002</thickness><shape>conical</shape>"
             "<aftradius>0.02</aftradius><material type=\"bulk\" density=\"1000\">X</material></nosecone>\n"
             "<bodytube><name>B</name><length>0.5</length><thickness>0.001</thickness><radius>0.02</radius>"
             "<material type=\"bulk\" density=\"700\">C</material>\n"
           + bodyExtra + "<subcomponents>\n" + bodyParts
           + "</subcomponents></bodytube>\n</subcomponents></stage></subcomponents></rocket>\n"
             "<simulations>" + simulations + "</simulations>\n</openrocket>\n";
}

std::string mass(const std::string& name, const std::string& position, double kg, double length = 0.02)
{
    return "<masscomponent><name>" + name + "</name>" + position + "<packedlength>" + std::to_string(length)
           + "</packedlength><packedradius>0.01</packedradius><mass>" + std::to_string(kg) + "</mass></masscomponent>\n";
}

std::string simulation(const std::string& name, const std::string& config, const std::string& extra = "")
{
    return "<simulation status=\"uptodate\"><name>" + name + "</name><conditions><configid>" + config
           + "</configid>" + extra + "</conditions></simulation>\n";
}

class TempOrk {
public:
    explicit TempOrk(const std::string& xml) : path_((dir_.path() + "/t.ork").toStdString())
    {
        std::ofstream(path_) << xml;
    }
    const std::string& path() const { return path_; }

private:
    QTemporaryDir dir_;
    std::string path_;
};

struct CsvRow {
    QMap<QString, QString> v;
};

std::vector<CsvRow> csvRows()
{
    std::vector<CsvRow> rows;
    QFile f(kOr + "/stored-results.csv");
    if (!f.open(QIODevice::ReadOnly))
        return rows;
    const QStringList header = QString(f.readLine()).trimmed().split(',');
    while (!f.atEnd()) {
        const QStringList c = QString(f.readLine()).trimmed().split(',');
        CsvRow r;
        for (int i = 0; i < header.size() && i < c.size(); ++i)
            r.v[header[i]] = c[i];
        rows.push_back(r);
    }
    return rows;
}

} // namespace

class TestOrkImport : public QObject {
    Q_OBJECT
private slots:
    void podAndBoosterSetsImported();
    void simpleModelRocketEqualsItsXml();
    void everyFileOpensAndListsWhatIsNotModelled_data();
    void everyFileOpensAndListsWhatIsNotModelled();
    void launchMassAndCgEqualOpenRockets();
    void storedSummariesEqualTheCsv();
    void simulationSelection();
    void axialPositionMethods();
    void massOverrides();
    void dragOverrides();
    void tubeFinSet();
    void deploymentOverridesPerConfiguration();
    void launchConditions();
    void oldFormatAutomaticRadii();
    void storedAutomaticValueIsNotTheRadius();
    void ringCopiesTabsAndClusters();
    void upperStageClusterFires();
    void upperStageSecondMountFliesItsOwnMotor();
    void unknownElementsWarn();
};

void TestOrkImport::simpleModelRocketEqualsItsXml()
{
    // Expected values: the <rocket> element of rocket.ork inside "A simple model rocket.ork"
    // (OpenRocket 24.12, format 1.10).
    Warnings w;
    const OrkFlight f = readOrkFlight((kOr + "/examples/A simple model rocket.ork").toStdString(), "", &w);
    const Rocket& r = *f.design.rocket;
    QCOMPARE(QString::fromStdString(r.name()), QString("A simple model rocket"));
    QCOMPARE(QString::fromStdString(r.designer), QString("Sampo Niskanen"));
    QCOMPARE(r.childCount(), std::size_t(1));
    // XML elements: 1 nosecone, 1 bodytube, 1 trapezoidfinset, 1 launchlug, 1 innertube,
    // 2 centeringring, 1 engineblock (a ring), 1 parachute, 1 shockcord + 1 masscomponent; the
    // nose cone's capped shoulder becomes an inner tube and a bulkhead.
    QCOMPARE(ofType(r, ComponentType::NoseCone).size(), std::size_t(1));
    QCOMPARE(ofType(r, ComponentType::BodyTube).size(), std::size_t(1));
    QCOMPARE(ofType(r, ComponentType::TrapezoidalFinSet).size(), std::size_t(1));
    QCOMPARE(ofType(r, ComponentType::LaunchLug).size(), std::size_t(1));
    QCOMPARE(ofType(r, ComponentType::InnerTube).size(), std::size_t(2));
    QCOMPARE(ofType(r, ComponentType::CenteringRing).size(), std::size_t(3));
    QCOMPARE(ofType(r, ComponentType::Bulkhead).size(), std::size_t(1));
    QCOMPARE(ofType(r, ComponentType::Parachute).size(), std::size_t(1));
    QCOMPARE(ofType(r, ComponentType::MassComponent).size(), std::size_t(2));

    const auto& nose = static_cast<const NoseCone&>(*ofType(r, ComponentType::NoseCone)[0]);
    LOFT_COMPARE_ABS(nose.length(), 0.1, 1e-12);
    LOFT_COMPARE_ABS(nose.thickness(), 0.002, 1e-12);
    QCOMPARE(nose.shape(), NoseShape::Ogive);
    LOFT_COMPARE_ABS(nose.kappa(), 1.0, 1e-12);
    LOFT_COMPARE_ABS(nose.aftRadius(), 0.0125, 1e-12);
    LOFT_COMPARE_ABS(nose.prop(Component::DensityP), 1050.0, 1e-9);
    QCOMPARE(QString::fromStdString(nose.materialName()), QString("Polystyrene"));
    const auto& shoulder = static_cast<const InnerTube&>(*componentNamed(r, "Nose cone shoulder"));
    LOFT_COMPARE_ABS(shoulder.outerRadius(), 0.0115, 1e-12);
    LOFT_COMPARE_ABS(shoulder.length(), 0.02, 1e-12);
    LOFT_COMPARE_ABS(shoulder.innerRadius(), 0.0095, 1e-12);
    LOFT_COMPARE_ABS(shoulder.absoluteX(), 0.1, 1e-12);

    const auto& body = static_cast<const BodyTube&>(*ofType(r, ComponentType::BodyTube)[0]);
    LOFT_COMPARE_ABS(body.length(), 0.3, 1e-12);
    LOFT_COMPARE_ABS(body.outerRadius(), 0.0125, 1e-12);
    LOFT_COMPARE_ABS(body.innerRadius(), 0.0115, 1e-12);
    LOFT_COMPARE_ABS(body.absoluteX(), 0.1, 1e-12);
    LOFT_COMPARE_ABS(body.prop(Component::DensityP), 680.0, 1e-9);

    const auto& fins = static_cast<const TrapezoidalFinSet&>(*ofType(r, ComponentType::TrapezoidalFinSet)[0]);
    QCOMPARE(fins.count(), 3);
    LOFT_COMPARE_ABS(fins.prop(TrapezoidalFinSet::RootChord), 0.0508, 1e-12);
    LOFT_COMPARE_ABS(fins.prop(TrapezoidalFinSet::TipChord), 0.0508, 1e-12);
    LOFT_COMPARE_ABS(fins.prop(TrapezoidalFinSet::Sweep), 0.0254, 1e-12);
    LOFT_COMPARE_ABS(fins.prop(TrapezoidalFinSet::Span), 0.03, 1e-12);
    LOFT_COMPARE_ABS(fins.thickness(), 0.002, 1e-12);
    QCOMPARE(fins.crossSection(), FinCrossSection::Rounded);
    LOFT_COMPARE_ABS(fins.absoluteX(), 0.4 - 0.0508, 1e-12);  // bottom, offset 0

    const auto& lug = static_cast<const LaunchLug&>(*ofType(r, ComponentType::LaunchLug)[0]);
    LOFT_COMPARE_ABS(lug.outerRadius(), 0.0035, 1e-12);
    LOFT_COMPARE_ABS(lug.length(), 0.035, 1e-12);
    LOFT_COMPARE_ABS(lug.innerRadius(), 0.0025, 1e-12);
    LOFT_COMPARE_ABS(lug.absoluteX(), 0.1 + 0.5 * (0.3 - 0.035), 1e-12);  // middle, offset 0

    const auto& mount = static_cast<const InnerTube&>(*componentNamed(r, "Inner Tube"));
    LOFT_COMPARE_ABS(mount.length(), 0.075, 1e-12);
    LOFT_COMPARE_ABS(mount.outerRadius(), 0.0095, 1e-12);
    LOFT_COMPARE_ABS(mount.innerRadius(), 0.009, 1e-12);
    LOFT_COMPARE_ABS(mount.absoluteX(), 0.1 + 0.3 - 0.075 + 0.005, 1e-12);  // bottom, +0.005
    QVERIFY(mount.isMotorMount());
    LOFT_COMPARE_ABS(mount.motorOverhang(), 0.003, 1e-12);

    // Centering rings: automatic outer radius = the body's inner radius, automatic inner radius
    // = the inner tube's outer radius; the engine block's inner radius is the mount's inner
    // radius less its 3 mm wall.
    for (const Component* c : ofType(r, ComponentType::CenteringRing)) {
        const auto& ring = static_cast<const CenteringRing&>(*c);
        if (ring.name() == "Engine block") {
            LOFT_COMPARE_ABS(ring.outerRadius(), 0.009, 1e-12);
            LOFT_COMPARE_ABS(ring.innerRadius(), 0.006, 1e-12);
            LOFT_COMPARE_ABS(ring.length(), 0.005, 1e-12);
            LOFT_COMPARE_ABS(ring.absoluteX(), mount.absoluteX() + 0.002, 1e-12);
        } else {
            LOFT_COMPARE_ABS(ring.outerRadius(), 0.0115, 1e-12);
            LOFT_COMPARE_ABS(ring.innerRadius(), 0.0095, 1e-12);
            LOFT_COMPARE_ABS(ring.length(), 0.002, 1e-12);
        }
    }
    const auto& chute = static_cast<const Parachute&>(*ofType(r, ComponentType::Parachute)[0]);
    LOFT_COMPARE_ABS(chute.diameter(), 0.3, 1e-12);
    LOFT_COMPARE_ABS(chute.cd(), 0.8, 1e-12);  // <cd>auto</cd>: techdoc 4.2.5
    QCOMPARE(chute.deployEvent(), DeployEvent::Ejection);
    LOFT_COMPARE_ABS(chute.prop(Parachute::LineCount), 6, 0);
    LOFT_COMPARE_ABS(chute.prop(Parachute::LineLength), 0.3, 1e-12);
    LOFT_COMPARE_ABS(chute.prop(Parachute::LineDensity), 0.0018, 1e-12);
    // <linematerial type="line" density="0.0018" group="Custom">Elastic cord (round 2mm, 1/16 in)
    QCOMPARE(chute.materialName(Parachute::LineDensity), std::string("Elastic cord (round 2mm, 1/16 in)"));
    QCOMPARE(chute.materialName(), std::string("Ripstop nylon"));
    // Canopy + lines, by hand: pi/4 0.3^2 x 0.067 + 6 x 0.3 x 0.0018 kg.
    LOFT_COMPARE_REL(chute.computedMass().mass_kg, M_PI / 4 * 0.09 * 0.067 + 6 * 0.3 * 0.0018, 1e-12);
    LOFT_COMPARE_ABS(chute.prop(Component::DensityP), 0.067, 1e-12);
    LOFT_COMPARE_ABS(chute.absoluteX(), 0.1 + 0.032, 1e-12);
    // Shock cord: 0.4 m of 0.0018 kg/m cord.
    LOFT_COMPARE_ABS(componentNamed(r, "Shock cord")->massProperties().mass_kg, 0.4 * 0.0018, 1e-12);
    LOFT_COMPARE_ABS(componentNamed(r, "Wadding")->massProperties().mass_kg, 0.002, 1e-12);

    // Simulation 1 flies the A8-3: 3 s ejection delay, 1 m rod, 2 m/s wind from pi/2 (east).
    QCOMPARE(QString::fromStdString(f.libraryMotor->digest.substr(0, 8)), QString("22aec012"));
    LOFT_COMPARE_ABS(f.design.options.get(SimulationOptions::MotorDelay), 3.0, 1e-12);
    LOFT_COMPARE_ABS(f.design.conditions.get(LaunchConditions::RailLength), 1.0, 1e-12);
    // OpenRocket's rod length is the rocket's travel on it (its stored flight clears the rod at
    // 1.05 m of height, the lug 0.13 m ahead of the aft end notwithstanding).
    QCOMPARE(f.design.conditions.get(LaunchConditions::RailExit), double(LaunchConditions::RailExitTravel));
    LOFT_COMPARE_ABS(f.design.conditions.get(LaunchConditions::WindSpeed), 2.0, 1e-12);
    LOFT_COMPARE_ABS(f.design.conditions.get(LaunchConditions::WindFrom), M_PI / 2, 1e-12);
    LOFT_COMPARE_ABS(f.design.conditions.get(LaunchConditions::Turbulence), 0.1, 1e-12);
    LOFT_COMPARE_ABS(f.design.conditions.get(LaunchConditions::Latitude), 45 * M_PI / 180, 1e-12);
    QVERIFY(f.fullyModelled());
    // The library holds more than one Estes A8 curve: the reference names the one OpenRocket's
    // digest names (its source and digest prefix), so that a .loft flies it again.
    QCOMPARE(QString::fromStdString(f.design.motorRef), QString("Estes:A8@thrustcurve-library.eng 22aec012"));
}

void TestOrkImport::everyFileOpensAndListsWhatIsNotModelled_data()
{
    QTest::addColumn<QString>("file");
    for (const QString& f : allOrkFiles())
        QTest::newRow(qPrintable(QFileInfo(f).fileName())) << f;
}

void TestOrkImport::everyFileOpensAndListsWhatIsNotModelled()
{
    QFETCH(QString, file);
    const std::string path = file.toStdString();
    Warnings listWarnings;
    const auto sims = listOrkSimulations(path, &listWarnings);
    const int n = std::max<int>(1, static_cast<int>(sims.size()));
    for (int i = 1; i <= n; ++i) {
        Warnings w;
        const OrkFlight f = readOrkFlight(path, sims.empty() ? "" : std::to_string(i), &w);
        QVERIFY(f.design.rocket && f.design.rocket->childCount() >= 1);
        for (const Warning& x : w)
            QVERIFY2(!x.message.empty() && x.where.file == path, qPrintable(QString::fromStdString(x.text())));
        // Parts Loft keeps as mass only are always both warned about and listed.
        if (!f.notModelled.empty())
            QVERIFY(!w.empty());
    }
    const QString name = QFileInfo(file).fileName();
    Warnings w;
    const OrkFlight first = readOrkFlight(path, "", &w);
    auto mentions = [&](const char* text) {
        for (const Warning& x : w)
            if (x.message.find(text) != std::string::npos)
                return true;
        return false;
    };
    if (name == "Tube fin rocket.ork")  // a real tube fin set since issue 11
        QVERIFY(first.fullyModelled() && ofType(*first.design.rocket, ComponentType::TubeFinSet).size() == 1);
    if (name.startsWith("Pods--")) {
        // Pod sets are components of their own (issue 11), no longer mass stand-ins.
        for (const std::string& n : first.notModelled)
            QVERIFY2(n.find("pod set") == std::string::npos, n.c_str());
        int sets = 0;
        first.design.rocket->visit([&](const Component& c) { sets += c.type() == ComponentType::PodSet; });
        QVERIFY(sets >= 2);
    }
    if (name == "Pods--airframes and winglets.ork") {
        // The free-form 'Cockpit' on the nose cone is a fin set there (not mass only), and the
        // fin sets keep their <rotation>: the right ventral fin's 150 deg.
        QVERIFY(first.fullyModelled());
        const Component* cockpit = componentNamed(*first.design.rocket, "Cockpit");
        QVERIFY(cockpit && cockpit->type() == ComponentType::FreeformFinSet);
        QCOMPARE(cockpit->parent()->type(), ComponentType::NoseCone);
        const auto* ventral = static_cast<const FinSet*>(componentNamed(*first.design.rocket, "Right ventral fin"));
        QVERIFY(ventral);
        LOFT_COMPARE_ABS(ventral->rotation_rad(), 150 * M_PI / 180, 1e-9);
    }
    if (name == "Three stage low power rocket.ork")
        QVERIFY(first.fullyModelled() && first.activeStages == 3);  // staging is flown
    if (name == "03.Three-stage.ork") {
        // The bottom stage's J315R lights at the burnout of the stage below, which it has not:
        // OpenRocket stores no ignition of it, so it is carried unlit; the middle stage's J90W
        // lights at launch as that stage's own motor.
        QVERIFY(first.fullyModelled() && first.activeStages == 3 && !first.motor);
        QVERIFY(mentions("carried but not fired, as OpenRocket does"));
        const auto& stages = first.design.rocket->children();
        QCOMPARE(static_cast<const Stage&>(*stages[1]).motor->designation, std::string("J90W"));
    }
    if (name == "A simple model rocket.ork" || name == "Dual parachute deployment.ork")
        QVERIFY(first.fullyModelled() && first.singleStage());
}

// OpenRocket stores the launch mass (with motors) and CG in the first data point of each
// simulation: the imported design must weigh the same. The stored values have 3 significant
// digits (0.065 kg), hence 1.5 %; the CG within 0.6 % of the rocket length (+ 0.5 mm rounding).
void TestOrkImport::launchMassAndCgEqualOpenRockets()
{
    int checked = 0;
    for (const QString& file : allOrkFiles()) {
        const auto sims = listOrkSimulations(file.toStdString(), nullptr);
        for (const OrkStoredSimulation& s : sims) {
            if (s.outdated || !std::isfinite(s.launchMass_kg) || !std::isfinite(s.launchCg_m))
                continue;
            Warnings w;
            const OrkFlight f = readOrkFlight(file.toStdString(), std::to_string(s.number), &w);
            MassProperties m = dryMass(*f.design.rocket);
            if (f.motor) {
                const MotorMountInfo mount = findDesignMotorMount(*f.design.rocket);
                const MotorMassState ms = f.motor->massState(0);
                // One motor per tube of a cluster (model/ClusterPattern.h).
                m += copiesAt({ms.mass_kg, mount.aftX_m - f.motor->length_m + ms.cg_m, 0, 0}, mount.instances);
            }
            // The upper stages' motors, each in its stage's mount.
            for (const auto& c : f.design.rocket->children()) {
                const auto* st = dynamic_cast<const Stage*>(c.get());
                if (!st || !st->motor)
                    continue;
                const MotorMountInfo mount = findMotorMount(*st);
                const MotorMassState ms = st->motor->massState(0);
                m += copiesAt({ms.mass_kg, mount.aftX_m - st->motor->length_m + ms.cg_m, 0, 0}, mount.instances);
            }
            // Each booster's and pod's motor, in its instance's mount.
            f.design.rocket->visit([&](const Component& c) {
                const auto* b = isInstanceSet(c.type()) ? static_cast<const PodSet*>(&c) : nullptr;
                if (!b || !b->motor)
                    return;
                const MotorMountInfo mount = findMotorMount(*b);
                const MotorMassState ms = b->motor->massState(0);
                for (int i = 0; i < b->instanceCount(); ++i)
                    m += copiesAt({ms.mass_kg, mount.aftX_m - b->motor->length_m + ms.cg_m, 0, 0}, mount.instances);
            });
            // Each inner tube's own motor (a mount beside its stage's), one per cluster tube.
            f.design.rocket->visit([&](const Component& c) {
                if (c.type() != ComponentType::InnerTube || !static_cast<const InnerTube&>(c).motor.motor)
                    return;
                const Motor& motor = *static_cast<const InnerTube&>(c).motor.motor;
                const MotorMountInfo mount = mountInfo(c);
                const MotorMassState ms = motor.massState(0);
                m += copiesAt({ms.mass_kg, mount.aftX_m - motor.length_m + ms.cg_m, 0, 0}, mount.instances);
            });
            const QString where = QFileInfo(file).fileName() + " / " + QString::fromStdString(s.name);
            QVERIFY2(std::abs(m.mass_kg - s.launchMass_kg) <= 0.015 * s.launchMass_kg,
                     qPrintable(where + QString(": mass %1 kg, OpenRocket %2 kg").arg(m.mass_kg).arg(s.launchMass_kg)));
            const double L = f.design.rocket->length();
            QVERIFY2(std::abs(m.cg_m - s.launchCg_m) <= 0.006 * L + 5e-4,
                     qPrintable(where + QString(": CG %1 m, OpenRocket %2 m").arg(m.cg_m).arg(s.launchCg_m)));
            ++checked;
        }
    }
    QVERIFY2(checked >= 55, qPrintable(QString("only %1 simulations had stored data").arg(checked)));
}

void TestOrkImport::storedSummariesEqualTheCsv()
{
    const auto rows = csvRows();
    QVERIFY(rows.size() >= 68);
    std::map<QString, std::vector<OrkStoredSimulation>> byFile;
    for (const CsvRow& r : rows) {
        const QString file = r.v["file"];
        if (!byFile.count(file)) {
            const QString dir = QFile::exists(kOr + "/examples/" + file) ? "/examples/" : "/test-files/";
            byFile[file] = listOrkSimulations((kOr + dir + file).toStdString(), nullptr);
        }
        const auto& sims = byFile[file];
        auto it = std::find_if(sims.begin(), sims.end(),
                               [&](const OrkStoredSimulation& s) { return QString::fromStdString(s.name) == r.v["sim"]; });
        QVERIFY2(it != sims.end(), qPrintable(file + ": " + r.v["sim"]));
        QCOMPARE(QString::fromStdString(it->status), r.v["status"]);
        QCOMPARE(QString::fromStdString(it->motorSummary), r.v["motors"]);
        QStringList branches;
        for (const auto& b : it->branches)
            branches << QString::fromStdString(b);
        QCOMPARE(branches.join('|'), r.v["branches"]);
        const std::pair<const char*, double> values[] = {
            {"maxaltitude", it->maxAltitude_m}, {"maxvelocity", it->maxVelocity_mps},
            {"maxacceleration", it->maxAcceleration_mps2}, {"timetoapogee", it->timeToApogee_s},
            {"flighttime", it->flightTime_s}, {"groundhitvelocity", it->groundHitVelocity_mps},
            {"rodlen_m", it->rodLength_m}, {"wind_avg_mps", it->windAverage_mps},
            {"turbulence", it->windTurbulence}, {"launch_alt_m", it->launchAltitude_m}};
        for (const auto& [key, value] : values) {
            const QString text = r.v[key];
            if (text.isEmpty())
                continue;
            LOFT_COMPARE_REL(value, text.toDouble(), 1e-9);
        }
    }
}

void TestOrkImport::simulationSelection()
{
    const std::string path = (kOr + "/examples/A simple model rocket.ork").toStdString();
    Warnings w;
    QCOMPARE(readOrkFlight(path, "3", &w).stored.name, std::string("Simulation 3 - too short delay"));
    QCOMPARE(readOrkFlight(path, "Simulation 4", &w).stored.number, 4);
    QCOMPARE(readOrkFlight(path, "simulation 5", &w).stored.number, 5);
    LOFT_COMPARE_ABS(readOrkFlight(path, "5", &w).design.options.get(SimulationOptions::MotorDelay), 7.0, 1e-12);
    try {
        readOrkFlight(path, "9", &w);
        QFAIL("no error for simulation 9");
    } catch (const InputError& e) {
        QVERIFY2(QString(e.what()).contains("Simulation 1"), e.what());
    }
    try {
        readOrkFlight(path, "No such", &w);
        QFAIL("no error for an unknown name");
    } catch (const InputError& e) {
        QCOMPARE(e.where().file, path);
    }
    // readOrkFile is the design of the same flight.
    const Design d = readOrkFile(path, &w, "2");
    QCOMPARE(QString::fromStdString(d.motorRef), QString("Estes:B4@thrustcurve-library.eng c15b9b96"));  // the digest's curve
}

void TestOrkImport::axialPositionMethods()
{
    // Body tube from x = 0.1 to 0.6; 0.02 m long parts.
    const TempOrk t(design(mass("top", "<axialoffset method=\"top\">0.01</axialoffset>", 0.01)
                           + mass("middle", "<axialoffset method=\"middle\">0.005</axialoffset>", 0.01)
                           + mass("bottom", "<axialoffset method=\"bottom\">-0.01</axialoffset>", 0.01)
                           + mass("after", "<axialoffset method=\"after\">0.03</axialoffset>", 0.01)
                           + mass("absolute", "<axialoffset method=\"absolute\">0.3</axialoffset>", 0.01)
                           + mass("old", "<position type=\"bottom\">0.0</position>", 0.01)));
    Warnings w;
    const OrkFlight f = readOrkFlight(t.path(), "", &w);
    const Rocket& r = *f.design.rocket;
    LOFT_COMPARE_ABS(componentNamed(r, "top")->absoluteX(), 0.11, 1e-12);
    LOFT_COMPARE_ABS(componentNamed(r, "middle")->absoluteX(), 0.1 + 0.5 * (0.5 - 0.02) + 0.005, 1e-12);
    LOFT_COMPARE_ABS(componentNamed(r, "bottom")->absoluteX(), 0.6 - 0.02 - 0.01, 1e-12);
    // "after": behind the previous part ("bottom": 0.57 to 0.59), plus the offset.
    LOFT_COMPARE_ABS(componentNamed(r, "after")->absoluteX(), 0.59 + 0.03, 1e-12);
    LOFT_COMPARE_ABS(componentNamed(r, "absolute")->absoluteX(), 0.3, 1e-12);
    LOFT_COMPARE_ABS(componentNamed(r, "old")->absoluteX(), 0.58, 1e-12);
}

void TestOrkImport::massOverrides()
{
    // Body tube (700 kg/m^3, 0.5 m, r 0.02 / 0.019) with two masses inside.
    const double tube = tubeMassOf(0.02, 0.019, 0.5, 700);
    const std::string parts = mass("m1", "<axialoffset method=\"top\">0.0</axialoffset>", 0.01)
                              + mass("m2", "<axialoffset method=\"bottom\">0.0</axialoffset>", 0.03);
    const double computed = tube + 0.04;
    const double computedCg = (tube * 0.35 + 0.01 * 0.11 + 0.03 * 0.59) / computed;
    Warnings w;
    {
        // Override of the tube and its parts: the subtree weighs 0.2 kg at the computed CG.
        const TempOrk t(design(parts, "", "1.10", "<overridemass>0.2</overridemass><overridesubcomponentsmass>true</overridesubcomponentsmass>"));
        const OrkFlight flight_r = readOrkFlight(t.path(), "", &w);
        const Rocket& r = *flight_r.design.rocket;
        const MassProperties m = subtree(*componentNamed(r, "B"));
        LOFT_COMPARE_REL(m.mass_kg, 0.2, 1e-9);
        LOFT_COMPARE_ABS(m.cg_m, computedCg, 1e-9);
    }
    {
        // The tube alone: parts keep their mass.
        const TempOrk t(design(parts, "", "1.10", "<overridemass>0.2</overridemass><overridesubcomponentsmass>false</overridesubcomponentsmass>"));
        const OrkFlight flight_r = readOrkFlight(t.path(), "", &w);
        const Rocket& r = *flight_r.design.rocket;
        LOFT_COMPARE_REL(subtree(*componentNamed(r, "B")).mass_kg, 0.24, 1e-9);
        LOFT_COMPARE_REL(componentNamed(r, "B")->massProperties().mass_kg, 0.2, 1e-9);
    }
    {
        // CG of the tube and its parts moved to 0.1 m behind the tube's fore end (format 1.8
        // "overridesubcomponents" covers mass and CG).
        const TempOrk t(design(parts, "", "1.8", "<overridecg>0.1</overridecg><overridesubcomponents>true</overridesubcomponents>"));
        const OrkFlight flight_r = readOrkFlight(t.path(), "", &w);
        const Rocket& r = *flight_r.design.rocket;
        const MassProperties m = subtree(*componentNamed(r, "B"));
        LOFT_COMPARE_REL(m.mass_kg, computed, 1e-9);
        LOFT_COMPARE_ABS(m.cg_m, 0.2, 1e-9);
    }
    {
        // A stage override of mass and CG (from the stage's fore end, the nose tip here).
        std::string xml = design(parts);
        xml.replace(xml.find("<stage><name>S</name>"), 21,
                    "<stage><name>S</name><overridemass>1.5</overridemass><overridecg>0.4</overridecg>"
                    "<overridesubcomponentsmass>true</overridesubcomponentsmass><overridesubcomponentscg>true</overridesubcomponentscg>");
        const TempOrk t2(xml);
        const OrkFlight f = readOrkFlight(t2.path(), "", &w);
        const MassProperties m = dryMass(*f.design.rocket);
        LOFT_COMPARE_REL(m.mass_kg, 1.5, 1e-9);
        LOFT_COMPARE_ABS(m.cg_m, 0.4, 1e-9);
    }
    {
        // An override beyond a part's mass range (the .loft field's 0..10000 kg; found by
        // fuzzing): limited to the bound with a warning naming the part and field, so that the
        // design saved as .loft reads back.
        Warnings big;
        const std::string xml = design(parts, "", "1.10", "<overridemass>5283495</overridemass><overridesubcomponentsmass>false</overridesubcomponentsmass>");
        const std::size_t tubeAt = xml.rfind("<bodytube", xml.find("<name>B</name>"));
        QVERIFY(tubeAt != std::string::npos);
        const int tubeLine = 1 + static_cast<int>(std::count(xml.begin(), xml.begin() + static_cast<std::ptrdiff_t>(tubeAt), '\n'));
        const TempOrk t(xml);
        const OrkFlight f = readOrkFlight(t.path(), "", &big);
        QCOMPARE(componentNamed(*f.design.rocket, "B")->massProperties().mass_kg, 1e4);
        const bool named = std::any_of(big.begin(), big.end(), [&](const Warning& x) {
            return x.where.file == t.path() && x.where.line == tubeLine && x.where.field == "B/mass"
                   && x.message.find("limited to") != std::string::npos;
        });
        QVERIFY2(named, qPrintable(QString("no warning names B/mass at line %1").arg(tubeLine)));
        const Design back = parseLoft(serializeLoft(f.design), "imported.loft");
        QCOMPARE(componentNamed(*back.rocket, "B")->massProperties().mass_kg, 1e4);
    }
}

void TestOrkImport::dragOverrides()
{
    // <overridecd> on the body tube (covering its parts or not), on a fin set inside it, and on
    // the stage (an assembly's always covers its parts); no warning about C_D overrides.
    const std::string fins =
        "<trapezoidfinset><name>F</name><fincount>3</fincount><rootchord>0.08</rootchord><tipchord>0.04</tipchord>"
        "<height>0.05</height><sweeplength>0.03</sweeplength><thickness>0.003</thickness>"
        "<overridecd>0.07</overridecd></trapezoidfinset>\n";
    Warnings w;
    {
        const TempOrk t(design(fins, "", "1.10", "<overridecd>0.25</overridecd><overridesubcomponentscd>true</overridesubcomponentscd>"));
        const OrkFlight f = readOrkFlight(t.path(), "", &w);
        const Component& b = *componentNamed(*f.design.rocket, "B");
        QCOMPARE(b.prop(Component::OverrideCd), 1.0);
        QCOMPARE(b.prop(Component::CdOverride), 0.25);
        QCOMPARE(b.prop(Component::OverrideSubcomponentsCd), 1.0);
        const Component& fs = *componentNamed(*f.design.rocket, "F");
        QCOMPARE(fs.prop(Component::CdOverride), 0.07);
        QCOMPARE(fs.prop(Component::OverrideSubcomponentsCd), 0.0);
        // The tube covers the fins: the rocket's override sum is the tube's alone.
        LOFT_COMPARE_REL(buildGeometry(*f.design.rocket).cdOverride, 0.25, 1e-12);
        for (const Warning& x : w)
            QVERIFY2(x.message.find("C_D") == std::string::npos, qPrintable(QString::fromStdString(x.text())));
    }
    {
        // Format 1.8: one <overridesubcomponents> flag; false: both overrides count.
        const TempOrk t(design(fins, "", "1.8", "<overridecd>0.25</overridecd><overridesubcomponents>false</overridesubcomponents>"));
        const OrkFlight f = readOrkFlight(t.path(), "", &w);
        LOFT_COMPARE_REL(buildGeometry(*f.design.rocket).cdOverride, 0.32, 1e-12);
    }
    {
        std::string xml = design(fins);
        xml.replace(xml.find("<stage><name>S</name>"), 21, "<stage><name>S</name><overridecd>0.6</overridecd>");
        const TempOrk t(xml);
        const OrkFlight f = readOrkFlight(t.path(), "", &w);
        const Component& stage = *f.design.rocket->child(0);
        QCOMPARE(stage.prop(AssemblyOverrides::CdP), 0.6);
        // The stage covers everything, the fins' own override too.
        LOFT_COMPARE_REL(buildGeometry(*f.design.rocket).cdOverride, 0.6, 1e-12);
    }
}

void TestOrkImport::tubeFinSet()
{
    // As OpenRocket 24.12 writes it (Tube fin rocket.ork): automatic radius, 6 tubes.
    const std::string tubes =
        "<tubefinset><name>TF</name><fincount>6</fincount><rotation>30.0</rotation>"
        "<axialoffset method=\"bottom\">0.0</axialoffset><material type=\"bulk\" density=\"900\">P</material>"
        "<radius>auto</radius><length>0.08</length><thickness>0.0005</thickness></tubefinset>\n";
    Warnings w;
    const TempOrk t(design(tubes));
    const OrkFlight f = readOrkFlight(t.path(), "", &w);
    QVERIFY(f.fullyModelled());
    const auto all = ofType(*f.design.rocket, ComponentType::TubeFinSet);
    QCOMPARE(all.size(), std::size_t(1));
    const auto& tf = static_cast<const TubeFinSet&>(*all[0]);
    QCOMPARE(tf.count(), 6);
    // Six touching tubes on a 0.02 m body: R sin 30 / (1 - sin 30) = R.
    LOFT_COMPARE_REL(tf.outerRadius(), 0.02, 1e-12);
    LOFT_COMPARE_REL(tf.angle_rad(), M_PI / 6, 1e-12);
    LOFT_COMPARE_ABS(tf.absoluteX(), 0.1 + 0.5 - 0.08, 1e-12);
    // Mass: 6 x 900 x pi (0.02^2 - 0.0195^2) x 0.08.
    LOFT_COMPARE_REL(tf.massProperties().mass_kg, 6 * 900 * M_PI * (0.0004 - 0.0195 * 0.0195) * 0.08, 1e-12);
}

void TestOrkImport::deploymentOverridesPerConfiguration()
{
    const std::string chute =
        "<parachute><name>P</name><axialoffset method=\"top\">0.05</axialoffset><packedlength>0.05</packedlength>"
        "<packedradius>0.015</packedradius><cd>auto</cd><material type=\"surface\" density=\"0.05\">Nylon</material>"
        "<deployevent>apogee</deployevent><deployaltitude>200</deployaltitude><deploydelay>1.5</deploydelay>"
        "<deploymentconfiguration configid=\"c2\"><deployevent>altitude</deployevent><deployaltitude>150</deployaltitude>"
        "<deploydelay>0</deploydelay></deploymentconfiguration>"
        "<deploymentconfiguration configid=\"c3\"><deployevent>never</deployevent></deploymentconfiguration>"
        "<deploymentconfiguration configid=\"c4\"><deployevent>launch</deployevent><deploydelay>2.5</deploydelay>"
        "</deploymentconfiguration>"
        "<diameter>0.5</diameter><linecount>4</linecount><linelength>0.4</linelength>"
        "<linematerial type=\"line\" density=\"0.002\">Line</linematerial></parachute>\n";
    const TempOrk t(design(chute, simulation("A", "c1") + simulation("B", "c2") + simulation("C", "c3")
                               + simulation("D", "c4")));
    Warnings w;
    const OrkFlight flight_a = readOrkFlight(t.path(), "A", &w);
    const Rocket& a = *flight_a.design.rocket;
    const auto& pa = static_cast<const Parachute&>(*componentNamed(a, "P"));
    QCOMPARE(pa.deployEvent(), DeployEvent::Apogee);
    LOFT_COMPARE_ABS(pa.deployDelay_s(), 1.5, 1e-12);
    const OrkFlight fb = readOrkFlight(t.path(), "B", &w);
    const auto& pb = static_cast<const Parachute&>(*componentNamed(*fb.design.rocket, "P"));
    QCOMPARE(pb.deployEvent(), DeployEvent::Altitude);
    LOFT_COMPARE_ABS(pb.deployAltitude_m(), 150.0, 1e-12);
    // "never": the parachute rides along packed (Loft's never), its mass
    // pi/4 0.5^2 0.05 + 4 x 0.4 x 0.002 kg at the middle of its packed length.
    const OrkFlight fc = readOrkFlight(t.path(), "C", &w);
    const auto& packed = static_cast<const Parachute&>(*componentNamed(*fc.design.rocket, "P"));
    QCOMPARE(packed.deployEvent(), DeployEvent::Never);
    LOFT_COMPARE_REL(packed.massProperties().mass_kg, M_PI / 4 * 0.25 * 0.05 + 4 * 0.4 * 0.002, 1e-12);
    LOFT_COMPARE_ABS(packed.absoluteX() + packed.massProperties().cg_m, 0.1 + 0.05 + 0.025, 1e-12);
    // "launch" (+ delay): Loft's launch event, without a warning.
    Warnings wd;
    const OrkFlight fd = readOrkFlight(t.path(), "D", &wd);
    const auto& pd = static_cast<const Parachute&>(*componentNamed(*fd.design.rocket, "P"));
    QCOMPARE(pd.deployEvent(), DeployEvent::Launch);
    LOFT_COMPARE_ABS(pd.deployDelay_s(), 2.5, 1e-12);
    for (const Warning& x : wd)
        QVERIFY2(x.message.find("deploy") == std::string::npos, x.text().c_str());
}

void TestOrkImport::launchConditions()
{
    const std::string conditions =
        "<launchrodlength>2.5</launchrodlength><launchintowind>false</launchintowind>"
        "<launchrodangle>5.0</launchrodangle><launchroddirection>30.0</launchroddirection>"
        "<windaverage>4.0</windaverage><windturbulence>0.2</windturbulence><winddirection>1.0</winddirection>"
        "<wind model=\"average\"><speed>4.0</speed><direction>1.0</direction><standarddeviation>0.8</standarddeviation></wind>"
        "<wind model=\"multilevel\" altituderef=\"msl\"><windlevel altitude=\"1400\" speed=\"3\" direction=\"0.5\" standarddeviation=\"0.3\"/>"
        "<windlevel altitude=\"2400\" speed=\"8\" direction=\"1.0\" standarddeviation=\"0.8\"/></wind>"
        "<windmodeltype>MultiLevel</windmodeltype>"
        "<launchaltitude>1400</launchaltitude><launchlatitude>32.0</launchlatitude><launchlongitude>-106.5</launchlongitude>"
        "<geodeticmethod>flat</geodeticmethod><atmosphere model=\"extendedisa\"><basetemperature>300</basetemperature>"
        "<basepressure>90000</basepressure></atmosphere><timestep>0.05</timestep><maxtime>500</maxtime>";
    const TempOrk t(design("", simulation("S", "c1", conditions)));
    Warnings w;
    const Design d = readOrkFlight(t.path(), "", &w).design;
    const LaunchConditions& c = d.conditions;
    constexpr double deg = M_PI / 180;
    LOFT_COMPARE_ABS(c.get(LaunchConditions::RailLength), 2.5, 1e-12);
    LOFT_COMPARE_ABS(c.get(LaunchConditions::RailAngle), 5 * deg, 1e-12);
    LOFT_COMPARE_ABS(c.get(LaunchConditions::RailAzimuth), 30 * deg, 1e-12);
    LOFT_COMPARE_ABS(c.get(LaunchConditions::SiteElevation), 1400, 1e-12);
    LOFT_COMPARE_ABS(c.get(LaunchConditions::Latitude), 32 * deg, 1e-12);
    LOFT_COMPARE_ABS(c.get(LaunchConditions::Longitude), -106.5 * deg, 1e-12);
    LOFT_COMPARE_ABS(c.get(LaunchConditions::UseSiteAtmosphere), 1, 0);
    LOFT_COMPARE_ABS(c.get(LaunchConditions::SiteTemperature), 300, 1e-12);
    LOFT_COMPARE_ABS(c.get(LaunchConditions::SitePressure), 90000, 1e-9);
    LOFT_COMPARE_ABS(d.options.get(SimulationOptions::MaxTime), 500, 1e-12);
    // Wind levels above the site (msl 1400 -> 0 m, 2400 -> 1000 m), directions in radians;
    // the turbulence intensity is the levels' mean (0.1 and 0.1).
    QCOMPARE(c.windLevels.size(), std::size_t(2));
    LOFT_COMPARE_ABS(c.windLevels[0].altitude_m, 0, 1e-9);
    LOFT_COMPARE_ABS(c.windLevels[1].altitude_m, 1000, 1e-9);
    LOFT_COMPARE_ABS(c.windLevels[1].speed_mps, 8, 1e-12);
    LOFT_COMPARE_ABS(c.windLevels[0].from_rad, 0.5, 1e-12);
    LOFT_COMPARE_ABS(c.get(LaunchConditions::Turbulence), 0.1, 1e-12);
}

void TestOrkImport::oldFormatAutomaticRadii()
{
    // Format 1.4 writes "auto" alone: the tube takes the nose cone's base radius, the boat
    // tail's fore end the tube's radius and its aft end the following tube's.
    std::string xml = design("", "", "1.4");
    xml.replace(xml.find("<radius>0.02</radius>"), 21, "<radius>auto</radius>");
    const std::string tail =
        "<transition><name>Tail</name><length>0.05</length><thickness>0.002</thickness><shape>conical</shape>"
        "<foreradius>auto</foreradius><aftradius>auto</aftradius></transition>\n"
        "<bodytube><name>Aft</name><length>0.1</length><thickness>0.001</thickness><radius>0.015</radius></bodytube>\n";
    xml.insert(xml.find("</subcomponents></stage>"), tail);
    const TempOrk t(xml);
    Warnings w;
    const OrkFlight flight_r = readOrkFlight(t.path(), "", &w);
    const Rocket& r = *flight_r.design.rocket;
    LOFT_COMPARE_ABS(static_cast<const BodyTube*>(componentNamed(r, "B"))->outerRadius(), 0.02, 1e-12);
    const auto* tr = static_cast<const Transition*>(componentNamed(r, "Tail"));
    LOFT_COMPARE_ABS(tr->foreRadius(), 0.02, 1e-12);
    LOFT_COMPARE_ABS(tr->aftRadius(), 0.015, 1e-12);
}

void TestOrkImport::storedAutomaticValueIsNotTheRadius()
{
    // Format 1.10 writes "auto <value>", the value being the part's last manual radius (a new
    // tube's 0.025 m default), not what OpenRocket resolves. Here the tube between an automatic
    // nose cone base and a fixed 0.03 m tube is 0.03 m, and so is the nose cone's base.
    std::string xml = design("", "", "1.10");
    xml.replace(xml.find("<aftradius>0.02</aftradius>"), 27, "<aftradius>auto 0.02</aftradius>");
    xml.replace(xml.find("<radius>0.02</radius>"), 21, "<radius>auto 0.025</radius>");
    xml.insert(xml.find("</subcomponents></stage>"),
               "<bodytube><name>Aft</name><length>0.1</length><thickness>0.001</thickness><radius>0.03</radius></bodytube>\n");
    const TempOrk t(xml);
    Warnings w;
    const OrkFlight flight = readOrkFlight(t.path(), "", &w);
    const Rocket& r = *flight.design.rocket;
    LOFT_COMPARE_ABS(static_cast<const BodyTube*>(componentNamed(r, "B"))->outerRadius(), 0.03, 1e-12);
    LOFT_COMPARE_ABS(static_cast<const NoseCone*>(componentNamed(r, "N"))->aftRadius(), 0.03, 1e-12);

    // The real case: "Dual parachute deployment.ork" stores "auto 0.025" on its first tube,
    // between an automatic nose cone base and automatic tubes that end at a fixed 0.028321 m
    // one. OpenRocket's stored base drag coefficient at t = 0.357 s (Mach 0.396) is 0.140, which
    // is 0.12 + 0.13 M^2 over the full base alone (techdoc eq. 3.94); a 0.025 m tube would add
    // 0.031 for the annulus behind the nose. So OpenRocket flew a 0.028321 m tube.
    const OrkFlight dual = readOrkFlight((kOr + "/examples/Dual parachute deployment.ork").toStdString(), "", &w);
    for (const Component* c : ofType(*dual.design.rocket, ComponentType::BodyTube))
        LOFT_COMPARE_ABS(static_cast<const BodyTube*>(c)->outerRadius(), 0.028321, 1e-9);
    const auto& nose = static_cast<const NoseCone&>(*ofType(*dual.design.rocket, ComponentType::NoseCone)[0]);
    LOFT_COMPARE_ABS(nose.aftRadius(), 0.028321, 1e-9);
}

void TestOrkImport::ringCopiesTabsAndClusters()
{
    const std::string parts =
        "<centeringring><name>R</name><instancecount>2</instancecount><instanceseparation>0.05</instanceseparation>"
        "<axialoffset method=\"top\">0.1</axialoffset><length>0.003</length><outerradius>auto</outerradius>"
        "<innerradius>0.01</innerradius><material type=\"bulk\" density=\"600\">Ply</material></centeringring>\n"
        "<trapezoidfinset><name>F</name><fincount>4</fincount><axialoffset method=\"bottom\">0.0</axialoffset>"
        "<material type=\"bulk\" density=\"700\">Ply</material><thickness>0.003</thickness><crosssection>square</crosssection>"
        "<cant>0</cant><tabheight>0.01</tabheight><tablength>0.04</tablength><tabposition relativeto=\"front\">0.005</tabposition>"
        "<rootchord>0.08</rootchord><tipchord>0.04</tipchord><sweeplength>0.03</sweeplength><height>0.05</height></trapezoidfinset>\n"
        "<innertube><name>Cluster</name><axialoffset method=\"bottom\">0</axialoffset><length>0.07</length>"
        "<outerradius>0.0095</outerradius><thickness>0.0005</thickness><clusterconfiguration>3-ring</clusterconfiguration>"
        "<material type=\"bulk\" density=\"680\">Card</material></innertube>\n";
    const TempOrk t(design(parts));
    Warnings w;
    const OrkFlight flight_r = readOrkFlight(t.path(), "", &w);
    const Rocket& r = *flight_r.design.rocket;
    const auto rings = ofType(r, ComponentType::CenteringRing);
    QCOMPARE(rings.size(), std::size_t(2));
    LOFT_COMPARE_ABS(rings[1]->absoluteX() - rings[0]->absoluteX(), 0.05, 1e-12);
    LOFT_COMPARE_REL(rings[0]->massProperties().mass_kg, tubeMassOf(0.019, 0.01, 0.003, 600), 1e-12);
    // Tabs: 4 x 10 mm x 40 mm x 3 mm of 700 kg/m^3, starting 5 mm behind the root leading edge.
    const Component* tabs = componentNamed(r, "F tabs");
    QVERIFY(tabs);
    LOFT_COMPARE_REL(tabs->massProperties().mass_kg, 4 * 0.01 * 0.04 * 0.003 * 700, 1e-12);
    LOFT_COMPARE_ABS(tabs->absoluteX(), componentNamed(r, "F")->absoluteX() + 0.005, 1e-12);
    // A 3-tube cluster weighs three tubes.
    LOFT_COMPARE_REL(componentNamed(r, "Cluster")->massProperties().mass_kg, 3 * tubeMassOf(0.0095, 0.009, 0.07, 680), 1e-12);
}

// 03.Three-stage.ork with its sustainer's mount made a "double" cluster: the stage holds one
// J315R per tube, the two tubes (neighbours touching, scale 1) one outer radius either side of
// the axis; the flight fires both (tests/core/sim/test_cluster_motors.cpp: twice the thrust and
// the mass).
void TestOrkImport::upperStageClusterFires()
{
    const std::string path = (kOr + "/test-files/03.Three-stage.ork").toStdString();
    std::string xml = readOrkContainer(path).xml;
    const std::string single = "<clusterconfiguration>single</clusterconfiguration>";
    const std::size_t at = xml.find(single);  // the sustainer's motor tube comes first
    QVERIFY(at != std::string::npos);
    xml.replace(at, single.size(), "<clusterconfiguration>double</clusterconfiguration>");
    const TempOrk t(xml);
    Warnings w1, w2;
    const OrkFlight one = readOrkFlight(path, "1", &w1), two = readOrkFlight(t.path(), "1", &w2);
    QVERIFY2(two.fullyModelled(), two.notModelled.empty() ? "" : two.notModelled.front().c_str());
    const Motor& m1 = *static_cast<const Stage&>(*one.design.rocket->children()[0]).motor;
    const Motor& m2 = *static_cast<const Stage&>(*two.design.rocket->children()[0]).motor;
    QCOMPARE(m1.designation, std::string("J315R"));
    QCOMPARE(m2.designation, m1.designation);
    LOFT_COMPARE_REL(m2.totalImpulse_ns(), m1.totalImpulse_ns(), 1e-12);
    const Stage& sustainer = static_cast<const Stage&>(*two.design.rocket->children()[0]);
    const MotorMountInfo mount = findMotorMount(sustainer);
    QCOMPARE(mount.instances.size(), size_t(2));
    const double r = static_cast<const InnerTube&>(*mount.tube).outerRadius();
    LOFT_COMPARE_REL(std::hypot(mount.instances[0].y_m, mount.instances[0].z_m), r, 1e-12);
    LOFT_COMPARE_ABS(mount.instances[0].y_m + mount.instances[1].y_m, 0.0, 1e-15);
    QCOMPARE(findMotorMount(static_cast<const Stage&>(*one.design.rocket->children()[0])).instances.size(), size_t(0));
}

void TestOrkImport::upperStageSecondMountFliesItsOwnMotor()
{
    // 03.Three-stage.ork with a copy of the sustainer's motor tube ("Second tube", its J315R lit
    // 1.5 s after the burnout of the stage below instead of at it): the sustainer keeps its own
    // J315R in its mount, the copy holds its own (model/InnerParts.h InnerTube::motor), and the
    // flight lights it 1.5 s after the sustainer's. Before, the second motor replaced the first.
    const std::string path = (kOr + "/test-files/03.Three-stage.ork").toStdString();
    std::string xml = readOrkContainer(path).xml;
    const std::size_t begin = xml.find("<innertube>");
    const std::size_t end = xml.find("</innertube>", begin) + std::string("</innertube>").size();
    QVERIFY(begin != std::string::npos && end > begin);
    std::string copy = xml.substr(begin, end - begin);
    copy.replace(copy.find("<name>Body tube</name>"), 22, "<name>Second tube</name>");
    const std::string zero = "<ignitiondelay>0.0</ignitiondelay>";
    const std::size_t at = copy.find(zero, copy.find("<ignitionconfiguration"));
    QVERIFY(at != std::string::npos);
    copy.replace(at, zero.size(), "<ignitiondelay>1.5</ignitiondelay>");
    xml.insert(end, copy);
    const TempOrk t(xml);
    Warnings w;
    const OrkFlight f = readOrkFlight(t.path(), "1", &w);
    const Stage& sustainer = static_cast<const Stage&>(*f.design.rocket->children()[0]);
    QVERIFY(sustainer.motor);
    QCOMPARE(sustainer.motor->designation, std::string("J315R"));
    QCOMPARE(QString::fromStdString(findMotorMount(sustainer).tube->name()), QString("Body tube"));
    const auto& second = static_cast<const InnerTube&>(*componentNamed(sustainer, "Second tube"));
    QVERIFY(second.hasOwnMotor());
    QCOMPARE(second.motor.motor->designation, std::string("J315R"));
    QCOMPARE(second.motor.ignitionEvent, IgnitionEvent::LowerBurnout);
    QCOMPARE(second.motor.ignitionDelay_s, 1.5);
    QVERIFY(second.motor.plugged);  // <delay>none</delay>

    const FlightResult r = simulateFlight(makeFlightSetup(resolveDesign(f.design)));
    QVERIFY2(r.ok(), r.failureMessage.c_str());
    double stageLit = -1, tubeLit = -1;
    for (const FlightEvent& e : r.events) {
        if (e.type == "ignition" && e.name == sustainer.name())
            stageLit = e.time_s;
        if (e.type == "ignition" && e.name == "Second tube")
            tubeLit = e.time_s;
    }
    QVERIFY2(stageLit > 0, "the sustainer lights");
    LOFT_COMPARE_ABS(tubeLit, stageLit + 1.5, 1e-6);
}

void TestOrkImport::unknownElementsWarn()
{
    std::string xml = design(mass("m", "<axialoffset method=\"top\">0</axialoffset>", 0.01));
    xml.insert(xml.find("<length>0.5</length>"), "<sparkles>yes</sparkles>\n");
    const TempOrk t(xml);
    Warnings w;
    readOrkFlight(t.path(), "", &w);
    bool found = false;
    for (const Warning& x : w)
        if (x.message.find("<sparkles>") != std::string::npos) {
            found = true;
            QCOMPARE(x.where.line, 9);  // the body tube's line in design()
        }
    QVERIFY(found);
}

// OpenRocket's pod sets and booster sets become PodSet / BoosterSet with their own parts: the
// winglet file's "Wing pods" (2 instances, "relative" radius 0.0508 m from the 16.83 mm airframe's
// surface to the 6.87 mm pod's: 0.0168275 + 0.0068707 + 0.0508 = 0.0744982 m from the axis,
// 90 deg) hold nose, body and tail; the booster file's "Booster Set" (2, separating at its
// motor's ejection) holds a nose and a tube with fins and its motor tube.
void TestOrkImport::podAndBoosterSetsImported()
{
    Warnings w;
    const OrkFlight pods = readOrkFlight((kOr + "/examples/Pods--airframes and winglets.ork").toStdString(), "", &w);
    const PodSet* wing = nullptr;
    pods.design.rocket->visit([&](const Component& c) {
        if (c.name() == "Wing pods")
            wing = dynamic_cast<const PodSet*>(&c);
    });
    QVERIFY(wing);
    QCOMPARE(wing->type(), ComponentType::PodSet);
    QCOMPARE(wing->instanceCount(), 2);
    QCOMPARE(wing->childCount(), size_t(3));
    LOFT_COMPARE_REL(wing->radialDistance_m(), 0.0168275 + 0.0068707 + 0.0508, 1e-9);
    LOFT_COMPARE_REL(wing->angleOffset_rad(), M_PI / 2, 1e-12);
    QCOMPARE(wing->parent()->name(), std::string("Airframe"));
    const RocketGeometry g = buildGeometry(*pods.design.rocket);
    QCOMPARE(g.pods.size(), size_t(2));

    const OrkFlight boost = readOrkFlight((kOr + "/examples/Parallel booster staging.ork").toStdString(), "", &w);
    const BoosterSet* set = nullptr;
    boost.design.rocket->visit([&](const Component& c) {
        if (c.type() == ComponentType::BoosterSet)
            set = static_cast<const BoosterSet*>(&c);
    });
    QVERIFY(set);
    QCOMPARE(set->name(), std::string("Booster Set"));
    QCOMPARE(set->instanceCount(), 2);
    QCOMPARE(set->separationEvent(), static_cast<int>(SeparationEvent::Ejection));
    QCOMPARE(set->childCount(), size_t(2));
    QCOMPARE(set->child(1)->name(), std::string("Booster Body Tube"));
}

QTEST_APPLESS_MAIN(TestOrkImport)
#include "test_ork_import.moc"
