// The normal force of fin sets of one or two fins at a given direction of the cross flow
// (OpenRocket techdoc eq. 3.52-3.53, ../shared/references): fin k at angle Lambda_k to the cross
// flow gives sin^2(Lambda_k) of a single fin's normal force, so one or two fins are roll-angle
// dependent while three or more evenly spaced fins sum to N/2 at any angle. Checked by hand.
#include "AeroTestRockets.h"
#include "NearCompare.h"
#include "aero/AeroBuildUp.h"
#include "aero/AeroModel.h"

#include <QtTest>
#include <cmath>

using namespace loft;
using namespace loft::test;

namespace {
constexpr double kDeg = M_PI / 180.0;

// 0.3 m conical nose and 1.0 m tube of radius 0.05 m; fins (root 0.08, tip 0.04, span 0.05,
// LE sweep 0.04 m) at the aft end, `count` of them, the first at `rotation`.
RocketGeometry finnedRocket(int count, double rotation)
{
    FinGeometry f = finSet(trapezoid(0.08, 0.04, 0.05, 0.04), count, 1.3 - 0.08, 0.05);
    f.rotation_rad = rotation;
    return assemble({noseSegment(NoseShape::Conical, 0, 0.3, 0.05), tubeSegment(0.3, 1.0, 0.05)}, {f});
}

// One fin's (CN_alpha)_1 at M = 0 by eq. 3.40 (the numbers in twoFinSetNormalForceByHand).
double singleFinHand()
{
    const double cosGc = 0.05 / std::hypot(0.02, 0.05);
    return 2 * M_PI * 0.0025 / (M_PI * 0.0025) / (1 + std::sqrt(1 + std::pow(0.0025 / (0.003 * cosGc), 2)));
}

// The fin set's CN_alpha at M = 0, alpha -> 0 (the last component before any tube fins).
double finCnAlpha(const RocketGeometry& g, double crossFlow)
{
    const AeroBuildUp b(g);
    return b.contributions(0.0, 0.0, crossFlow)[b.bodies().size()].cnAlpha;
}
} // namespace

class TestFinRollAngle : public QObject {
    Q_OBJECT

private slots:
    // Eq. 3.52 over its average N/2, by hand:
    //  two fins at 90 deg and 270 deg, cross flow at 0: (sin^2 90 + sin^2 270) / 1 = 2;
    //  at 90 deg: (sin^2 0 + sin^2 180) = 0; at 45 deg: (0.5 + 0.5) = 1.
    //  one fin at 0: cross flow at 0 gives 0, at 90 deg sin^2 90 / 0.5 = 2, at 30 deg
    //  sin^2 30 / 0.5 = 0.25 / 0.5 = 0.5.
    //  three fins at -30, 90, 210 deg (the HyperTEK's single fins): 3/2 at any angle, factor 1.
    //  NaN (no direction given): the roll average, factor 1.
    void rollFactorByHand()
    {
        const FinAero two(finnedRocket(2, 90 * kDeg).fins[0], M_PI * 0.0025, 0.1, 2);
        LOFT_COMPARE_ABS(two.rollFactor(0.0), 2.0, 1e-12);
        LOFT_COMPARE_ABS(two.rollFactor(90 * kDeg), 0.0, 1e-12);
        LOFT_COMPARE_ABS(two.rollFactor(45 * kDeg), 1.0, 1e-12);
        LOFT_COMPARE_ABS(two.rollFactor(180 * kDeg), 2.0, 1e-12);  // the cross flow's sense does not count
        LOFT_COMPARE_ABS(two.rollFactor(AeroBuildUp::kRollAveraged), 1.0, 0);

        const FinAero one(finnedRocket(1, 0.0).fins[0], M_PI * 0.0025, 0.1, 1);
        LOFT_COMPARE_ABS(one.rollFactor(0.0), 0.0, 1e-12);
        LOFT_COMPARE_ABS(one.rollFactor(90 * kDeg), 2.0, 1e-12);
        LOFT_COMPARE_ABS(one.rollFactor(30 * kDeg), 0.5, 1e-12);

        const FinAero three(finnedRocket(3, -30 * kDeg).fins[0], M_PI * 0.0025, 0.1, 3);
        for (double t : {0.0, 17.0, 90.0, 133.0})
            LOFT_COMPARE_ABS(three.rollFactor(t * kDeg), 1.0, 1e-12);
    }

    // The set's CN_alpha at M = 0 (eq. 3.40 with eq. 3.52 and 3.56): one fin,
    // (CN_alpha)_1 = 2 pi S^2 / A_ref / (1 + sqrt(1 + (S^2 / (A_fin cos G_c))^2)),
    // A_ref = pi 0.05^2, S = 0.05, A_fin = (0.08 + 0.04) / 2 x 0.05 = 0.003, the mid-chord line from
    // (0.04, 0) to (0.06, 0.05): cos G_c = 0.05 / hypot(0.02, 0.05) = 0.928477;
    // S^2 / (A_fin cos G_c) = 0.0025 / 0.00278543 = 0.897527, sqrt(1 + 0.805555) = 1.343710,
    // (CN_alpha)_1 = 2 pi 0.0025 / 0.00785398 / 2.343710 = 0.853349 per rad;
    // body interference 1 + r/(S + r) = 1.5. Two fins at 90 deg, cross flow at 0:
    // 2 x 0.853349 x 1.5 = 2.560047 (sum sin^2 = 2), against the average 1.280023.
    void twoFinSetNormalForceByHand()
    {
        const double cna1 = singleFinHand();
        LOFT_COMPARE_ABS(cna1, 0.853349, 1e-6);
        const RocketGeometry g = finnedRocket(2, 90 * kDeg);
        LOFT_COMPARE_ABS(finCnAlpha(g, 0.0), 2 * cna1 * 1.5, 1e-9);
        LOFT_COMPARE_ABS(finCnAlpha(g, AeroBuildUp::kRollAveraged), cna1 * 1.5, 1e-9);
        LOFT_COMPARE_ABS(finCnAlpha(g, 90 * kDeg), 0.0, 1e-12);
    }

    // The flight's model (AeroModel::evaluate, from its Mach tables) at M = 0 and alpha = 5 deg
    // (below the fin stall clamp; no cubic fin term subsonic): the pair at 90 and 270 deg gives
    // 2 x one fin's normal force, 2 x 1.5 x 0.853349 x alpha, for a cross flow at 0 (square on)
    // and 0 x at 90 deg (edge on: the bodies' normal force alone, that of the same rocket
    // without fins); no direction gives the roll average, 1 x.
    void flightModelTwoFinSetByHand()
    {
        const double alpha = 5 * kDeg, oneFin = 1.5 * singleFinHand() * alpha;
        const AeroModel model(finnedRocket(2, 90 * kDeg));
        const AeroModel bare(assemble({noseSegment(NoseShape::Conical, 0, 0.3, 0.05), tubeSegment(0.3, 1.0, 0.05)}, {}));
        auto cn = [&](const AeroModel& m, double crossFlow) {
            FlightCondition c;
            c.mach = 0;
            c.alpha_rad = alpha;
            c.crossFlowAngle_rad = crossFlow;
            return m.evaluate(c).cn;
        };
        const double body = cn(bare, AeroBuildUp::kRollAveraged);
        QVERIFY(body > 0);
        LOFT_COMPARE_ABS(cn(model, 0.0) - body, 2 * oneFin, 1e-9);
        LOFT_COMPARE_ABS(cn(model, 90 * kDeg) - body, 0.0, 1e-12);
        LOFT_COMPARE_ABS(cn(model, 180 * kDeg) - body, 2 * oneFin, 1e-9);  // the sense does not count
        LOFT_COMPARE_ABS(cn(model, AeroBuildUp::kRollAveraged) - body, oneFin, 1e-9);
        // The same pair turned by 90 deg (at 0 and 180 deg) swaps them.
        const AeroModel turned(finnedRocket(2, 0.0));
        LOFT_COMPARE_ABS(cn(turned, 90 * kDeg) - body, 2 * oneFin, 1e-9);
        LOFT_COMPARE_ABS(cn(turned, 0.0) - body, 0.0, 1e-12);
        QVERIFY(model.hasRollDependentFins());
        // Three fins: the direction changes nothing (factor 1, N/2 at any angle), bit for bit.
        const AeroModel three(finnedRocket(3, 0.0));
        QVERIFY(!three.hasRollDependentFins());
        QCOMPARE(cn(three, 0.0), cn(three, AeroBuildUp::kRollAveraged));
        QCOMPARE(cn(three, 37 * kDeg), cn(three, AeroBuildUp::kRollAveraged));
    }

    // A pod instance turns its fins with it (OpenRocket: a fin instance's x rotation is its
    // pod's angle plus its own): one fin at 0 on each of two pods at 90 and 270 deg, cross flow
    // at 0: each fin at 90 deg to it, sin^2 = 1, each instance 2 x the average (0.5 x 0.853349
    // x (1 + 0.02/0.07) on the pod's radius 0.02 m). Without the pods' angles it would be 0.
    void podInstanceTurnsItsFins()
    {
        RocketGeometry g = assemble({noseSegment(NoseShape::Conical, 0, 0.3, 0.05), tubeSegment(0.3, 1.0, 0.05)});
        PodGeometry p;
        p.name = "Pods";
        p.instances = 2;
        p.radialDistance_m = 0.07;
        p.angleOffset_rad = 90 * kDeg;
        FinGeometry f = finSet(trapezoid(0.08, 0.04, 0.05, 0.04), 1, 1.0 - 0.08, 0.02);
        p.body = {tubeSegment(0.6, 0.4, 0.02)};
        p.fins = {f};
        g.pods.push_back(p);
        const AeroBuildUp b(g);
        const auto c = b.contributions(0.0, 0.0, 0.0);
        const double cna1 = singleFinHand(), tau = 0.02 / 0.07;
        int fins = 0;
        for (const auto& x : c)
            if (x.name.rfind("Fins", 0) == 0) {
                ++fins;
                LOFT_COMPARE_ABS(x.cnAlpha, 1.0 * cna1 * (1 + tau), 1e-6);
            }
        QCOMPARE(fins, 2);
    }
};

QTEST_APPLESS_MAIN(TestFinRollAngle)
#include "test_fin_roll_angle.moc"
