#include "editor/LiveAnalysis.h"

#include "model/InnerParts.h"
#include "model/MassComponent.h"
#include "model/MotorConfigurations.h"
#include "model/PodSet.h"
#include "model/RecoveryDevice.h"
#include "model/Simulations.h"
#include "sim/MotorSetup.h"
#include "sim/ResolvedDesign.h"
#include "util/InputError.h"

#include <QElapsedTimer>

#include <cmath>
#include <optional>

namespace loft::ui {

namespace {
// Flags after which the numbers shown can differ (names and sigmas change nothing here).
constexpr unsigned kRelevant = ChangeGeometry | ChangeMass | ChangeAero | ChangeTree | ChangeMotor
                               | ChangeDocument | ChangeSimulations | ChangeConfigurations;
} // namespace

std::vector<InternalPart> collectInternalParts(const Rocket& rocket)
{
    using T = ComponentType;
    std::vector<InternalPart> parts;
    // The body's own parts: a pod's or booster's inside is not drawn on the rocket's axis.
    visitOwnParts(rocket, [&](const Component& c) {
        const double x = c.absoluteX();
        const double parentInner = parentInnerRadius(c);
        switch (c.type()) {
        case T::InnerTube: {
            const auto& t = static_cast<const InnerTube&>(c);
            const std::vector<LateralOffset> copies = t.clusterOffsets();
            if (copies.empty())
                parts.push_back({&c, c.type(), x, t.length(), t.outerRadius(), t.innerRadius()});
            for (const LateralOffset& at : copies)
                parts.push_back({&c, c.type(), x, t.length(), t.outerRadius(), t.innerRadius(), at.y_m});
            break;
        }
        case T::CenteringRing: {
            const auto& r = static_cast<const CenteringRing&>(c);
            parts.push_back({&c, c.type(), x, r.length(), r.outerRadius(), r.innerRadius()});
            break;
        }
        case T::Bulkhead: {
            const auto& b = static_cast<const Bulkhead&>(c);
            parts.push_back({&c, c.type(), x, b.length(), b.outerRadius(), 0});
            break;
        }
        case T::MassComponent:
            parts.push_back({&c, c.type(), x, c.length(), c.prop(MassComponent::Radius), 0});
            break;
        case T::Parachute:
        case T::Streamer:
            parts.push_back({&c, c.type(), x, c.length(), std::min(c.prop(RecoveryDevice::PackedRadius),
                                                               parentInner > 0 ? parentInner : 1e9), 0});
            break;
        default: break;
        }
    });
    return parts;
}

LiveAnalysis::LiveAnalysis(DesignDocument* doc, QObject* parent) : QObject(parent), doc_(doc)
{
    connect(doc, &DesignDocument::changed, this, [this](unsigned flags) {
        if (flags & (ChangeMotor | ChangeSimulations | ChangeDocument | ChangeTree))
            configMotor_.reset();  // a motor, a mount or the list changed: read it again
        if (flags & (ChangeMotor | ChangeSimulations | ChangeDocument | ChangeTree | ChangeConfigurations))
            resetConfigurationMotors();
        if (flags & kRelevant)
            recompute();
    });
    recompute();
}

void LiveAnalysis::setMach(double mach)
{
    if (mach == analysis_.mach)
        return;
    analysis_.mach = mach;
    recompute();
}

void LiveAnalysis::setConfiguration(int simulation)
{
    if (simulation == configuration_)
        return;
    configuration_ = simulation;
    configMotor_.reset();
    named_.reset();  // the simulation's own configuration
    resetConfigurationMotors();
    recompute();
}

void LiveAnalysis::setNamedConfiguration(std::optional<std::string> name)
{
    if (name == named_)
        return;
    named_ = std::move(name);
    resetConfigurationMotors();
    recompute();
}

std::string LiveAnalysis::shownConfiguration() const
{
    const Design& d = doc_->design();
    if (named_ && (named_->empty() || findConfiguration(d, *named_)))
        return *named_;
    const bool active = configuration_ < 0 || configuration_ == d.activeSimulation
                        || configuration_ >= static_cast<int>(d.simulations.size());
    return active ? d.configuration : d.simulations[static_cast<size_t>(configuration_)].configuration;
}

const Motor* LiveAnalysis::configurationMotor(QString* error)
{
    const Design& d = doc_->design();
    if (configuration_ < 0 || configuration_ == d.activeSimulation
        || configuration_ >= static_cast<int>(d.simulations.size()))
        return doc_->motor();
    // The same reading rules as the flight (sim/ResolvedDesign.h).
    const std::optional<Motor>& m = configMotor_.get([&] { return resolveDesignMotor(simulationDesign(d, configuration_)); });
    *error = configMotor_.error();
    return m ? &*m : nullptr;
}

void LiveAnalysis::resetConfigurationMotors()
{
    configStageMotors_.reset();
    tubeMotors_.reset();
    setMotors_.reset();
}

void LiveAnalysis::recompute()
{
    QElapsedTimer timer;
    timer.start();
    DesignAnalysis a;
    a.mach = analysis_.mach;
    const Rocket& edited = doc_->rocket();
    try {
        a.geometry = buildGeometry(edited);
        a.hasGeometry = true;
        a.internals = collectInternalParts(edited);
        // The rocket the shown configuration flies (the edited one as built).
        const std::string config = shownConfiguration();
        std::optional<Design> flown;
        if (!config.empty()) {
            Design chosen(doc_->design());
            chosen.configuration = config;
            flown = configuredDesign(chosen);
        }
        const Rocket& rocket = flown ? *flown->rocket : edited;
        const MassProperties* motorPtr = nullptr;
        QString motorError;
        const Motor* aftMotor = configurationMotor(&motorError);
        if (!motorError.isEmpty())
            throw InputError({"", 0, "motor"}, motorError.toStdString());
        // A motor as drawn in its mount: one in each of a cluster's tubes.
        const auto shown = [](const Motor& m, const MotorMountInfo& mount) {
            const DesignAnalysis::ShownMotor one{QString::fromStdString(m.designation), motorForeX(mount, m),
                                                 m.length_m, 0.5 * m.diameter_m};
            std::vector<DesignAnalysis::ShownMotor> copies(std::max<size_t>(1, mount.instances.size()), one);
            for (size_t i = 0; i < mount.instances.size(); ++i) {
                copies[i].centreY_m = mount.instances[i].y_m;
                copies[i].depthZ_m = mount.instances[i].z_m;
            }
            return copies;
        };
        const auto show = [&](const std::vector<DesignAnalysis::ShownMotor>& copies) {
            a.motors.insert(a.motors.end(), copies.begin(), copies.end());
        };
        std::vector<DesignAnalysis::ShownMotor> aftShown;
        if (const Motor* m = aftMotor) {
            const MotorMountInfo mount = findDesignMotorMount(rocket);
            if (mount.found) {
                a.hasMotor = true;
                a.motorName = QString::fromStdString(m->designation);
                aftShown = shown(*m, mount);
                a.motorMass = motorMassInMount(*m, mount, 0);  // every copy of a cluster
                motorPtr = &a.motorMass;
            }
        }
        // Every stack the flight flies as, each with its own loaded motors; the full stack's
        // numbers are the panel's.
        std::vector<const Motor*> upper;
        if (flown) {
            const auto& stageMotors = configStageMotors_.get([&] { return resolveStageMotors(*flown); });
            if (!configStageMotors_.error().isEmpty())
                throw InputError({"", 0, "motor"}, configStageMotors_.error().toStdString());
            for (const std::optional<Motor>& m : stageMotors)
                upper.push_back(m ? &*m : nullptr);
        } else {
            for (size_t i = 0; i + 1 < rocket.childCount(); ++i)
                upper.push_back(doc_->stageMotor(i));
        }
        for (size_t i = 0; i < upper.size() && i + 1 < rocket.childCount(); ++i)
            if (const Motor* m = upper[i])
                if (const MotorMountInfo mount = findMotorMount(*rocket.child(i)); mount.found)
                    show(shown(*m, mount));
        show(aftShown);
        // The inner tubes' own motors (model/InnerParts.h), loaded in their tubes, as the flight
        // carries them; read once per design or configuration, by the flight's rules.
        const auto& tubeMotors = tubeMotors_.get([&] { return resolveTubeMotors(flown ? *flown : doc_->design()); });
        if (!tubeMotors_.error().isEmpty())
            throw InputError({"", 0, "motor"}, tubeMotors_.error().toStdString());
        // The pod and booster sets' motors, one in each instance's mount (setMotorMount, as the
        // flight places them), read the same way.
        const auto& setMotors = setMotors_.get([&] { return resolveSetMotors(flown ? *flown : doc_->design()); });
        if (!setMotors_.error().isEmpty())
            throw InputError({"", 0, "motor"}, setMotors_.error().toStdString());
        visitOwnParts(rocket, [&](const Component& c) {
            const bool tube = c.type() == ComponentType::InnerTube;
            if (!tube && !isInstanceSet(c.type()))
                return;
            const std::vector<int> path = indexPathOf(c);
            for (const DesignReferences::SetMotor& t : tube ? tubeMotors : setMotors)
                if (t.path == path)
                    if (const MotorMountInfo mount = tube ? mountInfo(c) : setMotorMount(static_cast<const PodSet&>(c));
                        mount.found)
                        show(shown(t.motor, mount));
        });
        a.stacks = stackStability(rocket, motorPtr ? aftMotor : nullptr, upper, a.mach, 0.0, &tubeMotors, &setMotors);
        if (!a.stacks.empty() && a.stacks.front().error.empty())
            a.stability = a.stacks.front().report;
        else
            a.stability = computeStability(rocket, motorPtr, a.mach, 0.0);
        a.valid = std::isfinite(a.stability.margin_cal);
        if (!a.valid)
            a.error = tr("The stability margin is undefined (no normal force).");
    } catch (const InputError& e) {
        a.valid = false;
        a.error = QString::fromStdString(e.message());
    }
    analysis_ = std::move(a);
    lastMs_ = timer.nsecsElapsed() / 1e6;
    emit updated();
}

} // namespace loft::ui
