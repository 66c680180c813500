#include "SetLaunchTimeCommand.h"

namespace loft::ui {

SetLaunchTimeCommand::SetLaunchTimeCommand(DesignDocument* doc, double unixTime_s, QUndoCommand* parent)
    : QUndoCommand(parent), doc_(doc), old_(doc->launchTime()), new_(unixTime_s)
{
    setText(QObject::tr("Set launch time"));
}

void SetLaunchTimeCommand::redo()
{
    doc_->setLaunchTime(new_);
}

void SetLaunchTimeCommand::undo()
{
    doc_->setLaunchTime(old_);
}

} // namespace loft::ui
