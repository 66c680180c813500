#include "SetMotorCommand.h"

#include <QFileInfo>

namespace loft::ui {

SetMotorCommand::SetMotorCommand(DesignDocument* doc, const std::string& motorRef, QUndoCommand* parent)
    : QUndoCommand(parent), doc_(doc), old_(doc->design().motorRef), new_(motorRef)
{
    const QString shown = QString::fromStdString(motorRef);
    setText(motorRef.empty() ? QObject::tr("Remove motor")
                             : QObject::tr("Set motor %1").arg(shown.contains('/') ? QFileInfo(shown).fileName() : shown));
}

SetMotorCommand::SetMotorCommand(DesignDocument* doc, const std::string& motorRef, const MotorSettings& settings,
                                 QUndoCommand* parent)
    : SetMotorCommand(doc, motorRef, parent)
{
    oldSettings_ = doc->design().motorSettings;
    newSettings_ = settings;
    withSettings_ = true;
}

void SetMotorCommand::redo()
{
    if (withSettings_)
        doc_->setMotor(new_, newSettings_);
    else
        doc_->setMotorRef(new_);
}

void SetMotorCommand::undo()
{
    if (withSettings_)
        doc_->setMotor(old_, oldSettings_);
    else
        doc_->setMotorRef(old_);
}

} // namespace loft::ui
