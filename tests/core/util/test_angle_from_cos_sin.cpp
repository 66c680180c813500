// util/AngleFromCosSin.h against libm: the series branch is asin to rounding (the series'
// truncation, 0.0065 x^24, is below a quarter of the last bit at x < 1/4: Abramowitz & Stegun
// 4.4.40), the branch past it is std::acos bit for bit, and the two meet at the limit.
#include "util/AngleFromCosSin.h"

#include <QtTest>

#include <cmath>
#include <limits>

using namespace loft;

namespace {
// Distance in units of the last place of `exact`.
double ulps(double got, double exact)
{
    return std::abs(got - exact) / (std::nextafter(std::abs(exact), INFINITY) - std::abs(exact));
}
} // namespace

class TestAngleFromCosSin : public QObject {
    Q_OBJECT
private slots:
    void coefficientsAreTheSeries()
    {
        // c_0..c_4 of asin x = x + x^3/6 + 3x^5/40 + 5x^7/112 + 35x^9/1152 (A&S 4.4.40).
        QCOMPARE(detail::kAsinSeries[0], 1.0);
        QCOMPARE(detail::kAsinSeries[1], 1.0 / 6);
        QCOMPARE(detail::kAsinSeries[2], 3.0 / 40);
        QCOMPARE(detail::kAsinSeries[3], 5.0 / 112);
        QCOMPARE(detail::kAsinSeries[4], 35.0 / 1152);
        // c_11 = C(22, 11) / 4^11 / 23 = 705432 / 4194304 / 23.
        QCOMPARE(detail::kAsinSeries[11], 705432.0 / 4194304.0 / 23.0);
    }

    void smallAnglesAreAsinToRounding()
    {
        double worst = 0;
        for (int i = 1; i <= 200000; ++i) {
            const double s = kAngleSeriesLimit * i / 200001.0;
            worst = std::max(worst, ulps(asinSmall(s), std::asin(s)));
        }
        qInfo("worst |asinSmall - asin| %.2f ulp", worst);
        QVERIFY2(worst <= 3.0, qPrintable(QString::number(worst)));
        QCOMPARE(asinSmall(0.0), 0.0);
        QCOMPARE(asinSmall(1e-300), 1e-300);
    }

    void agreesWithAcosOfTheCosine()
    {
        // A unit direction at angle a: the angle from (cos a, sin a) is a, on both sides of the
        // limit and past pi/2 (c < 0), as acos gives it from the cosine (whose own rounding,
        // near a = 0, is the larger error: hence the absolute bound).
        for (int i = 0; i <= 18000; ++i) {
            const double a = M_PI * i / 18000.0;
            const double got = angleFromCosSin(std::cos(a), std::abs(std::sin(a)));
            QVERIFY2(std::abs(got - a) <= 4e-15 * std::max(1.0, a), qPrintable(QString("a %1: %2").arg(a, 0, 'g', 17).arg(got, 0, 'g', 17)));
        }
    }

    void pastTheLimitIsAcosBitForBit()
    {
        for (double c : {0.96, 0.5, 0.0, -0.3, -0.999})
            QCOMPARE(angleFromCosSin(c, std::sqrt(1 - c * c)), std::acos(c));
        // A sine that is no sine falls back to acos too.
        QCOMPARE(angleFromCosSin(0.5, -1.0), std::acos(0.5));
        QCOMPARE(angleFromCosSin(0.5, std::numeric_limits<double>::quiet_NaN()), std::acos(0.5));
        QVERIFY(std::isnan(angleFromCosSin(std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN())));
    }

    void continuousAtTheLimit()
    {
        const double below = std::nextafter(kAngleSeriesLimit, 0.0);
        const double c = std::sqrt(1 - kAngleSeriesLimit * kAngleSeriesLimit);
        const double a = angleFromCosSin(c, below), b = angleFromCosSin(c, kAngleSeriesLimit);
        QVERIFY2(std::abs(a - b) < 1e-15, qPrintable(QString("%1 %2").arg(a, 0, 'g', 17).arg(b, 0, 'g', 17)));
        // Backwards (c < 0): pi - asin.
        QVERIFY(std::abs(angleFromCosSin(-c, below) - (M_PI - b)) < 1e-15);
    }
};

QTEST_GUILESS_MAIN(TestAngleFromCosSin)
#include "test_angle_from_cos_sin.moc"
