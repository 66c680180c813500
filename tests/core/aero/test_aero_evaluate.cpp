// AeroModel::evaluate() on bad and extreme input (never NaN, clamped as documented) and its cost
// (reported, not asserted as a time).
#include "AeroTestRockets.h"
#include "NearCompare.h"
#include "aero/AeroModel.h"

#include <QtTest>
#include <chrono>
#include <ctime>
#include <cmath>
#include <limits>

using namespace loft;
using namespace loft::test;

namespace {
bool allFinite(const AeroCoefficients& a)
{
    for (double v : {a.cn, a.cnAlpha, a.cp_m, a.ca, a.cd0, a.cdFriction, a.cdPressure, a.cdBase,
                     a.cdParasitic, a.cmDamping, a.clForcing, a.clDamping})
        if (!std::isfinite(v))
            return false;
    return true;
}
} // namespace

class TestAeroEvaluate : public QObject {
    Q_OBJECT

private slots:
    void badInputStaysFinite()
    {
        RocketGeometry g = handRocket();
        g.fins[0].cant_rad = 0.02;
        const AeroModel m(g, 0.02);
        const double nan = std::numeric_limits<double>::quiet_NaN();
        const double inf = std::numeric_limits<double>::infinity();
        for (double mach : {nan, -1.0, 0.0, 1.0, 7.99, 8.0, 50.0, inf})
            for (double alpha : {nan, -0.5, 0.0, M_PI / 2, M_PI, 4.0})
                for (double speed : {nan, -5.0, 0.0, 1e-9, 300.0})
                    for (double rate : {0.0, 1e3, nan}) {
                        FlightCondition c;
                        c.mach = mach;
                        c.alpha_rad = alpha;
                        c.speed_mps = speed;
                        c.rollRate_radps = rate;
                        c.pitchRate_radps = rate;
                        c.kinematicViscosity = speed;  // garbage too
                        c.motorBurning = speed > 0;
                        const AeroCoefficients a = m.evaluate(c);
                        QVERIFY2(allFinite(a), qPrintable(QString("M %1 a %2 v %3 w %4").arg(mach).arg(alpha).arg(speed).arg(rate)));
                        QVERIFY(a.cmDamping >= 0 && a.clDamping >= 0 && a.ca >= 0);
                    }
        // Above the table's end the coefficients are held.
        FlightCondition hi, top;
        hi.mach = 12;
        top.mach = AeroModel::kMachMax;
        hi.speed_mps = top.speed_mps = 2700;
        LOFT_COMPARE_REL(m.evaluate(hi).cnAlpha, m.evaluate(top).cnAlpha, 1e-12);
        // No speed given: taken as mach x 340.29 m/s.
        FlightCondition a, b;
        a.mach = b.mach = 0.5;
        b.speed_mps = 0.5 * 340.29;
        LOFT_COMPARE_REL(m.evaluate(a).cd0, m.evaluate(b).cd0, 1e-12);
    }

    // A caller's sin(alpha) (FlightCondition::sinAlpha, the flight's |v_perp| / V) is the sine
    // evaluate would take: the same coefficients to rounding; outside [0, 1] or NaN it is ignored.
    // The normal force is C_N,alpha sin(alpha) + lift sin^2(alpha) plus the fins: a wrong sine
    // shows in C_N at once.
    void givenSineOfAlpha()
    {
        const AeroModel m(handRocket());
        for (double alpha : {0.0, 1e-6, 0.05, 0.3, M_PI / 2, 2.5, M_PI}) {
            FlightCondition own, given;
            own.mach = given.mach = 0.6;
            own.speed_mps = given.speed_mps = 200;
            own.alpha_rad = given.alpha_rad = alpha;
            given.sinAlpha = std::sin(alpha);
            const AeroCoefficients a = m.evaluate(own), b = m.evaluate(given);
            QCOMPARE(b.cn, a.cn);
            QCOMPARE(b.cp_m, a.cp_m);
            QCOMPARE(b.ca, a.ca);
            for (double bad : {-0.1, 1.5, std::numeric_limits<double>::quiet_NaN()}) {
                given.sinAlpha = bad;
                QCOMPARE(m.evaluate(given).cn, a.cn);
            }
        }
        // And it is used: half the sine at 0.3 rad gives another normal force.
        FlightCondition c;
        c.mach = 0.6;
        c.speed_mps = 200;
        c.alpha_rad = 0.3;
        const double cn = m.evaluate(c).cn;
        c.sinAlpha = 0.5 * std::sin(0.3);
        QVERIFY(std::abs(m.evaluate(c).cn / cn - 1) > 0.1);
    }

    // Between table rows evaluate() interpolates linearly; against the direct build-up the error
    // stays small (0.005 Mach steps).
    void tableMatchesDirectBuildUp()
    {
        const AeroModel m(handRocket());
        const AeroBuildUp& b = m.buildUp();
        for (double mach = 0.0013; mach < 3; mach += 0.0371) {
            FlightCondition c;
            c.mach = mach;
            c.speed_mps = 300;
            const AeroCoefficients a = m.evaluate(c);
            LOFT_COMPARE_REL(a.cdPressure, b.pressureDrag(mach), 2e-3);
            LOFT_COMPARE_REL(a.cnAlpha, b.bodyCnAlpha() + b.fins()[0].cnAlpha(mach, 0), 1e-3);
        }
    }

    void costPerCall()
    {
        RocketGeometry g = handRocket();
        g.fins[0].cant_rad = 0.01;
        const AeroModel m(g, 0.019);
        FlightCondition c;
        c.speed_mps = 250;
        c.rollRate_radps = 3;
        c.pitchRate_radps = 0.4;
        c.cg_m = 0.9;
        c.motorBurning = true;
        const int n = 1000000;
        double sink = 0;
        // CPU time of this process as well as wall time: the build machine is shared, and the
        // wall clock then counts time spent waiting for a core.
        const std::clock_t c0 = std::clock();
        const auto t0 = std::chrono::steady_clock::now();
        for (int i = 0; i < n; ++i) {
            c.mach = 0.05 + 0.0021 * (i % 1000);
            c.alpha_rad = 0.0007 * (i % 113);
            const AeroCoefficients a = m.evaluate(c);
            sink += a.ca + a.cn + a.cp_m;
        }
        const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() / n;
        const double cpuNs = 1e9 * double(std::clock() - c0) / CLOCKS_PER_SEC / n;
        const auto t1 = std::chrono::steady_clock::now();
        for (int i = 0; i < 20; ++i)
            sink += AeroModel(g, 0.019).geometry().length_m;
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count() / 20;
        qInfo("AeroModel::evaluate: %.1f ns per call (CPU), %.1f ns wall; construction %.2f ms wall",
              cpuNs, ns, ms);
        QVERIFY(std::isfinite(sink));
    }
};

QTEST_APPLESS_MAIN(TestAeroEvaluate)
#include "test_aero_evaluate.moc"
