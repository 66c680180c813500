#include "aero/FinAero.h"

#include "aero/AeroMath.h"
#include "aero/DragFormulas.h"
#include "model/FinSet.h"

#include <algorithm>
#include <cmath>

namespace loft {

namespace {

// The fin normal-force regimes (docs/aero-methods.md, "Normal force"; techdoc 3.2.2):
// Barrowman/Diederich with beta = sqrt(|1 - M^2|) up to Mach 0.9 (beta -> 0 makes it singular at
// Mach 1; 0.9 keeps it out of the band the techdoc's table 3.1 calls transonic only marginally),
// Busemann's theory from Mach 1.5 ("M >= ~1.5" in aero-methods.md), a smooth polynomial between.
// The limits are the method's, not fitted to any result.
constexpr double kSubsonicLimit = 0.9;
constexpr double kSupersonicLimit = 1.5;

struct Strip {
    double le = 0, te = 0, chord = 0;  // chord: sum of the real intervals (a gap is not fin)
};

Strip stripAt(const std::vector<std::pair<double, double>>& p, double y, std::vector<double>& xs)
{
    planformCrossings(p, y, xs);
    Strip s;
    if (xs.size() < 2)
        return s;
    s.le = xs.front();
    s.te = xs.back();
    for (size_t i = 0; i + 1 < xs.size(); i += 2)
        s.chord += xs[i + 1] - xs[i];
    return s;
}

// Busemann's third-order coefficient (techdoc eq. 3.44).
double busemannK3(double mach)
{
    const double g = aeromath::kGamma;
    const double m2 = mach * mach, m4 = m2 * m2, m6 = m4 * m2, m8 = m4 * m4;
    const double b = aeromath::beta(mach);
    const double b7 = b * b * b * b * b * b * b;
    return ((g + 1) * m8 + (2 * g * g - 7 * g - 5) * m6 + 10 * (g + 1) * m4 + 8) / (6 * b7);
}

// Supersonic lift slope of one flat-plate fin per unit fin area, per rad.
// Busemann's first-order term taken on both surfaces: C_p = +K1 eta on the windward and -K1 eta on
// the leeward side, so the pressure difference is 2 K1 alpha = 4 alpha / beta (Ackeret's flat plate).
// Techdoc eq. 3.49 writes K1 + K2 alpha + K3 alpha^2, the pressure of one surface only: half of
// linear theory, and inconsistent with the two-sided 2 pi / beta of eq. 3.38 used below M 0.9
// (it would make CN_alpha drop by about half across the transonic blend).
// The techdoc also drops Barrowman's fin-tip Mach-cone correction. We keep its linear-theory form:
// the tip loses half its lift inside the Mach cone from the tip, a factor 1 - 1/(2 beta A) with
// A = 2 s^2 / A_fin (exact for a rectangular fin on a reflecting body, beta A >= 1). Below
// beta A = 1 the cone covers the root and the slope is joined by a cubic in x = beta A to
// slender-wing theory (pi A / 2 as x -> 0, Jones), matching value and slope at x = 1.
// In beta * slope = g(x): g = 4 - 2/x (x >= 1), g = a x^3 + b x^2 + (pi/2) x (x < 1).
double supersonicLiftSlope(double mach, double aspect)
{
    const double b = aeromath::beta(mach);
    const double x = b * aspect;
    double g;
    if (x >= 1.0) {
        g = 4.0 - 2.0 / x;
    } else {
        const double a3 = -(2.0 - M_PI / 2), a2 = 2.0 * (2.0 - M_PI / 2);
        g = ((a3 * x + a2) * x + M_PI / 2) * x;
    }
    return g / b;
}

// Supersonic CP position along the MAC, eq. 3.35: (A beta - 0.67)/(2 A beta - 1). The fit has a
// pole at A beta = 0.5 and falls below the subsonic quarter chord for A beta < 0.84; there the
// quarter chord is kept (a low-aspect fin's CP does not run forward of it).
double supersonicCpFraction(double aspect, double mach, double* slope)
{
    const double b = aeromath::beta(mach);
    const double x = aspect * b;
    if (x <= 0.84) {
        if (slope)
            *slope = 0;
        return 0.25;
    }
    const double den = 2 * x - 1;
    if (slope)
        *slope = 0.34 / (den * den) * aspect * mach / b;  // d/dM via dx/dM = A M / beta
    return (x - 0.67) / den;
}

} // namespace

double FinAero::finCountInterference(int n)
{
    // Fin-fin interference for many fins (techdoc eq. 3.54, after [24, p. 5-24]).
    if (n <= 4)
        return 1.0;
    switch (n) {
    case 5: return 0.948;
    case 6: return 0.913;
    case 7: return 0.854;
    case 8: return 0.810;
    default: return 0.75;
    }
}

FinAero::FinAero(const FinGeometry& f, double refArea, double refLength, int interferenceFinCount)
    : name_(f.name), count_(std::max(0, f.count)), refArea_(refArea), refLength_(refLength),
      xRoot_(f.xRootLeadingEdge_m), bodyRadius_(std::max(0.0, f.bodyRadius_m)),
      thickness_(std::max(0.0, f.thickness_m)), cant_(f.cant_rad),
      rotation_(std::isfinite(f.rotation_rad) ? f.rotation_rad : 0.0), section_(f.crossSection),
      sectionSlope_(f.liftSlope_perRad > 0 ? f.liftSlope_perRad : 2 * M_PI), slopeTable_(f.liftSlopeByMach)
{
    cos2Rotation_ = std::cos(2 * rotation_);
    sin2Rotation_ = std::sin(2 * rotation_);
    const FinPlanform& pf = f.planform;
    span_ = pf.span_m;
    area_ = pf.area_m2;
    centroidX_ = xRoot_ + pf.centroidX_m;
    active_ = count_ > 0 && span_ > 0 && area_ > 0 && pf.points.size() >= 3 && refArea > 0;
    if (!active_)
        return;

    // Pieces between the vertex heights: chord and leading edge are linear in y on each.
    std::vector<double> levels{0.0, span_};
    for (const auto& q : pf.points)
        if (q.second > 0 && q.second < span_)
            levels.push_back(q.second);
    std::sort(levels.begin(), levels.end());
    levels.erase(std::unique(levels.begin(), levels.end(),
                             [&](double a, double b) { return b - a < 1e-12 * span_; }),
                 levels.end());

    // 3-point Gauss-Legendre on sub-intervals of each piece: exact up to degree 5 in y. About 48
    // sub-intervals over the span, so that the same nodes also resolve where the roll-damping
    // strips stall.
    const double gx[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)};
    const double gw[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
    std::vector<double> xs;
    double aEnv = 0, c2 = 0, yc = 0, lec = 0, s2 = 0, s4 = 0;
    for (size_t k = 0; k + 1 < levels.size(); ++k) {
        const double ya = levels[k], yb = levels[k + 1];
        const int parts = std::max(1, static_cast<int>(std::ceil(48.0 * (yb - ya) / span_)));
        for (int q = 0; q < parts; ++q) {
            const double y0 = ya + (yb - ya) * q / parts, y1 = ya + (yb - ya) * (q + 1) / parts;
            const double half = 0.5 * (y1 - y0), mid = 0.5 * (y0 + y1);
            for (int g = 0; g < 3; ++g) {
                const double y = mid + half * gx[g];
                const double w = half * gw[g];
                const Strip s = stripAt(pf.points, y, xs);
                // MAC integrals use the leading-to-trailing-edge chord, gaps included (techdoc
                // 3.2.2, Fig. 3.3), which moves the CP of a jagged fin slightly aft.
                const double ce = s.te - s.le;
                aEnv += w * ce;
                c2 += w * ce * ce;      // eq. 3.30
                yc += w * y * ce;       // eq. 3.31
                lec += w * s.le * ce;   // eq. 3.32
                const double xi = bodyRadius_ + y;
                s2 += w * s.chord * xi * xi;            // eq. 3.69 sum
                s4 += w * s.chord * xi * xi * xi * xi;  // third-order roll term
                stripXi_.push_back(xi);
                stripChordXiDxi_.push_back(w * s.chord * xi);
            }
        }
    }
    if (aEnv > 0) {
        mac_ = c2 / aEnv;
        macSpan_ = yc / aEnv;
        macLead_ = lec / aEnv;
    }
    rollS2_ = s2;
    rollS4_ = s4;

    // Mid-chord and leading-edge sweep: the mean of the angles between consecutive strip
    // midpoints (techdoc 3.2.2, Fig. 3.4); the mid-chord angle is exact for trapezoids and ellipses.
    const int n = 200;
    const double dy = span_ / n;
    double sumMid = 0, sumLe = 0, prevMid = 0, prevLe = 0;
    for (int i = 0; i < n; ++i) {
        const Strip s = stripAt(pf.points, (i + 0.5) * dy, xs);
        const double midX = 0.5 * (s.le + s.te);
        if (i > 0) {
            sumMid += std::atan2(midX - prevMid, dy);
            sumLe += std::atan2(s.le - prevLe, dy);
        }
        prevMid = midX;
        prevLe = s.le;
    }
    midSweep_ = sumMid / (n - 1);
    leSweep_ = sumLe / (n - 1);
    cosMidSweep_ = std::max(std::cos(midSweep_), 1e-3);

    aspect_ = 2 * span_ * span_ / area_;
    const double bodyInterference = 1.0 + bodyRadius_ / (span_ + bodyRadius_);  // eq. 3.56
    setFactor_ = 0.5 * count_ * finCountInterference(std::max(interferenceFinCount, count_))
                 * bodyInterference;

    // CP interpolation (eq. 3.36): p(0.5) = 0.25, p'(0.5) = 0, p(2) = f(2), p'(2) = f'(2),
    // p''(2) = p'''(2) = 0. In t = M - 2 that is f2 + f2' t + c4 t^4 + c5 t^5.
    double f2d = 0;
    const double f2 = supersonicCpFraction(aspect_, 2.0, &f2d);
    const double t0 = -1.5;
    const double r1 = 0.25 - f2 - f2d * t0;
    const double r2 = -f2d;
    const double a11 = std::pow(t0, 4), a12 = std::pow(t0, 5);
    const double a21 = 4 * std::pow(t0, 3), a22 = 5 * std::pow(t0, 4);
    const double det = a11 * a22 - a12 * a21;
    cpPoly_[0] = f2;
    cpPoly_[1] = f2d;
    cpPoly_[4] = (r1 * a22 - a12 * r2) / det;
    cpPoly_[5] = (a11 * r2 - a21 * r1) / det;

    // Pitch damping of the fins, techdoc eq. 3.60: 0.6 N A_fin, with N capped at 4 ("the other
    // fins are not exposed to any direct airflow").
    dampingArea_ = 0.6 * std::min(count_, 4) * area_;
    frictionArea_ = (1.0 + (mac_ > 0 ? 2.0 * thickness_ / mac_ : 0.0)) * 2.0 * count_ * area_;
}

double FinAero::sectionSlope(double mach, double* dSlope) const
{
    if (dSlope)
        *dSlope = 0;
    if (slopeTable_.empty())
        return sectionSlope_;
    if (mach <= slopeTable_.front().first)
        return slopeTable_.front().second;
    if (mach >= slopeTable_.back().first)
        return slopeTable_.back().second;
    std::size_t k = 1;
    while (slopeTable_[k].first < mach)
        ++k;
    const auto [m0, a0] = slopeTable_[k - 1];
    const auto [m1, a1] = slopeTable_[k];
    if (dSlope)
        *dSlope = (a1 - a0) / (m1 - m0);
    return a0 + (mach - m0) * (a1 - a0) / (m1 - m0);
}

double FinAero::subsonicLinear(double mach) const
{
    // eq. 3.40 (Diederich's planform correlation with thin-airfoil 2 pi / beta, eq. 3.37-3.39).
    // An airfoil's own section slope a0 enters Diederich's correlation through its efficiency
    // kappa = a0 / (2 pi): the aspect-ratio term beta A / cos(sweep) becomes beta A / (kappa
    // cos(sweep)) (DATCOM 4.1.3.2; RocketPy's fins take an airfoil's lift curve the same way), so
    // the thin plate (kappa = 1) is unchanged. A slope table gives a0 at each Mach number.
    const double b = aeromath::beta(mach);
    const double x = span_ * span_ / (area_ * cosMidSweep_) * (2 * M_PI / sectionSlope(mach));
    const double u = b * x;
    return 2 * M_PI * span_ * span_ / refArea_ / (1.0 + std::sqrt(1.0 + u * u));
}

double FinAero::subsonicLinearSlope(double mach) const
{
    // d/dM of c / (1 + sqrt(1 + u^2)), u = beta x: -c u / (d^2 root) du/dM, with
    // du/dM = -x M / beta + beta dx/dM and dx/dM = -x a0' / a0 (a0' from the slope table).
    double da0 = 0;
    const double a0 = sectionSlope(mach, &da0);
    const double b = aeromath::beta(mach);
    const double x = span_ * span_ / (area_ * cosMidSweep_) * (2 * M_PI / a0);
    const double u = b * x;
    const double root = std::sqrt(1.0 + u * u);
    const double d = 1.0 + root;
    const double c = 2 * M_PI * span_ * span_ / refArea_;
    return c / (d * d) * (u / root) * (x * mach / b + b * x * da0 / a0);
}

double FinAero::supersonicLinear(double mach) const
{
    return area_ / refArea_ * supersonicLiftSlope(mach, aspect_);
}

double FinAero::singleFinCnAlphaLinear(double mach) const
{
    if (!active_)
        return 0.0;
    mach = std::max(0.0, mach);
    if (mach <= kSubsonicLimit)
        return subsonicLinear(mach);
    if (mach >= kSupersonicLimit)
        return supersonicLinear(mach);
    const double m1 = kSupersonicLimit;
    const double h = 1e-6;
    const double supSlope = (supersonicLinear(m1 + h) - supersonicLinear(m1 - h)) / (2 * h);
    return aeromath::hermite(mach, kSubsonicLimit, m1, subsonicLinear(kSubsonicLimit),
                             supersonicLinear(m1), subsonicLinearSlope(kSubsonicLimit), supSlope);
}

double FinAero::singleFinCnAlphaCubic(double mach) const
{
    if (!active_ || mach <= kSubsonicLimit)
        return 0.0;
    // Third-order term on both surfaces: 2 K3 alpha^3 (K2 alpha^2 cancels for a flat plate).
    const double m = std::max(mach, kSupersonicLimit);
    const double full = area_ / refArea_ * 2.0 * busemannK3(m);
    if (mach >= kSupersonicLimit)
        return full;
    return aeromath::smoothstep((mach - kSubsonicLimit) / (kSupersonicLimit - kSubsonicLimit)) * full;
}

double FinAero::cnAlpha(double mach, double alpha) const
{
    if (!active_)
        return 0.0;
    const double a = std::clamp(std::min(alpha, M_PI - alpha), 0.0, kFinStallAngle_rad);
    return setFactor_ * (singleFinCnAlphaLinear(mach) + singleFinCnAlphaCubic(mach) * a * a);
}

double FinAero::rollFactor(double theta) const
{
    // Techdoc eq. 3.52-3.53: fin k at angle Lambda_k = theta - phi_k to the cross flow gives
    // sin^2(Lambda_k) of a fin's normal force; evenly spaced N >= 3 fins sum to N/2 at any theta.
    // One fin: sin^2(theta - phi) / (1/2); two at phi and phi + pi: 2 sin^2(theta - phi) / 1;
    // both 1 - cos 2(theta - phi) (rollFactor2).
    if (!rollDependent() || !std::isfinite(theta))
        return 1.0;
    return rollFactor2(std::cos(2 * theta), std::sin(2 * theta));
}

double FinAero::cn(double mach, double alpha) const
{
    const double a = std::clamp(std::min(alpha, M_PI - alpha), 0.0, kFinStallAngle_rad);
    return cnAlpha(mach, alpha) * a;
}

double FinAero::cpFraction(double mach) const
{
    mach = std::max(0.0, mach);
    if (mach <= 0.5)
        return 0.25;  // Barrowman: quarter MAC at low subsonic speed
    if (mach >= 2.0)
        return supersonicCpFraction(aspect_, mach, nullptr);
    const double t = mach - 2.0;
    const double t2 = t * t;
    const double p = cpPoly_[0] + cpPoly_[1] * t + cpPoly_[4] * t2 * t2 + cpPoly_[5] * t2 * t2 * t;
    // For low-aspect fins the quintic can dip under the quarter chord on its way to a steep
    // f(2); the CP does not move forward with Mach, so it is held there (and never past mid-chord,
    // the limit of eq. 3.35).
    return std::clamp(p, 0.25, 0.5);
}

double FinAero::cp_m(double mach) const
{
    return xRoot_ + macLead_ + cpFraction(mach) * mac_;
}

double FinAero::rollForcing(double mach) const
{
    if (!active_)
        return 0.0;
    return count_ * (macSpan_ + bodyRadius_) * singleFinCnAlphaLinear(mach) * cant_ / refLength_;
}

void FinAero::rollStripCoefficients(double mach, double* k1, double* k3) const
{
    mach = std::max(0.0, mach);
    if (mach <= kSubsonicLimit) {
        *k1 = sectionSlope(mach) / aeromath::beta(mach);  // eq. 3.38 (2 pi for a thin plate)
        *k3 = 0;
        return;
    }
    // 2 K1 with the same tip correction as the normal force.
    const double kSupK1 = supersonicLiftSlope(std::max(mach, kSupersonicLimit), aspect_);
    const double kSupK3 = 2.0 * busemannK3(std::max(mach, kSupersonicLimit));
    if (mach >= kSupersonicLimit) {
        *k1 = kSupK1;
        *k3 = kSupK3;
        return;
    }
    // Transonic: linear between the two ends.
    const double t = (mach - kSubsonicLimit) / (kSupersonicLimit - kSubsonicLimit);
    *k1 = (1 - t) * sectionSlope(kSubsonicLimit) / aeromath::beta(kSubsonicLimit) + t * kSupK1;
    *k3 = t * kSupK3;
}

double FinAero::rollDamping(double k1, double k3, double w) const
{
    if (!active_ || !(w > 0))
        return 0.0;
    const double scale = count_ / (refArea_ * refLength_);
    double sum = k1 * rollS2_ * w + k3 * rollS4_ * w * w * w;  // eq. 3.69 / 3.72, exact sums
    if (w * (bodyRadius_ + span_) > kFinStallAngle_rad) {
        // Outer strips past the stall angle produce only the stalled lift: remove the excess
        // strip by strip (zero at the onset, so the result stays continuous in the roll rate).
        for (size_t i = 0; i < stripXi_.size(); ++i) {
            const double eta = w * stripXi_[i];
            if (eta > kFinStallAngle_rad)
                sum -= (k1 * (eta - kFinStallAngle_rad) + k3 * (eta * eta * eta - kFinStallAngle_rad * kFinStallAngle_rad * kFinStallAngle_rad))
                       * stripChordXiDxi_[i];
        }
    }
    return scale * std::max(sum, 0.0);
}

double FinAero::pressureDrag(double mach) const
{
    if (!active_ || thickness_ <= 0)
        return 0.0;
    double le = 0, te = 0;
    switch (section_) {
    case FinCrossSection::Square:
        le = drag::stagnation(mach);  // eq. 3.90
        te = drag::base(mach);        // eq. 3.92
        break;
    case FinCrossSection::Rounded:
        le = drag::roundedLeadingEdge(mach);
        te = 0.5 * drag::base(mach);
        break;
    case FinCrossSection::Airfoil:
        le = drag::roundedLeadingEdge(mach);
        te = 0;
        break;
    }
    const double c = std::cos(leSweep_);
    // eq. 3.91 (cross-flow principle) and 3.93, on the frontal area N t s.
    return (le * c * c + te) * count_ * thickness_ * span_ / refArea_;
}

} // namespace loft
