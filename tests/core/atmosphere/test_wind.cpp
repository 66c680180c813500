// Wind: meteorological direction convention, profile interpolation of vector components,
// CSV readers, and seeded pink-noise turbulence (OpenRocket techdoc 4.1.2).
#include "atmosphere/PinkNoise.h"
#include "atmosphere/Wind.h"

#include "ExpectInputError.h"
#include "NearCompare.h"
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <complex>
#include <fstream>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

using namespace loft;
using loft::test::writeFile;

namespace {
// In-place radix-2 FFT (n a power of two), for the spectral estimate below.
void fft(std::vector<std::complex<double>>& x)
{
    const size_t n = x.size();
    for (size_t i = 1, j = 0; i < n; ++i) {
        size_t bit = n >> 1;
        for (; j & bit; bit >>= 1)
            j ^= bit;
        j ^= bit;
        if (i < j)
            std::swap(x[i], x[j]);
    }
    for (size_t len = 2; len <= n; len <<= 1) {
        const std::complex<double> w = std::polar(1.0, -2 * M_PI / static_cast<double>(len));
        for (size_t i = 0; i < n; i += len) {
            std::complex<double> wk = 1;
            for (size_t k = 0; k < len / 2; ++k) {
                const std::complex<double> a = x[i + k], b = x[i + k + len / 2] * wk;
                x[i + k] = a + b;
                x[i + k + len / 2] = a - b;
                wk *= w;
            }
        }
    }
}

// Welch estimate (Hann window, non-overlapping segments) of the one-sided spectrum, then the
// least-squares slope of log10 S against log10 f over [f1, f2].
double spectralSlope(const std::vector<double>& x, double fs, double f1, double f2)
{
    const size_t seg = 1024;
    std::vector<double> psd(seg / 2 + 1, 0.0);
    size_t count = 0;
    for (size_t start = 0; start + seg <= x.size(); start += seg, ++count) {
        std::vector<std::complex<double>> buf(seg);
        double mean = 0;
        for (size_t i = 0; i < seg; ++i)
            mean += x[start + i];
        mean /= seg;
        for (size_t i = 0; i < seg; ++i)
            buf[i] = (x[start + i] - mean) * (0.5 - 0.5 * std::cos(2 * M_PI * static_cast<double>(i) / seg));
        fft(buf);
        for (size_t k = 0; k < psd.size(); ++k)
            psd[k] += std::norm(buf[k]);
    }
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int m = 0;
    for (size_t k = 1; k < psd.size(); ++k) {
        const double f = static_cast<double>(k) * fs / seg;
        if (f < f1 || f > f2)
            continue;
        const double lx = std::log10(f), ly = std::log10(psd[k] / static_cast<double>(count));
        sx += lx;
        sy += ly;
        sxx += lx * lx;
        sxy += lx * ly;
        ++m;
    }
    return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}
} // namespace

class TestWind : public QObject {
    Q_OBJECT

private slots:
    void directionConvention_data()
    {
        QTest::addColumn<double>("from");
        QTest::addColumn<double>("east");
        QTest::addColumn<double>("north");
        const double v = 6.0, d = v / std::sqrt(2.0);
        QTest::newRow("from north blows south") << 0.0 << 0.0 << -v;
        QTest::newRow("from east blows west") << 90.0 << -v << 0.0;
        QTest::newRow("from south blows north") << 180.0 << 0.0 << v;
        QTest::newRow("from west blows east") << 270.0 << v << 0.0;
        QTest::newRow("from north-east") << 45.0 << -d << -d;
        QTest::newRow("from 360 = north") << 360.0 << 0.0 << -v;
        QTest::newRow("from -90 = 270") << -90.0 << v << 0.0;
    }
    void directionConvention()
    {
        QFETCH(double, from);
        QFETCH(double, east);
        QFETCH(double, north);
        const WindModel w = WindModel::constant(6.0, from);
        for (double h : {0.0, 100.0, 5000.0}) {
            const WindSample s = w.velocityAt(h, 3.0);
            LOFT_COMPARE_ABS(s.east_mps, east, 1e-12);
            LOFT_COMPARE_ABS(s.north_mps, north, 1e-12);
        }
        LOFT_COMPARE_REL(w.meanSpeedAt(50.0), 6.0, 1e-14);
    }

    void none()
    {
        const WindModel w = WindModel::none().withTurbulence(0.3, 1);
        const WindSample s = w.velocityAt(100.0, 12.0);
        QCOMPARE(s.east_mps, 0.0);
        QCOMPARE(s.north_mps, 0.0);
        QCOMPARE(w.meanSpeedAt(10.0), 0.0);
        QCOMPARE(WindModel().velocityAt(10.0, 1.0).north_mps, 0.0);
    }

    void tableInterpolatesComponents()
    {
        // 4 m/s from west at 0 m (east +4), 8 m/s from north at 100 m (north -8). Given unsorted.
        const WindModel w = WindModel::table({100.0, 0.0}, {8.0, 4.0}, {0.0, 270.0});
        const WindSample mid = w.velocityAt(50.0, 0.0);
        LOFT_COMPARE_ABS(mid.east_mps, 2.0, 1e-12);
        LOFT_COMPARE_ABS(mid.north_mps, -4.0, 1e-12);
        LOFT_COMPARE_REL(w.meanSpeedAt(50.0), std::sqrt(20.0), 1e-12); // |vector|, not (4+8)/2
        const WindSample quarter = w.velocityAt(25.0, 0.0);
        LOFT_COMPARE_ABS(quarter.east_mps, 3.0, 1e-12);
        LOFT_COMPARE_ABS(quarter.north_mps, -2.0, 1e-12);
        // Ends held.
        LOFT_COMPARE_ABS(w.velocityAt(-10.0, 0.0).east_mps, 4.0, 1e-12);
        LOFT_COMPARE_ABS(w.velocityAt(3000.0, 0.0).north_mps, -8.0, 1e-12);
    }

    void tableAcrossNorth()
    {
        // 350 deg and 10 deg at 10 m/s: halfway the wind is from north, speed 10 cos 10 deg.
        // Interpolating the angle would give a wind from the south.
        const WindModel w = WindModel::table({0.0, 200.0}, {10.0, 10.0}, {350.0, 10.0});
        const WindSample s = w.velocityAt(100.0, 0.0);
        LOFT_COMPARE_ABS(s.east_mps, 0.0, 1e-12);
        LOFT_COMPARE_ABS(s.north_mps, -10.0 * std::cos(10.0 * M_PI / 180.0), 1e-12);
    }

    void tableRejectsBadInput()
    {
        QVERIFY_THROWS_EXCEPTION(InputError, WindModel::table({0.0, 10.0}, {1.0}, {0.0, 0.0}));
        QVERIFY_THROWS_EXCEPTION(InputError, WindModel::table({}, {}, {}));
        QVERIFY_THROWS_EXCEPTION(InputError, WindModel::table({0.0, 0.0}, {1.0, 2.0}, {0.0, 0.0}));
        QVERIFY_THROWS_EXCEPTION(InputError, WindModel::constant(-1.0, 0.0));
        QVERIFY_THROWS_EXCEPTION(InputError, WindModel::constant(std::nan(""), 0.0));
        QVERIFY_THROWS_EXCEPTION(InputError, WindModel::constant(5.0, std::numeric_limits<double>::infinity()));
        QVERIFY_THROWS_EXCEPTION(InputError, WindModel::constant(5.0, 1e308));
        QVERIFY_THROWS_EXCEPTION(InputError, WindModel::constant(5.0, -360.5));
        // One full turn either way is still a direction: from -360 deg is from north.
        LOFT_COMPARE_ABS(WindModel::constant(5.0, -360.0).velocityAt(0.0, 0.0).north_mps, -5.0, 1e-12);
        QVERIFY_THROWS_EXCEPTION(InputError, WindModel::constant(5.0, 0.0).withTurbulence(1.5, 1));
        QVERIFY_THROWS_EXCEPTION(InputError, WindModel::constant(5.0, 0.0).withTurbulence(0.1, 1, 0.0));
    }

    void csvWithHeader()
    {
        QTemporaryDir dir;
        const std::string path = writeFile(dir, "wind.csv",
                                           "\xEF\xBB\xBF" "altitude_m,speed_kt,direction_deg,gust_kt\r\n"
                                           "500,20,180,25\r\n"
                                           "0,10,270,15\r\n");
        Warnings warnings;
        const WindModel w = WindModel::fromCsv(path, &warnings);
        QCOMPARE(warnings.size(), size_t(1));
        const double kt = 1852.0 / 3600.0;
        LOFT_COMPARE_ABS(w.velocityAt(0.0, 0.0).east_mps, 10 * kt, 1e-12);
        LOFT_COMPARE_ABS(w.velocityAt(250.0, 0.0).east_mps, 5 * kt, 1e-12);
        LOFT_COMPARE_ABS(w.velocityAt(250.0, 0.0).north_mps, 10 * kt, 1e-12);
    }

    void csvWithoutHeader()
    {
        QTemporaryDir dir;
        const std::string path = writeFile(dir, "wind.csv", "0 3 90\n1000 9 90\n");
        const WindModel w = WindModel::fromCsv(path);
        LOFT_COMPARE_ABS(w.velocityAt(500.0, 0.0).east_mps, -6.0, 1e-12);
    }

    void csvErrors_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<int>("line");
        QTest::addColumn<QString>("field");
        QTest::newRow("bad speed") << "0,3,90\n100,x,90\n" << 2 << "speed_mps";
        QTest::newRow("negative speed") << "altitude_m,speed_mps,direction_deg\n0,3,90\n100,-2,90\n" << 3 << "speed_mps";
        QTest::newRow("two columns") << "0,3\n100,4\n" << 1 << "";
        QTest::newRow("repeated altitude") << "0,3,90\n100,4,90\n100,5,90\n" << 3 << "altitude_m";
        QTest::newRow("no direction column") << "altitude_m,speed_mps\n0,3\n" << 1 << "";
        // Found by fuzzing (issue 15): a finite but huge direction gave NaN components, and a
        // header without rows threw without the file's name.
        QTest::newRow("direction 1e308") << "0,3,1e308\n" << 1 << "direction_deg";
        QTest::newRow("direction 361") << "altitude_m,speed_mps,direction_deg\n0,3,361\n" << 2 << "direction_deg";
        QTest::newRow("header and no rows") << "altitude_m,speed_mps,direction_deg\n" << 1 << "";
    }
    void csvErrors()
    {
        QFETCH(QString, text);
        QFETCH(int, line);
        QFETCH(QString, field);
        QTemporaryDir dir;
        const std::string path = writeFile(dir, "bad.csv", text.toStdString());
        test::verifyInputErrorAt([&] { WindModel::fromCsv(path); }, path, line, field);
    }

    void soundingWindIsAboveSite()
    {
        QTemporaryDir dir;
        const std::string path = writeFile(dir, "sounding.csv",
                                           "altitude_m,temperature_K,pressure_Pa,wind_speed_mps,wind_direction_deg\n"
                                           "1200,290,88000,2,270\n"
                                           "2200,284,78000,12,270\n");
        const WindModel w = WindModel::fromSoundingCsv(path, 1200.0);
        LOFT_COMPARE_ABS(w.velocityAt(0.0, 0.0).east_mps, 2.0, 1e-12);
        LOFT_COMPARE_ABS(w.velocityAt(500.0, 0.0).east_mps, 7.0, 1e-12);
    }

    void turbulenceDeterministic()
    {
        const WindModel base = WindModel::constant(8.0, 300.0);
        const WindModel a = base.withTurbulence(0.2, 12345);
        const WindModel b = base.withTurbulence(0.2, 12345);
        const WindModel c = base.withTurbulence(0.2, 12346);
        double maxDiff = 0;
        for (int i = 0; i < 2000; ++i) {
            const double t = 0.0173 * i;
            const WindSample sa = a.velocityAt(40.0, t), sb = b.velocityAt(40.0, t);
            QCOMPARE(sa.east_mps, sb.east_mps);
            QCOMPARE(sa.north_mps, sb.north_mps);
            maxDiff = std::max(maxDiff, std::abs(sa.east_mps - c.velocityAt(40.0, t).east_mps));
        }
        QVERIFY2(maxDiff > 0.5, qPrintable(QString("different seeds differ by only %1 m/s").arg(maxDiff)));
    }

    void turbulenceIndependentOfSampling()
    {
        // The wind at time t is a function of t alone: any evaluation order, any step.
        const WindModel w = WindModel::constant(5.0, 90.0).withTurbulence(0.3, 7, 60.0);
        std::vector<double> times;
        std::mt19937_64 rng(99);
        std::uniform_real_distribution<double> u(0.0, 80.0);
        for (int i = 0; i < 500; ++i)
            times.push_back(u(rng));
        std::vector<double> forward;
        for (double t : times)
            forward.push_back(w.velocityAt(10.0, t).east_mps);
        for (size_t i = times.size(); i-- > 0;)
            QCOMPARE(w.velocityAt(10.0, times[i]).east_mps, forward[i]);
        // Continuous in t, also at the generated samples and at the end of the series (mirrored).
        for (double t : {0.0, 0.05, 1.0, 30.025, 60.0, 61.3}) {
            const double lo = w.velocityAt(10.0, t - 1e-7).east_mps, hi = w.velocityAt(10.0, t + 1e-7).east_mps;
            QVERIFY2(std::abs(hi - lo) < 1e-4, qPrintable(QString("jump %1 at t=%2").arg(hi - lo).arg(t)));
        }
    }

    void turbulenceStatistics()
    {
        const double speed = 10.0, intensity = 0.15, from = 225.0;
        const WindModel w = WindModel::constant(speed, from).withTurbulence(intensity, 2024, 3600.0);
        const WindSample mean = windFromDirection(speed, from);
        const size_t n = static_cast<size_t>(3600.0 / WindModel::kTurbulenceStep_s);
        std::vector<double> s(n);
        double sumE = 0, sumN = 0;
        for (size_t i = 0; i < n; ++i) {
            const WindSample v = w.velocityAt(100.0, static_cast<double>(i) * WindModel::kTurbulenceStep_s);
            sumE += v.east_mps;
            sumN += v.north_mps;
            s[i] = std::hypot(v.east_mps, v.north_mps);
            // Gusts along the mean direction only.
            LOFT_COMPARE_ABS(v.east_mps * mean.north_mps - v.north_mps * mean.east_mps, 0.0, 1e-9);
        }
        const double sigma = intensity * speed;
        // Mean: the standard error of the mean of this series is ~0.01 sigma (plateau of the
        // spectrum below 0.3 Hz); 0.05 sigma is a 5-standard-error bound.
        LOFT_COMPARE_ABS(sumE / n, mean.east_mps, 0.05 * sigma);
        LOFT_COMPARE_ABS(sumN / n, mean.north_mps, 0.05 * sigma);
        const double m = std::accumulate(s.begin(), s.end(), 0.0) / n;
        double var = 0;
        for (double x : s)
            var += (x - m) * (x - m);
        const double sd = std::sqrt(var / (n - 1));
        // Relative standard error of the sample std over 72000 correlated samples is ~1 %.
        LOFT_COMPARE_REL(sd, sigma, 0.05);

        // Spectrum ~ 1/f^(5/3) (Kolmogorov, techdoc 4.1.2: "pink noise ... 1/f^alpha with
        // alpha = 5/3"): slope -5/3 +- 0.3 over the decade 0.5..5 Hz, above the 2-pole filter's
        // ~0.3 Hz limiting frequency.
        std::vector<double> fluct(n);
        for (size_t i = 0; i < n; ++i)
            fluct[i] = s[i] - m;
        const double slope = spectralSlope(fluct, 1.0 / WindModel::kTurbulenceStep_s, 0.5, 5.0);
        LOFT_COMPARE_ABS(slope, -5.0 / 3.0, 0.3);
    }

    void pinkNoiseStartsStationary()
    {
        // The filter's autocovariances against the closed forms for unit white noise (Brockwell &
        // Davis, Time Series: Theory and Methods, 2nd ed., ex. 3.3.5; AR(p) written as
        // x_n = phi_1 x_{n-1} + ... + w_n, phi_k = -a_k): AR(1) gamma_0 = 1 / (1 - phi^2);
        // AR(2) gamma_0 = (1 - phi_2) / ((1 + phi_2) ((1 - phi_2)^2 - phi_1^2)),
        // gamma_1 = phi_1 gamma_0 / (1 - phi_2).
        const double alpha = WindModel::kTurbulenceAlpha;
        {
            const std::vector<double> a = PinkNoise(alpha, 1, 1).coefficients();
            const double phi = -a[0];
            LOFT_COMPARE_REL(PinkNoise::autocovariances(a)[0], 1.0 / (1.0 - phi * phi), 1e-12);
        }
        const PinkNoise two(alpha, 2, 1);
        const std::vector<double>& a = two.coefficients();
        const double p1 = -a[0], p2 = -a[1];
        const double g0 = (1 - p2) / ((1 + p2) * ((1 - p2) * (1 - p2) - p1 * p1));
        const double g1 = p1 * g0 / (1 - p2);
        const std::vector<double> gamma = PinkNoise::autocovariances(a);
        LOFT_COMPARE_REL(gamma[0], g0, 1e-12);
        LOFT_COMPARE_REL(gamma[1], g1, 1e-12);
        LOFT_COMPARE_REL(two.rawStandardDeviation(), std::sqrt(g0), 1e-12);
        // The start is computed once per (alpha, poles) and shared: filters of other exponents
        // made in between get their own (the AR(2) closed form of each).
        for (double other : {1.0, alpha, 0.5, 1.0}) {
            const PinkNoise f(other, 2, 3);
            const double q1 = -f.coefficients()[0], q2 = -f.coefficients()[1];
            LOFT_COMPARE_REL(f.rawStandardDeviation(),
                             std::sqrt((1 - q2) / ((1 + q2) * ((1 - q2) * (1 - q2) - q1 * q1))), 1e-12);
        }

        // The first two outputs of many seeds have the stationary statistics: unit variance and
        // the lag-1 correlation gamma_1 / gamma_0 (0.78). A filter started at rest would give a
        // first variance of 1 / gamma_0 (0.20). Standard errors over 20000 seeds: mean 0.007,
        // variance 0.01, correlation (1 - rho^2) / sqrt(n) = 0.003; the bounds are 5 of them.
        const int n = 20000;
        double s0 = 0, s00 = 0, s11 = 0, s01 = 0;
        for (int seed = 0; seed < n; ++seed) {
            PinkNoise noise(alpha, WindModel::kTurbulencePoles, static_cast<uint64_t>(seed) * 7919 + 3);
            const double x0 = noise.next(), x1 = noise.next();
            s0 += x0;
            s00 += x0 * x0;
            s11 += x1 * x1;
            s01 += x0 * x1;
        }
        LOFT_COMPARE_ABS(s0 / n, 0.0, 0.035);
        LOFT_COMPARE_ABS(s00 / n, 1.0, 0.05);
        LOFT_COMPARE_ABS(s11 / n, 1.0, 0.05);
        LOFT_COMPARE_ABS(s01 / std::sqrt(s00 * s11), g1 / g0, 0.015);
    }

    void turbulenceIsTheSeriesInsideAndMirrored()
    {
        // The series is the pink noise's output, sample k at t = k dt: inside the series
        // (turbulenceAt's direct path) and mirrored beyond its end (the reduced path), and
        // between samples the Catmull-Rom cubic of the four around (by hand at f = 1/2:
        // (-p0 + 9 p1 + 9 p2 - p3) / 16).
        const double dt = WindModel::kTurbulenceStep_s;
        const WindModel w = WindModel::constant(5.0, 90.0).withTurbulence(0.3, 11, 10.0);
        PinkNoise noise(WindModel::kTurbulenceAlpha, WindModel::kTurbulencePoles, 11);
        const size_t n = static_cast<size_t>(std::ceil(10.0 / dt)) + 1;  // as withTurbulence
        std::vector<double> s(n);
        for (double& x : s)
            x = noise.next();
        for (size_t k = 0; k < n; ++k)
            LOFT_COMPARE_ABS(w.turbulenceAt(static_cast<double>(k) * dt), s[k], 1e-12);
        for (size_t k = 1; k < 40; ++k)  // mirrored: sample n - 1 + k is sample n - 1 - k
            LOFT_COMPARE_ABS(w.turbulenceAt(static_cast<double>(n - 1 + k) * dt), s[n - 1 - k], 1e-12);
        for (size_t k : {1, 50, 197}) {
            const double mid = (-s[k - 1] + 9 * s[k] + 9 * s[k + 1] - s[k + 2]) / 16;
            LOFT_COMPARE_ABS(w.turbulenceAt((static_cast<double>(k) + 0.5) * dt), mid, 1e-12);
        }
        // Continuous where the direct path hands over to the reduced one (t = (n - 2) dt).
        const double edge = static_cast<double>(n - 2) * dt;
        LOFT_COMPARE_ABS(w.turbulenceAt(edge - 1e-9), w.turbulenceAt(edge + 1e-9), 1e-6);
    }

    void turbulenceScalesWithLocalMean()
    {
        // Intensity is relative to the local mean speed: twice the mean, twice the gust.
        const WindModel w = WindModel::table({0.0, 1000.0}, {4.0, 8.0}, {90.0, 90.0}).withTurbulence(0.25, 5);
        for (double t : {1.0, 2.5, 9.0}) {
            const double low = w.velocityAt(0.0, t).east_mps + 4.0;   // deviation from the mean (-4)
            const double high = w.velocityAt(1000.0, t).east_mps + 8.0;
            LOFT_COMPARE_ABS(high, 2.0 * low, 1e-12);
            LOFT_COMPARE_ABS(low, -4.0 * 0.25 * w.turbulenceAt(t), 1e-12);
        }
    }

    void speedHistoryScalesTheMean()
    {
        // f(t) linear between the samples and held beyond them, on the local mean vector:
        // from 90 deg at 4 m/s the air moves west (east = -4), at 2 s f = 1.25 (half-way 1.0-1.5).
        const WindModel w = WindModel::table({0.0, 1000.0}, {4.0, 8.0}, {90.0, 90.0})
                                .withTurbulence(0.25, 5)
                                .withSpeedHistory({1.0, 3.0, 4.0}, {1.0, 1.5, 0.5});
        QCOMPARE(w.turbulenceIntensity(), 0.0);  // the history replaces the generated gusts
        LOFT_COMPARE_ABS(w.velocityAt(0.0, 2.0).east_mps, -4.0 * 1.25, 1e-12);
        LOFT_COMPARE_ABS(w.velocityAt(1000.0, 3.5).east_mps, -8.0 * 1.0, 1e-12);
        LOFT_COMPARE_ABS(w.velocityAt(0.0, 0.0).east_mps, -4.0, 1e-12);   // before: the first factor
        LOFT_COMPARE_ABS(w.velocityAt(0.0, 99.0).east_mps, -2.0, 1e-12);  // after: the last
        LOFT_COMPARE_ABS(w.gustFactorAt(3.0), 1.5, 1e-12);
        QVERIFY(std::isnan(w.gustFactorAt(std::nan(""))));
        // A steady wind's factor is exactly 1; turbulence's is 1 + intensity n(t).
        QCOMPARE(WindModel::constant(3.0, 0.0).gustFactorAt(7.0), 1.0);
        const WindModel gusty = WindModel::constant(3.0, 0.0).withTurbulence(0.2, 9);
        QCOMPARE(gusty.gustFactorAt(1.3), 1.0 + 0.2 * gusty.turbulenceAt(1.3));
    }

    void speedHistoryRejectsBadInput()
    {
        const WindModel w = WindModel::constant(3.0, 0.0);
        QVERIFY_THROWS_EXCEPTION(InputError, w.withSpeedHistory({}, {}));
        QVERIFY_THROWS_EXCEPTION(InputError, w.withSpeedHistory({0.0, 1.0}, {1.0}));
        QVERIFY_THROWS_EXCEPTION(InputError, w.withSpeedHistory({0.0, 0.0}, {1.0, 1.0}));
        QVERIFY_THROWS_EXCEPTION(InputError, w.withSpeedHistory({1.0, 0.5}, {1.0, 1.0}));
        QVERIFY_THROWS_EXCEPTION(InputError, w.withSpeedHistory({0.0, std::nan("")}, {1.0, 1.0}));
        QVERIFY_THROWS_EXCEPTION(InputError, w.withSpeedHistory({0.0, 1.0}, {1.0, std::nan("")}));
        QVERIFY_THROWS_EXCEPTION(InputError, w.withSpeedHistory({0.0}, {11.0}));
        try {
            w.withSpeedHistory({0.0, 1.0, 1.0}, {1.0, 1.0, 1.0});
            QFAIL("no InputError");
        } catch (const InputError& e) {
            QVERIFY(QString(e.what()).contains("sample 3 time"));
        }
    }
};

QTEST_APPLESS_MAIN(TestWind)
#include "test_wind.moc"
