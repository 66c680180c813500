#include "SetTubeMotorCommand.h"

#include "model/InnerParts.h"

namespace loft::ui {

SetTubeMotorCommand::SetTubeMotorCommand(DesignDocument* doc, const ComponentPath& tube, loft::MountMotor motor,
                                         const QString& text, QUndoCommand* parent)
    : QUndoCommand(text, parent), doc_(doc), tube_(tube), new_(std::move(motor))
{
    if (const auto* t = dynamic_cast<const InnerTube*>(doc->component(tube)))
        old_ = t->motor;
}

void SetTubeMotorCommand::redo()
{
    doc_->setTubeMotor(tube_, new_);
}

void SetTubeMotorCommand::undo()
{
    doc_->setTubeMotor(tube_, old_);
}

} // namespace loft::ui
