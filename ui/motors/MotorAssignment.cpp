#include "motors/MotorAssignment.h"

#include "commands/SetMotorCommand.h"
#include "commands/SetPropertyCommand.h"
#include "commands/SetStageMotorCommand.h"
#include "model/Assembly.h"
#include "model/BodyTube.h"
#include "model/InnerParts.h"
#include "motors/TubeMotors.h"

#include <QComboBox>

namespace loft::ui {

namespace {
bool isTube(const Component& c)
{
    return c.type() == ComponentType::BodyTube || c.type() == ComponentType::InnerTube;
}
// BodyTube and InnerTube share the tube property layout (tubeSpecs), so one index serves both.
static_assert(static_cast<int>(BodyTube::MotorMount) == static_cast<int>(InnerTube::MotorMount));

} // namespace

std::vector<const Component*> motorMountCandidates(const Rocket& rocket)
{
    std::vector<const Component*> out;
    rocket.visit([&](const Component& c) {
        if (isTube(c))
            out.push_back(&c);
    });
    return out;
}

bool fillMountCombo(QComboBox* combo, const Rocket& rocket, const ComponentPath& preselect)
{
    combo->clear();
    const auto candidates = motorMountCandidates(rocket);
    const MotorMountInfo current = findDesignMotorMount(rocket);
    const bool staged = rocket.childCount() > 1;
    int pick = -1, fallback = -1;
    for (const Component* c : candidates) {
        const ComponentPath p = pathOf(*c);
        const Stage* stage = stageOf(c);
        const QString name = QString::fromStdString(c->name());
        combo->addItem(staged && stage ? QObject::tr("%1 (%2)").arg(name, QString::fromStdString(stage->name())) : name,
                       QVariant::fromValue(p));
        if (!preselect.isEmpty() && p == preselect)
            pick = combo->count() - 1;
        if (current.found && c == current.tube && fallback < 0)
            fallback = combo->count() - 1;
    }
    if (pick < 0)
        pick = fallback;
    if (pick >= 0)
        combo->setCurrentIndex(pick);
    return !candidates.empty();
}

ComponentPath selectedMount(const QComboBox* combo)
{
    return combo->currentData().value<ComponentPath>();
}

MountMotor mountMotorOf(const DesignDocument& doc, const ComponentPath& mount)
{
    MountMotor out;
    const Rocket& rocket = doc.rocket();
    out.stage = stageOf(doc.component(mount));
    const int index = out.stage ? out.stage->indexInParent() : -1;
    out.designMotor = !out.stage || index + 1 == static_cast<int>(rocket.childCount());
    if (out.designMotor) {
        const SimulationOptions& o = doc.design().options;
        out.motor = doc.motor();
        out.motorRef = doc.design().motorRef;
        out.delay_s = o.get(SimulationOptions::MotorDelay);
        out.plugged = o.get(SimulationOptions::MotorPlugged) != 0;
    } else {
        out.motor = doc.stageMotor(static_cast<size_t>(index));
        out.motorRef = out.stage->motorRef;
        out.delay_s = out.stage->prop(Stage::MotorDelayP);
        out.plugged = out.stage->prop(Stage::MotorPluggedP) != 0;
    }
    return out;
}

void assignMotor(DesignDocument* doc, const std::string& motorRef, const ComponentPath& mount,
                 const QString& motorName, const MotorSettings* settings, std::optional<double> delay_s,
                 std::optional<bool> plugged)
{
    QUndoStack* stack = doc->undoStack();
    DesignDocument::ChangeBatch batch(doc);
    const Component* m = doc->component(mount);
    const MountMotor now = mountMotorOf(*doc, mount);
    stack->beginMacro(m ? QObject::tr("Assign motor %1 to %2").arg(motorName, QString::fromStdString(m->name()))
                        : QObject::tr("Assign motor %1").arg(motorName));
    if (m && isTube(*m)) {
        // The first flagged tube of a stage is its mount (findMotorMount), so exactly one tube of
        // the stage keeps the flag; the other stages' mounts stay.
        for (const Component* c : motorMountCandidates(doc->rocket())) {
            if (stageOf(c) != now.stage)
                continue;
            const bool want = c == m;
            if ((c->prop(BodyTube::MotorMount) != 0.0) != want)
                stack->push(new SetPropertyCommand(doc, PropertyTarget::component(pathOf(*c)), BodyTube::MotorMount,
                                                   false, want ? 1.0 : 0.0));
        }
    }
    // The mount's motor numbers describe the motor they were entered for: a new motor starts
    // from its own file unless the caller gives numbers for it.
    const MotorSettings numbers = settings ? *settings : MotorSettings{};
    PropertyTarget delayTarget = PropertyTarget::options();
    int delayIndex = SimulationOptions::MotorDelay, pluggedIndex = SimulationOptions::MotorPlugged;
    if (now.designMotor) {
        stack->push(new SetMotorCommand(doc, motorRef, numbers));
    } else {
        const ComponentPath stagePath = pathOf(*now.stage);
        stack->push(new SetStageMotorCommand(doc, stagePath, motorRef, numbers));
        delayTarget = PropertyTarget::component(stagePath);
        delayIndex = Stage::MotorDelayP;
        pluggedIndex = Stage::MotorPluggedP;
    }
    if (delay_s && *delay_s != now.delay_s)
        stack->push(new SetPropertyCommand(doc, delayTarget, delayIndex, false, *delay_s));
    if (plugged && *plugged != now.plugged)
        stack->push(new SetPropertyCommand(doc, delayTarget, pluggedIndex, false, *plugged ? 1.0 : 0.0));
    stack->endMacro();
}

} // namespace loft::ui
