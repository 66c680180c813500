#include "model/Assembly.h"

#include "model/BodyTube.h"
#include "model/InnerParts.h"
#include "model/Protuberances.h"
#include "model/ShapedBody.h"
#include "util/InputError.h"

#include <algorithm>
#include <cmath>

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

RocketGeometry buildGeometry(const Rocket& rocket)
{
    RocketGeometry g;
    double guideAft = -1;
    rocket.visit([&](const Component& c) {
        switch (c.type()) {
        case ComponentType::NoseCone:
        case ComponentType::Transition: {
            const auto& s = static_cast<const ShapedBody&>(c);
            g.body.push_back({c.type(), c.name(), c.absoluteX(), s.length(), s.foreRadius(),
                              s.aftRadius(), s.shape(), s.kappa(), c.roughness_m()});
            break;
        }
        case ComponentType::BodyTube: {
            const auto& t = static_cast<const BodyTube&>(c);
            g.body.push_back({c.type(), c.name(), c.absoluteX(), t.length(), t.outerRadius(),
                              t.outerRadius(), NoseShape::Conical, 0, c.roughness_m()});
            break;
        }
        case ComponentType::TrapezoidalFinSet:
        case ComponentType::EllipticalFinSet:
        case ComponentType::FreeformFinSet: {
            const auto& f = static_cast<const FinSet&>(c);
            g.fins.push_back({c.name(), c.absoluteX(), f.count(), f.planform(), f.thickness(),
                              f.cant_rad(), f.crossSection(), f.bodyRadius(), c.roughness_m(),
                              f.liftSlope_perRad()});
            break;
        }
        case ComponentType::LaunchLug: {
            const auto& l = static_cast<const LaunchLug&>(c);
            const double ro = l.outerRadius(), ri = l.innerRadius();
            g.protuberances.push_back({Protuberance::Lug, c.name(), c.absoluteX(), l.length(),
                                       M_PI * (ro * ro - ri * ri), 2 * M_PI * ro * l.length(), 1});
            guideAft = std::max(guideAft, c.absoluteX() + l.length());
            break;
        }
        case ComponentType::RailButton: {
            const auto& b = static_cast<const RailButton&>(c);
            const double r = 0.5 * b.outerDiameter();
            g.protuberances.push_back({Protuberance::Button, c.name(), c.absoluteX(),
                                       b.length(), b.count() * b.outerDiameter() * b.height(),
                                       b.count() * (2 * M_PI * r * b.height() + M_PI * r * r),
                                       b.count()});
            guideAft = std::max(guideAft, c.absoluteX() + b.length() + r);
            break;
        }
        default: break;
        }
    });
    std::sort(g.body.begin(), g.body.end(),
              [](const BodySegment& a, const BodySegment& b) { return a.x0_m < b.x0_m; });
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

static MassProperties subtreeMass(const Component& c)
{
    MassProperties m;
    if (c.type() != ComponentType::Rocket && c.type() != ComponentType::Stage)
        m = c.massProperties().shifted(c.absoluteX());
    for (const auto& ch : c.children())
        m += subtreeMass(*ch);
    if (c.type() == ComponentType::Rocket || c.type() == ComponentType::Stage)
        m = static_cast<const AssemblyOverrides&>(c).applyOverrides(m);
    return m;
}

MassProperties dryMass(const Rocket& rocket)
{
    return subtreeMass(rocket);
}

MotorMountInfo findMotorMount(const Rocket& rocket)
{
    MotorMountInfo flagged, lastInner, lastBody;
    rocket.visit([&](const Component& c) {
        if (c.type() == ComponentType::InnerTube) {
            const auto& t = static_cast<const InnerTube&>(c);
            MotorMountInfo m{true, c.name(), c.absoluteX() + t.length() + t.motorOverhang(),
                             t.innerRadius()};
            if (t.isMotorMount() && !flagged.found)
                flagged = m;
            if (!lastInner.found || m.aftX_m >= lastInner.aftX_m)
                lastInner = m;
        } else if (c.type() == ComponentType::BodyTube) {
            const auto& t = static_cast<const BodyTube&>(c);
            MotorMountInfo m{true, c.name(), c.absoluteX() + t.length() + t.motorOverhang(),
                             t.innerRadius()};
            if (t.isMotorMount() && !flagged.found)
                flagged = m;
            if (!lastBody.found || m.aftX_m >= lastBody.aftX_m)
                lastBody = m;
        }
    });
    if (flagged.found)
        return flagged;
    if (lastInner.found)
        return lastInner;
    return lastBody;
}

std::vector<RecoveryInfo> recoveryDevices(const Rocket& rocket)
{
    std::vector<RecoveryInfo> out;
    rocket.visit([&](const Component& c) {
        if (c.type() != ComponentType::Parachute && c.type() != ComponentType::Streamer)
            return;
        const auto& r = static_cast<const RecoveryDevice&>(c);
        out.push_back({c.name(), r.cd() * r.referenceArea(), r.cd(), r.referenceArea(),
                       r.deployEvent(), r.deployDelay_s(), r.deployAltitude_m(),
                       r.massProperties().mass_kg});
    });
    return out;
}

} // namespace loft
