// Tests of the Dormand–Prince 5(4) integrator against closed-form solutions and the Runge–Kutta
// order conditions (Hairer, Nørsett & Wanner, "Solving ODEs I", Sect. II.2; the
// conditions are sum_i b_i Φ_i(t) = 1/γ(t) for a method, and θ^ρ(t)/γ(t) for its continuous
// extension at θ, HNW II.6).
#include "sim/ode/DormandPrince.h"
#include "sim/ode/FixedIntervalSampler.h"

#include "NearCompare.h"

#include <QtTest>

#include <cmath>
#include <string>
#include <vector>

using namespace loft::ode;

namespace {

constexpr double kPi = 3.14159265358979323846;

using DP1 = DormandPrince<1>;
using DP2 = DormandPrince<2>;

// Harmonic oscillator x'' = -ω² x as (x, v); closed form from (x0, v0) at t = 0.
struct Oscillator {
    double omega;
    DP2::State operator()(double, const DP2::State& y) const
    {
        return DP2::State(y[1], -omega * omega * y[0]);
    }
    DP2::State exact(double t, double x0, double v0) const
    {
        const double c = std::cos(omega * t), s = std::sin(omega * t);
        return DP2::State(x0 * c + v0 / omega * s, -x0 * omega * s + v0 * c);
    }
};

// The stage quantities Φ_i(t) for the trees of order <= 5 (HNW I, Sect. II.2), with γ(t).
struct Tree {
    std::vector<double> phi;
    double gamma;
    int order;
};

std::vector<Tree> treesUpToOrder5()
{
    using namespace dopri5;
    const int n = kStages;
    auto vec = [n](auto fn) {
        std::vector<double> v(n);
        for (int i = 0; i < n; ++i)
            v[i] = fn(i);
        return v;
    };
    auto aTimes = [n](const std::vector<double>& x) {
        std::vector<double> v(n, 0.0);
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
                v[i] += a[i][j] * x[j];
        return v;
    };
    const auto one = vec([](int) { return 1.0; });
    const auto cc = vec([](int i) { return c[i]; });
    const auto c2 = vec([](int i) { return c[i] * c[i]; });
    const auto c3 = vec([](int i) { return c[i] * c[i] * c[i]; });
    const auto ac = aTimes(cc);
    const auto ac2 = aTimes(c2);
    const auto aac = aTimes(ac);
    const auto ac3 = aTimes(c3);
    const auto cac = vec([&](int i) { return c[i] * ac[i]; });
    const auto acac = aTimes(cac);
    const auto aac2 = aTimes(ac2);
    const auto aaac = aTimes(aac);
    return {
        {one, 1, 1},
        {cc, 2, 2},
        {c2, 3, 3},
        {ac, 6, 3},
        {c3, 4, 4},
        {cac, 8, 4},
        {ac2, 12, 4},
        {aac, 24, 4},
        {vec([&](int i) { return c[i] * c3[i]; }), 5, 5},
        {vec([&](int i) { return c2[i] * ac[i]; }), 10, 5},
        {vec([&](int i) { return c[i] * ac2[i]; }), 15, 5},
        {vec([&](int i) { return c[i] * aac[i]; }), 30, 5},
        {vec([&](int i) { return ac[i] * ac[i]; }), 20, 5},
        {ac3, 20, 5},
        {acac, 40, 5},
        {aac2, 60, 5},
        {aaac, 120, 5},
    };
}

double weighted(const double* w, const std::vector<double>& phi)
{
    double s = 0;
    for (int i = 0; i < dopri5::kStages; ++i)
        s += w[i] * phi[static_cast<std::size_t>(i)];
    return s;
}

// Fixed-step global error of the oscillator at t = 10 (max over components).
double fixedStepError(double h)
{
    const Oscillator osc{1.0};
    Tolerance tol;
    tol.fixedStep = h;
    DP2 dp;
    const auto out = dp.integrate(osc, 0.0, DP2::State(1.0, 0.0), 10.0, tol);
    return (out.y - osc.exact(10.0, 1.0, 0.0)).cwiseAbs().maxCoeff();
}

// Largest dense-output error at step midpoints with a fixed step h, oscillator on [0, 10].
double denseMidpointError(double h)
{
    const Oscillator osc{1.0};
    Tolerance tol;
    tol.fixedStep = h;
    DP2 dp;
    double worst = 0;
    dp.integrate(osc, 0.0, DP2::State(1.0, 0.0), 10.0, tol, {},
                 [&](double, const DP2::State&, const DP2& d) {
                     const double tm = 0.5 * (d.stepBegin() + d.stepEnd());
                     const double e = (d.interpolate(tm) - osc.exact(tm, 1.0, 0.0)).cwiseAbs().maxCoeff();
                     worst = std::max(worst, e);
                 });
    return worst;
}

} // namespace

class TestDormandPrince : public QObject {
    Q_OBJECT

private slots:
    // The tableau is a genuine 5(4) pair: b meets all 17 conditions up to order 5, bHat the
    // 8 up to order 4 but not all of order 5, and rows sum to c (HNW I, Sect. II.1).
    void tableauOrderConditions()
    {
        using namespace dopri5;
        for (int i = 0; i < kStages; ++i) {
            double s = 0;
            for (int j = 0; j < kStages; ++j)
                s += a[i][j];
            LOFT_COMPARE_ABS(s, c[i], 1e-15);
            LOFT_COMPARE_ABS(e[i], b[i] - bHat[i], 1e-16);
            LOFT_COMPARE_ABS(a[6][i], b[i], 0.0);
        }
        bool bHatFailsOrder5 = false;
        for (const Tree& tr : treesUpToOrder5()) {
            LOFT_COMPARE_ABS(weighted(b, tr.phi), 1.0 / tr.gamma, 1e-14);
            if (tr.order <= 4)
                LOFT_COMPARE_ABS(weighted(bHat, tr.phi), 1.0 / tr.gamma, 1e-14);
            else if (std::abs(weighted(bHat, tr.phi) - 1.0 / tr.gamma) > 1e-6)
                bHatFailsOrder5 = true;
        }
        QVERIFY(bHatFailsOrder5);
    }

    // The continuous extension has order 4 for every θ (HNW I, II.6: Σ b_i(θ) Φ_i(t) = θ^ρ/γ
    // for ρ(t) <= 4), reduces to y0 and y1 at the ends, and is not of order 5 in between.
    void denseOutputOrderConditions()
    {
        const auto trees = treesUpToOrder5();
        for (double theta : {0.0, 0.1, 0.25, 0.5, 0.77, 0.9, 1.0}) {
            double w[dopri5::kStages];
            dopri5::denseWeights(theta, w);
            for (const Tree& tr : trees) {
                const double expected = std::pow(theta, tr.order) / tr.gamma;
                if (tr.order <= 4)
                    LOFT_COMPARE_ABS(weighted(w, tr.phi), expected, 1e-14);
            }
            for (int i = 0; i < dopri5::kStages; ++i) {
                if (theta == 0.0)
                    LOFT_COMPARE_ABS(w[i], 0.0, 0.0);
                if (theta == 1.0)
                    LOFT_COMPARE_ABS(w[i], dopri5::b[i], 1e-15);
            }
        }
        // Slopes at the ends: w'(0) = (1,0,...,0) (selects f0) and w'(1) = (0,...,0,1) (f1),
        // by central differences; the interpolant is therefore C¹ across steps.
        const double d = 1e-6;
        double wp[dopri5::kStages], wm[dopri5::kStages];
        dopri5::denseWeights(d, wp);
        dopri5::denseWeights(-d, wm);
        for (int i = 0; i < dopri5::kStages; ++i)
            LOFT_COMPARE_ABS((wp[i] - wm[i]) / (2 * d), i == 0 ? 1.0 : 0.0, 1e-8);
        dopri5::denseWeights(1 + d, wp);
        dopri5::denseWeights(1 - d, wm);
        for (int i = 0; i < dopri5::kStages; ++i)
            LOFT_COMPARE_ABS((wp[i] - wm[i]) / (2 * d), i == 6 ? 1.0 : 0.0, 1e-8);
    }

    // y' = t³ over one step [0, 1]: an order-4 dense output integrates cubics exactly, so
    // y(θ) = θ⁴/4 (a cubic Hermite interpolant would be off by θ²(1-θ)²/4).
    void denseOutputExactForQuartic()
    {
        Tolerance tol;
        tol.fixedStep = 1.0;
        DP1 dp;
        std::vector<double> errors;
        dp.integrate([](double t, const DP1::State&) { return DP1::State(t * t * t); }, 0.0,
                     DP1::State(0.0), 1.0, tol, {}, [&](double, const DP1::State&, const DP1& d) {
                         for (double th : {0.2, 0.5, 0.8})
                             errors.push_back(d.interpolate(th)[0] - std::pow(th, 4) / 4);
                     });
        QCOMPARE(errors.size(), std::size_t(3));
        for (double e : errors)
            LOFT_COMPARE_ABS(e, 0.0, 1e-15);
    }

    void exponentialDecay()
    {
        Tolerance tol;
        tol.rtol = 1e-9;
        tol.atol = 1e-14;
        tol.maxStep = 0;
        DP1 dp;
        const auto out = dp.integrate([](double, const DP1::State& y) { return DP1::State(-2.0 * y[0]); },
                                      0.0, DP1::State(3.0), 5.0, tol);
        QVERIFY(!out.failed);
        QCOMPARE(out.t, 5.0);
        LOFT_COMPARE_REL(out.y[0], 3.0 * std::exp(-10.0), 1e-7);
        QVERIFY(out.steps > 0);
        // FSAL: 1 (first f) + 1 (starting step estimate) + 6 per attempted step.
        QCOMPARE(out.evaluations, 2 + 6 * (out.steps + out.rejected));
    }

    // Per-component absolute tolerances (Tolerance::atolEach): two decays, y0' = -y0 of size 1
    // and y1' = -5 y1 of size 1e-6, with a pure absolute tolerance (rtol 0). One atol of 1e-9
    // for both leaves the small, fast one nearly uncontrolled (1e-3 of its size per step) and
    // lets the large one choose the steps; atolEach = {1e-9, 1e-15} holds each to 1e-9 of its
    // own size, so the fast one now sets the step. Reference: y(t) = y(0) e^(-k t).
    void perComponentAbsoluteTolerance()
    {
        const auto rhs = [](double, const DP2::State& y) { return DP2::State(-y[0], -5.0 * y[1]); };
        const DP2::State y0(1.0, 1e-6);
        Tolerance tol;
        tol.rtol = 0;
        tol.maxStep = 0;
        tol.atolEach = {1e-9, 1e-15};
        DP2 dp;
        const auto each = dp.integrate(rhs, 0.0, y0, 1.0, tol);
        QVERIFY(!each.failed);
        LOFT_COMPARE_REL(each.y[0], std::exp(-1.0), 1e-7);
        LOFT_COMPARE_REL(each.y[1], 1e-6 * std::exp(-5.0), 1e-6);
        tol.atolEach.clear();
        tol.atol = 1e-9;
        const auto one = dp.integrate(rhs, 0.0, y0, 1.0, tol);
        QVERIFY(!one.failed);
        QVERIFY(one.steps < each.steps);  // the small component no longer drives the step
        tol.atolEach = {1e-9};  // not one per component
        QVERIFY(dp.integrate(rhs, 0.0, y0, 1.0, tol).failed);
        tol.atolEach = {1e-9, -1};
        QVERIFY(dp.integrate(rhs, 0.0, y0, 1.0, tol).failed);
    }

    void harmonicOscillator()
    {
        const Oscillator osc{3.0};
        Tolerance tol;
        tol.rtol = 1e-10;
        tol.atol = 1e-10;
        DP2 dp;
        const auto out = dp.integrate(osc, 0.0, DP2::State(0.5, 1.0), 10.0, tol);
        QVERIFY(!out.failed);
        const DP2::State ex = osc.exact(10.0, 0.5, 1.0);
        LOFT_COMPARE_ABS(out.y[0], ex[0], 1e-8);
        LOFT_COMPARE_ABS(out.y[1], ex[1], 3e-8);
    }

    // Global error is roughly proportional to the tolerance (HNW I, II.4): tightening
    // rtol = atol by 100 must cut the error at least 30-fold, for both controllers.
    void errorFallsWithTolerance()
    {
        const Oscillator osc{1.0};
        for (double beta : {0.04, 0.0}) {
            auto errAt = [&](double tolerance) {
                Tolerance tol;
                tol.rtol = tol.atol = tolerance;
                tol.maxStep = 0;
                tol.beta = beta;
                DP2 dp;
                const auto out = dp.integrate(osc, 0.0, DP2::State(1.0, 0.0), 20.0, tol);
                return (out.y - osc.exact(20.0, 1.0, 0.0)).cwiseAbs().maxCoeff();
            };
            const double coarse = errAt(1e-6);
            const double fine = errAt(1e-8);
            QVERIFY2(fine > 0 && coarse / fine >= 30.0,
                     qPrintable(QString("beta %1: error %2 -> %3").arg(beta).arg(coarse).arg(fine)));
            QVERIFY2(coarse < 1e-4, qPrintable(QString("error %1 at rtol 1e-6").arg(coarse)));
        }
    }

    // Controller off: halving h divides the global error by ≈ 2⁵ = 32 (order 5).
    void fixedStepIsFifthOrder()
    {
        const double e1 = fixedStepError(0.1);
        const double e2 = fixedStepError(0.05);
        const double ratio = e1 / e2;
        QVERIFY2(ratio > 28.0 && ratio < 36.0, qPrintable(QString("error ratio %1 (%2, %3)").arg(ratio).arg(e1).arg(e2)));
    }

    // Dense output of order 4 has a local error O(h⁵), the same power as the global error of
    // the order-5 solution it starts from: halving h must cut the midpoint error by ≈ 32, where
    // a cubic Hermite interpolant (order 3, local O(h⁴)) would only give ≈ 16.
    void denseOutputConverges()
    {
        const double e1 = denseMidpointError(0.2);
        const double e2 = denseMidpointError(0.1);
        const double ratio = e1 / e2;
        QVERIFY2(ratio > 25.0 && ratio < 40.0, qPrintable(QString("dense error ratio %1 (%2, %3)").arg(ratio).arg(e1).arg(e2)));
        // Bound for order 4: the error at h = 0.1 is below h⁵ ≈ 1e-5 times a modest constant.
        QVERIFY2(e2 < 1e-7, qPrintable(QString("dense error %1").arg(e2)));
    }

    // Projectile z'' = -g from the ground with v0 up: apogee (v = 0, falling) at v0/g with
    // height v0²/(2g), ground hit (z = 0 falling) at 2 v0/g. z starts at exactly 0: no event.
    void projectileEvents()
    {
        const double g = 9.80665, v0 = 50.0;
        DP2::Event apogee;
        apogee.g = [](double, const DP2::State& y) { return y[1]; };
        apogee.direction = EventDirection::Falling;
        apogee.terminal = false;
        apogee.id = 1;
        DP2::Event ground;
        ground.g = [](double, const DP2::State& y) { return y[0]; };
        ground.direction = EventDirection::Falling;
        ground.terminal = true;
        ground.id = 2;
        Tolerance tol;
        DP2 dp;
        double lastObserved = -1, lastStepEnd = -1;
        const auto out = dp.integrate([g](double, const DP2::State& y) { return DP2::State(y[1], -g); },
                                      0.0, DP2::State(0.0, v0), 100.0, tol, {apogee, ground},
                                      [&](double t, const DP2::State&, const DP2& d) {
                                          lastObserved = t;
                                          lastStepEnd = d.stepEnd();
                                      });
        // The observer also sees the truncated last step, ending at the terminal event.
        QCOMPARE(lastObserved, out.t);
        QCOMPARE(lastStepEnd, out.t);
        QVERIFY(!out.failed);
        QVERIFY(out.stoppedByEvent);
        QCOMPARE(out.events.size(), std::size_t(2));
        QCOMPARE(out.events[0].id, 1);
        QVERIFY(out.events[0].direction == EventDirection::Falling);
        LOFT_COMPARE_REL(out.events[0].t, v0 / g, 1e-9);
        LOFT_COMPARE_REL(out.events[0].y[0], v0 * v0 / (2 * g), 1e-9);
        QCOMPARE(out.events[1].id, 2);
        LOFT_COMPARE_REL(out.events[1].t, 2 * v0 / g, 1e-9);
        LOFT_COMPARE_REL(out.t, 2 * v0 / g, 1e-9);
        LOFT_COMPARE_REL(out.y[1], -v0, 1e-9);
        LOFT_COMPARE_ABS(out.y[0], 0.0, 1e-7);
        // The located time is at or just past the crossing: altitude not positive.
        QVERIFY(out.y[0] <= 0.0);
    }

    // x = sin t crosses 0 rising at 2π, 4π and falling at π, 3π. Non-terminal events are
    // recorded and integration continues to tEnd.
    void directionFilter()
    {
        const Oscillator osc{1.0};
        Tolerance tol;
        tol.rtol = 1e-11;
        tol.atol = 1e-12;
        auto run = [&](EventDirection dirn) {
            DP2::Event zero;
            zero.g = [](double, const DP2::State& y) { return y[0]; };
            zero.direction = dirn;
            zero.terminal = false;
            zero.id = 7;
            DP2 dp;
            return dp.integrate(osc, 0.0, DP2::State(0.0, 1.0), 13.0, tol, {zero});
        };
        const auto rising = run(EventDirection::Rising);
        const auto falling = run(EventDirection::Falling);
        const auto any = run(EventDirection::Any);
        QVERIFY(!rising.stoppedByEvent && !rising.failed);
        QCOMPARE(rising.t, 13.0);
        QCOMPARE(rising.events.size(), std::size_t(2));
        QCOMPARE(falling.events.size(), std::size_t(2));
        QCOMPARE(any.events.size(), std::size_t(4));
        for (int k = 0; k < 2; ++k) {
            LOFT_COMPARE_ABS(rising.events[k].t, (2 * k + 2) * kPi, 1e-8);
            QVERIFY(rising.events[k].direction == EventDirection::Rising);
            LOFT_COMPARE_ABS(falling.events[k].t, (2 * k + 1) * kPi, 1e-8);
            QVERIFY(falling.events[k].direction == EventDirection::Falling);
        }
        for (int k = 0; k < 4; ++k)
            LOFT_COMPARE_ABS(any.events[k].t, (k + 1) * kPi, 1e-8);
    }

    // Two terminal events in one step: the earlier one in time wins, whatever the list order.
    void earliestTerminalEventWins()
    {
        const Oscillator osc{1.0};
        DP2::Event late, early;
        late.g = [](double t, const DP2::State&) { return t - 1.06; };
        late.id = 2;
        early.g = [](double t, const DP2::State&) { return t - 1.03; };
        early.id = 1;
        Tolerance tol;
        tol.maxStep = 0.5;
        DP2 dp;
        const auto out = dp.integrate(osc, 0.0, DP2::State(1.0, 0.0), 5.0, tol, {late, early});
        QVERIFY(out.stoppedByEvent);
        QCOMPARE(out.events.size(), std::size_t(1));
        QCOMPARE(out.events[0].id, 1);
        LOFT_COMPARE_ABS(out.t, 1.03, 1e-9);
        LOFT_COMPARE_ABS(out.y[0], std::cos(1.03), 1e-5);
    }

    // Crossings closer than eventTimeTol to the terminal one are simultaneous: all reported at
    // the stop time (a restart from there could not detect them any more); later ones are not.
    void simultaneousEventsAllReported()
    {
        const Oscillator osc{1.0};
        const auto at = [](double te, int id, bool terminal) {
            DP2::Event ev;
            ev.g = [te](double t, const DP2::State&) { return t - te; };
            ev.id = id;
            ev.terminal = terminal;
            return ev;
        };
        Tolerance tol;
        DP2 dp;
        const auto out = dp.integrate(osc, 0.0, DP2::State(1.0, 0.0), 5.0, tol,
                                      {at(1.06, 4, false), at(1.03 + 3e-10, 3, false), at(1.03, 1, true),
                                       at(1.03 + 2e-10, 2, true)});
        QVERIFY(out.stoppedByEvent);
        QCOMPARE(out.events.size(), std::size_t(3));
        int mask = 0;
        for (const auto& hit : out.events) {
            mask |= 1 << hit.id;
            QCOMPARE(hit.t, out.t);
            QCOMPARE(hit.y[0], out.y[0]);
        }
        QCOMPARE(mask, (1 << 1) | (1 << 2) | (1 << 3));
        LOFT_COMPARE_ABS(out.t, 1.03, 1.5e-9);
    }

    void observerStops()
    {
        const Oscillator osc{1.0};
        Tolerance tol;
        tol.rtol = tol.atol = 1e-9;
        DP2 dp;
        long calls = 0;
        const auto out = dp.integrate(osc, 0.0, DP2::State(1.0, 0.0), 10.0, tol, {},
                                      [&](double t, const DP2::State&, const DP2&) {
                                          ++calls;
                                          return t >= 2.0 ? ObserverAction::Stop : ObserverAction::Continue;
                                      });
        QVERIFY(out.stoppedByObserver);
        QVERIFY(!out.failed && !out.stoppedByEvent);
        QCOMPARE(calls, out.steps);
        QVERIFY(out.t >= 2.0 && out.t <= 2.0 + tol.maxStep);
        LOFT_COMPARE_ABS(out.y[0], std::cos(out.t), 1e-8);
    }

    // A fixed output grid from the dense output: every 0.1 s from 0 to 3 inclusive.
    void fixedIntervalSampling()
    {
        const Oscillator osc{2.0};
        Tolerance tol;
        tol.rtol = tol.atol = 1e-10;
        tol.maxStep = 0.37; // steps deliberately not aligned with the grid
        std::vector<double> ts, errs;
        FixedIntervalSampler sampler(0.0, 0.1, [&](double t, const DP2::State& y) {
            ts.push_back(t);
            errs.push_back((y - osc.exact(t, 1.0, 0.0)).cwiseAbs().maxCoeff());
        });
        DP2 dp;
        const auto out = dp.integrate(osc, 0.0, DP2::State(1.0, 0.0), 3.0, tol, {}, sampler);
        QVERIFY(!out.failed);
        QCOMPARE(ts.size(), std::size_t(31));
        for (std::size_t k = 0; k < ts.size(); ++k) {
            LOFT_COMPARE_ABS(ts[k], 0.1 * static_cast<double>(k), 1e-12);
            LOFT_COMPARE_ABS(errs[k], 0.0, 1e-8);
        }
    }

    void maxStepRespected()
    {
        Tolerance tol;
        tol.maxStep = 0.25;
        double largest = 0;
        DP1 dp;
        const auto out = dp.integrate([](double, const DP1::State& y) { return DP1::State(-0.01 * y[0]); },
                                      0.0, DP1::State(1.0), 10.0, tol, {},
                                      [&](double, const DP1::State&, const DP1& d) {
                                          largest = std::max(largest, d.stepEnd() - d.stepBegin());
                                      });
        QVERIFY(!out.failed);
        QVERIFY2(largest <= 0.25 * (1 + 1e-12), qPrintable(QString("largest step %1").arg(largest)));
        QVERIFY(largest > 0.2); // the slow decay lets the controller reach the cap
        QVERIFY(out.steps >= 40);
    }

    // y' = -y from t = 2 back to 0: y(0) = y(2) e².
    void backwardIntegration()
    {
        Tolerance tol;
        tol.rtol = 1e-10;
        tol.atol = 1e-12;
        DP1 dp;
        const auto out = dp.integrate([](double, const DP1::State& y) { return DP1::State(-y[0]); }, 2.0,
                                      DP1::State(std::exp(-2.0)), 0.0, tol);
        QVERIFY(!out.failed);
        QCOMPARE(out.t, 0.0);
        LOFT_COMPARE_REL(out.y[0], 1.0, 1e-8);
    }

    // A right-hand side given as std::function, and a flight-sized (13) state of decoupled
    // decays y_i' = -(i+1) y_i / 4.
    void stdFunctionAndThirteenStates()
    {
        using DP13 = DormandPrince<13>;
        const DP13::Rhs rhs = [](double, const DP13::State& y) {
            DP13::State d;
            for (int i = 0; i < 13; ++i)
                d[i] = -(i + 1) * 0.25 * y[i];
            return d;
        };
        Tolerance tol;
        tol.rtol = 1e-10;
        tol.atol = 1e-13;
        DP13 dp;
        const auto out = dp.integrate(rhs, 0.0, DP13::State::Ones(), 2.0, tol);
        QVERIFY(!out.failed);
        for (int i = 0; i < 13; ++i)
            LOFT_COMPARE_REL(out.y[i], std::exp(-(i + 1) * 0.25 * 2.0), 1e-8);
    }

    // f becomes NaN for t > 1: the integrator gives up with a reason, finite state, t <= 1.
    void nanRhsFails()
    {
        Tolerance tol;
        DP1 dp;
        const auto out = dp.integrate(
            [](double t, const DP1::State& y) {
                return DP1::State(t > 1.0 ? std::numeric_limits<double>::quiet_NaN() : -y[0]);
            },
            0.0, DP1::State(1.0), 3.0, tol);
        QVERIFY(out.failed);
        QVERIFY(out.failure.find("non-finite") != std::string::npos);
        QVERIFY(std::isfinite(out.t) && out.t <= 1.0 && out.t > 0.9);
        QVERIFY(out.y.allFinite());
        LOFT_COMPARE_REL(out.y[0], std::exp(-out.t), 1e-5);
        QVERIFY(out.rejected > 0);
    }

    // y' = -sqrt(y), y(0) = 1: exact y = (1 - t/2)². A large first step drives a stage
    // negative (sqrt -> NaN); the step must be rejected and retried smaller, not fail.
    void nanRecoveredByShrinking()
    {
        long nanCount = 0;
        Tolerance tol;
        tol.rtol = 1e-10;
        tol.atol = 1e-12;
        tol.maxStep = 0;
        tol.initialStep = 1.5;
        DP1 dp;
        const auto out = dp.integrate(
            [&nanCount](double, const DP1::State& y) {
                const double d = -std::sqrt(y[0]);
                if (std::isnan(d))
                    ++nanCount;
                return DP1::State(d);
            },
            0.0, DP1::State(1.0), 1.5, tol);
        QVERIFY2(!out.failed, out.failure.c_str());
        QVERIFY(nanCount > 0);
        LOFT_COMPARE_REL(out.y[0], 0.0625, 1e-7);
    }

    // y' = y², y(0) = 1 blows up at t = 1 (y = 1/(1-t)): must fail in bounded work, with
    // finite output, close to the singularity (the numerical one may sit a hair past 1).
    void blowUpFails()
    {
        Tolerance tol;
        DP1 dp;
        const auto out = dp.integrate([](double, const DP1::State& y) { return DP1::State(y[0] * y[0]); }, 0.0,
                                      DP1::State(1.0), 2.0, tol);
        QVERIFY(out.failed);
        QVERIFY(!out.failure.empty());
        QVERIFY(out.t < 1.001 && out.t > 0.99);
        QVERIFY(out.y.allFinite());
        QVERIFY(out.evaluations < 100000);
    }

    void maxStepsFails()
    {
        Tolerance tol;
        tol.maxSteps = 5;
        DP1 dp;
        const auto out = dp.integrate([](double, const DP1::State& y) { return DP1::State(-y[0]); }, 0.0,
                                      DP1::State(1.0), 10.0, tol);
        QVERIFY(out.failed);
        QVERIFY(out.failure.find("maximum number of steps") != std::string::npos);
        QCOMPARE(out.steps + out.rejected, 5L);
        QVERIFY(out.y.allFinite());
    }

    void frozenComponentsHoldAndKeepTheSteps()
    {
        // activeComponents = 2 of a 3-state: the oscillator in (x, v) and a third component held
        // at its start although f gives it a derivative. Against the same oscillator with that
        // derivative exactly 0 integrated in full: the same steps and, component by component,
        // the same numbers (the error norm is the RMS over all 3, the frozen one exact), and the
        // closed form of the oscillator to the tolerance.
        using DP3 = DormandPrince<3>;
        const double omega = 2.0;
        const auto full = [omega](double, const DP3::State& y) { return DP3::State(y[1], -omega * omega * y[0], 0.0); };
        const auto pushed = [omega](double, const DP3::State& y) { return DP3::State(y[1], -omega * omega * y[0], 7.0); };
        Tolerance tol;
        tol.rtol = 1e-7;
        tol.atol = 1e-9;
        const DP3::State y0(1.0, 0.5, 3.25);
        DP3 a, b;
        const auto ra = a.integrate(full, 0.0, y0, 4.0, tol);
        tol.activeComponents = 2;
        const auto rb = b.integrate(pushed, 0.0, y0, 4.0, tol);
        QVERIFY(!ra.failed && !rb.failed);
        QCOMPARE(rb.steps, ra.steps);
        QCOMPARE(rb.rejected, ra.rejected);
        QCOMPARE(rb.y[0], ra.y[0]);
        QCOMPARE(rb.y[1], ra.y[1]);
        QCOMPARE(rb.y[2], 3.25);
        QCOMPARE(b.interpolate(0.5 * (b.stepBegin() + b.stepEnd()))[2], 3.25);
        const DP2::State exact = Oscillator{omega}.exact(4.0, 1.0, 0.5);
        LOFT_COMPARE_ABS(rb.y[0], exact[0], 1e-5);
        LOFT_COMPARE_ABS(rb.y[1], exact[1], 1e-5);
        tol.activeComponents = 4;  // more than the state holds
        QVERIFY(b.integrate(full, 0.0, y0, 4.0, tol).failed);
        tol.activeComponents = -1;
        QVERIFY(b.integrate(full, 0.0, y0, 4.0, tol).failed);
    }

    void badInputFails()
    {
        const auto decay = [](double, const DP1::State& y) { return DP1::State(-y[0]); };
        DP1 dp;
        QVERIFY(dp.integrate(decay, 0.0, DP1::State(std::nan("")), 1.0, Tolerance{}).failed);
        Tolerance zero;
        zero.rtol = zero.atol = 0;
        QVERIFY(dp.integrate(decay, 0.0, DP1::State(1.0), 1.0, zero).failed);
        const auto nanAtStart = dp.integrate(
            [](double, const DP1::State&) { return DP1::State(std::numeric_limits<double>::infinity()); }, 0.0,
            DP1::State(1.0), 1.0, Tolerance{});
        QVERIFY(nanAtStart.failed);
        QCOMPARE(nanAtStart.y[0], 1.0);
        // t0 == tEnd: nothing to do, not a failure.
        const auto empty = dp.integrate(decay, 1.0, DP1::State(2.0), 1.0, Tolerance{});
        QVERIFY(!empty.failed);
        QCOMPARE(empty.y[0], 2.0);
    }
};

QTEST_APPLESS_MAIN(TestDormandPrince)
#include "test_dormand_prince.moc"
