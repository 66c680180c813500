#include "aero/AeroBuildUp.h"

#include "aero/DragFormulas.h"
#include "aero/SkinFriction.h"
#include "model/BodyOfRevolution.h"

#include <algorithm>
#include <cmath>

namespace loft {

namespace {
// Samples of the body radius r(x) over the length for the body-lift and pitch-damping
// integrals: a numerical resolution (Simpson's rule on each cell), not a physical constant.
constexpr int kRadiusGrid = 512;
} // namespace

AeroBuildUp::AeroBuildUp(const RocketGeometry& g)
    : aRef_(g.referenceArea_m2()), dRef_(g.referenceLength_m()), length_(g.length_m)
{
    if (!(aRef_ > 0))
        aRef_ = 1.0;  // buildGeometry() rejects such a body; keep every division finite anyway
    if (!(dRef_ > 0))
        dRef_ = 1.0;
    fineness_ = length_ / dRef_;
    // The base belongs to the aft-most body part: none under its C_D override.
    const bool baseOverridden = !g.body.empty() && g.body.back().dragOverridden;
    baseArea_ = baseOverridden ? 0.0 : M_PI * g.aftRadius_m * g.aftRadius_m;
    cdOverride_ = std::max(0.0, g.cdOverride);

    auto addBody = [&](const BodySegment& s, const std::string& name) {
        BodySegmentAero b;
        b.name = name;
        b.x0_m = s.x0_m;
        b.length_m = std::max(0.0, s.length_m);
        b.roughness_m = s.roughness_m;
        b.dragOverridden = s.dragOverridden;
        const double L = b.length_m;
        const double a1 = M_PI * s.foreRadius_m * s.foreRadius_m;
        const double a2 = M_PI * s.aftRadius_m * s.aftRadius_m;
        double planCentroid = 0.5 * L;
        if (L > 0) {
            if (s.isCylinder()) {
                const double r = s.foreRadius_m;
                b.volume_m3 = a1 * L;
                b.planformArea_m2 = 2 * r * L;
                b.wettedArea_m2 = 2 * M_PI * r * L;
            } else {
                const RevolutionIntegrals in =
                    integrateProfile([&](double x) { return s.radiusAt(x); }, L, 400);
                b.volume_m3 = in.volume_m3;
                b.planformArea_m2 = in.planformArea_m2;
                b.wettedArea_m2 = in.wettedArea_m2;
                planCentroid = in.planformCentroid_m;
            }
        }
        // Barrowman's slender-body normal force and its centre (techdoc eq. 3.19, 3.28).
        b.cnAlpha = 2.0 * (a2 - a1) / aRef_;
        if (std::abs(a2 - a1) > 1e-12 * aRef_)
            b.cp_m = s.x0_m + (L * a2 - b.volume_m3) / (a2 - a1);
        else
            b.cp_m = s.x0_m + planCentroid;
        // Body lift (Galejs; techdoc eq. 3.26-3.27).
        b.lift = kBodyLiftK * b.planformArea_m2 / aRef_;
        b.liftCp_m = s.x0_m + planCentroid;
        b.pressure = BodyPressureDrag(s);

        bodyCnAlpha_ += b.cnAlpha;
        bodyMoment_ += b.cnAlpha * b.cp_m;
        bodyLift_ += b.lift;
        bodyLiftMoment_ += b.lift * b.liftCp_m;
        bodies_.push_back(std::move(b));
    };
    for (const BodySegment& s : g.body)
        addBody(s, s.name);

    // Radius steps between segments: a face into the flow has stagnation drag, one facing aft has
    // base drag on the annulus (techdoc B.1 and 3.4.5 applied to the step), see stepDrag().
    auto addFaces = [&](const std::vector<BodySegment>& body, int instances) {
        if (!body.empty() && body.front().foreRadius_m > 0 && !body.front().dragOverridden)
            noseFaceArea_ += instances * M_PI * body.front().foreRadius_m * body.front().foreRadius_m;
        for (size_t i = 0; i + 1 < body.size(); ++i) {
            const double ra = body[i].aftRadius_m, rb = body[i + 1].foreRadius_m;
            const double d = M_PI * (rb * rb - ra * ra);
            // A face into the flow is the aft part's fore end, one facing aft the fore part's base.
            const bool overridden = d > 0 ? body[i + 1].dragOverridden : body[i].dragOverridden;
            if (std::abs(rb - ra) > 1e-9)
                steps_.push_back({body[i + 1].x0_m, instances * std::abs(d), std::abs(rb - ra), d > 0, overridden});
        }
    };
    addFaces(g.body, 1);

    // Fin sets; the fins of every set on the same body part whose root chord overlaps this one's
    // interfere (eq. 3.54; OpenRocket's FinSetCalc counts the fin sets of the fins' parent only,
    // so sets on two tubes that meet, their chords touching at the joint, do not).
    std::vector<double> finRoughness;  // of each entry of fins_
    auto addFins = [&](const std::vector<FinGeometry>& fins, const std::string& suffix, double rotation) {
        for (const FinGeometry& f : fins) {
            const double a0 = f.xRootLeadingEdge_m, a1 = a0 + f.planform.rootChord_m;
            int parallel = 0;
            for (const FinGeometry& o : fins) {
                const double b0 = o.xRootLeadingEdge_m, b1 = b0 + o.planform.rootChord_m;
                const bool sameMount = f.mountId == 0 || o.mountId == 0 || f.mountId == o.mountId;
                if (sameMount && b0 < a1 - 1e-9 && b1 > a0 + 1e-9)
                    parallel += o.count;
            }
            FinGeometry named = f;
            named.name += suffix;
            named.rotation_rad += rotation;  // a pod instance turns its fins with it
            finRoughness.push_back(f.roughness_m);
            finDragOverridden_.push_back(f.dragOverridden);
            fins_.emplace_back(named, aRef_, dRef_, std::max(parallel, f.count));
        }
    };
    addFins(g.fins, "", 0.0);
    const size_t ownBodies = bodies_.size();
    for (const Protuberance& p : g.protuberances)
        if (!p.dragOverridden)
            lugs_.push_back(p);
    auto addTubeFins = [&](const std::vector<TubeFinGeometry>& sets, const std::string& suffix) {
        for (const TubeFinGeometry& t : sets) {
            TubeFinGeometry named = t;
            named.name += suffix;
            tubeFins_.emplace_back(named, aRef_);
            bodyCnAlpha_ += tubeFins_.back().cnAlpha();
            bodyMoment_ += tubeFins_.back().cnAlpha() * tubeFins_.back().cp_m();
        }
    };
    addTubeFins(g.tubeFins, "");

    // Pod and booster sets (staging-notes.md, "Aerodynamics of assemblies"): every instance's
    // nose, body and fins give their own normal force at their own axial position, referenced
    // to the rocket's A_ref; each is a body segment or fin set of its own here, so the sums,
    // the component list, pressure and friction drag count it once per instance (its tube fins
    // too: a tube fin set of its own per instance, against the instance's tube). The faces of
    // an instance's body (a blunt front, steps) and its base add to the rocket's.
    std::vector<double> podForm;  // friction form factor of each pod body segment
    for (const PodGeometry& p : g.pods) {
        double podLength = 0, podRadius = 0;
        for (const BodySegment& s : p.body) {
            podLength += std::max(0.0, s.length_m);
            podRadius = std::max({podRadius, s.foreRadius_m, s.aftRadius_m});
        }
        const double f = podRadius > 0 ? podLength / (2 * podRadius) : 0.0;
        for (int i = 1; i <= p.instances; ++i) {
            const std::string suffix = p.instances > 1 ? " (" + p.name + " " + std::to_string(i) + ")"
                                                       : " (" + p.name + ")";
            for (const BodySegment& s : p.body) {
                addBody(s, s.name + suffix);
                podForm.push_back(f > 0 ? 1.0 + 1.0 / (2.0 * f) : 1.0);
            }
            addFins(p.fins, suffix, p.instanceAngle_rad(i - 1));
            addTubeFins(p.tubeFins, suffix);
            for (const Protuberance& pr : p.protuberances)
                if (!pr.dragOverridden)
                    lugs_.push_back(pr);
        }
        addFaces(p.body, p.instances);
        if (!p.body.empty() && !p.body.back().dragOverridden)
            baseArea_ += p.instances * M_PI * p.body.back().aftRadius_m * p.body.back().aftRadius_m;
    }

    // Friction surfaces by roughness: body with the fineness correction 1 + 1/(2 f_B), fins with
    // 1 + 2 t/MAC (eq. 3.85). Rail guides are left out as the techdoc's wetted area (body and fins)
    // does; their drag is the parasitic pressure drag of 3.4.6.
    auto addFriction = [&](double roughness, double area) {
        const double ratio = length_ > 0 ? roughness / length_ : 0.0;
        for (auto& fg : friction_)
            if (fg.roughnessRatio == ratio) {
                fg.area += area / aRef_;
                return;
            }
        friction_.push_back({ratio, area / aRef_});
    };
    const double bodyForm = fineness_ > 0 ? 1.0 + 1.0 / (2.0 * fineness_) : 1.0;
    for (size_t j = 0; j < bodies_.size(); ++j)
        if (!bodies_[j].dragOverridden)
            addFriction(bodies_[j].roughness_m, (j < ownBodies ? bodyForm : podForm[j - ownBodies]) * bodies_[j].wettedArea_m2);
    for (size_t j = 0; j < fins_.size(); ++j)
        if (!finDragOverridden_[j])
            addFriction(finRoughness[j], fins_[j].frictionArea_m2());
    for (const TubeFinAero& t : tubeFins_)
        if (!t.dragOverridden())
            addFriction(t.roughness_m(), t.frictionArea_m2());
    // Cumulative integral of r(x) for the pitch-damping arms (Simpson on each grid cell).
    auto radiusAt = [&](double x) {
        for (const auto& s : g.body)
            if (x >= s.x0_m && x <= s.x0_m + s.length_m)
                return s.radiusAt(x - s.x0_m);
        return 0.0;
    };
    radiusCum_.assign(kRadiusGrid + 1, 0.0);
    const double h = length_ / kRadiusGrid;
    for (int k = 0; k < kRadiusGrid && h > 0; ++k) {
        const double x0 = k * h;
        radiusCum_[k + 1] = radiusCum_[k]
                            + h / 6.0 * (radiusAt(x0) + 4 * radiusAt(x0 + 0.5 * h) + radiusAt(x0 + h));
    }
}

std::vector<ComponentAero> AeroBuildUp::contributions(double mach, double alpha, double crossFlow) const
{
    if (!std::isfinite(mach) || mach < 0)
        mach = 0;
    alpha = std::isfinite(alpha) ? std::clamp(alpha, 0.0, M_PI) : 0.0;
    std::vector<ComponentAero> out;
    out.reserve(bodies_.size() + fins_.size() + tubeFins_.size());
    const double sa = std::sin(alpha);
    const bool atZero = alpha < 1e-9;
    for (const auto& b : bodies_) {
        ComponentAero c{b.name, b.cnAlpha, b.cnAlpha != 0 ? b.cp_m : b.liftCp_m};
        if (!atZero) {
            const double lin = b.cnAlpha * sa, lift = b.lift * sa * sa;
            const double cn = lin + lift;
            c.cnAlpha = cn / alpha;
            if (std::abs(cn) > 1e-9 * (std::abs(lin) + std::abs(lift)))
                c.cp_m = (lin * b.cp_m + lift * b.liftCp_m) / cn;
        }
        out.push_back(std::move(c));
    }
    for (const auto& f : fins_) {
        const double roll = f.rollFactor(crossFlow);
        ComponentAero c{f.name(), roll * f.cnAlpha(mach, 0.0), f.cp_m(mach)};
        if (!atZero)
            c.cnAlpha = roll * f.cn(mach, alpha) / alpha;
        out.push_back(std::move(c));
    }
    for (const auto& t : tubeFins_) {
        ComponentAero c{t.name(), t.cnAlpha(), t.cp_m()};
        if (!atZero)
            c.cnAlpha = t.cnAlpha() * sa / alpha;
        out.push_back(std::move(c));
    }
    return out;
}

double AeroBuildUp::pressureDrag(double mach) const
{
    double cd = drag::stagnation(mach) * noseFaceArea_ / aRef_ + cdOverride_;
    for (const auto& b : bodies_)
        if (!b.dragOverridden)
            cd += b.pressure.coefficient(mach) * b.pressure.frontalArea_m2() / aRef_;
    for (size_t j = 0; j < fins_.size(); ++j)
        if (!finDragOverridden_[j])
            cd += fins_[j].pressureDrag(mach);
    for (const TubeFinAero& t : tubeFins_)
        if (!t.dragOverridden())
            cd += t.pressureDrag(mach);
    return cd;
}

double AeroBuildUp::submergedDynamicPressure(double h, double delta)
{
    if (!(delta > 0) || !(h > 0))
        return 1.0;
    // Dynamic pressure in a turbulent boundary layer with the 1/7-power velocity profile
    // u/U = (y/delta)^(1/7) (Prandtl; Hoerner, Fluid-Dynamic Drag, ch. 2): q/q_inf = (y/delta)^(2/7).
    constexpr double e = 2.0 / 7.0;
    if (h <= delta)
        return std::pow(h / delta, e) / (1.0 + e);
    // Part of the face inside the layer (mean 1/(1+e) of it), the rest in the free stream.
    return 1.0 - (delta / h) * (1.0 - 1.0 / (1.0 + e));
}

double AeroBuildUp::stepDrag(double mach, double reynoldsPerMetre) const
{
    // A step well behind the nose sits inside the turbulent boundary layer, whose thickness is
    // delta = 0.37 x / Re_x^0.2 (flat plate, Schlichting, Boundary-Layer Theory, ch. 21). Its
    // face meets the slower air of the layer, not the free stream, so the stagnation (forward)
    // or base (backward) drag of the annulus is taken at the mean dynamic pressure over its
    // height (Hoerner, Fluid-Dynamic Drag, 1965, ch. 8: protuberances submerged in the boundary
    // layer, 1/7-power profile). Without this a 3 mm step on a 57 mm tube would cost as much
    // drag as the whole nose and fins together.
    if (steps_.empty())  // a smooth body: nothing to evaluate (the hot path of most rockets)
        return 0.0;
    const double stag = drag::stagnation(mach), base = baseDragPerArea(mach) * aRef_;
    double cd = 0;
    for (const BodyStep& st : steps_) {
        if (st.dragOverridden)
            continue;
        const double rex = std::max(reynoldsPerMetre * st.x_m, 1.0);
        const double delta = 0.37 * st.x_m / std::pow(rex, 0.2);
        const double q = submergedDynamicPressure(st.height_m, delta);
        cd += (st.forward ? stag : base) * q * st.area_m2 / aRef_;
    }
    return cd;
}

double AeroBuildUp::tubeDuctDrag(double reynoldsPerMetre) const
{
    double cd = 0;
    for (const TubeFinAero& t : tubeFins_)
        if (!t.dragOverridden())
            cd += t.ductDrag(reynoldsPerMetre);
    return cd;
}

double AeroBuildUp::parasiticDrag(double mach) const
{
    const double stag = drag::stagnation(mach);
    double cd = 0;
    for (const auto& p : lugs_) {
        if (p.kind == Protuberance::Button || !(p.length_m > 0) || !(p.wettedArea_m2 > 0)) {
            // A rail button is a lug of its own frontal area and length = diameter (techdoc 3.4.6):
            // factor max(1.3 - 0.3, 1) = 1 on a solid frontal area.
            cd += stag * p.frontalArea_m2 / aRef_;
            continue;
        }
        // Tube radii back from the stored areas: wetted = 2 pi r_o l, frontal = pi (r_o^2 - r_i^2).
        const double ro = p.wettedArea_m2 / (2 * M_PI * p.length_m);
        const double ri2 = std::max(0.0, ro * ro - p.frontalArea_m2 / M_PI);
        const double ld = p.length_m / (2 * ro);
        const double area = M_PI * ro * ro - M_PI * ri2 * std::max(1.0 - ld, 0.0);  // eq. 3.96
        cd += std::max(1.3 - 0.3 * ld, 1.0) * stag * area / aRef_;                  // eq. 3.95
    }
    return cd;
}

double AeroBuildUp::baseDragPerArea(double mach) const
{
    return drag::base(mach) / aRef_;
}

double AeroBuildUp::frictionDrag(double re, double mach) const
{
    double cd = 0;
    for (const auto& fg : friction_)
        cd += friction::coefficient(re, mach, fg.roughnessRatio) * fg.area;
    return cd;
}

double AeroBuildUp::radiusIntegral(double x) const
{
    if (!(length_ > 0) || radiusCum_.size() < 2)
        return 0.0;
    const double u = std::clamp(x / length_, 0.0, 1.0) * kRadiusGrid;
    const int k = std::min(static_cast<int>(u), kRadiusGrid - 1);
    const double t = u - k;
    return radiusCum_[k] + t * (radiusCum_[k + 1] - radiusCum_[k]);
}

double AeroBuildUp::pitchDampingFactor(double cg) const
{
    cg = std::clamp(std::isfinite(cg) ? cg : 0.5 * length_, 0.0, length_);
    // Body fore and aft of the CG as rotating cylinders of their mean radius (eq. 3.59):
    // l^4 r_mean = l^3 * integral r dx.
    const double pf = radiusIntegral(cg), pa = radiusIntegral(length_) - pf;
    const double lf = cg, la = length_ - cg;
    double m = 0.55 * (lf * lf * lf * pf + la * la * la * pa);
    for (const auto& f : fins_) {
        const double xi = std::abs(f.centroid_m() - cg);
        m += f.dampingArea_m2() * xi * xi * xi;  // eq. 3.60
    }
    return m / (aRef_ * dRef_);
}

} // namespace loft
