#include "motors/MotorAssignment.h"

#include "commands/SetMotorCommand.h"
#include "commands/SetPropertyCommand.h"
#include "model/Assembly.h"
#include "model/BodyTube.h"
#include "model/InnerParts.h"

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

bool fillMountCombo(QComboBox* combo, const Rocket& rocket)
{
    combo->clear();
    const auto candidates = motorMountCandidates(rocket);
    const MotorMountInfo current = findDesignMotorMount(rocket);
    int pick = -1;
    for (const Component* c : candidates) {
        const ComponentPath p = pathOf(*c);
        combo->addItem(QString::fromStdString(c->name()), QVariant::fromValue(p));
        if (current.found && c->name() == current.name && pick < 0)
            pick = combo->count() - 1;
    }
    if (pick >= 0)
        combo->setCurrentIndex(pick);
    return !candidates.empty();
}

ComponentPath selectedMount(const QComboBox* combo)
{
    return combo->currentData().value<ComponentPath>();
}

void assignMotor(DesignDocument* doc, const std::string& motorRef, const ComponentPath& mount,
                 const QString& motorName, const MotorSettings* settings, std::optional<double> delay_s,
                 std::optional<bool> plugged)
{
    QUndoStack* stack = doc->undoStack();
    DesignDocument::ChangeBatch batch(doc);
    const Component* m = doc->component(mount);
    stack->beginMacro(m ? QObject::tr("Assign motor %1 to %2").arg(motorName, QString::fromStdString(m->name()))
                        : QObject::tr("Assign motor %1").arg(motorName));
    if (m && isTube(*m)) {
        // The first flagged tube is the mount (findMotorMount), so exactly one keeps the flag.
        for (const Component* c : motorMountCandidates(doc->rocket())) {
            const bool want = c == m;
            if ((c->prop(BodyTube::MotorMount) != 0.0) != want)
                stack->push(new SetPropertyCommand(doc, PropertyTarget::component(pathOf(*c)), BodyTube::MotorMount,
                                                   false, want ? 1.0 : 0.0));
        }
    }
    // The design's motor numbers describe the motor they were entered for: a new motor starts
    // from its own file unless the caller gives numbers for it.
    stack->push(new SetMotorCommand(doc, motorRef, settings ? *settings : MotorSettings{}));
    if (delay_s && *delay_s != doc->design().options.get(SimulationOptions::MotorDelay))
        stack->push(new SetPropertyCommand(doc, PropertyTarget::options(), SimulationOptions::MotorDelay, false, *delay_s));
    const double pluggedValue = plugged && *plugged ? 1.0 : 0.0;
    if (plugged && pluggedValue != doc->design().options.get(SimulationOptions::MotorPlugged))
        stack->push(new SetPropertyCommand(doc, PropertyTarget::options(), SimulationOptions::MotorPlugged, false,
                                           pluggedValue));
    stack->endMacro();
}

} // namespace loft::ui
