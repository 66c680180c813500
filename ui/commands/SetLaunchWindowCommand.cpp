#include "SetLaunchWindowCommand.h"

namespace loft::ui {

SetLaunchWindowCommand::SetLaunchWindowCommand(DesignDocument* doc, double start_s, double end_s,
                                               QUndoCommand* parent)
    : QUndoCommand(parent), doc_(doc), oldStart_(doc->design().conditions.launchWindowStart_s),
      oldEnd_(doc->design().conditions.launchWindowEnd_s), newStart_(start_s), newEnd_(end_s)
{
    setText(QObject::tr("Set Monte Carlo launch window"));
}

void SetLaunchWindowCommand::redo()
{
    doc_->setLaunchWindow(newStart_, newEnd_);
}

void SetLaunchWindowCommand::undo()
{
    doc_->setLaunchWindow(oldStart_, oldEnd_);
}

} // namespace loft::ui
