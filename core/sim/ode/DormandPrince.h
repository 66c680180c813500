#pragma once
// Adaptive Dormand–Prince 5(4) integrator ("DOPRI5") for y' = f(t, y) with a fixed-size state.
//
// Method (coefficients and sources in DormandPrinceTableau.h):
//  - 7-stage embedded pair, the 5th-order solution is propagated (local extrapolation), FSAL:
//    6 evaluations of f per step after the first.
//  - Error estimate err = || h Σ e_i k_i ||, RMS norm with the mixed scale
//    sc_i = atol_i + rtol * max(|y0_i|, |y1_i|) (HNW I, Sect. II.4), atol_i = Tolerance::atolEach[i]
//    when given (one absolute tolerance per component, for a state whose components have
//    different units and sizes), else Tolerance::atol for every component.
//    A step is accepted when err <= 1.
//  - Step-size control (HNW I, Sect. II.4): after a rejection h *= max(facMin, safety err^-1/5);
//    after an acceptance the PI controller of Gustafsson (1991, ACM TOMS 17(4)) in the form
//    used by Hairer's DOPRI5 code (beta = 0.04):
//        h *= clamp(safety err^-(1/5 - 0.75 beta) errOld^beta, facMin, facMax),
//    with no growth directly after a rejection. beta = 0 is the standard controller.
//  - Starting step (when Tolerance::initialStep is 0): the algorithm of HNW I, Sect. II.4
//    ("Starting step size"), one extra evaluation of f.
//  - Frozen components (Tolerance::activeComponents = M < N): only the first M components are
//    integrated; components M..N-1 keep their values of y0 through the whole call, whatever f
//    returns for them (a reduced model inside a larger state: Loft's descent under a parachute,
//    a point mass whose attitude no longer changes). The error norm stays the RMS over all N
//    components, the frozen ones counting as exact (error 0): the same norm, hence the same
//    steps, as integrating them with a derivative that is exactly 0, at a fraction of the cost.
//  - Dense output: the order-4 continuous extension of HNW I, Sect. II.6, evaluated on demand
//    from the stored stages (no per-step cost unless used).
//  - Events: after every accepted step each g(t, y) is evaluated at the step end; a sign change
//    against the last non-zero value is located on the dense output by Brent's method
//    (BrentRoot.h) to Tolerance::eventTimeTol. A zero value is not a crossing by itself: a g that
//    starts at exactly 0 (e.g. altitude on the pad) fires only after it has left 0 and come
//    back. Two sign changes inside one step cancel and are not seen; limit maxStep accordingly.
//    Direction: Rising = g goes from negative to non-negative as the integration proceeds
//    (for tEnd < t0 that is "as t decreases"). Non-terminal events are recorded and the
//    integration continues; the first terminal event (in integration order) ends it at the
//    located time with the dense-output state there. Crossings within eventTimeTol after that
//    time count as simultaneous: they are reported too (same t and y, after the terminal
//    hit), so Outcome::events may end with several hits at the stop time; check them all.
//    The located time is at or just past the crossing (g has already changed sign there), so
//    an integration restarted from it does not see the same crossing again.
//  - Observer, called after each accepted step (and at a terminal event) with
//    (t, y, const DormandPrince&): it may call interpolate(t') for t' in
//    [stepBegin(), stepEnd()], and may return ObserverAction::Stop (or return void).
//
// Units: whatever the caller uses for t and y (Loft: seconds and SI); tolerances are in the
// units of y, maxStep/initialStep/fixedStep/eventTimeTol in the units of t (magnitudes; the sign
// follows tEnd − t0, backward integration is supported).
//
// Failure handling (never throws, never loops forever, never returns NaN): a non-finite
// derivative or error estimate rejects the step and shrinks h by 5; after 20 consecutive such
// rejections, or when |h| falls below 16 eps max(|t0|, |tEnd|), or after maxSteps attempted
// steps, or on invalid input (non-finite y0/t0/tEnd, negative or all-zero tolerances, a
// non-finite initial derivative or event value) it returns failed = true with a reason in
// `failure`; t and y are then the last accepted (finite) point.
//
// Performance: allocates nothing per step (fixed-size Eigen vectors held as members; the event
// work lists are sized once per integrate() call; recording an EventHit may grow a vector).
// Pass f as a lambda or functor for inlining; a std::function (Rhs) also works.
// One object is not re-entrant: use one per thread.
#include "sim/ode/BrentRoot.h"
#include "sim/ode/DormandPrinceTableau.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <new>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace loft::ode {

struct Tolerance {
    double rtol = 1e-6;
    double atol = 1e-6;
    std::vector<double> atolEach; // N values >= 0 replacing atol per component; empty: atol for all
    double maxStep = 0.1;      // upper bound on |h|; <= 0 means unlimited
    double initialStep = 0;    // 0: chosen automatically (HNW I, II.4)
    long maxSteps = 1000000;   // attempted (accepted + rejected) steps before giving up
    double fixedStep = 0;      // > 0: constant step, error control off (last step trimmed to tEnd)
    double safety = 0.9;
    double facMin = 0.2;       // smallest step ratio per step
    double facMax = 5.0;       // largest step ratio per step
    double beta = 0.04;        // PI-controller exponent; 0 = standard controller
    double eventTimeTol = 1e-9; // event times located to this (plus a few ulps of t)
    int activeComponents = 0;   // 1..N: integrate the first ones, hold the rest (see above); 0: all N
};

enum class EventDirection { Rising, Falling, Any };
enum class ObserverAction { Continue, Stop };

template <int N>
class DormandPrince {
    static_assert(N > 0, "DormandPrince needs a fixed-size state (a dynamic size would allocate)");

public:
    using State = Eigen::Matrix<double, N, 1>;
    using Rhs = std::function<State(double, const State&)>;

    struct Event {
        std::function<double(double, const State&)> g;
        EventDirection direction = EventDirection::Any;
        bool terminal = true;
        int id = 0;
    };
    struct EventHit {
        int id = 0;
        double t = 0;
        State y = State::Zero();
        EventDirection direction = EventDirection::Any; // how g crossed: Rising or Falling
    };
    struct Outcome {
        double t = 0;
        State y = State::Zero();
        long steps = 0;       // accepted
        long rejected = 0;
        long evaluations = 0; // calls of f
        std::vector<EventHit> events; // in integration order, including a terminal one
        bool stoppedByEvent = false;
        bool stoppedByObserver = false;
        bool failed = false;
        std::string failure;
        double nextStep = 0;  // step size the controller proposes next (signed), for restarts
    };

    // Integrates from (t0, y0) to tEnd, a terminal event, an observer stop, or a failure.
    template <class F, class Obs>
    Outcome integrate(F&& f, double t0, const State& y0, double tEnd, const Tolerance& tol,
                      const std::vector<Event>& events, Obs&& observer);

    template <class F>
    Outcome integrate(F&& f, double t0, const State& y0, double tEnd, const Tolerance& tol,
                      const std::vector<Event>& events = {})
    {
        return integrate(std::forward<F>(f), t0, y0, tEnd, tol, events,
                         [](double, const State&, const DormandPrince&) {});
    }

    // Dense output on the last accepted step; meaningful during observer calls for
    // t in [stepBegin(), stepEnd()] (outside it the polynomial is extrapolated).
    State interpolate(double t) const
    {
        if (hStep_ == 0)
            return yStep_;
        double w[dopri5::kStages];
        dopri5::denseWeights((t - tStep_) / hStep_, w);
        // w[1] is identically 0 (b_2 = 0 and no bubble term for stage 2).
        const int m = active_;
        State y = yStep_;
        y.head(m) = yStep_.head(m) + hStep_ * (w[0] * k_[0].head(m) + w[2] * k_[2].head(m)
                                               + w[3] * k_[3].head(m) + w[4] * k_[4].head(m)
                                               + w[5] * k_[5].head(m) + w[6] * k_[6].head(m));
        return y;
    }
    double stepBegin() const { return tStep_; }
    double stepEnd() const { return tValidEnd_; }
    // Events recorded so far in the current (or last) integrate() call.
    const std::vector<EventHit>& eventsSoFar() const { return hits_; }

private:
    static constexpr int kMaxNonFiniteRetries = 20;
    static constexpr double kNonFiniteShrink = 0.2;

    struct Crossing {
        double t;
        int index;
        EventDirection direction;
    };
    enum class EventResult { None, Terminal, Failed };

    static std::string message(const char* what, double t, double h)
    {
        char buf[320];
        std::snprintf(buf, sizeof buf, "%s (at t = %.12g, step %.3g)", what, t, h);
        return buf;
    }

    static double rms(const State& v) { return std::sqrt(v.squaredNorm() / N); }

    // Mixed error scale, floored so that a pure relative tolerance on an exactly-zero component
    // gives 0/tiny = 0 rather than 0/0.
    State scale(const Tolerance& tol, const State& y0, const State& y1) const
    {
        return (atol_.array() + tol.rtol * y0.cwiseAbs().cwiseMax(y1.cwiseAbs()).array())
            .max(std::numeric_limits<double>::min())
            .matrix();
    }

    // The stage combinations are plain loops over the integrated components on the vectors'
    // storage: all N, a count known at compile time (M = N), or the first active_ (M = 0, frozen
    // components, Tolerance::activeComponents). The compiler vectorises them, where Eigen keeps
    // a fixed size that is not a multiple of its packet (13) scalar and runs a runtime-sized
    // block through a generic loop. Each element is summed in the order the tableau's row is
    // written, as the vector expressions did, so the numbers are the same to the bit.
    //
    // out = y + h (w_0 k_0 + ... + w_{K-1} k_{K-1}) on the first n components.
    template <int K>
    static void combine(int n, double* __restrict out, const double* __restrict y, double h,
                        const double (&w)[K], const double* const (&k)[K])
    {
        for (int i = 0; i < n; ++i) {
            double sum = w[0] * k[0][i];
            for (int j = 1; j < K; ++j)
                sum += w[j] * k[j][i];
            out[i] = y[i] + h * sum;
        }
    }
    // k = f(t, y) with f's result built in k's storage (guaranteed copy elision of the returned
    // prvalue): no copy of the state per evaluation. State is trivially destructible, so its
    // storage may be reused without ending the old object first.
    template <class F>
    static void evaluate(F& f, double t, const State& y, State& k)
    {
        static_assert(std::is_trivially_destructible_v<State>, "the stage storage is reused in place");
        ::new (static_cast<void*>(&k)) State(f(t, y));
    }
    // Whether the first n elements of a, b and c are all finite (|x| <= max is false for NaN and
    // infinities), in one pass without branches.
    static bool allFinite(int n, const double* a, const double* b, const double* c)
    {
        constexpr double big = std::numeric_limits<double>::max();
        bool finite = true;
        for (int i = 0; i < n; ++i)
            finite = finite & (std::abs(a[i]) <= big) & (std::abs(b[i]) <= big) & (std::abs(c[i]) <= big);
        return finite;
    }

    // Stages 2..7 of a step of size h from (t, yStep_) with k_[0] = f(t, yStep_); writes
    // k_[1..6] and yNew_ (its first n components: the frozen ones were set at the start).
    // Returns false if anything integrated came out non-finite.
    template <int M, class F>
    bool attemptStep(F& f, double t, double h)
    {
        using namespace dopri5;
        const int n = M > 0 ? M : active_;
        const double* y = yStep_.data();
        const double *k0 = k_[0].data(), *k1 = k_[1].data(), *k2 = k_[2].data(), *k3 = k_[3].data(),
                     *k4 = k_[4].data(), *k5 = k_[5].data();
        combine<1>(n, yTmp_.data(), y, h, {a[1][0]}, {k0});
        evaluate(f, t + c[1] * h, yTmp_, k_[1]);
        combine<2>(n, yTmp_.data(), y, h, {a[2][0], a[2][1]}, {k0, k1});
        evaluate(f, t + c[2] * h, yTmp_, k_[2]);
        combine<3>(n, yTmp_.data(), y, h, {a[3][0], a[3][1], a[3][2]}, {k0, k1, k2});
        evaluate(f, t + c[3] * h, yTmp_, k_[3]);
        combine<4>(n, yTmp_.data(), y, h, {a[4][0], a[4][1], a[4][2], a[4][3]}, {k0, k1, k2, k3});
        evaluate(f, t + c[4] * h, yTmp_, k_[4]);
        combine<5>(n, yTmp_.data(), y, h, {a[5][0], a[5][1], a[5][2], a[5][3], a[5][4]},
                   {k0, k1, k2, k3, k4});
        evaluate(f, t + c[5] * h, yTmp_, k_[5]);
        combine<5>(n, yNew_.data(), y, h, {a[6][0], a[6][2], a[6][3], a[6][4], a[6][5]},
                   {k0, k2, k3, k4, k5});
        evaluate(f, t + h, yNew_, k_[6]);
        // A non-finite stage makes anything it enters with a non-zero weight non-finite: k_[2..5]
        // enter yNew_ (b_i != 0); k_[1] (b_2 = 0, and weight 0 in the error estimate) and k_[6]
        // (b_7 = 0; with a fixed step no error estimate is formed) are checked themselves.
        return allFinite(n, yNew_.data(), k1, k_[6].data());
    }

    // RMS over all N components of the error estimate h sum e_i k_i over the mixed scale
    // (scale()); the frozen components count as exact (0).
    template <int M>
    double errorNorm(double h, const Tolerance& tol) const
    {
        using namespace dopri5;
        const int n = M > 0 ? M : active_;
        const double *k0 = k_[0].data(), *k2 = k_[2].data(), *k3 = k_[3].data(), *k4 = k_[4].data(),
                     *k5 = k_[5].data(), *k6 = k_[6].data();
        const double *y0 = yStep_.data(), *y1 = yNew_.data(), *atol = atol_.data();
        const double rtol = tol.rtol;
        State q = State::Zero();
        double* __restrict qd = q.data();
        for (int i = 0; i < n; ++i) {
            const double err = h * (e[0] * k0[i] + e[2] * k2[i] + e[3] * k3[i] + e[4] * k4[i]
                                    + e[5] * k5[i] + e[6] * k6[i]);
            const double a0 = std::abs(y0[i]), a1 = std::abs(y1[i]);
            const double sc = atol[i] + rtol * (a0 < a1 ? a1 : a0);  // std::max, as cwiseMax
            constexpr double tiny = std::numeric_limits<double>::min();
            qd[i] = err / (sc < tiny ? tiny : sc);
        }
        return rms(q);
    }

    // A step attempt and its error norm (0 for a fixed step); false if non-finite.
    template <class F>
    bool attemptStepAndNorm(F& f, double t, double h, const Tolerance& tol, bool fixed, double& err)
    {
        bool ok;
        if (active_ == N) {
            ok = attemptStep<N>(f, t, h);
            err = ok && !fixed ? errorNorm<N>(h, tol) : 0.0;
        } else {
            ok = attemptStep<0>(f, t, h);
            err = ok && !fixed ? errorNorm<0>(h, tol) : 0.0;
        }
        return ok && std::isfinite(err);
    }

    // HNW I, Sect. II.4, "Starting step size": h0 from ||y0||/||f0||, one explicit Euler step to
    // estimate ||y''||, then h1 = (0.01 / max(||f0||, ||y''||))^(1/5) for this order-5 pair.
    template <class F>
    double startingStep(F& f, double t, const Tolerance& tol, double dir, double hCap, long& evals)
    {
        const State sc = scale(tol, yStep_, yStep_);
        const double d0 = rms(yStep_.cwiseQuotient(sc));
        k_[0].tail(N - active_).setZero();  // frozen components do not move
        const double d1 = rms(k_[0].cwiseQuotient(sc));
        double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
        h0 = std::min(h0, hCap);
        yTmp_ = yStep_ + (dir * h0) * k_[0];
        evaluate(f, t + dir * h0, yTmp_, k_[1]);
        k_[1].tail(N - active_).setZero();
        ++evals;
        if (!k_[1].allFinite())
            return h0;
        const double d2 = rms((k_[1] - k_[0]).cwiseQuotient(sc)) / h0;
        const double m = std::max(d1, d2);
        const double h1 = (m <= 1e-15) ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / m, 0.2);
        return std::min({100.0 * h0, h1, hCap});
    }

    template <class Obs>
    bool observerWantsStop(Obs& obs, double t, const State& y) const
    {
        using R = std::invoke_result_t<Obs&, double, const State&, const DormandPrince&>;
        if constexpr (std::is_void_v<R>) {
            obs(t, y, *this);
            return false;
        } else {
            static_assert(std::is_same_v<std::decay_t<R>, ObserverAction>,
                          "observer must return void or loft::ode::ObserverAction");
            return obs(t, y, *this) == ObserverAction::Stop;
        }
    }

    // Checks all events on the accepted step [tStep_, t1] (end state yNew_). Records hits in
    // integration order up to and including the first terminal one.
    EventResult processEvents(const std::vector<Event>& events, double t1, double dir,
                              const Tolerance& tol, std::string& failure)
    {
        crossings_.clear();
        for (std::size_t j = 0; j < events.size(); ++j) {
            const Event& ev = events[j];
            const double g1 = ev.g(t1, static_cast<const State&>(yNew_));
            if (!std::isfinite(g1)) {
                char what[96];
                std::snprintf(what, sizeof what, "event function (id %d) returned a non-finite value", ev.id);
                failure = message(what, t1, hStep_);
                return EventResult::Failed;
            }
            const int s = gSign_[j];
            const bool crossed = s != 0 && (g1 == 0 || (g1 > 0) != (s > 0));
            if (crossed) {
                const EventDirection d = s < 0 ? EventDirection::Rising : EventDirection::Falling;
                if (ev.direction == EventDirection::Any || ev.direction == d) {
                    const auto gAt = [this, &ev](double tt) { return ev.g(tt, interpolate(tt)); };
                    const double tolT = std::max(tol.eventTimeTol,
                                                 4.0 * std::numeric_limits<double>::epsilon() * std::abs(t1));
                    const double tc = brentRoot(gAt, tStep_, gPrev_[j], t1, g1, tolT);
                    crossings_.push_back({tc, static_cast<int>(j), d});
                }
                gSign_[j] = g1 > 0 ? 1 : (g1 < 0 ? -1 : -s);
            } else if (g1 != 0) {
                gSign_[j] = g1 > 0 ? 1 : -1;
            }
            gPrev_[j] = g1;
        }
        std::sort(crossings_.begin(), crossings_.end(),
                  [dir](const Crossing& x, const Crossing& y) { return dir * x.t < dir * y.t; });
        // Record in time order up to the first terminal crossing, plus any crossing that is
        // simultaneous with it (within the event time tolerance): a restart from the stop time
        // could not see those again, their g being already past zero there.
        bool terminal = false;
        double tStop = 0;
        for (const Crossing& cr : crossings_) {
            if (terminal && dir * (cr.t - tStop) > tol.eventTimeTol)
                break;
            const Event& ev = events[static_cast<std::size_t>(cr.index)];
            EventHit hit;
            hit.id = ev.id;
            hit.t = terminal ? tStop : cr.t;
            hit.y = interpolate(hit.t);
            hit.direction = cr.direction;
            hits_.push_back(hit);
            if (ev.terminal && !terminal) {
                terminal = true;
                tStop = cr.t;
            }
        }
        return terminal ? EventResult::Terminal : EventResult::None;
    }

    State k_[dopri5::kStages];
    State yStep_ = State::Zero(); // state at the start of the current step
    State yNew_ = State::Zero();  // candidate state at its end
    State yTmp_ = State::Zero();  // stage argument
    State atol_ = State::Zero();  // absolute tolerance of each component (Tolerance::atol/atolEach)
    int active_ = N;              // components integrated (Tolerance::activeComponents)
    double tStep_ = 0;
    double hStep_ = 0;
    double tValidEnd_ = 0;
    std::vector<double> gPrev_;
    std::vector<int> gSign_;
    std::vector<Crossing> crossings_;
    std::vector<EventHit> hits_;
};

template <int N>
template <class F, class Obs>
typename DormandPrince<N>::Outcome DormandPrince<N>::integrate(F&& f, double t0, const State& y0, double tEnd,
                                                               const Tolerance& tol,
                                                               const std::vector<Event>& events, Obs&& observer)
{
    Outcome out;
    out.t = t0;
    out.y = y0;
    hits_.clear();
    hStep_ = 0;
    tStep_ = tValidEnd_ = t0;
    yStep_ = y0;
    const auto finish = [&out, this]() {
        out.events = hits_;
        return out;
    };
    const auto fail = [&](std::string why) {
        out.failed = true;
        out.failure = std::move(why);
        return finish();
    };

    if (!std::isfinite(t0) || !std::isfinite(tEnd) || !y0.allFinite())
        return fail(message("non-finite start time, end time or initial state", t0, 0));
    const bool fixed = tol.fixedStep > 0;
    if (!tol.atolEach.empty() && tol.atolEach.size() != static_cast<std::size_t>(N))
        return fail(message("atolEach must hold one tolerance per state component", t0, 0));
    if (tol.atolEach.empty())
        atol_.setConstant(tol.atol);
    else
        atol_ = Eigen::Map<const State>(tol.atolEach.data());
    if (!fixed && !(tol.rtol >= 0 && (atol_.array() >= 0).all() && (tol.rtol > 0 || (atol_.array() > 0).all())))
        return fail(message("tolerances must be non-negative and not both zero", t0, 0));
    if (!(tol.fixedStep >= 0) || !(tol.safety > 0) || !(tol.facMin > 0) || !(tol.facMax >= 1)
        || std::isnan(tol.maxStep) || !(tol.initialStep >= 0))
        return fail(message("invalid step-size control settings", t0, 0));
    if (tol.activeComponents < 0 || tol.activeComponents > N)
        return fail(message("activeComponents must be 0 (all) or 1 to the state size", t0, 0));
    active_ = tol.activeComponents == 0 ? N : tol.activeComponents;
    yTmp_ = y0;  // the frozen components of every stage argument and step end, set once
    yNew_ = y0;
    for (const Event& ev : events)
        if (!ev.g)
            return fail(message("event without a function", t0, 0));

    const double span = tEnd - t0;
    if (span == 0)
        return finish();
    const double dir = span > 0 ? 1.0 : -1.0;
    const double maxStep = tol.maxStep > 0 ? tol.maxStep : std::numeric_limits<double>::infinity();
    const double hMin = 16.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(t0), std::abs(tEnd));

    evaluate(f, t0, yStep_, k_[0]);
    out.evaluations = 1;
    if (!k_[0].allFinite())
        return fail(message("right-hand side is non-finite at the initial state", t0, 0));

    gPrev_.assign(events.size(), 0.0);
    gSign_.assign(events.size(), 0);
    crossings_.clear();
    crossings_.reserve(events.size());
    hits_.reserve(16);
    for (std::size_t j = 0; j < events.size(); ++j) {
        const double g0 = events[j].g(t0, y0);
        if (!std::isfinite(g0))
            return fail(message("event function returned a non-finite value at the initial state", t0, 0));
        gPrev_[j] = g0;
        gSign_[j] = g0 > 0 ? 1 : (g0 < 0 ? -1 : 0);
    }

    double h;
    if (fixed)
        h = dir * tol.fixedStep;
    else if (tol.initialStep > 0)
        h = dir * std::min(tol.initialStep, maxStep);
    else
        h = dir * startingStep(f, t0, tol, dir, std::min(maxStep, std::abs(span)), out.evaluations);

    const double alpha = 0.2 - 0.75 * tol.beta;
    double logErrOld = std::log(1e-4);  // ln errOld: the controller works with logarithms
    bool lastRejected = false;
    int nonFiniteStreak = 0;
    long attempts = 0;
    double t = t0;

    for (;;) {
        if (attempts >= tol.maxSteps) {
            char what[96];
            std::snprintf(what, sizeof what, "maximum number of steps (%ld) reached before the end time",
                          tol.maxSteps);
            return fail(message(what, t, h));
        }
        ++attempts;
        bool last = false;
        if (fixed) {
            if ((t + h * (1.0 + 1e-9) - tEnd) * dir >= 0) {
                h = tEnd - t;
                last = true;
            }
        } else {
            if (std::abs(h) > maxStep)
                h = dir * maxStep;
            // Stretch the step to tEnd rather than leave a sliver (as the DOPRI5 code does),
            // unless that would exceed maxStep.
            if ((t + 1.01 * h - tEnd) * dir >= 0 && std::abs(tEnd - t) <= maxStep) {
                h = tEnd - t;
                last = true;
            }
        }

        double err = 0;
        bool ok = attemptStepAndNorm(f, t, h, tol, fixed, err);
        out.evaluations += 6;
        if (!ok) {
            ++out.rejected;
            ++nonFiniteStreak;
            if (fixed)
                return fail(message("right-hand side returned a non-finite value (NaN or Inf) "
                                    "with a fixed step size", t, h));
            h *= kNonFiniteShrink;
            lastRejected = true;
            if (nonFiniteStreak > kMaxNonFiniteRetries || std::abs(h) < hMin)
                return fail(message("right-hand side returned a non-finite value (NaN or Inf) "
                                    "even after repeated step-size reductions", t, h));
            continue;
        }
        if (!fixed && err > 1.0) {
            ++out.rejected;
            nonFiniteStreak = 0;
            h *= std::max(tol.facMin, tol.safety * std::pow(err, -0.2));
            lastRejected = true;
            if (std::abs(h) < hMin)
                return fail(message("step size underflow: the tolerance cannot be met "
                                    "(singular or extremely stiff problem?)", t, h));
            continue;
        }

        // Accepted.
        nonFiniteStreak = 0;
        ++out.steps;
        double hNext = h;
        if (!fixed) {
            // err^-alpha errOld^beta as one exp of logarithms (one log and one exp per step
            // instead of two pow; the same factor to a few ulps).
            const double logErr = std::log(std::max(err, 1e-16));
            double fac = tol.safety * std::exp(tol.beta * logErrOld - alpha * logErr);
            fac = std::min(tol.facMax, std::max(tol.facMin, fac));
            if (lastRejected)
                fac = std::min(fac, 1.0);
            hNext = h * fac;
            logErrOld = std::max(logErr, std::log(1e-4));
        }
        lastRejected = false;
        const double t1 = last ? tEnd : t + h;
        tStep_ = t;
        hStep_ = h;
        tValidEnd_ = t1;
        out.nextStep = hNext;

        if (!events.empty()) {
            const EventResult r = processEvents(events, t1, dir, tol, out.failure);
            if (r == EventResult::Failed) {
                out.failed = true;
                out.t = t;
                out.y = yStep_;
                return finish();
            }
            if (r == EventResult::Terminal) {
                const EventHit& hit = hits_.back(); // all hits at the stop time share t and y
                tValidEnd_ = hit.t;
                out.t = hit.t;
                out.y = hit.y;
                out.stoppedByEvent = true;
                observerWantsStop(observer, hit.t, hit.y);
                return finish();
            }
        }
        if (observerWantsStop(observer, t1, yNew_)) {
            out.t = t1;
            out.y = yNew_;
            out.stoppedByObserver = true;
            return finish();
        }

        yStep_ = yNew_;
        k_[0] = k_[6];
        t = t1;
        out.t = t;
        out.y = yStep_;
        if (last)
            return finish();
        h = hNext;
    }
}

} // namespace loft::ode
