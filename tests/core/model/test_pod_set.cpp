// Pod and booster sets in the component model: tree rules, positions, and the mass of N
// instances against the parallel-axis theorem done by hand (MassProperties.h; Steiner).
#include "NearCompare.h"
#include "model/Assembly.h"
#include "model/BodyTube.h"
#include "model/Design.h"
#include "model/InnerParts.h"
#include "model/NoseCone.h"
#include "model/PodSet.h"
#include "model/RecoveryDevice.h"
#include "model/TubeFinSet.h"
#include "util/InputError.h"

#include <QtTest>

#include <cmath>

using namespace loft;

namespace {
// A tube of length L, outer radius ro, wall t, density rho: mass and inertias about its own CG
// (thick-walled cylinder: Ixx = m (ro^2 + ri^2)/2, Iyy = m ((ro^2 + ri^2)/4 + L^2/12)).
struct Tube {
    double m, ixx, iyy;
};
Tube tube(double L, double ro, double t, double rho)
{
    const double ri = ro - t, m = rho * M_PI * (ro * ro - ri * ri) * L;
    return {m, m * (ro * ro + ri * ri) / 2, m * ((ro * ro + ri * ri) / 4 + L * L / 12)};
}

BodyTube& addTube(Component& parent, double L, double ro, double t, double rho)
{
    auto b = std::make_unique<BodyTube>();
    b->setProperty(BodyTube::Length, L);
    b->setProperty(BodyTube::OuterRadius, ro);
    b->setProperty(BodyTube::Thickness, t);
    b->setProperty(Component::DensityP, rho);
    return static_cast<BodyTube&>(parent.addChild(std::move(b)));
}

// Main tube 1.0 m x 50 mm (2 mm wall, 1000 kg/m^3); on it a set of 3 pod tubes 0.3 m x 20 mm
// (1 mm wall), their fore end 0.2 m from the main tube's top, their axes 0.1 m off the rocket's.
PodSet& podRocket(Design& d, int count)
{
    Component& stage = *d.rocket->child(0);
    BodyTube& main = addTube(stage, 1.0, 0.05, 0.002, 1000);
    auto set = std::make_unique<PodSet>();
    set->setProperty(Component::AxialMethodP, static_cast<int>(AxialMethod::Top));
    set->setProperty(Component::AxialOffset, 0.2);
    set->setProperty(PodSet::InstanceCountP, count);
    set->setProperty(PodSet::RadialDistanceP, 0.1);
    auto& pods = static_cast<PodSet&>(main.addChild(std::move(set)));
    addTube(pods, 0.3, 0.02, 0.001, 1000);
    return pods;
}
} // namespace

class TestPodSet : public QObject {
    Q_OBJECT

private slots:
    void treeRules()
    {
        PodSet pods;
        BoosterSet boosters;
        BodyTube t;
        for (const Component* set : {static_cast<const Component*>(&pods), static_cast<const Component*>(&boosters)}) {
            QVERIFY(set->canHaveChild(ComponentType::NoseCone));
            QVERIFY(set->canHaveChild(ComponentType::BodyTube));
            QVERIFY(set->canHaveChild(ComponentType::Transition));
            QVERIFY(!set->canHaveChild(ComponentType::TrapezoidalFinSet));  // fins go on its tubes
            QVERIFY(!set->canHaveChild(ComponentType::Stage));
        }
        QVERIFY(t.canHaveChild(ComponentType::PodSet));
        QVERIFY(t.canHaveChild(ComponentType::BoosterSet));
        Design d;
        QVERIFY_THROWS_EXCEPTION(InputError, d.rocket->addChild(std::make_unique<PodSet>()));
        ComponentType k;
        QVERIFY(typeFromKey("podset", &k) && k == ComponentType::PodSet);
        QVERIFY(typeFromKey("boosterset", &k) && k == ComponentType::BoosterSet);
        QVERIFY(createComponent(ComponentType::BoosterSet)->props().has("separation_event"));
    }

    // The set's parts stack from its own fore end; the set adds nothing to the stage's length.
    void positions()
    {
        Design d;
        PodSet& pods = podRocket(d, 3);
        auto nose = std::make_unique<NoseCone>();
        nose->setProperty("length", 0.05);
        nose->setProperty("base_radius", 0.02);
        pods.addChild(std::move(nose), 0);
        LOFT_COMPARE_REL(pods.absoluteX(), 0.2, 1e-15);
        LOFT_COMPARE_REL(pods.child(1)->absoluteX(), 0.25, 1e-15);
        LOFT_COMPARE_REL(pods.length(), 0.35, 1e-15);
        LOFT_COMPARE_REL(d.rocket->length(), 1.0, 1e-15);
        const RocketGeometry g = buildGeometry(*d.rocket);
        QCOMPARE(g.body.size(), size_t(1));
        QCOMPARE(g.pods.size(), size_t(1));
        QCOMPARE(g.pods[0].instances, 3);
        QCOMPARE(g.pods[0].body.size(), size_t(2));
        LOFT_COMPARE_REL(g.pods[0].body[1].x0_m, 0.25, 1e-15);
        LOFT_COMPARE_REL(g.pods[0].radialDistance_m, 0.1, 1e-15);
        LOFT_COMPARE_REL(g.length_m, 1.0, 1e-15);
        LOFT_COMPARE_REL(pods.instanceAngle_rad(1), 2 * M_PI / 3, 1e-15);
    }

    // Mass: main tube (CG 0.5 m) + 3 pod tubes (CG 0.35 m). About the combined CG x_c:
    //   Ixx = Ixx_main + 3 (Ixx_pod + m_pod d^2)
    //   Iyy = Iyy_main + m_main (0.5 - x_c)^2 + 3 (Iyy_pod + m_pod d^2/2 + m_pod (0.35 - x_c)^2)
    // (three copies evenly spread: sum of sin^2 over them = 3/2, about either transverse axis).
    void massOfInstancesByParallelAxes()
    {
        Design d;
        podRocket(d, 3);
        const Tube a = tube(1.0, 0.05, 0.002, 1000), p = tube(0.3, 0.02, 0.001, 1000);
        const double dist = 0.1, M = a.m + 3 * p.m;
        const double xc = (a.m * 0.5 + 3 * p.m * 0.35) / M;
        const MassProperties m = dryMass(*d.rocket);
        LOFT_COMPARE_REL(m.mass_kg, M, 1e-12);
        LOFT_COMPARE_REL(m.cg_m, xc, 1e-12);
        LOFT_COMPARE_REL(m.ixx_kgm2, a.ixx + 3 * (p.ixx + p.m * dist * dist), 1e-12);
        LOFT_COMPARE_REL(m.iyy_kgm2, a.iyy + a.m * std::pow(0.5 - xc, 2)
                                         + 3 * (p.iyy + p.m * dist * dist / 2 + p.m * std::pow(0.35 - xc, 2)), 1e-12);
    }

    // The design's motor mount is in the body, not in a pod; a pod's parachute counts once
    // per instance; a booster set's recovery devices are its own.
    void mountsAndRecoveryOutsideAndInside()
    {
        Design d;
        PodSet& pods = podRocket(d, 2);
        Component& main = *d.rocket->child(0)->child(0);
        auto inner = std::make_unique<InnerTube>();
        inner->setName("pod mount");
        inner->setProperty(InnerTube::MotorMount, 1);
        pods.child(0)->addChild(std::move(inner));
        auto chute = std::make_unique<Parachute>();
        const double cdA = chute->cd() * chute->referenceArea();
        pods.child(0)->addChild(std::move(chute));
        const MotorMountInfo mount = findMotorMount(*d.rocket);
        QVERIFY(mount.found);
        QCOMPARE(mount.tube, &main);
        const auto devices = recoveryDevices(*d.rocket);
        QCOMPARE(devices.size(), size_t(1));
        LOFT_COMPARE_REL(devices[0].cdArea_m2, 2 * cdA, 1e-12);

        auto boosters = std::make_unique<BoosterSet>();
        Component& b = main.addChild(std::move(boosters));
        addTube(b, 0.2, 0.02, 0.001, 1000).addChild(std::make_unique<Streamer>());
        QCOMPARE(recoveryDevices(*d.rocket).size(), size_t(1));
        QCOMPARE(instanceMultiplier(*b.child(0)->child(0)), 2);
        QCOMPARE(enclosingBoosterSet(*b.child(0)->child(0)), &b);
        QCOMPARE(enclosingBoosterSet(main), nullptr);
    }

    // A tube fin set on a pod's tube is part of each instance: flattened with the pod (against
    // the pod's tube, not the main body), and weighing 3 instances x 4 tubes x rho pi
    // (r_o^2 - r_i^2) L = 12 x 1000 pi (1e-4 - 0.81e-4) 0.1 kg.
    void tubeFinsOnPodsCountPerInstance()
    {
        Design d;
        PodSet& pods = podRocket(d, 3);
        const MassProperties without = dryMass(*d.rocket);
        auto& t = static_cast<TubeFinSet&>(pods.child(0)->addChild(std::make_unique<TubeFinSet>()));
        t.setProperty(TubeFinSet::TubeCount, 4);
        t.setProperty(TubeFinSet::OuterRadius, 0.01);
        t.setProperty(TubeFinSet::Thickness, 0.001);
        t.setProperty(TubeFinSet::Length, 0.1);
        t.setProperty(Component::DensityP, 1000);
        LOFT_COMPARE_REL(dryMass(*d.rocket).mass_kg - without.mass_kg, 12 * 1000 * M_PI * (1e-4 - 0.81e-4) * 0.1, 1e-9);
        const RocketGeometry g = buildGeometry(*d.rocket);
        QVERIFY(g.tubeFins.empty());
        QCOMPARE(g.pods.size(), size_t(1));
        QCOMPARE(g.pods[0].tubeFins.size(), size_t(1));
        const TubeFinGeometry& f = g.pods[0].tubeFins[0];
        QCOMPARE(f.count, 4);
        LOFT_COMPARE_REL(f.bodyRadius_m, 0.02, 1e-12);
        LOFT_COMPARE_ABS(f.x_m, 0.2 + 0.3 - 0.1, 1e-12);  // at the aft end of the pod's tube
    }
};

QTEST_APPLESS_MAIN(TestPodSet)
#include "test_pod_set.moc"
