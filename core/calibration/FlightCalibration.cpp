#include "calibration/FlightCalibration.h"

#include "sim/FlightSimulator.h"
#include "sim/ResolvedDesign.h"

#include <Eigen/Dense>

#include <cmath>

namespace loft {

namespace {

constexpr double kQuantile95 = 1.959964;  // two-sided 95 % of the standard normal
constexpr int kMaxIterations = 30;

struct Problem {
    const Design& design;
    const FlightLog& log;
    bool cd, thrust;

    // Factors vector -> (cd, thrust).
    std::pair<double, double> factors(const Eigen::VectorXd& p) const
    {
        int k = 0;
        const double c = cd ? p(k++) : 1.0;
        const double t = thrust ? p(k++) : 1.0;
        return {c, t};
    }

    Eigen::VectorXd residuals(const Eigen::VectorXd& p) const
    {
        const auto [c, t] = factors(p);
        const FlightResult result = flyForComparison(withCalibrationFactors(design, c, t), kCalibrationRtol);
        const std::vector<double> r = ascentResiduals(log, simulatedTrack(result));
        return Eigen::Map<const Eigen::VectorXd>(r.data(), static_cast<Eigen::Index>(r.size()));
    }
};

// Residual vectors of two flights differ in length when one lands before the log's apogee time
// (a trial far off): the missing residuals are minus the log's altitude, what a flight already on
// the ground misses by, so that every trial is scored on the same samples.
Eigen::VectorXd paddedTo(const Eigen::VectorXd& r, const FlightLog& log, Eigen::Index m)
{
    if (r.size() >= m)
        return r.head(m);
    Eigen::VectorXd out(m);
    out.head(r.size()) = r;
    for (Eigen::Index i = r.size(); i < m; ++i)
        out(i) = -log.altitude_m[static_cast<size_t>(i)];
    return out;
}

} // namespace

Design withCalibrationFactors(const Design& design, double cdScale, double thrustScale)
{
    Design d = design;
    SimulationOptions& o = d.options;
    const auto model = static_cast<int>(o.get(SimulationOptions::DragModel));
    try {
        if (cdScale != 1.0) {
            if (model == SimulationOptions::DragTable) {
                o.props.set(SimulationOptions::DragScalePowerOff, o.get(SimulationOptions::DragScalePowerOff) * cdScale);
                o.props.set(SimulationOptions::DragScalePowerOn, o.get(SimulationOptions::DragScalePowerOn) * cdScale);
            } else if (model == SimulationOptions::DragConstant) {
                o.props.set(SimulationOptions::ConstantCd, o.get(SimulationOptions::ConstantCd) * cdScale);
            } else {
                throw InputError({design.sourcePath, 0, "drag_model"},
                                 "the component build-up has no drag scale to fit; give the design a C_D(Mach) "
                                 "table (drag_model table) or a constant C_D");
            }
        }
        if (thrustScale != 1.0) {
            const double m = d.motorSettings.thrustMultiplier * thrustScale;
            if (!(m > 0 && std::isfinite(m)))
                throw InputError({design.sourcePath, 0, "thrust_multiplier"}, "must be greater than 0");
            d.motorSettings.thrustMultiplier = m;
        }
    } catch (const InputError& e) {
        throw e.inFile(design.sourcePath);
    }
    return d;
}

FlightResult flyForComparison(const Design& design, double maxRtol)
{
    ResolvedDesign resolved = resolveDesign(design);
    FlightSetup setup = makeFlightSetup(resolved);
    setup.outputInterval_s = kComparisonOutputInterval_s;
    setup.rtol = std::min(setup.rtol, maxRtol);
    SimulationControl control;
    control.recordSeries = true;
    return simulateFlight(setup, control);
}

CalibrationResult calibrateToLog(const Design& design, const FlightLog& log, CalibrationFit fit)
{
    if (!log.hasAltitude())
        throw InputError({log.path, 0, "altitude"}, "the log has no altitude to fit (a GNSS track)");
    const Problem problem{design, log, fit != CalibrationFit::ThrustScale, fit != CalibrationFit::CdScale};
    const Eigen::Index n = (problem.cd ? 1 : 0) + (problem.thrust ? 1 : 0);
    Eigen::VectorXd p = Eigen::VectorXd::Ones(n);
    if (problem.cd)
        withCalibrationFactors(design, 1.0 + kJacobianStep, 1.0);  // a build-up design fails here, early

    CalibrationResult out;
    Eigen::VectorXd r = problem.residuals(p);
    const Eigen::Index m = r.size();
    if (m < n + 1)
        throw InputError({log.path, 0, "altitude"}, "too few ascent samples the simulated flight covers ("
                                                        + std::to_string(m) + ") to fit " + std::to_string(n)
                                                        + " factors");
    out.samples = static_cast<int>(m);
    out.rmsBefore_m = std::sqrt(r.squaredNorm() / static_cast<double>(m));

    auto jacobian = [&](const Eigen::VectorXd& at) {
        Eigen::MatrixXd J(m, n);
        for (Eigen::Index k = 0; k < n; ++k) {
            Eigen::VectorXd up = at, down = at;
            up(k) += kJacobianStep;
            down(k) -= kJacobianStep;
            J.col(k) = (paddedTo(problem.residuals(up), log, m) - paddedTo(problem.residuals(down), log, m))
                       / (2 * kJacobianStep);
        }
        return J;
    };

    double lambda = 1e-3;
    double ssr = r.squaredNorm();
    Eigen::MatrixXd J = jacobian(p);
    for (int it = 0; it < kMaxIterations; ++it) {
        out.iterations = it + 1;
        const Eigen::MatrixXd JtJ = J.transpose() * J;
        const Eigen::VectorXd g = J.transpose() * r;
        bool improved = false;
        Eigen::VectorXd step;
        while (lambda < 1e10) {
            Eigen::MatrixXd A = JtJ;
            A.diagonal() += lambda * JtJ.diagonal();
            step = A.ldlt().solve(-g);
            Eigen::VectorXd trial = p + step;
            // Keep every factor positive: a step across zero is halved until it is not.
            while ((trial.array() <= 0.05).any())
                trial = p + (step *= 0.5);
            const Eigen::VectorXd rt = paddedTo(problem.residuals(trial), log, m);
            if (rt.squaredNorm() < ssr) {
                p = trial;
                r = rt;
                ssr = rt.squaredNorm();
                lambda = std::max(lambda / 10, 1e-7);
                improved = true;
                break;
            }
            lambda *= 10;
        }
        if (!improved || step.cwiseAbs().maxCoeff() < 1e-6) {
            out.converged = true;
            break;
        }
        J = jacobian(p);
    }

    const Eigen::MatrixXd JtJ = J.transpose() * J;
    const double s2 = ssr / static_cast<double>(m - n);
    const Eigen::MatrixXd cov = s2 * JtJ.inverse();
    int k = 0;
    if (problem.cd) {
        out.factors.push_back({"cd_scale", p(k), kQuantile95 * std::sqrt(cov(k, k))});
        ++k;
    }
    if (problem.thrust)
        out.factors.push_back({"thrust_scale", p(k), kQuantile95 * std::sqrt(cov(k, k))});
    for (const FittedFactor& f : out.factors)
        if (!std::isfinite(f.value) || !std::isfinite(f.halfWidth95))
            throw InputError({log.path, 0, f.key}, "the fit found no finite value (the ascent does not depend on it)");
    out.rmsAfter_m = std::sqrt(ssr / static_cast<double>(m));
    const auto [c, t] = problem.factors(p);
    out.calibrated = withCalibrationFactors(design, c, t);
    if (!out.converged)
        out.notes.push_back("the fit stopped after " + std::to_string(kMaxIterations) + " iterations");
    if (n == 2)
        out.notes.push_back("C_D and thrust scales trade against each other in the altitude alone: a joint "
                            "fit can absorb model errors into an implausible pair; compare each fitted alone");
    return out;
}

} // namespace loft
