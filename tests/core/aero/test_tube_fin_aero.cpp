// Tube fin sets (aero/TubeFinAero.h): the normal-force slope against Ribner's ring-airfoil
// formula by hand, the pocket between tube and body against its closed form for touching
// tubes, the pipe friction factor against Colebrook's, and the set's place in the build-up.
#include "AeroTestRockets.h"
#include "NearCompare.h"
#include "aero/AeroBuildUp.h"
#include "aero/AeroModel.h"
#include "aero/DragFormulas.h"
#include "aero/TubeFinAero.h"

#include <QtTest>
#include <cmath>

using namespace loft;
using namespace loft::test;

namespace {
// The Tube fin rocket of ../shared/openrocket/examples: 6 tubes of the body's radius
// R = 12.3952 mm (automatic radius, R sin 30 / (1 - sin 30) = R), wall 0.3302 mm, 76.2 mm long.
constexpr double kR = 0.0123952, kWall = 0.0003302, kChord = 0.0762;

TubeFinGeometry tubes(double x0)
{
    TubeFinGeometry t;
    t.name = "Tube fins";
    t.x_m = x0;
    t.count = 6;
    t.length_m = kChord;
    t.outerRadius_m = kR;
    t.innerRadius_m = kR - kWall;
    t.bodyRadius_m = kR;
    t.roughness_m = 60e-6;
    return t;
}
} // namespace

class TestTubeFinAero : public QObject {
    Q_OBJECT

private slots:
    // Ribner 1947 eq. (5) by hand for one tube: r = 12.0650 mm (inner), c = 76.2 mm,
    // A = 2 r / c = 0.316667, A' = 2 A / pi = 0.201596, A'/(1 + A') = 0.167774,
    // CN_alpha A_ref = 2 pi^2 r c 0.167774 = 2 x 9.869604 x 0.012065 x 0.0762 x 0.167774
    //               = 3.04464e-3 m^2; six tubes over A_ref = pi R^2 = 4.82678e-4 m^2: 37.847 per rad.
    void normalForceSlopeByHand()
    {
        LOFT_COMPARE_REL(TubeFinAero::ringCnAlphaArea(kR - kWall, kChord), 3.04464e-3, 1e-5);
        const TubeFinAero a(tubes(0.5), M_PI * kR * kR);
        LOFT_COMPARE_REL(a.cnAlpha(), 37.847, 1e-4);
        // At the quarter chord (subsonic CP of a wing).
        LOFT_COMPARE_REL(a.cp_m(), 0.5 + 0.25 * kChord, 1e-12);
    }

    // The two-dimensional limit: a ring much wider than its chord lifts 2 pi^2 r c (each element
    // of the circumference a 2 pi airfoil at alpha cos(phi), its share cos(phi)).
    void thinRingTendsToTwoDimensionalLift()
    {
        const double r = 1.0, c = 1e-4;
        LOFT_COMPARE_REL(TubeFinAero::ringCnAlphaArea(r, c), 2 * M_PI * M_PI * r * c, 1e-4);
    }

    // Six touching tubes of the body's radius: the tangent lines from the body axis meet the
    // tube at d = sqrt(3) r, theta1 = 60 deg, theta2 = 30 deg, so the pocket (both halves) is
    // sqrt(3) r^2 - (pi/3) r^2 - (pi/6) r^2 = (sqrt(3) - pi/2) r^2.
    void pocketOfTouchingTubes()
    {
        LOFT_COMPARE_REL(TubeFinAero::pocketArea(kR, kR), (std::sqrt(3.0) - M_PI / 2) * kR * kR, 1e-12);
        // Wetted: the outside but the 120 deg facing the body, less the 60 deg of body inside
        // the pocket: (2 pi - 2 pi/3) r c - (pi/3) R c = pi r c for R = r.
        LOFT_COMPARE_REL(TubeFinAero::wettedArea(kR, kR, kChord), M_PI * kR * kChord, 1e-12);
    }

    // Swamee-Jain against the Colebrook-White equation solved by iteration: a smooth pipe at
    // Re 1e5 has f = 0.017990 (1/sqrt(f) = -2 log10(2.51 / (Re sqrt(f)))); Swamee and Jain state
    // 1 % for 5e3 < Re < 1e8. Laminar below 2300: 64 / Re.
    void pipeFrictionFactor()
    {
        LOFT_COMPARE_REL(TubeFinAero::pipeFriction(1e5, 0), 0.017990, 0.01);
        LOFT_COMPARE_REL(TubeFinAero::pipeFriction(1000, 0), 0.064, 1e-12);
        QVERIFY(std::isfinite(TubeFinAero::pipeFriction(0, 0)));
    }

    // In the build-up: the rocket's CN_alpha grows by the set's, its drag by the set's wall ends,
    // pockets and bore flow; the pressure drag at Mach 0.3 by hand from eq. B.2 and 3.94.
    void inTheBuildUp()
    {
        RocketGeometry g = assemble({noseSegment(NoseShape::Ogive, 1, 0.12, kR), tubeSegment(0.12, 0.4572, kR)});
        const AeroBuildUp bare(g);
        g.tubeFins.push_back(tubes(0.12 + 0.4572 - kChord));
        const AeroBuildUp with(g);
        LOFT_COMPARE_REL(with.bodyCnAlpha() - bare.bodyCnAlpha(), 37.847, 1e-4);
        // Annulus and pocket of each tube, stagnation (eq. B.2) + base (eq. 3.94) at Mach 0.3:
        // 0.85 (1 + 0.09/4 + 0.0081/40) + 0.12 + 0.13 x 0.09 = 0.869297 + 0.1317 = 1.000997.
        const double m = 0.3, ri = kR - kWall;
        const double faces = 6 * M_PI * (kR * kR - ri * ri) + 6 * (std::sqrt(3.0) - M_PI / 2) * kR * kR;
        LOFT_COMPARE_REL(drag::stagnation(m) + drag::base(m), 1.000997, 1e-6);
        LOFT_COMPARE_REL(with.pressureDrag(m) - bare.pressureDrag(m), 1.000997 * faces / (M_PI * kR * kR), 1e-6);
        // Bore flow at 100 m/s, nu 1.5e-5: Re_D = 100 x 0.02413 / 1.5e-5 = 160867.
        const double reD = 100 * 2 * ri / 1.5e-5;
        const double f = TubeFinAero::pipeFriction(reD, 60e-6 / (2 * ri));
        LOFT_COMPARE_REL(with.tubeDuctDrag(100 / 1.5e-5), 6 * f * kChord / (2 * ri) * ri * ri / (kR * kR), 1e-9);
        QVERIFY(with.frictionGroups().size() >= 1);
    }

    // On a pod set of 3 instances (each a tube of radius kR carrying the six tubes above), on a
    // body of radius 2 kR: every instance's set lifts as one set alone, referred to the rocket's
    // A_ref = pi (2 kR)^2, four times the single set's: 3 x 37.847 / 4 = 28.38525 per rad, at
    // each set's quarter chord; the bore flow and wall ends count three times too.
    void onEveryPodInstance()
    {
        RocketGeometry g = assemble({noseSegment(NoseShape::Ogive, 1, 0.12, 2 * kR), tubeSegment(0.12, 0.6, 2 * kR)});
        PodGeometry p;
        p.name = "Pods";
        p.instances = 3;
        p.radialDistance_m = 3 * kR;
        p.body = {tubeSegment(0.3, 0.3, kR)};
        g.pods.push_back(p);
        const AeroBuildUp bare(g);
        g.pods[0].tubeFins.push_back(tubes(0.6 - kChord));
        const AeroBuildUp with(g);
        LOFT_COMPARE_REL(with.bodyCnAlpha() - bare.bodyCnAlpha(), 3 * 37.847 / 4, 1e-4);
        LOFT_COMPARE_REL(with.bodyCnAlphaMoment() - bare.bodyCnAlphaMoment(),
                         3 * 37.847 / 4 * (0.6 - kChord + 0.25 * kChord), 1e-4);
        QCOMPARE(with.tubeFins().size(), size_t(3));
        QCOMPARE(with.tubeFins()[1].name(), std::string("Tube fins (Pods 2)"));
        const TubeFinAero one(tubes(0.6 - kChord), M_PI * 4 * kR * kR);
        LOFT_COMPARE_REL(with.pressureDrag(0.3) - bare.pressureDrag(0.3), 3 * one.pressureDrag(0.3), 1e-9);
        LOFT_COMPARE_REL(with.tubeDuctDrag(1e6), 3 * one.ductDrag(1e6), 1e-9);
    }

    // Zero count, length or radius: no force and no drag, nothing NaN.
    void degenerateSets()
    {
        TubeFinGeometry t = tubes(0.5);
        t.count = 0;
        const TubeFinAero a(t, 1e-3);
        QCOMPARE(a.cnAlpha(), 0.0);
        QCOMPARE(a.pressureDrag(0.5), 0.0);
        QCOMPARE(a.ductDrag(1e6), 0.0);
        t = tubes(0.5);
        t.outerRadius_m = 0;
        t.innerRadius_m = 0;
        const TubeFinAero b(t, 1e-3);
        QCOMPARE(b.cnAlpha(), 0.0);
        QVERIFY(std::isfinite(b.pressureDrag(2.0)));
    }
};

QTEST_APPLESS_MAIN(TestTubeFinAero)
#include "test_tube_fin_aero.moc"
