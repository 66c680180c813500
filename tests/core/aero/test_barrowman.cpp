// Barrowman normal force and centre of pressure at M -> 0 against hand calculations from the
// published equations (Barrowman 1967 / TIR-33; OpenRocket techdoc 3.2.1-3.2.2).
#include "AeroTestRockets.h"
#include "NearCompare.h"
#include "aero/AeroModel.h"
#include "model/FinSet.h"

#include <QtTest>
#include <cmath>

using namespace loft;
using namespace loft::test;

class TestBarrowman : public QObject {
    Q_OBJECT

private slots:
    // Hand calculation for handRocket() (see AeroTestRockets.h), M = 0, alpha -> 0:
    //  A_ref = pi 0.05^2 = 7.853982e-3 m^2, d = 0.1 m.
    //  Nose, tangent ogive L = 0.3, R = 0.05: CN_alpha = 2 (Barrowman, any nose).
    //    rho = (R^2 + L^2)/(2R) = 0.925, a = rho - R = 0.875, r(x) = sqrt(rho^2 - (L-x)^2) - a,
    //    V = pi [rho^2 L - L^3/3 - a rho^2 asin(L/rho)] = 1.266565e-3 m^3 (integrating r^2),
    //    X_N = L - V/A_base = 0.138736 m (0.4625 L; TIR-33's 0.466 L is the slender limit).
    //  Fins (TIR-33): Cr = 0.2, Ct = 0.1, S = 0.12, X_R = 0.1, l_m = hypot(X_R + Ct/2 - Cr/2, S) = 0.13,
    //    N = 4, R = 0.05: CN_F = [1 + R/(S + R)] 4N (S/d)^2 / (1 + sqrt(1 + (2 l_m/(Cr + Ct))^2))
    //    = 1.294118 x 23.04 / 2.323292 = 12.833697.
    //    X_F = X_B + X_R (Cr + 2Ct)/(3(Cr + Ct)) + (Cr + Ct - Cr Ct/(Cr + Ct))/6 = 1.3 + 0.083333.
    //  Total CN_alpha = 14.833697, CP = (2 x 0.138736 + 12.833697 x 1.383333)/14.833697 = 1.215527 m.
    void handRocketAtLowMach()
    {
        const AeroModel m(handRocket());
        FlightCondition c;
        c.mach = 0;
        c.speed_mps = 1;
        const AeroCoefficients a = m.evaluate(c);
        const double R = 0.05, L = 0.3, rho = (R * R + L * L) / (2 * R), ar = rho - R;
        const double V = M_PI * (rho * rho * L - L * L * L / 3 - ar * rho * rho * std::asin(L / rho));
        const double xN = L - V / (M_PI * R * R);
        const double lm = std::hypot(0.1 + 0.05 - 0.1, 0.12);
        const double cnF = (1 + R / (0.12 + R)) * 4 * 4 * std::pow(0.12 / 0.1, 2)
                           / (1 + std::sqrt(1 + std::pow(2 * lm / 0.3, 2)));
        const double xF = 1.3 + 0.1 * 0.4 / (3 * 0.3) + (0.3 - 0.02 / 0.3) / 6;
        LOFT_COMPARE_REL(xN, 0.138736, 1e-5);  // the closed form itself, as printed above
        LOFT_COMPARE_REL(cnF, 12.833697, 1e-6);
        LOFT_COMPARE_REL(a.cnAlpha, 2 + cnF, 1e-3);
        LOFT_COMPARE_REL(a.cp_m, (2 * xN + cnF * xF) / (2 + cnF), 1e-3);
        LOFT_COMPARE_REL(a.cp_m, 1.215527, 1e-4);

        const auto parts = m.contributions(0, 0);
        QCOMPARE(parts.size(), size_t(3));
        LOFT_COMPARE_REL(parts[0].cnAlpha, 2.0, 1e-9);
        LOFT_COMPARE_REL(parts[0].cp_m, xN, 1e-5);
        LOFT_COMPARE_ABS(parts[1].cnAlpha, 0.0, 1e-12);  // a cylinder carries no Barrowman lift
        LOFT_COMPARE_REL(parts[2].cnAlpha, cnF, 1e-6);
        LOFT_COMPARE_REL(parts[2].cp_m, xF, 1e-6);
    }

    // seed-errata 18: X_R is the leading-edge sweep distance, not the mid-chord line length.
    void errata18FinCp()
    {
        const RocketGeometry g = handRocket();
        const FinAero f(g.fins[0], g.referenceArea_m2(), g.referenceLength_m(), 4);
        const double fromLe = f.cp_m(0.0) - 1.3;
        LOFT_COMPARE_REL(fromLe, 0.1 * 0.4 / 0.9 + (0.3 - 0.02 / 0.3) / 6, 1e-9);  // 0.083333
        QVERIFY(std::abs(fromLe - 0.0966667) > 0.01);  // BIRD's l_m instead of X_R
        // MAC (Barrowman): 2/3 (Cr + Ct - Cr Ct/(Cr + Ct)), at y = S/3 (Cr + 2Ct)/(Cr + Ct).
        LOFT_COMPARE_REL(f.mac_m(), 2.0 / 3.0 * (0.3 - 0.02 / 0.3), 1e-9);
        LOFT_COMPARE_REL(f.macSpanwise_m(), 0.12 / 3 * 0.4 / 0.3, 1e-9);
        LOFT_COMPARE_REL(f.midChordSweep_rad(), std::atan2(0.05, 0.12), 1e-9);
    }

    void noseCnAlphaIsTwo_data()
    {
        QTest::addColumn<int>("shape");
        QTest::addColumn<double>("kappa");
        QTest::newRow("cone") << int(NoseShape::Conical) << 0.0;
        QTest::newRow("secant ogive") << int(NoseShape::Ogive) << 0.5;
        QTest::newRow("tangent ogive") << int(NoseShape::Ogive) << 1.0;
        QTest::newRow("ellipsoid") << int(NoseShape::Ellipsoid) << 0.0;
        QTest::newRow("power 1/2") << int(NoseShape::PowerSeries) << 0.5;
        QTest::newRow("parabolic 3/4") << int(NoseShape::ParabolicSeries) << 0.75;
        QTest::newRow("Von Karman") << int(NoseShape::Haack) << 0.0;
        QTest::newRow("LV-Haack") << int(NoseShape::Haack) << 1.0 / 3.0;
    }
    // CN_alpha = 2 (A_base - 0)/A_ref = 2 for every nose whose base is the reference (eq. 3.19).
    void noseCnAlphaIsTwo()
    {
        QFETCH(int, shape);
        QFETCH(double, kappa);
        const AeroModel m(assemble({noseSegment(static_cast<NoseShape>(shape), kappa, 0.25, 0.04)}));
        FlightCondition c;
        const AeroCoefficients a = m.evaluate(c);
        LOFT_COMPARE_REL(a.cnAlpha, 2.0, 1e-12);
        QVERIFY(a.cp_m > 0 && a.cp_m < 0.25);
    }

    // Closed-form body CPs, X = L - V/A_base: cone V = A L/3 -> 2L/3; half prolate spheroid
    // V = 2/3 A L -> L/3 (Barrowman; both r^2 profiles are polynomials, so exact).
    void bodyCpClosedForms()
    {
        const AeroModel cone(assemble({noseSegment(NoseShape::Conical, 0, 0.4, 0.05)}));
        LOFT_COMPARE_REL(cone.evaluate({}).cp_m, 2.0 * 0.4 / 3.0, 1e-9);
        const AeroModel ell(assemble({noseSegment(NoseShape::Ellipsoid, 0, 0.3, 0.05)}));
        LOFT_COMPARE_REL(ell.evaluate({}).cp_m, 0.1, 1e-7);
    }

    // Conical boat tail from r1 = 0.05 to r2 = 0.035 over 0.1 m at x0 = 1.0:
    // CN_alpha = 2 pi (r2^2 - r1^2)/A_ref (negative), V = pi L (r1^2 + r1 r2 + r2^2)/3,
    // X = x0 + (L A2 - V)/(A2 - A1).
    void boattailClosedForm()
    {
        const double r1 = 0.05, r2 = 0.035, L = 0.1;
        const RocketGeometry g = assemble({noseSegment(NoseShape::Ogive, 1, 0.3, 0.05),
                                           tubeSegment(0.3, 0.7, 0.05),
                                           transitionSegment(NoseShape::Conical, 0, 1.0, L, r1, r2)});
        const auto parts = AeroModel(g).contributions(0, 0);
        const double a1 = M_PI * r1 * r1, a2 = M_PI * r2 * r2;
        const double V = M_PI * L * (r1 * r1 + r1 * r2 + r2 * r2) / 3;
        LOFT_COMPARE_REL(parts[2].cnAlpha, 2 * (a2 - a1) / a1, 1e-12);
        LOFT_COMPARE_REL(parts[2].cp_m, 1.0 + (L * a2 - V) / (a2 - a1), 1e-9);
    }

    // Half-ellipse fin (the model's 64-gon), root Cr, span s: A = pi Cr s/4, MAC = 8 Cr/(3 pi),
    // y_MAC = 4 s/(3 pi), MAC leading edge Cr (1/2 - 4/(3 pi)), so the quarter-MAC CP is at
    // Cr (1/2 - 2/(3 pi)) from the root LE; mid-chord sweep 0, so eq. 3.40 with cos = 1.
    // The polygon is inscribed, so agreement is to its discretisation (~1e-3).
    void ellipticalFin()
    {
        EllipticalFinSet e;
        e.setProperty(EllipticalFinSet::RootChord, 0.12);
        e.setProperty(EllipticalFinSet::Span, 0.08);
        const double cr = 0.12, s = 0.08, rt = 0.04;
        const FinGeometry fg = finSet(e.planform(), 3, 0.5, rt);
        const double aref = M_PI * rt * rt;
        const FinAero f(fg, aref, 2 * rt, 3);
        LOFT_COMPARE_REL(f.area_m2(), M_PI * cr * s / 4, 2e-3);
        LOFT_COMPARE_REL(f.mac_m(), 8 * cr / (3 * M_PI), 2e-3);
        LOFT_COMPARE_REL(f.macSpanwise_m(), 4 * s / (3 * M_PI), 2e-3);
        LOFT_COMPARE_REL(f.cp_m(0) - 0.5, cr * (0.5 - 2 / (3 * M_PI)), 2e-3);
        LOFT_COMPARE_ABS(f.midChordSweep_rad(), 0.0, 1e-9);
        const double afin = M_PI * cr * s / 4;
        const double cn1 = 2 * M_PI * s * s / aref / (1 + std::sqrt(1 + std::pow(s * s / afin, 2)));
        LOFT_COMPARE_REL(f.singleFinCnAlphaLinear(0), cn1, 3e-3);
        // Roll sum, techdoc eq. 3.71: Cr (pi/4 r^2 s + 2/3 r s^2 + pi/16 s^3).
        LOFT_COMPARE_REL(f.rollSumSquare(),
                         cr * (M_PI / 4 * rt * rt * s + 2.0 / 3 * rt * s * s + M_PI / 16 * s * s * s), 3e-3);
    }

    // A jagged free-form fin: the MAC integrals take the chord from leading to trailing edge, gap
    // included (techdoc Fig. 3.3), while the normal force uses the real area.
    void jaggedFreeformFin()
    {
        // A 0.1 x 0.06 rectangle with a slot 0.02 wide (x 0.04 .. 0.06) cut down from the tip to
        // y = 0.02: above that a chordwise line crosses two separate pieces of fin.
        const FinPlanform p = makePlanform({{0, 0}, {0, 0.06}, {0.04, 0.06}, {0.04, 0.02},
                                            {0.06, 0.02}, {0.06, 0.06}, {0.1, 0.06}, {0.1, 0}});
        const FinAero f(finSet(p, 3, 1.0, 0.05), M_PI * 0.0025, 0.1, 3);
        LOFT_COMPARE_REL(f.area_m2(), 0.006 - 0.02 * 0.04, 1e-12);
        LOFT_COMPARE_REL(f.mac_m(), 0.1, 1e-9);  // the envelope is the full rectangle
        LOFT_COMPARE_REL(f.cp_m(0), 1.025, 1e-9);
    }

    // Fin-count interference (techdoc eq. 3.54): six fins give 1.37 and eight 1.62 times the normal
    // force of four (0.913 x 6/4, 0.810 x 8/4).
    void finCountInterference()
    {
        auto finCna = [](int n) { return AeroModel(handRocket(n)).contributions(0, 0)[2].cnAlpha; };
        const double four = finCna(4);
        LOFT_COMPARE_REL(finCna(3) / four, 0.75, 1e-12);
        LOFT_COMPARE_REL(finCna(5) / four, 0.948 * 5 / 4, 1e-12);
        LOFT_COMPARE_REL(finCna(6) / four, 0.913 * 6 / 4, 1e-12);
        LOFT_COMPARE_REL(finCna(8) / four, 0.810 * 8 / 4, 1e-12);
    }

    // Eq. 3.54 counts the fins of the sets on the same body part whose root chords overlap
    // (OpenRocket's FinSetCalc counts the sets of the fins' own parent): two 3-fin sets over the
    // same stretch of one tube are 6 parallel fins, 0.913 each; on two different parts (a joint
    // between tubes, chords touching there) each set is 3 fins, factor 1.
    void finCountInterferencePerBodyPart()
    {
        RocketGeometry g = handRocket(3);
        g.fins.push_back(g.fins[0]);
        g.fins[1].name = "Other fins";
        auto finCna = [&](std::uintptr_t mountA, std::uintptr_t mountB) {
            g.fins[0].mountId = mountA;
            g.fins[1].mountId = mountB;
            return AeroModel(g).contributions(0, 0)[2].cnAlpha;
        };
        const double apart = finCna(1, 2), together = finCna(1, 1);
        LOFT_COMPARE_REL(together / apart, 0.913, 1e-12);
        LOFT_COMPARE_REL(finCna(0, 2) / apart, 0.913, 1e-12);  // a part not known counts with all
    }

    // Body-fin interference K_T(B) = 1 + r/(s + r) (eq. 3.56).
    void bodyInterference()
    {
        RocketGeometry g = handRocket();
        const FinAero on(g.fins[0], g.referenceArea_m2(), 0.1, 4);
        g.fins[0].bodyRadius_m = 0;
        const FinAero off(g.fins[0], g.referenceArea_m2(), 0.1, 4);
        LOFT_COMPARE_REL(on.cnAlpha(0, 0) / off.cnAlpha(0, 0), 1 + 0.05 / 0.17, 1e-9);
    }

    // The CP from evaluate() is the CN_alpha-weighted mean of the contributions (eq. 3.29).
    void evaluateMatchesContributions()
    {
        const AeroModel m(handRocket());
        for (double mach : {0.0, 0.4, 1.2, 2.5})
            for (double alpha : {0.0, 0.05, 0.3}) {
                FlightCondition c;
                c.mach = mach;
                c.alpha_rad = alpha;
                c.speed_mps = 300;
                const AeroCoefficients a = m.evaluate(c);
                double cna = 0, mom = 0;
                for (const auto& p : m.contributions(mach, alpha)) {
                    cna += p.cnAlpha;
                    mom += p.cnAlpha * p.cp_m;
                }
                LOFT_COMPARE_REL(a.cp_m, mom / cna, 1e-9);
                if (alpha > 0)
                    LOFT_COMPARE_REL(a.cn, cna * alpha, 1e-9);
                else
                    LOFT_COMPARE_REL(a.cnAlpha, cna, 1e-9);
            }
    }
};

QTEST_APPLESS_MAIN(TestBarrowman)
#include "test_barrowman.moc"
