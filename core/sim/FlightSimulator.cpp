#include "sim/FlightSimulator.h"

#include "util/Angles.h"
#include "sim/FlightDynamics.h"
#include "sim/ode/DormandPrince.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace loft {

namespace {

using Integrator = ode::DormandPrince<state::Size>;
using Event = Integrator::Event;

// Trigger ids for the integrator's events.
enum EventId { RailExit = 1, Apogee, Ground, PadContact, Separation, DeployBase = 100,
               IgnitionBase = 1000, BurnoutBase = 2000 };

// An angle of attack under power that means the rocket is lost (tumbled). A judgement, not a
// measurement: far past the stall of the fins (kFinStallAngle_rad, 20 deg) and of the body's linear
// range, where no stable rocket goes under thrust; checked only above kTumbleMinAirspeed_mps,
// because at lift-off the airspeed is small and its direction follows the wind, not the rocket.
constexpr double kTumbleAngle_rad = degToRad(60.0);
constexpr double kTumbleMinAirspeed_mps = 10;

// The top of the trajectory (vertical speed falling through zero) and the ground.
Event apogeeEvent()
{
    return {[](double, const FlightState& s) { return s[state::VerticalSpeed]; }, ode::EventDirection::Falling, true, Apogee};
}
Event groundEvent()
{
    return {[](double, const FlightState& s) { return s[state::Up]; }, ode::EventDirection::Falling, true, Ground};
}

// Where a branch starts: the launch pad, or the state of the stack at a separation.
struct BranchStart {
    double t = 0;
    FlightState y;
    FlightPhase phase = FlightPhase::Rail;
    std::vector<std::string> deployed;  // devices already open (by name)
};

class Flight {
public:
    Flight(const FlightSetup& s, const SimulationControl& c) : s_(&s), c_(c) { dyn_.emplace(s); }
    FlightResult run();
    // A separated part, from the stack's state at the separation to the ground.
    FlightResult runBranch(const BranchStart& start);

private:
    void record(const std::string& type, double t, const FlightState& y, const std::string& name = {});
    void sampleUpTo(double tEnd, const Integrator& dp, FlightPhase phase);
    void addRow(double t, const FlightState& y, FlightPhase phase);
    bool cancelled(double t) const;
    void deploy(size_t i, double t, FlightState& y, FlightPhase& phase);
    void findBallisticApogee(double t, const FlightState& y);
    ode::Tolerance tolerance() const;
    void finishSummary(double t, const FlightState& y);
    FlightResult fly(double t, FlightState y, FlightPhase phase);
    // Separation at t: the separated part is flown to the ground as a branch of its own, and
    // this flight goes on with the stack above (its set-up, its devices, its inertia).
    void separate(double t, FlightState& y, FlightPhase& phase);
    void setBody(const FlightSetup& s, double t, FlightState& y, const std::vector<std::string>& open);

    const FlightSetup* s_;
    const SimulationControl& c_;
    std::optional<FlightDynamics> dyn_;
    FlightResult r_;
    long nextSample_ = 0;
    bool railExited_ = false, apogeeDone_ = false, ballisticDone_ = false;
    // A separated part's flight (runBranch): one that tumbles under power flies on to the ground
    // with a "tumble" event (tumbled_), where the main branch's flight stops as lost.
    bool separatedPart_ = false, tumbled_ = false;
    std::vector<bool> ignited_, burnedOut_, deployed_;
    double apogeeTime_ = 0;
};

bool Flight::cancelled(double t) const
{
    if (c_.cancel && c_.cancel->load(std::memory_order_relaxed))
        return true;
    return c_.progress && !c_.progress(t);
}

void Flight::record(const std::string& type, double t, const FlightState& y, const std::string& name)
{
    r_.events.push_back({type, name, t, y[state::Up], y.segment<3>(state::Velocity).norm()});
}

void Flight::addRow(double t, const FlightState& y, FlightPhase phase)
{
    FlightDiagnostics d;
    dyn_->derivative(phase, t, y, &d);
    const double v = y.segment<3>(state::Velocity).norm();
    r_.series.rows.push_back({t, y[state::Up], y[state::VerticalSpeed], v, d.acceleration.z(), d.acceleration.norm(), d.mach,
                              radToDeg(d.alpha_rad), d.thrust_n, d.mass_kg, d.cg_m, d.cp_m,
                              d.margin_cal, d.cd, d.drag_n, y[state::East], y[state::North], std::hypot(y[state::East], y[state::North]),
                              std::hypot(d.wind.x(), d.wind.y()), d.density_kgm3});
}

void Flight::sampleUpTo(double tEnd, const Integrator& dp, FlightPhase phase)
{
    if (!c_.recordSeries || !(s_->outputInterval_s > 0))
        return;
    for (;;) {
        const double tk = static_cast<double>(nextSample_) * s_->outputInterval_s;
        if (tk > tEnd + 1e-12)
            break;
        addRow(tk, dp.interpolate(tk), phase);
        ++nextSample_;
    }
}

FlightResult Flight::run()
{
    const bool fires = std::any_of(s_->motors.begin(), s_->motors.end(),
                                   [](const MountedMotor& m) { return m.fires() && m.ignition_s == 0; });
    if (!fires) {
        r_.failure = FlightFailure::NoMotor;
        r_.failureMessage = "no motor: choose one with --motor or in the design";
        return r_;
    }
    r_.branchName = s_->branchName;
    FlightState y = dyn_->initialState();
    record("launch", 0, y);
    setBody(*s_, 0, y, {});
    return fly(0, y, FlightPhase::Rail);
}

FlightResult Flight::runBranch(const BranchStart& start)
{
    r_.branchName = s_->branchName;
    FlightState y = start.y;
    railExited_ = true;
    separatedPart_ = true;
    setBody(*s_, start.t, y, start.deployed);
    if (c_.recordSeries && s_->outputInterval_s > 0)
        nextSample_ = static_cast<long>(std::ceil(start.t / s_->outputInterval_s - 1e-9));
    FlightPhase phase = start.phase == FlightPhase::Rail ? FlightPhase::Free : start.phase;
    if (std::any_of(deployed_.begin(), deployed_.end(), [](bool d) { return d; }))
        phase = FlightPhase::Descent;
    else if (phase == FlightPhase::Descent)
        phase = FlightPhase::Free;
    if (y[state::VerticalSpeed] <= 0) {
        // Separated on the way down: its top is where it starts.
        apogeeDone_ = true;
        apogeeTime_ = start.t;
        r_.apogee_m = y[state::Up];
        r_.timeToApogee_s = start.t;
    }
    return fly(start.t, y, phase);
}

void Flight::setBody(const FlightSetup& s, double t, FlightState& y, const std::vector<std::string>& open)
{
    const double iyyBefore = dyn_->setup().massAt(t).iyy_kgm2;
    s_ = &s;
    dyn_.emplace(s);
    const double iyyAfter = s.massAt(t).iyy_kgm2;
    // The body turns on at the rate it had: its angular momentum scales with its inertia.
    if (iyyBefore > 0)
        y.segment<3>(state::AngularMomentum) *= iyyAfter / iyyBefore;
    ignited_.assign(s.motors.size(), false);
    burnedOut_.assign(s.motors.size(), false);
    for (size_t i = 0; i < s.motors.size(); ++i) {
        ignited_[i] = !s.motors[i].fires() || s.motors[i].ignition_s <= t;
        burnedOut_[i] = !s.motors[i].fires() || s.burnoutTime(i) <= t;
    }
    deployed_.assign(s.recovery.size(), false);
    double cdA = 0;
    for (size_t i = 0; i < s.recovery.size(); ++i)
        if (std::find(open.begin(), open.end(), s.recovery[i].name) != open.end()) {
            deployed_[i] = true;
            cdA += s.recovery[i].cdArea_m2 * s.perturbation.chuteCdScale;
        }
    dyn_->setDescentCdA(cdA);
}

void Flight::separate(double t, FlightState& y, FlightPhase& phase)
{
    const StageSeparation& sep = *s_->nextSeparation;
    record("separation", t, y, sep.stage);
    std::vector<std::string> open;
    for (size_t i = 0; i < s_->recovery.size(); ++i)
        if (deployed_[i])
            open.push_back(s_->recovery[i].name);
    Flight branch(*sep.separated, c_);
    branch.dyn_.emplace(*s_);  // the inertia it separates with
    r_.branches.push_back(branch.runBranch({t, y, phase, open}));
    // A separated part that itself separates later brings its own branches along.
    FlightResult& b = r_.branches.back();
    std::vector<FlightResult> nested = std::move(b.branches);
    b.branches.clear();
    for (FlightResult& n : nested)
        r_.branches.push_back(std::move(n));
    const FlightSetup& upper = *sep.upper;
    setBody(upper, t, y, open);
    if (phase == FlightPhase::Descent && !std::any_of(deployed_.begin(), deployed_.end(), [](bool d) { return d; }))
        phase = FlightPhase::Free;
}

FlightResult Flight::fly(double t, FlightState y, FlightPhase phase)
{
    ode::Tolerance tol = tolerance();
    Integrator dp;
    double maxAccel = 0, maxSpeed = 0, maxMach = 0, maxRoll = 0, minMargin = std::numeric_limits<double>::infinity();

    while (true) {
        const double tb = s_->lastBurnoutTime();
        std::vector<double> thrustPointTimes;
        for (const MountedMotor& m : s_->motors)
            if (m.fires())
                for (double tp : m.motor.time_s)
                    thrustPointTimes.push_back(m.ignition_s + tp * s_->perturbation.burnTimeScale);
        std::vector<Event> events;
        const auto add = [&](int id, ode::EventDirection dir, std::function<double(double, const FlightState&)> g) {
            events.push_back({std::move(g), dir, true, id});
        };
        if (phase == FlightPhase::Rail) {
            const Eigen::Vector3d u = dyn_->railDirection();
            const double travel = s_->railTravel_m;
            add(RailExit, ode::EventDirection::Rising,
                [u, travel](double, const FlightState& s) { return s.segment<3>(state::Position).dot(u) - travel; });
            // Sliding back onto the pad (thrust dipping below weight just after lift-off): the
            // pad stops the rocket, which waits there for the thrust to rise again.
            add(PadContact, ode::EventDirection::Falling,
                [u](double, const FlightState& s) { return s.segment<3>(state::Position).dot(u); });
        } else {
            events.push_back(groundEvent());
        }
        const auto at = [&](int id, double te) {
            add(id, ode::EventDirection::Rising, [te](double tt, const FlightState&) { return tt - te; });
        };
        for (size_t i = 0; i < s_->motors.size(); ++i) {
            if (!ignited_[i])
                at(IgnitionBase + static_cast<int>(i), s_->motors[i].ignition_s);
            if (!burnedOut_[i])
                at(BurnoutBase + static_cast<int>(i), s_->burnoutTime(i));
        }
        if (s_->nextSeparation)
            at(Separation, s_->nextSeparation->time_s);
        if (!apogeeDone_ && phase != FlightPhase::Rail)
            events.push_back(apogeeEvent());
        for (size_t i = 0; i < s_->recovery.size(); ++i) {
            if (deployed_[i])
                continue;
            const RecoveryInfo& rd = s_->recovery[i];
            const int id = DeployBase + static_cast<int>(i);
            if (rd.event == DeployEvent::Ejection && std::isfinite(rd.ejectionTime_s)) {
                at(id, rd.ejectionTime_s);
            } else if (rd.event == DeployEvent::Separation && std::isfinite(rd.separationTime_s)) {
                at(id, rd.separationTime_s);
            } else if (rd.event == DeployEvent::LowerSeparation && std::isfinite(rd.lowerSeparationTime_s)) {
                at(id, rd.lowerSeparationTime_s);
            } else if (rd.event == DeployEvent::Launch) {
                at(id, rd.delay_s);  // launch is the flight's time 0, a branch's clock included
            } else if (apogeeDone_ && rd.event == DeployEvent::Apogee) {
                const double te = apogeeTime_ + rd.delay_s;
                add(id, ode::EventDirection::Rising, [te](double tt, const FlightState&) { return tt - te; });
            } else if (apogeeDone_ && rd.event == DeployEvent::Altitude) {
                const double h = rd.altitude_m;
                add(id, ode::EventDirection::Falling, [h](double, const FlightState& s) { return s[state::Up] - h; });
            }
        }
        // A rocket that cannot lift itself stays on the rail until its motor is spent; the rail
        // phase ends one second after burnout (a margin, not physics: any time after burnout
        // would do, since thrust and mass no longer change there; one second clears the
        // rounding of a burn-time scale as FlightDynamics' spent-mass time does).
        const double tEnd = phase == FlightPhase::Rail ? tb + 1.0 : s_->maxTime_s;

        // Under a recovery device nothing oscillates and every event is a single crossing, so
        // the step limit (there to keep two sign changes out of one step) can be looser. The
        // factor 20 (2 s at the default 0.1 s) is a choice: the error control still bounds the
        // step, and the descent's only events (an altitude deployment, the ground) are crossings
        // of an altitude that falls steadily under a recovery device.
        tol.maxStep = phase == FlightPhase::Descent ? 20 * s_->maxStep_s : s_->maxStep_s;
        // Under a recovery device the attitude and angular momentum are frozen (3-DOF: the
        // descent's derivative of them is 0): only position and velocity are integrated, with
        // the same error norm and so the same steps (DormandPrince.h, frozen components).
        tol.activeComponents = phase == FlightPhase::Descent ? state::Quaternion : 0;
        bool stop = false;
        // The integrator's last evaluation of a step is at the step's end (Dormand-Prince is
        // "first same as last"), where the observer needs the diagnostics: they are kept, and
        // the observer takes them when its (t, y) is exactly that point instead of evaluating
        // the right-hand side once more.
        double lastT = std::numeric_limits<double>::quiet_NaN();
        FlightState lastY;
        FlightDiagnostics lastDiag;
        const auto rhs = [&](double tt, const FlightState& s) {
            if (phase == FlightPhase::Descent)  // the observer takes no diagnostics there
                return dyn_->derivative(phase, tt, s);
            lastT = tt;
            lastY = s;
            lastDiag = FlightDiagnostics();
            return dyn_->derivative(phase, tt, s, &lastDiag);
        };
        const auto observer = [&](double tt, const FlightState& s, const Integrator& integ) {
            sampleUpTo(tt, integ, phase);
            const double speed = s.segment<3>(state::Velocity).norm();
            maxSpeed = std::max(maxSpeed, speed);
            if (phase != FlightPhase::Descent) {
                // Thrust peaks are short and sit on the curve's points; a step end rarely falls
                // on one, so the acceleration is also evaluated at every curve point in the step.
                const double t0 = integ.stepBegin();
                for (double tk : thrustPointTimes) {
                    if (tk <= t0 || tk >= tt)
                        continue;
                    FlightDiagnostics dk;
                    dyn_->derivative(phase, tk, integ.interpolate(tk), &dk);
                    maxAccel = std::max(maxAccel, dk.acceleration.norm());
                }
                FlightDiagnostics d;
                if (tt == lastT && s == lastY)
                    d = lastDiag;
                else
                    dyn_->derivative(phase, tt, s, &d);
                maxAccel = std::max(maxAccel, d.acceleration.norm());
                maxMach = std::max(maxMach, d.mach);
                if (std::abs(d.rollRate_radps) > std::abs(maxRoll))
                    maxRoll = d.rollRate_radps;
                if (phase == FlightPhase::Free && tt <= tb) {
                    minMargin = std::min(minMargin, d.margin_cal);
                    const bool tumbles = d.alpha_rad > kTumbleAngle_rad && d.airspeed_mps > kTumbleMinAirspeed_mps;
                    if (tumbles && separatedPart_ && !tumbled_) {
                        // A jettisoned booster still burning (Pods--powered with recovery
                        // deployment.ork's pods, lit to 1.01 s, separate at 0.86 s) is no lost
                        // flight: it tumbles and falls, as OpenRocket's branch does.
                        tumbled_ = true;
                        record("tumble", tt, s);
                    } else if (tumbles && !separatedPart_) {
                        r_.failure = FlightFailure::Tumbled;
                        r_.failureMessage = "the rocket tumbled under power at t = "
                                            + std::to_string(tt) + " s (angle of attack "
                                            + std::to_string(static_cast<int>(radToDeg(d.alpha_rad)))
                                            + " deg): it is unstable";
                        stop = true;
                    }
                }
            }
            if (cancelled(tt)) {
                r_.failure = FlightFailure::Cancelled;
                r_.failureMessage = "cancelled";
                stop = true;
            }
            return stop ? ode::ObserverAction::Stop : ode::ObserverAction::Continue;
        };
        const Integrator::Outcome out = dp.integrate(rhs, t, y, tEnd, tol, events, observer);
        r_.integratorSteps += out.steps;
        r_.rhsEvaluations += out.evaluations;
        tol.initialStep = std::abs(out.nextStep) > 0 ? std::abs(out.nextStep) : 0;
        t = out.t;
        y = out.y;
        r_.maxVelocity_mps = maxSpeed;
        r_.maxAcceleration_mps2 = maxAccel;
        r_.maxMach = maxMach;
        r_.maxRollRate_radps = maxRoll;
        r_.minStabilityPowered_cal = std::isfinite(minMargin) ? minMargin : r_.stabilityRailExit_cal;
        if (out.failed) {
            r_.failure = FlightFailure::IntegratorFailed;
            r_.failureMessage = "the integrator failed at t = " + std::to_string(t) + " s: " + out.failure;
            return r_;
        }
        if (stop)
            return r_;
        if (!out.stoppedByEvent) {
            if (phase == FlightPhase::Rail) {
                r_.failure = FlightFailure::NeverLeftRail;
                r_.failureMessage = "the rocket never left the rail: thrust "
                                    + std::to_string(s_->motors.front().motor.maxThrust_n() * s_->perturbation.thrustScale)
                                    + " N at most against a weight of "
                                    + std::to_string(s_->massAt(0).mass_kg * 9.81) + " N";
            } else {
                r_.failure = FlightFailure::Timeout;
                r_.failureMessage = "the flight had not ended after " + std::to_string(s_->maxTime_s) + " s";
            }
            return r_;
        }
        // Every event located at this instant (burnout and a zero-delay ejection coincide).
        bool landed = false, separates = false;
        for (const auto& hit : out.events) {
            if (hit.t != out.t)
                continue;
            const int id = hit.id;
            if (id == PadContact) {
                y.segment<3>(state::Position).setZero();
                y.segment<3>(state::Velocity).setZero();
            } else if (id == Ground) {
                landed = true;
            } else if (id == RailExit) {
                railExited_ = true;
                phase = FlightPhase::Free;
                record("rail_exit", t, y);
                r_.railExitTime_s = t;
                r_.railExitVelocity_mps = y.segment<3>(state::Velocity).norm();
                FlightDiagnostics d;
                dyn_->derivative(FlightPhase::Free, t, y, &d);
                r_.stabilityRailExit_cal = d.margin_cal;
                minMargin = std::min(minMargin, d.margin_cal);
                r_.minStabilityPowered_cal = minMargin;
            } else if (id == Separation) {
                separates = true;  // after the other events of this instant (an ignition that triggers it)
            } else if (id >= BurnoutBase) {
                const size_t i = static_cast<size_t>(id - BurnoutBase);
                burnedOut_[i] = true;
                record("burnout", t, y, s_->motors.size() > 1 || s_->nextSeparation || !r_.branches.empty() ? s_->motors[i].stage : std::string());
                r_.burnoutTime_s = t;
                r_.burnoutAltitude_m = y[state::Up];
            } else if (id >= IgnitionBase) {
                const size_t i = static_cast<size_t>(id - IgnitionBase);
                ignited_[i] = true;
                record("ignition", t, y, s_->motors[i].stage);
            } else if (id == Apogee) {
                apogeeDone_ = true;
                apogeeTime_ = t;
                record("apogee", t, y);
                r_.apogee_m = y[state::Up];
                r_.timeToApogee_s = t;
            } else if (id >= DeployBase) {
                deploy(static_cast<size_t>(id - DeployBase), t, y, phase);
            }
        }
        if (separates && !landed) {
            separate(t, y, phase);
            tol = tolerance();
        }
        // Devices whose trigger is already due (zero delay at apogee, ejection before this
        // instant, deployment altitude above the apogee) open now: an event function that starts
        // at exactly zero would never fire.
        for (size_t i = 0; i < s_->recovery.size(); ++i) {
            if (deployed_[i])
                continue;
            const RecoveryInfo& rd = s_->recovery[i];
            const bool due = (rd.event == DeployEvent::Ejection && rd.ejectionTime_s <= t)
                             || (rd.event == DeployEvent::Separation && rd.separationTime_s <= t)
                             || (rd.event == DeployEvent::LowerSeparation && rd.lowerSeparationTime_s <= t)
                             || (rd.event == DeployEvent::Launch && rd.delay_s <= t)
                             || (apogeeDone_ && rd.event == DeployEvent::Apogee && apogeeTime_ + rd.delay_s <= t)
                             || (apogeeDone_ && rd.event == DeployEvent::Altitude && rd.altitude_m >= y[state::Up]);
            if (due && !landed)
                deploy(i, t, y, phase);
        }
        if (landed) {
            record("ground_hit", t, y);
            finishSummary(t, y);
            return r_;
        }
    }
}

void Flight::deploy(size_t i, double t, FlightState& y, FlightPhase& phase)
{
    if (!apogeeDone_ && phase != FlightPhase::Descent && !ballisticDone_)
        findBallisticApogee(t, y);
    deployed_[i] = true;
    if (!r_.deployments.empty())
        r_.deployments.back().descentRate_mps = std::abs(y[state::VerticalSpeed]);
    const RecoveryInfo& rd = s_->recovery[i];
    record("deployment", t, y, rd.name);
    r_.deployments.push_back({rd.name, t, y[state::Up], y.segment<3>(state::Velocity).norm(), 0});
    dyn_->setDescentCdA(dyn_->descentCdA() + rd.cdArea_m2 * s_->perturbation.chuteCdScale);
    phase = FlightPhase::Descent;
    // Under a recovery device the rocket's attitude no longer matters (3-DOF descent).
    y.segment<3>(state::AngularMomentum).setZero();
}

ode::Tolerance Flight::tolerance() const
{
    // Each component is controlled relative to its own size: the error scale of component i is
    // atol_i + rtol |y_i| (HNW I, Sect. II.4) with atol_i = rtol S_i, S_i the component's scale
    // in this flight, derived from the rocket (issue 10, section 3):
    //   position          S = L          the rocket's length
    //   velocity          S = L / tau    tau = sqrt(L / g): the time scale of falling a length
    //   quaternion        S = 1          a unit quaternion
    //   angular momentum  S = I / tau    I the loaded rocket's transverse inertia at launch
    // (one rate, 1/tau, for the rotation). A single atol = rtol in SI units (1 m, 1 m/s,
    // 1 kg m^2/s) barely controlled a small rocket's angular momentum of ~1e-3 kg m^2/s.
    ode::Tolerance tol;
    tol.rtol = s_->rtol;
    const double length = s_->geometry.length_m;
    const double tau = std::sqrt(length / s_->gravityAt(s_->siteElevation_m));
    const double inertia = s_->massAt(0).iyy_kgm2;
    tol.atolEach.assign(state::Size, s_->rtol);  // the quaternion's
    for (int i = 0; i < 3; ++i) {
        tol.atolEach[state::Position + i] = s_->rtol * length;
        tol.atolEach[state::Velocity + i] = s_->rtol * length / tau;
        tol.atolEach[state::AngularMomentum + i] = s_->rtol * inertia / tau;
    }
    tol.maxStep = s_->maxStep_s;
    return tol;
}

// A device opened on the way up: the apogee the rocket would have coasted to without it (the
// reference for the optimum ejection delay). The free flight goes on from (t, y) on a separate
// integration to the top, with the flight's tolerance and no output; the flight itself, and its
// step counts, are untouched. Only flights that deploy before apogee pay for it.
void Flight::findBallisticApogee(double t, const FlightState& y)
{
    ballisticDone_ = true;
    Integrator coast;
    const std::vector<Event> events{apogeeEvent(), groundEvent()};
    const auto rhs = [&](double tt, const FlightState& s) { return dyn_->derivative(FlightPhase::Free, tt, s); };
    const Integrator::Outcome out = coast.integrate(rhs, t, y, s_->maxTime_s, tolerance(), events);
    const bool top = out.stoppedByEvent && !out.events.empty() && out.events.back().id == Apogee;
    r_.ballisticApogee_m = top ? out.y[state::Up] : y[state::Up];
    r_.timeToBallisticApogee_s = top ? out.t : t;
}

void Flight::finishSummary(double t, const FlightState& y)
{
    if (c_.recordSeries) {
        const double lastRow = r_.series.rows.empty() ? -1 : r_.series.rows.back()[0];
        if (t > lastRow + 1e-9)
            addRow(t, y, FlightPhase::Descent);
    }
    if (!apogeeDone_) {
        // Landed without the apogee event (flight ended on the way up is impossible; keep safe).
        r_.apogee_m = 0;
        for (const auto& row : r_.series.rows)
            r_.apogee_m = std::max(r_.apogee_m, row[1]);
    }
    if (!ballisticDone_) {
        r_.ballisticApogee_m = r_.apogee_m;
        r_.timeToBallisticApogee_s = r_.timeToApogee_s;
    }
    r_.apogeeMsl_m = r_.apogee_m + s_->siteElevation_m;
    if (!r_.deployments.empty())
        r_.deployments.back().descentRate_mps = std::abs(y[state::VerticalSpeed]);
    r_.groundHitVelocity_mps = y.segment<3>(state::Velocity).norm();
    r_.landingEast_m = y[state::East];
    r_.landingNorth_m = y[state::North];
    r_.drift_m = std::hypot(y[state::East], y[state::North]);
    r_.flightTime_s = t;
}

} // namespace

FlightResult simulateFlight(const FlightSetup& setup, const SimulationControl& control)
{
    Flight f(setup, control);
    return f.run();
}

} // namespace loft
