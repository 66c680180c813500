#include "model/FinSet.h"

#include "util/InputError.h"

#include <algorithm>
#include <cmath>

namespace loft {

void planformCrossings(const std::vector<std::pair<double, double>>& p, double y, std::vector<double>& xs)
{
    xs.clear();
    const size_t n = p.size();
    for (size_t i = 0; i < n; ++i) {
        const auto& a = p[i];
        const auto& b = p[(i + 1) % n];
        if ((a.second <= y && b.second > y) || (b.second <= y && a.second > y)) {
            const double t = (y - a.second) / (b.second - a.second);
            xs.push_back(a.first + t * (b.first - a.first));
        }
    }
    std::sort(xs.begin(), xs.end());
}

double FinPlanform::chordAt(double y) const
{
    std::vector<double> xs;
    planformCrossings(points, std::clamp(y, 1e-12 * span_m, span_m * (1 - 1e-12)), xs);
    double c = 0;
    for (size_t i = 0; i + 1 < xs.size(); i += 2)
        c += xs[i + 1] - xs[i];
    return c;
}

double FinPlanform::leadingEdgeAt(double y) const
{
    std::vector<double> xs;
    planformCrossings(points, std::clamp(y, 1e-12 * span_m, span_m * (1 - 1e-12)), xs);
    return xs.empty() ? 0.0 : xs.front();
}

FinPlanform makePlanform(std::vector<std::pair<double, double>> points)
{
    FinPlanform f;
    f.points = std::move(points);
    const auto& p = f.points;
    if (p.size() < 3)
        return f;
    double xmin = p[0].first, xmax = p[0].first;
    for (const auto& q : p) {
        f.span_m = std::max(f.span_m, q.second);
        if (q.second == 0) {
            xmin = std::min(xmin, q.first);
            xmax = std::max(xmax, q.first);
        }
    }
    f.rootChord_m = xmax - xmin;
    // Shoelace formula for area and centroid of the polygon (exact for any simple polygon).
    double a2 = 0, cx = 0, cy = 0;
    for (size_t i = 0; i < p.size(); ++i) {
        const auto& u = p[i];
        const auto& v = p[(i + 1) % p.size()];
        const double cr = u.first * v.second - v.first * u.second;
        a2 += cr;
        cx += (u.first + v.first) * cr;
        cy += (u.second + v.second) * cr;
    }
    f.area_m2 = std::abs(a2) / 2;
    if (a2 != 0) {
        f.centroidX_m = cx / (3 * a2);
        f.centroidY_m = cy / (3 * a2);
    }
    return f;
}

std::vector<PropertySpec> finSpecs(std::vector<PropertySpec> own)
{
    std::vector<PropertySpec> s{
        {"count", "Number of fins", Quantity::Count, 3, 1, 8, false, {}, ""},
        {"thickness", "Thickness", Quantity::Length, 0.003, 0, 0.1, false, {}, ""},
        {"cant", "Cant angle", Quantity::Angle, 0, -M_PI / 12, M_PI / 12, false, {},
         "Rotation of each fin about its span axis; makes the rocket roll"},
        {"cross_section", "Cross section", Quantity::Choice, 0, 0, 2, false,
         {"square", "rounded", "airfoil"}, "Shape of the leading and trailing edges"},
        {"lift_slope", "Section lift-curve slope", Quantity::Ratio, 0, 0, 20, false, {},
         "Per radian, of the fins' airfoil at low speed (e.g. from its lift curve); 0: a thin flat "
         "plate's 2 pi"},
        {"rotation", "Rotation", Quantity::Angle, 0, -2 * M_PI, 2 * M_PI, false, {},
         "Angle of the first fin about the body axis; the others follow evenly. Sets the normal "
         "force of one or two fins for a given cross-flow direction"},
    };
    for (auto& o : own)
        s.push_back(std::move(o));
    auto all = withCommonSpecs(170, Quantity::Density, s);  // balsa by default
    all[Component::AxialMethodP].defaultValue = static_cast<double>(AxialMethod::Bottom);
    return all;
}

double FinSet::length() const
{
    return planform().rootChord_m;
}

double FinSet::bodyRadius() const
{
    if (!parent())
        return 0;
    return parent()->outerRadiusAt(absoluteX() - parent()->absoluteX());
}

MassProperties FinSet::computedMass() const
{
    const FinPlanform f = planform();
    const double n = count();
    const double mFin = prop(DensityP) * f.area_m2 * thickness();
    const double m = n * mFin;
    if (m <= 0)
        return {0, f.centroidX_m, 0, 0};
    // Second moments of the planform about its centroid, from chord strips (span included:
    // seed-errata 11, BIRD treated a fin as a box of thickness x root chord).
    const int strips = 100;
    const double dy = f.span_m / strips;
    double ixx = 0, iyyChord = 0, iyySpan = 0;
    const double R = bodyRadius();
    for (int i = 0; i < strips; ++i) {
        const double y = (i + 0.5) * dy;
        const double c = f.chordAt(y), le = f.leadingEdgeAt(y);
        const double dm = mFin * c * dy / f.area_m2;
        const double xm = le + 0.5 * c - f.centroidX_m;
        const double r = R + y;
        ixx += dm * r * r;                        // roll: distance from the rocket axis
        iyyChord += dm * (xm * xm + c * c / 12);  // along the body axis
        iyySpan += dm * r * r;                    // out of the pitch plane, averaged below
    }
    // For n >= 2 evenly spaced fins the spanwise term averages to half about any transverse axis.
    const double spanFactor = n >= 2 ? 0.5 : 1.0;
    return {m, f.centroidX_m, n * ixx, n * (iyyChord + spanFactor * iyySpan)};
}

static const std::vector<PropertySpec>* trapezoidSpecs()
{
    static const std::vector<PropertySpec> specs = finSpecs({
        {"root_chord", "Root chord", Quantity::Length, 0.1, 0, 10, true, {}, ""},
        {"tip_chord", "Tip chord", Quantity::Length, 0.05, 0, 10, false, {}, ""},
        {"span", "Span", Quantity::Length, 0.06, 0, 10, true, {}, "Height from root to tip"},
        {"sweep", "Sweep length", Quantity::Length, 0.05, -10, 10, false, {},
         "Axial distance from the root leading edge to the tip leading edge"},
    });
    return &specs;
}

TrapezoidalFinSet::TrapezoidalFinSet()
    : FinSet(ComponentType::TrapezoidalFinSet, trapezoidSpecs(), "Fins")
{
}

std::vector<std::pair<double, double>> TrapezoidalFinSet::planformPoints() const
{
    const double cr = prop(RootChord), ct = prop(TipChord), s = prop(Span), sw = prop(Sweep);
    return {{0, 0}, {sw, s}, {sw + ct, s}, {cr, 0}};
}

static const std::vector<PropertySpec>* ellipticSpecs()
{
    static const std::vector<PropertySpec> specs = finSpecs({
        {"root_chord", "Root chord", Quantity::Length, 0.1, 0, 10, true, {}, ""},
        {"span", "Span", Quantity::Length, 0.06, 0, 10, true, {}, ""},
    });
    return &specs;
}

EllipticalFinSet::EllipticalFinSet()
    : FinSet(ComponentType::EllipticalFinSet, ellipticSpecs(), "Elliptical fins")
{
}

std::vector<std::pair<double, double>> EllipticalFinSet::planformPoints() const
{
    const double c = prop(RootChord), s = prop(Span);
    std::vector<std::pair<double, double>> p;
    const int n = 64;
    for (int i = 0; i <= n; ++i) {
        const double t = M_PI * (1.0 - static_cast<double>(i) / n);  // from LE (pi) to TE (0)
        p.push_back({0.5 * c * (1 + std::cos(t)), s * std::sin(t)});
    }
    p.front().second = 0;
    p.back().second = 0;
    return p;
}

static const std::vector<PropertySpec>* freeformSpecs()
{
    static const std::vector<PropertySpec> specs = finSpecs({});
    return &specs;
}

FreeformFinSet::FreeformFinSet()
    : FinSet(ComponentType::FreeformFinSet, freeformSpecs(), "Free-form fins"),
      points_{{0, 0}, {0.05, 0.06}, {0.1, 0.06}, {0.1, 0}}
{
}

void FreeformFinSet::setPoints(std::vector<std::pair<double, double>> pts)
{
    if (pts.size() < 3)
        throw InputError({"", 0, "fin points"}, "a fin needs at least 3 points");
    for (const auto& p : pts)
        if (!std::isfinite(p.first) || !std::isfinite(p.second) || p.second < 0)
            throw InputError({"", 0, "fin points"}, "points must be finite with y >= 0");
    if (pts.front().second != 0 || pts.back().second != 0)
        throw InputError({"", 0, "fin points"}, "first and last point must lie on the root (y = 0)");
    const FinPlanform f = makePlanform(pts);
    if (f.span_m <= 0 || f.area_m2 <= 0)
        throw InputError({"", 0, "fin points"}, "the fin has no span or no area");
    points_ = std::move(pts);
    notify(ChangeGeometry | ChangeMass | ChangeAero);
}

void FreeformFinSet::copyExtraFrom(const Component& o)
{
    FinSet::copyExtraFrom(o);
    points_ = static_cast<const FreeformFinSet&>(o).points_;
}

void FinSet::setLiftSlopeTable(std::vector<std::pair<double, double>> table)
{
    for (std::size_t i = 0; i < table.size(); ++i) {
        const auto [mach, slope] = table[i];
        if (!std::isfinite(mach) || mach < 0 || (i > 0 && !(mach > table[i - 1].first)))
            throw InputError({"", 0, "lift_slope_table"},
                             "Mach numbers must be 0 or more and increase from point to point");
        if (!std::isfinite(slope) || !(slope > 0) || slope > 20)
            throw InputError({"", 0, "lift_slope_table"},
                             "a lift-curve slope must be more than 0 and at most 20 per radian");
    }
    liftSlopeTable_ = std::move(table);
    notify(ChangeAero);
}

void FinSet::copyExtraFrom(const Component& o)
{
    liftSlopeTable_ = static_cast<const FinSet&>(o).liftSlopeTable_;
}

} // namespace loft
