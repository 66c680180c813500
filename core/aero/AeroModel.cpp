#include "aero/AeroModel.h"

#include "util/PhysicalConstants.h"
#include "aero/DragFormulas.h"
#include "aero/FinAero.h"
#include "aero/SkinFriction.h"

#include <algorithm>
#include <cmath>

namespace loft {

namespace {
// Kinematic viscosity of ISA sea-level air, 1.4607e-5 m^2/s (U.S. Standard Atmosphere 1976,
// Table I: mu 1.7894e-5 Pa s / rho 1.225 kg/m^3), used to three figures; only where the flight
// condition brings none (the Mach-only evaluations of the drag chart and tests).
constexpr double kDefaultViscosity = 1.46e-5;
// Row layout.
enum Column { CdPressure = 0, CdParasitic, FrictionSmooth, FrictionRough, CommonColumns };
enum FinColumn { FinCnLinear = 0, FinCnCubic, FinCp, FinRollK1, FinRollK3, FinRollForcing, FinColumns };
} // namespace

AeroModel::AeroModel(const RocketGeometry& g, double nozzleRadius)
    : geometry_(g), buildUp_(g)
{
    nozzleArea_ = M_PI * std::max(0.0, nozzleRadius) * std::max(0.0, nozzleRadius);
    const auto& fins = buildUp_.fins();
    stride_ = CommonColumns + FinColumns * static_cast<int>(fins.size());
    rows_ = static_cast<int>(std::lround(kMachMax / kMachStep)) + 1;
    table_.assign(static_cast<size_t>(rows_) * stride_, 0.0);
    for (int k = 0; k < rows_; ++k) {
        const double m = k * kMachStep;
        double* row = &table_[static_cast<size_t>(k) * stride_];
        row[CdPressure] = buildUp_.pressureDrag(m);
        row[CdParasitic] = buildUp_.parasiticDrag(m);
        row[FrictionSmooth] = friction::smoothCompressibility(m);
        row[FrictionRough] = friction::roughCompressibility(m);
        for (size_t j = 0; j < fins.size(); ++j) {
            const FinAero& f = fins[j];
            double* fr = row + CommonColumns + FinColumns * j;
            fr[FinCnLinear] = f.setFactor() * f.singleFinCnAlphaLinear(m);
            fr[FinCnCubic] = f.setFactor() * f.singleFinCnAlphaCubic(m);
            fr[FinCp] = f.cp_m(m);
            f.rollStripCoefficients(m, &fr[FinRollK1], &fr[FinRollK3]);
            fr[FinRollForcing] = f.rollForcing(m);
        }
    }
    for (const FinAero& f : fins)
        hasRollDependent_ = hasRollDependent_ || f.rollDependent();
    for (const auto& fg : buildUp_.frictionGroups())
        rough_.push_back({fg.area, friction::roughSurface(fg.roughnessRatio)});
    if (buildUp_.bodyLift() > 0)
        liftCentroid_ = buildUp_.bodyLiftMoment() / buildUp_.bodyLift();
    else
        liftCentroid_ = 0.5 * g.length_m;
}

AeroCoefficients AeroModel::evaluate(const FlightCondition& c) const
{
    AeroCoefficients out;
    double mach = std::isfinite(c.mach) ? std::max(0.0, c.mach) : 0.0;
    const double alpha = std::isfinite(c.alpha_rad) ? std::clamp(c.alpha_rad, 0.0, M_PI) : 0.0;
    const double speed = c.speed_mps > 0 && std::isfinite(c.speed_mps) ? c.speed_mps
                                                                        : mach * kIsaSeaLevelSpeedOfSound_mps;
    const double nu = c.kinematicViscosity > 0 && std::isfinite(c.kinematicViscosity)
                          ? c.kinematicViscosity
                          : kDefaultViscosity;

    // Linear interpolation in the Mach table.
    mach = std::min(mach, kMachMax);
    const double u = mach / kMachStep;
    const int k = std::min(static_cast<int>(u), rows_ - 2);
    const double t = u - k;
    const double* r0 = &table_[static_cast<size_t>(k) * stride_];
    const double* r1 = r0 + stride_;
    auto at = [&](int col) { return r0[col] + t * (r1[col] - r0[col]); };

    // --- normal force and CP: bodies (linear + lift) and fins (eq. 3.19, 3.26, 3.29) ---
    const double sa = c.sinAlpha >= 0 && c.sinAlpha <= 1 ? c.sinAlpha : std::sin(alpha);
    const double sa2 = sa * sa;
    const double as = std::clamp(std::min(alpha, M_PI - alpha), 0.0, kFinStallAngle_rad);
    double cn = buildUp_.bodyCnAlpha() * sa + buildUp_.bodyLift() * sa2;
    double mom = buildUp_.bodyCnAlphaMoment() * sa + buildUp_.bodyLiftMoment() * sa2;
    double cnA0 = buildUp_.bodyCnAlpha(), mom0 = buildUp_.bodyCnAlphaMoment();
    double clf = 0, cld = 0;
    const double rollW = speed > 0 ? std::abs(c.rollRate_radps) / speed : 0.0;
    const auto& fins = buildUp_.fins();
    // Eq. 3.52 at the cross flow's direction for sets of 1 or 2 fins; the others (and all sets
    // without a direction) keep the roll average already in the table, untouched.
    const bool atDirection = hasRollDependent_ && std::isfinite(c.crossFlowAngle_rad);
    const double cos2 = atDirection ? std::cos(2 * c.crossFlowAngle_rad) : 1.0;
    const double sin2 = atDirection ? std::sin(2 * c.crossFlowAngle_rad) : 0.0;
    for (size_t j = 0; j < fins.size(); ++j) {
        const int base = CommonColumns + FinColumns * static_cast<int>(j);
        double lin = at(base + FinCnLinear);
        double cub = at(base + FinCnCubic);
        if (atDirection && fins[j].rollDependent()) {
            const double roll = fins[j].rollFactor2(cos2, sin2);
            lin *= roll;
            cub *= roll;
        }
        const double cp = at(base + FinCp);
        const double cnj = (lin + cub * as * as) * as;
        cn += cnj;
        mom += cnj * cp;
        cnA0 += lin;
        mom0 += lin * cp;
        clf += at(base + FinRollForcing);
        if (rollW > 0)
            cld += fins[j].rollDamping(at(base + FinRollK1), at(base + FinRollK3), rollW);
    }
    out.cn = cn;
    out.cnAlpha = cnA0;
    if (std::abs(cn) > 1e-12)
        out.cp_m = mom / cn;
    else if (std::abs(cnA0) > 1e-12)
        out.cp_m = mom0 / cnA0;  // the alpha -> 0 limit (eq. 3.5)
    else
        out.cp_m = liftCentroid_;
    out.clForcing = clf;
    out.clDamping = cld;

    // --- drag (techdoc 3.4) ---
    const double re = speed * geometry_.length_m / nu;
    const double lnRe = std::log(re);  // once: the turbulent Re^0.2 and every surface's rough blend
    const double smoothCf = friction::smoothIncompressible(re, lnRe);
    const double fs = at(FrictionSmooth), fr = at(FrictionRough);
    double cdf = 0;
    for (const auto& g : rough_)
        cdf += g.area * friction::coefficientFast(smoothCf, re, lnRe, fs, fr, g.surface);
    const double basePerArea = buildUp_.baseDragPerArea(mach);
    const double baseArea = c.motorBurning ? std::max(0.0, buildUp_.baseArea_m2() - nozzleArea_)
                                           : buildUp_.baseArea_m2();
    out.cdFriction = cdf;
    out.cdPressure = at(CdPressure);
    // Radius steps and tube fins add drag that depends on the Reynolds number; a body with
    // neither (most rockets) skips the two calls, whose sum is then exactly 0.
    if (!buildUp_.steps().empty() || !buildUp_.tubeFins().empty())
        out.cdPressure += buildUp_.stepDrag(mach, speed / nu) + buildUp_.tubeDuctDrag(speed / nu);
    out.cdParasitic = at(CdParasitic);
    out.cdBase = basePerArea * baseArea;
    out.cd0 = out.cdFriction + out.cdPressure + out.cdParasitic + out.cdBase;
    out.ca = out.cd0 * drag::axialFactor(alpha);

    // --- pitch damping (eq. 3.59-3.60), proportional to (omega / v)^2 ---
    if (c.pitchRate_radps != 0 && std::isfinite(c.pitchRate_radps)) {
        const double w = c.pitchRate_radps / std::max(speed, 1e-3);
        const double factor = c.pitchDampingFactor >= 0 ? c.pitchDampingFactor : pitchDampingFactor(c.cg_m);
        out.cmDamping = factor * w * w;
    }
    return out;
}

double AeroModel::pitchDampingFactor(double cg_m) const
{
    return buildUp_.pitchDampingFactor(cg_m >= 0 ? cg_m : 0.5 * geometry_.length_m);
}

std::vector<ComponentAero> AeroModel::contributions(double mach, double alpha) const
{
    return buildUp_.contributions(mach, alpha);
}

} // namespace loft
