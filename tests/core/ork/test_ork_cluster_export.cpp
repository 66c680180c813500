// Clustered inner tubes through the .ork export (ork/OrkWriter.cpp, orkMassOverride): the
// written <overridemass> of a cluster tube and of the parts inside it, in OpenRocket's meaning,
// and the masses read back.
//
// OpenRocket's meaning (RingComponent.getComponentMass: one ring's mass times the instance count;
// MassCalculation.calculateStructure: a component's override replaces its own mass, its children
// are computed once per instance; techdoc 5.1, p. 76: "Components and motors that are attached to
// a clustered inner tube are automatically replicated to all tubes within the cluster"): an override on a clustered tube is the mass of the set of N tubes, one on a
// part inside it the mass of one copy. Loft's reader reads it so (OrkTreePasses.cpp
// applyMassOverrides) and is validated against OpenRocket's stored flight of Clustered motors.ork
// (docs/validation.md); Loft's model holds every part's mass as the whole of what it stands for
// (InnerParts.h), so the writer must write a part inside N tubes as Loft's mass / N.
// And the cluster itself against OpenRocket's stored flight: four motors' thrust and mass.
// (Hand calculations of N motors' thrust, mass and inertia: tests/core/sim/test_cluster_motors.cpp,
// tests/core/files/test_ork_clusters.cpp; the liftoff mass against OpenRocket's: docs/validation.md.)
#include "ComponentNamed.h"
#include "NearCompare.h"
#include "TestRockets.h"
#include "model/Assembly.h"
#include "ork/OrkFile.h"
#include "ork/OrkWriter.h"
#include "sim/FlightSetup.h"
#include "sim/ResolvedDesign.h"

#include <QTemporaryDir>
#include <QtTest>

#include <pugixml.hpp>

#include <cmath>
#include <fstream>

using namespace loft;
using loft::test::componentNamed;

namespace {

// A ring's mass (a tube, a centering ring): density x pi (R^2 - r^2) x length.
double ringMass(double density, double outer_m, double inner_m, double length_m)
{
    return density * M_PI * (outer_m * outer_m - inner_m * inner_m) * length_m;
}

// The first element named `tag` whose <name> is `name`, anywhere below `root`.
pugi::xml_node element(const pugi::xml_node& root, const char* tag, const char* name)
{
    return root.find_node([&](const pugi::xml_node& n) {
        return std::string(n.name()) == tag && std::string(n.child_value("name")) == name;
    });
}

// `design` written as .ork and read back.
Design roundTrip(const Design& design, pugi::xml_document* xml)
{
    const std::string text = serializeOrk(design);
    const pugi::xml_parse_result ok = xml->load_string(text.c_str());
    if (!ok)
        qFatal("the export is not XML: %s", ok.description());
    QTemporaryDir dir;
    const std::string path = (dir.path() + "/export.ork").toStdString();
    std::ofstream(path) << text;
    return readOrkFile(path, nullptr);
}

} // namespace

class TestOrkClusterExport : public QObject {
    Q_OBJECT
private slots:
    void clusteredMotorsWritesOpenRocketsMeaning();
    void loftClusterWeighsTheSameInOpenRocket();
    void clusterThrustAndMotorMassAsOpenRocketStored();
};

void TestOrkClusterExport::clusteredMotorsWritesOpenRocketsMeaning()
{
    // Clustered motors.ork: a 4-ring of cardboard tubes (680 kg/m3, R 9.5 mm, wall 0.5 mm,
    // 75 mm) with an engine block in each (R auto = the tube's inner 9 mm, wall 3 mm, 5 mm);
    // no overrides in the file. By hand: one tube 1.4820 g, one block 0.48066 g.
    const std::string path = std::string(LOFT_SHARED_DIR) + "/openrocket/examples/Clustered motors.ork";
    const Design d = readOrkFile(path, nullptr);
    const double tube = ringMass(680, 0.0095, 0.009, 0.075), block = ringMass(680, 0.009, 0.006, 0.005);
    LOFT_COMPARE_REL(tube, 1.4820e-3, 1e-4);
    LOFT_COMPARE_REL(block, 0.48066e-3, 1e-4);
    const Component* mount = componentNamed(*d.rocket, "Clustered Inner Tube");
    const Component* engineBlock = componentNamed(*d.rocket, "Engine block");
    QVERIFY(mount && engineBlock);
    // The import holds each as four copies' mass (one tube of four tubes' mass, on the axis).
    LOFT_COMPARE_REL(mount->massProperties().mass_kg, 4 * tube, 1e-12);
    LOFT_COMPARE_REL(engineBlock->massProperties().mass_kg, 4 * block, 1e-12);

    pugi::xml_document xml;
    const Design back = roundTrip(d, &xml);
    const pugi::xml_node t = element(xml, "innertube", "Clustered Inner Tube");
    QVERIFY(t);
    QCOMPARE(QString(t.child_value("clusterconfiguration")), QString("4-ring"));
    // The tube's override is the set's: the four tubes.
    LOFT_COMPARE_REL(t.child("overridemass").text().as_double(), 4 * tube, 1e-12);
    QCOMPARE(QString(t.child_value("overridesubcomponentsmass")), QString("false"));
    // The engine block's is one copy's: OpenRocket weighs it once per tube.
    const pugi::xml_node b = element(t, "centeringring", "Engine block");
    QVERIFY(b);
    LOFT_COMPARE_REL(b.child("overridemass").text().as_double(), block, 1e-12);
    QCOMPARE(QString(b.child_value("overridesubcomponentsmass")), QString("false"));

    // Read back: the same masses (the reader's meaning, validated against OpenRocket's flight).
    const Component* mountBack = componentNamed(*back.rocket, "Clustered Inner Tube");
    const Component* blockBack = componentNamed(*back.rocket, "Engine block");
    QVERIFY(mountBack && blockBack);
    LOFT_COMPARE_REL(mountBack->massProperties().mass_kg, mount->massProperties().mass_kg, 1e-12);
    LOFT_COMPARE_REL(blockBack->massProperties().mass_kg, engineBlock->massProperties().mass_kg, 1e-12);
    LOFT_COMPARE_REL(dryMass(*back.rocket).mass_kg, dryMass(*d.rocket).mass_kg, 1e-12);
    LOFT_COMPARE_REL(dryMass(*back.rocket).cg_m, dryMass(*d.rocket).cg_m, 1e-12);
}

void TestOrkClusterExport::loftClusterWeighsTheSameInOpenRocket()
{
    // A design made in Loft: the simple rocket's mount (R 15.5 mm, wall 1 mm, 0.35 m, 680 kg/m3)
    // a 3-ring with a centering ring inside it and a mass override on that ring. Loft weighs the
    // tube once and the ring as its override (InnerParts.h); OpenRocket would weigh the tube 3
    // times and the ring's override 3 times, so the export writes the tube's mass as the set's
    // override and the ring's override / 3.
    Design d = test::simpleRocket(false);
    Component& mmt = *d.rocket->child(0)->child(1)->child(1);
    QCOMPARE(mmt.type(), ComponentType::InnerTube);
    mmt.setProperty(InnerTube::ClusterCount, 3);
    mmt.setProperty(InnerTube::ClusterScale, 1.1);
    mmt.setName("Cluster");
    auto ring = std::make_unique<CenteringRing>();
    ring->setName("Thrust ring");
    ring->setProperty(CenteringRing::OuterRadius, 0.0145);
    ring->setProperty(CenteringRing::InnerRadius, 0.01);
    ring->setProperty(Component::OverrideMass, 1);
    ring->setProperty(Component::MassOverride, 0.006);
    mmt.addChild(std::move(ring));
    const double tube = ringMass(680, 0.0155, 0.0145, 0.35);
    LOFT_COMPARE_REL(mmt.massProperties().mass_kg, tube, 1e-12);

    pugi::xml_document xml;
    const Design back = roundTrip(d, &xml);
    const pugi::xml_node t = element(xml, "innertube", "Cluster");
    QVERIFY(t);
    QCOMPARE(QString(t.child_value("clusterconfiguration")), QString("3-ring"));
    LOFT_COMPARE_REL(t.child("overridemass").text().as_double(), tube, 1e-12);
    QCOMPARE(QString(t.child_value("overridesubcomponentsmass")), QString("false"));
    const pugi::xml_node r = element(t, "centeringring", "Thrust ring");
    QVERIFY(r);
    LOFT_COMPARE_REL(r.child("overridemass").text().as_double(), 0.002, 1e-12);

    // Read back (the reader multiplies a cluster's parts by 3, as OpenRocket does): the same
    // dry mass and CG as Loft's design.
    const Component* ringBack = componentNamed(*back.rocket, "Thrust ring");
    QVERIFY(ringBack);
    LOFT_COMPARE_REL(ringBack->massProperties().mass_kg, 0.006, 1e-12);
    LOFT_COMPARE_REL(dryMass(*back.rocket).mass_kg, dryMass(*d.rocket).mass_kg, 1e-12);
    LOFT_COMPARE_REL(dryMass(*back.rocket).cg_m, dryMass(*d.rocket).cg_m, 1e-12);

    // The tube's override covering its subcomponents (0.1 kg for the tube and the ring): in
    // both programs the whole cluster's, written as it is.
    mmt.setProperty(Component::OverrideMass, 1);
    mmt.setProperty(Component::MassOverride, 0.1);
    mmt.setProperty(Component::OverrideSubcomponentsMass, 1);
    pugi::xml_document whole;
    const Design wholeBack = roundTrip(d, &whole);
    const pugi::xml_node w = element(whole, "innertube", "Cluster");
    LOFT_COMPARE_REL(w.child("overridemass").text().as_double(), 0.1, 1e-12);
    QCOMPARE(QString(w.child_value("overridesubcomponentsmass")), QString("true"));
    LOFT_COMPARE_REL(massWithContents(mmt).mass_kg, 0.1, 1e-12);
    LOFT_COMPARE_REL(dryMass(*wholeBack.rocket).mass_kg, dryMass(*d.rocket).mass_kg, 1e-12);
}

void TestOrkClusterExport::clusterThrustAndMotorMassAsOpenRocketStored()
{
    // Clustered motors.ork, Simulation 1 (four Estes A8-3 in the 4-ring): the thrust and motor
    // mass OpenRocket stored at each of its time points up to burnout, against Loft's cluster
    // (four copies of the A8 curve OpenRocket's digest names, sim/FlightSetup.h).
    const std::string path = std::string(LOFT_SHARED_DIR) + "/openrocket/examples/Clustered motors.ork";
    const OrkFlight f = readOrkFlight(path, "1", nullptr);
    const FlightSetup s = makeFlightSetup(resolveDesign(f.design, f.motor ? &*f.motor : nullptr));
    QCOMPARE(s.motors.size(), std::size_t(1));
    QCOMPARE(s.motors.front().copies(), 4);
    const OrkSeries& or_ = f.stored.series;
    QVERIFY(or_.column("Thrust") >= 0 && or_.column("Motor mass") >= 0);
    // OpenRocket stores 4 significant digits, the motor mass to the gram.
    LOFT_COMPARE_ABS(s.loadedMotorMass().mass_kg, or_.at(0, "Motor mass"), 5e-4);
    // Its times are printed to the millisecond and its thrusts to 4 significant digits: the
    // stored thrust must lie within Loft's thrust over t +- 0.5 ms, widened by half a unit of
    // its last digit.
    int points = 0, outside = 0;
    double worst = 0;
    for (std::size_t i = 0; i < or_.rows.size(); ++i) {
        const double t = or_.at(i, "Time");
        if (t > s.motors.front().motor.burnTime_s())
            break;
        const double stored = or_.at(i, "Thrust");
        double lo = s.thrust(t), hi = lo;
        for (double dt = -5e-4; dt <= 5e-4; dt += 1e-4) {
            lo = std::min(lo, s.thrust(std::max(0.0, t + dt)));
            hi = std::max(hi, s.thrust(std::max(0.0, t + dt)));
        }
        const double digit = stored > 0 ? 0.5 * std::pow(10.0, std::floor(std::log10(stored)) - 3) : 5e-4;
        outside += stored < lo - digit || stored > hi + digit;
        worst = std::max(worst, std::abs(s.thrust(t) - stored));
        ++points;
    }
    qInfo("%d stored points to burnout, %d outside; largest difference at the stored time %.3g N", points, outside, worst);
    QCOMPARE(outside, 0);
    QVERIFY(points > 20);
}

QTEST_APPLESS_MAIN(TestOrkClusterExport)
#include "test_ork_cluster_export.moc"
