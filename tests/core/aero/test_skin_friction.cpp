// Skin friction coefficient branches (Barrowman 1967 via the BIRD thesis eq. 28 as corrected in
// seed-errata; roughness limit and compressibility from OpenRocket techdoc 3.4.2).
#include "NearCompare.h"
#include "aero/SkinFriction.h"

#include <QtTest>
#include <cmath>

using namespace loft;

namespace {
double rc() { return 5e5; }
// Prandtl-Schlichting transitional law with the laminar run up to Rc, constants at Rc.
double transitionalByHand(double re)
{
    return 0.074 / std::pow(re, 0.2) - rc() / re * (0.074 / std::pow(rc(), 0.2) - 1.328 / std::sqrt(rc()));
}
} // namespace

class TestSkinFriction : public QObject {
    Q_OBJECT

private slots:
    void laminarBranch()
    {
        for (double re : {1e4, 1e5, 4.9e5}) {
            LOFT_COMPARE_REL(friction::coefficient(re, 0, 0), 1.328 / std::sqrt(re), 1e-12);
            LOFT_COMPARE_REL(friction::laminar(re), 1.328 / std::sqrt(re), 1e-15);
        }
        // Below Re 1e4 the value at 1e4 (techdoc 3.4.2).
        LOFT_COMPARE_REL(friction::coefficient(100, 0, 0), 0.01328, 1e-12);
        LOFT_COMPARE_REL(friction::coefficient(0, 0, 0), 0.01328, 1e-12);
    }

    // Transitional: 0.074/Re^0.2 - (Rc/Re)(0.074/Rc^0.2 - 1.328/sqrt(Rc)), constants at Rc = 5e5.
    // At Re = 1e6: 0.0046691 - 0.5 (0.0053633 - 0.0018781) = 0.0029265. BIRD evaluated the bracket
    // at Re (seed-errata 10), giving 0.0029985.
    void transitionalBranchErrata10()
    {
        LOFT_COMPARE_REL(friction::coefficient(1e6, 0, 0), transitionalByHand(1e6), 1e-12);
        LOFT_COMPARE_REL(friction::coefficient(1e6, 0, 0), 0.0029265, 1e-4);
        const double bird = 0.074 / std::pow(1e6, 0.2)
                            - 0.5 * (0.074 / std::pow(1e6, 0.2) - 1.328 / std::sqrt(1e6));
        QVERIFY(std::abs(friction::coefficient(1e6, 0, 0) / bird - 1) > 0.02);
        // Continuous with the laminar branch at Rc, and the fully turbulent 1/5-power law at high Re.
        LOFT_COMPARE_REL(friction::transitional(rc()), friction::laminar(rc()), 1e-12);
        LOFT_COMPARE_REL(friction::coefficient(1e9, 0, 0), 0.074 / std::pow(1e9, 0.2), 2e-3);
    }

    // Rough limit: Rcrit = 51 (Rs/L)^-1.039, above it C_f = 0.032 (Rs/L)^0.2 (techdoc eq. 3.79-3.80).
    // 60 um paint on a 1.5 m rocket: Rs/L = 4e-5, Rcrit = 1.893e6, C_f,rough = 4.2224e-3.
    void roughLimitAboveCriticalRe()
    {
        const double ratio = 60e-6 / 1.5;
        const double rcrit = 51 * std::pow(ratio, -1.039);
        const double rough = 0.032 * std::pow(ratio, 0.2);
        LOFT_COMPARE_REL(friction::roughCriticalRe(ratio), rcrit, 1e-12);
        LOFT_COMPARE_REL(rcrit, 1.893e6, 1e-3);
        LOFT_COMPARE_REL(rough, 4.2224e-3, 1e-4);
        for (double k : {1.0, 1.5, 5.0, 100.0})
            LOFT_COMPARE_REL(friction::coefficient(k * rcrit, 0, ratio), rough, 1e-12);
        // Well below Rcrit the smooth law holds.
        LOFT_COMPARE_REL(friction::coefficient(0.4 * rcrit, 0, ratio), transitionalByHand(0.4 * rcrit), 1e-12);
        // A mirror finish (Rs = 0) has no rough limit.
        LOFT_COMPARE_REL(friction::coefficient(1e8, 0, 0), transitionalByHand(1e8), 1e-12);
    }

    // Inside the join the weight is smoothstep(log2(Re / (Rcrit / 2))) (SkinFriction.h): at
    // Re = Rcrit / sqrt(2) it is 1/2, at Re = 2^0.25 Rcrit / 2 it is 3/16 - 2/64 = 5/32, between the
    // smooth law and the rough limit (Mach 0: no compressibility factor).
    void roughBlendWeights()
    {
        const double ratio = 60e-6 / 1.5;
        const double rcrit = 51 * std::pow(ratio, -1.039), rough = 0.032 * std::pow(ratio, 0.2);
        const double reHalf = rcrit / std::sqrt(2.0), reQuarter = 0.5 * rcrit * std::pow(2.0, 0.25);
        const double half = transitionalByHand(reHalf) + 0.5 * (rough - transitionalByHand(reHalf));
        const double quarter = transitionalByHand(reQuarter) + 5.0 / 32 * (rough - transitionalByHand(reQuarter));
        LOFT_COMPARE_REL(friction::coefficient(reHalf, 0, ratio), half, 1e-12);
        LOFT_COMPARE_REL(friction::coefficient(reQuarter, 0, ratio), quarter, 1e-12);
        // The hot path's form (ln Re and the surface's constants given) is the same function.
        const friction::RoughSurface surface = friction::roughSurface(ratio);
        const double lnRe = std::log(reQuarter);
        LOFT_COMPARE_REL(friction::coefficientFast(friction::smoothIncompressible(reQuarter, lnRe), reQuarter,
                                                   lnRe, 1.0, 1.0, surface),
                         quarter, 1e-12);
    }

    // The step up to the rough value is spread over Rcrit/2..Rcrit: no jump in Re.
    void continuousInReynolds()
    {
        const double ratio = 60e-6 / 1.5;
        double prev = friction::coefficient(1e5, 0.3, ratio);
        for (double re = 1e5 * 1.001; re < 1e8; re *= 1.001) {
            const double cf = friction::coefficient(re, 0.3, ratio);
            QVERIFY2(std::abs(cf / prev - 1) < 2e-3, qPrintable(QString("jump at Re %1").arg(re)));
            prev = cf;
        }
    }

    // Compressibility (eq. 3.82-3.84) on the turbulent and rough values.
    void compressibility()
    {
        LOFT_COMPARE_REL(friction::smoothCompressibility(0.5), 1 - 0.1 * 0.25, 1e-12);
        LOFT_COMPARE_REL(friction::roughCompressibility(0.5), 1 - 0.1 * 0.25, 1e-12);
        LOFT_COMPARE_REL(friction::smoothCompressibility(2.0), std::pow(1 + 0.15 * 4, -0.58), 1e-12);
        LOFT_COMPARE_REL(friction::roughCompressibility(2.0), 1 / (1 + 0.18 * 4), 1e-12);
        // The rough value is not used below the turbulent one: at M 3 and 2 Rcrit the corrected
        // rough 4.2224e-3/2.62 falls under the corrected smooth value, which is then kept.
        const double ratio = 60e-6 / 1.5, re = 2 * friction::roughCriticalRe(ratio);
        const double smooth = transitionalByHand(re) * std::pow(1 + 0.15 * 9, -0.58);
        const double rough = 0.032 * std::pow(ratio, 0.2) / (1 + 0.18 * 9);
        LOFT_COMPARE_REL(friction::coefficient(re, 3.0, ratio), std::max(smooth, rough), 1e-12);
        // Continuous through the M 0.9-1.1 join.
        for (double m = 0.8; m < 1.2; m += 0.001) {
            QVERIFY(std::abs(friction::smoothCompressibility(m + 0.001) / friction::smoothCompressibility(m) - 1) < 1e-3);
            QVERIFY(std::abs(friction::roughCompressibility(m + 0.001) / friction::roughCompressibility(m) - 1) < 2e-3);
        }
    }
};

QTEST_APPLESS_MAIN(TestSkinFriction)
#include "test_skin_friction.moc"
