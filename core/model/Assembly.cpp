#include "model/Assembly.h"

#include "model/BodyTube.h"
#include "model/InnerParts.h"
#include "model/PodSet.h"
#include "model/Protuberances.h"
#include "model/ShapedBody.h"
#include "model/TubeFinSet.h"
#include "util/InputError.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace loft {

double BodySegment::radiusAt(double x) const
{
    if (kind == ComponentType::BodyTube)
        return foreRadius_m;
    return transitionRadius(shape, kappa, length_m, foreRadius_m, aftRadius_m, x);
}

double RocketGeometry::referenceArea_m2() const
{
    return M_PI * referenceRadius_m * referenceRadius_m;
}

namespace {
// Whether an ancestor's C_D override covers c's drag (its "subcomponents" flag).
bool cdCoveredByAncestor(const Component& c)
{
    for (const Component* p = c.parent(); p; p = p->parent()) {
        const bool assembly = p->type() == ComponentType::Rocket || p->type() == ComponentType::Stage;
        if (assembly ? static_cast<const AssemblyOverrides*>(p)->overridesCd() : p->overridesContentsCd())
            return true;
    }
    return false;
}

bool bodyBefore(const BodySegment& a, const BodySegment& b) { return a.x0_m < b.x0_m; }

// The parts buildGeometry collects from one body: the rocket's own, or one pod instance's.
struct BodyParts {
    std::vector<BodySegment>& body;
    std::vector<FinGeometry>& fins;
    std::vector<Protuberance>& protuberances;
    std::vector<TubeFinGeometry>& tubeFins;
    double& guideAft;
    double& cdOverride;  // the rocket's sum of C_D overrides (every instance's)
};

// The body segments, fins, tube fins and rail guides of `root`'s own parts (model/PodSet.h:
// visitOwnParts), with their C_D overrides; each pod or booster set met on the way becomes a
// PodGeometry of `instances` times its count.
void collectParts(const Component& root, BodyParts out, std::vector<PodGeometry>& pods, int instances)
{
    auto& body = out.body;
    auto& fins = out.fins;
    auto& protuberances = out.protuberances;
    double& guideAft = out.guideAft;
    visitOwnParts(root, [&](const Component& c) {
        const std::size_t bodies = body.size(), finCount = fins.size(), lugs = protuberances.size(),
                          tubes = out.tubeFins.size();
        switch (c.type()) {
        case ComponentType::PodSet:
        case ComponentType::BoosterSet: {
            if (&c == &root)
                break;
            const auto& set = static_cast<const PodSet&>(c);
            PodGeometry p;
            p.name = c.name();
            p.instances = instances * std::max(1, set.instanceCount());
            p.radialDistance_m = set.radialDistance_m();
            p.angleOffset_rad = set.angleOffset_rad();
            double podGuide = -1;
            const size_t at = pods.size();
            pods.emplace_back();
            collectParts(c, {p.body, p.fins, p.protuberances, p.tubeFins, podGuide, out.cdOverride}, pods,
                         p.instances);
            std::sort(p.body.begin(), p.body.end(), bodyBefore);
            pods[at] = std::move(p);
            break;
        }
        case ComponentType::NoseCone:
        case ComponentType::Transition: {
            const auto& s = static_cast<const ShapedBody&>(c);
            body.push_back({c.type(), c.name(), c.absoluteX(), s.length(), s.foreRadius(),
                              s.aftRadius(), s.shape(), s.kappa(), c.roughness_m()});
            break;
        }
        case ComponentType::BodyTube: {
            const auto& t = static_cast<const BodyTube&>(c);
            body.push_back({c.type(), c.name(), c.absoluteX(), t.length(), t.outerRadius(),
                              t.outerRadius(), NoseShape::Conical, 0, c.roughness_m()});
            break;
        }
        case ComponentType::TrapezoidalFinSet:
        case ComponentType::EllipticalFinSet:
        case ComponentType::FreeformFinSet: {
            const auto& f = static_cast<const FinSet&>(c);
            fins.push_back({c.name(), c.absoluteX(), f.count(), f.planform(), f.thickness(),
                              f.cant_rad(), f.crossSection(), f.bodyRadius(), c.roughness_m(),
                              f.liftSlope_perRad(), f.liftSlopeTable()});
            fins.back().rotation_rad = f.rotation_rad();
            fins.back().mountId = reinterpret_cast<std::uintptr_t>(c.parent());
            break;
        }
        case ComponentType::TubeFinSet: {
            const auto& t = static_cast<const TubeFinSet&>(c);
            if (t.count() > 0 && t.length() > 0 && t.outerRadius() > 0)
                out.tubeFins.push_back({c.name(), c.absoluteX(), t.count(), t.length(), t.outerRadius(),
                                      t.innerRadius(), t.bodyRadius(), c.roughness_m(), false, t.angle_rad()});
            break;
        }
        case ComponentType::LaunchLug: {
            const auto& l = static_cast<const LaunchLug&>(c);
            const double ro = l.outerRadius(), ri = l.innerRadius();
            protuberances.push_back({Protuberance::Lug, c.name(), c.absoluteX(), l.length(),
                                       M_PI * (ro * ro - ri * ri), 2 * M_PI * ro * l.length(), 1});
            guideAft = std::max(guideAft, c.absoluteX() + l.length());
            break;
        }
        case ComponentType::RailButton: {
            const auto& b = static_cast<const RailButton&>(c);
            const double r = 0.5 * b.outerDiameter();
            protuberances.push_back({Protuberance::Button, c.name(), c.absoluteX(),
                                       b.length(), b.count() * b.outerDiameter() * b.height(),
                                       b.count() * (2 * M_PI * r * b.height() + M_PI * r * r),
                                       b.count()});
            guideAft = std::max(guideAft, c.absoluteX() + b.length() + r);
            break;
        }
        default: break;
        }
        const bool covered = cdCoveredByAncestor(c);
        if (c.type() == ComponentType::Rocket || c.type() == ComponentType::Stage) {
            const auto& a = static_cast<const AssemblyOverrides&>(c);
            if (a.overridesCd() && !covered)
                out.cdOverride += a.prop(AssemblyOverrides::CdP);
            return;
        }
        // Only outer parts have drag to override (OpenRocket's aerodynamic components).
        const bool outer = body.size() > bodies || fins.size() > finCount
                           || protuberances.size() > lugs || out.tubeFins.size() > tubes;
        if (!outer)
            return;
        const bool own = c.prop(Component::OverrideCd) != 0.0;
        if (own && !covered)
            out.cdOverride += instances * c.prop(Component::CdOverride);
        if (own || covered) {
            for (std::size_t i = bodies; i < body.size(); ++i)
                body[i].dragOverridden = true;
            for (std::size_t i = finCount; i < fins.size(); ++i)
                fins[i].dragOverridden = true;
            for (std::size_t i = lugs; i < protuberances.size(); ++i)
                protuberances[i].dragOverridden = true;
            for (std::size_t i = tubes; i < out.tubeFins.size(); ++i)
                out.tubeFins[i].dragOverridden = true;
        }
    });
}
} // namespace

RocketGeometry buildGeometry(const Rocket& rocket)
{
    RocketGeometry g;
    double guideAft = -1;
    collectParts(rocket, {g.body, g.fins, g.protuberances, g.tubeFins, guideAft, g.cdOverride}, g.pods, 1);
    std::sort(g.body.begin(), g.body.end(), bodyBefore);
    if (g.body.empty())
        throw InputError({"", 0, "rocket"}, "the design has no nose cone, body tube or transition");
    for (const auto& s : g.body) {
        g.referenceRadius_m = std::max({g.referenceRadius_m, s.foreRadius_m, s.aftRadius_m});
        g.length_m = std::max(g.length_m, s.x0_m + s.length_m);
    }
    if (!(g.referenceRadius_m > 0))
        throw InputError({"", 0, "body radius"}, "the body has zero diameter");
    g.aftRadius_m = g.body.back().aftRadius_m;
    g.aftGuideX_m = guideAft >= 0 ? std::min(guideAft, g.length_m) : g.length_m;
    return g;
}

MassProperties massWithContents(const Component& c)
{
    MassProperties m;
    const bool assembly = c.type() == ComponentType::Rocket || c.type() == ComponentType::Stage;
    if (!assembly)
        m = c.massProperties().shifted(c.absoluteX());
    MassProperties contents;
    for (const auto& ch : c.children())
        contents += massWithContents(*ch);
    // A pod or booster set holds one instance's parts; it weighs as all of them.
    m += isInstanceSet(c.type()) ? static_cast<const PodSet&>(c).instancesMass(contents) : contents;
    if (assembly)
        return static_cast<const AssemblyOverrides&>(c).applyOverrides(m);
    // A part's override of its contents (OpenRocket's "override subcomponents", MassCalculation):
    // the mass scales the whole (each part keeps its share, so the CG stays the computed one and
    // the inertias scale with it); the CG moves the whole, its inertia about the CG kept.
    if (c.overridesContentsMass()) {
        const double M = c.prop(Component::MassOverride);
        if (m.mass_kg > 0) {
            const double f = M / m.mass_kg;
            m.ixx_kgm2 *= f;
            m.iyy_kgm2 *= f;
        } else {
            // Nothing computed to scale: a thin rod along the part, as Component::massProperties.
            const double L = c.length();
            m = {0, c.absoluteX() + 0.5 * L, 0, M * L * L / 12.0};
        }
        m.mass_kg = M;
    }
    if (c.overridesContentsCg())
        m.cg_m = c.absoluteX() + c.prop(Component::CgOverride);
    return m;
}

MassProperties dryMass(const Rocket& rocket)
{
    return massWithContents(rocket);
}

MotorMountInfo mountInfo(const Component& c)
{
    // BodyTube and InnerTube hold a motor the same way: aft end + overhang, the tube's bore.
    if (c.type() == ComponentType::InnerTube) {
        const auto& t = static_cast<const InnerTube&>(c);
        MotorMountInfo m{true, c.name(), c.absoluteX() + t.length() + t.motorOverhang(), t.innerRadius(), c.absoluteX(), &c, {}};
        if (t.prop(InnerTube::ClusterCount) > 1)
            m.instances = t.clusterOffsets();
        return m;
    }
    if (c.type() == ComponentType::BodyTube) {
        const auto& t = static_cast<const BodyTube&>(c);
        return {true, c.name(), c.absoluteX() + t.length() + t.motorOverhang(), t.innerRadius(), c.absoluteX(), &c};
    }
    return {};
}

std::vector<std::string> motorFitProblems(const MotorMountInfo& mount, double motorDiameter_m, double motorLength_m)
{
    std::vector<std::string> out;
    if (!mount.found)
        return out;
    char msg[200];
    // 0.1 % of slack: a 29.0 mm motor in a 29.0 mm bore written with rounding fits.
    if (mount.innerRadius_m > 0 && 0.5 * motorDiameter_m > mount.innerRadius_m * 1.001) {
        std::snprintf(msg, sizeof msg, "the motor (%.1f mm) is wider than the mount tube %s (%.1f mm inside)",
                      motorDiameter_m * 1000, mount.name.c_str(), 2000 * mount.innerRadius_m);
        out.emplace_back(msg);
    }
    const double tubeLength = mount.aftX_m - mount.foreX_m;  // with the overhang
    if (motorLength_m > tubeLength * 1.001 + 1e-4) {
        std::snprintf(msg, sizeof msg, "the motor (%.0f mm long) is longer than the mount tube %s (%.0f mm with overhang)",
                      motorLength_m * 1000, mount.name.c_str(), tubeLength * 1000);
        out.emplace_back(msg);
    }
    return out;
}

MotorMountInfo findMotorMount(const Component& rocket)
{
    MotorMountInfo flagged, lastInner, lastBody;
    visitOwnParts(rocket, [&](const Component& c) {
        const bool inner = c.type() == ComponentType::InnerTube;
        if (!inner && c.type() != ComponentType::BodyTube)
            return;
        const MotorMountInfo m = mountInfo(c);
        // The tube property layout is shared (tubeSpecs): one index reads the flag of both.
        const bool flaggedMount = inner ? static_cast<const InnerTube&>(c).isMotorMount()
                                        : static_cast<const BodyTube&>(c).isMotorMount();
        if (flaggedMount && !flagged.found)
            flagged = m;
        MotorMountInfo& last = inner ? lastInner : lastBody;
        if (!last.found || m.aftX_m >= last.aftX_m)
            last = m;
    });
    if (flagged.found)
        return flagged;
    if (lastInner.found)
        return lastInner;
    return lastBody;
}

MotorMountInfo findDesignMotorMount(const Rocket& rocket)
{
    const Component* aft = nullptr;
    for (const auto& c : rocket.children())
        if (c->type() == ComponentType::Stage)
            aft = c.get();
    return findMotorMount(aft ? *aft : static_cast<const Component&>(rocket));
}

MotorMountInfo setMotorMount(const PodSet& set)
{
    MotorMountInfo mount = findMotorMount(set);
    if (!mount.found)
        return mount;
    const std::vector<LateralOffset> inMount = mount.instances.empty() ? std::vector<LateralOffset>{{}} : mount.instances;
    std::vector<LateralOffset> at;
    for (const LateralOffset& i : set.instanceOffsets())
        for (const LateralOffset& c : inMount)
            at.push_back({i.y_m + c.y_m, i.z_m + c.z_m});
    mount.instances = std::move(at);
    return mount;
}

std::vector<RecoveryInfo> recoveryDevices(const Component& rocket)
{
    std::vector<RecoveryInfo> out;
    visitOwnParts(rocket, [&](const Component& c) {
        if (c.type() == ComponentType::PodSet && &c != &rocket) {
            const int n = std::max(1, static_cast<const PodSet&>(c).instanceCount());
            for (RecoveryInfo r : recoveryDevices(c)) {
                r.cdArea_m2 *= n;
                r.area_m2 *= n;
                r.mass_kg *= n;
                out.push_back(std::move(r));
            }
            return;
        }
        if (c.type() != ComponentType::Parachute && c.type() != ComponentType::Streamer)
            return;
        const auto& r = static_cast<const RecoveryDevice&>(c);
        out.push_back({c.name(), r.cd() * r.referenceArea(), r.cd(), r.referenceArea(),
                       r.deployEvent(), r.deployDelay_s(), r.deployAltitude_m(),
                       r.massProperties().mass_kg, std::numeric_limits<double>::infinity(),
                       std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()});
    });
    return out;
}

} // namespace loft
