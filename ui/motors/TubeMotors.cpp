#include "motors/TubeMotors.h"

#include "model/Assembly.h"
#include "model/PodSet.h"
#include "motor/Motor.h"

#include <QFileInfo>
#include <QObject>

namespace loft::ui {

QString whyNoOwnMotor(const InnerTube& tube)
{
    const Stage* stage = stageOf(&tube);
    if (!stage)
        return QObject::tr("This tube is in no stage, so no motor of its own can fly in it.");
    for (const Component* p = tube.parent(); p && p != stage; p = p->parent())
        if (isInstanceSet(p->type()))
            return QObject::tr("This tube is inside the pod or booster set '%1': the set's motor is the set's "
                               "(choose it on the set), no tube in it holds one of its own.")
                .arg(QString::fromStdString(p->name()));
    const MotorMountInfo mount = findMotorMount(*stage);
    if (mount.found && mount.tube == &tube)
        return QObject::tr("This tube is the motor mount of stage '%1': it burns the stage's motor (choose it on "
                           "the stage). Another inner tube of the stage can hold a motor of its own.")
            .arg(QString::fromStdString(stage->name()));
    return {};
}

bool offersOwnMotor(const InnerTube& tube)
{
    if (!whyNoOwnMotor(tube).isEmpty())
        return false;
    return tube.isMotorMount() || tube.hasOwnMotor() || !tube.configurationMotors.empty();
}

QString mountMotorText(const loft::MountMotor& m)
{
    if (m.motor && m.motorRef.empty())
        return QString::fromStdString(m.motor->designation);
    if (m.motorRef.empty())
        return QObject::tr("empty");
    const QString ref = QString::fromStdString(m.motorRef);
    if (ref.contains('/'))
        return QFileInfo(ref).fileName();
    // A library id narrowed to one curve ("id@source digest", MotorLibrary::referenceFor): the id.
    return ref.section('@', 0, 0);
}

QString ignitionText(const loft::MountMotor& m, bool aftMostStage)
{
    const double delay = m.ignitionDelay_s;
    QString event;
    switch (m.ignitionEvent) {
    case IgnitionEvent::Automatic:
        event = aftMostStage ? QObject::tr("launch") : QObject::tr("the ejection charge of the stage below");
        break;
    case IgnitionEvent::Launch: event = QObject::tr("launch"); break;
    case IgnitionEvent::LowerBurnout:
        if (aftMostStage)
            return QObject::tr("never ignites (no stage below burns out)");
        event = QObject::tr("the burnout of the stage below");
        break;
    case IgnitionEvent::LowerEjection:
        if (aftMostStage)
            return QObject::tr("never ignites (no stage below ejects)");
        event = QObject::tr("the ejection charge of the stage below");
        break;
    case IgnitionEvent::Never: return QObject::tr("never ignites");
    }
    return delay > 0 ? QObject::tr("ignites %1 s after %2").arg(delay).arg(event) : QObject::tr("ignites at %1").arg(event);
}

bool inAftMostStage(const Component& c)
{
    const Stage* stage = stageOf(&c);
    return stage && stage->parent() && stage->indexInParent() + 1 == static_cast<int>(stage->parent()->childCount());
}

loft::MountMotor withChosenMotor(loft::MountMotor now, const std::string& motorRef, std::optional<double> delay_s,
                                 std::optional<bool> plugged)
{
    now.motorRef = motorRef;
    now.motorSettings = MotorSettings{};
    now.motor.reset();
    if (delay_s)
        now.ejectionDelay_s = *delay_s;
    if (plugged)
        now.plugged = *plugged;
    return now;
}

} // namespace loft::ui
