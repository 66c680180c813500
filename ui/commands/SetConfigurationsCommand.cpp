#include "SetConfigurationsCommand.h"

namespace loft::ui {

SetConfigurationsCommand::SetConfigurationsCommand(DesignDocument* doc, ConfigurationState next,
                                                   const QString& text, QUndoCommand* parent)
    : QUndoCommand(text, parent), doc_(doc), old_(ConfigurationState::of(doc->design())), new_(std::move(next))
{
}

void SetConfigurationsCommand::redo()
{
    doc_->setConfigurationState(new_);
}

void SetConfigurationsCommand::undo()
{
    doc_->setConfigurationState(old_);
}

} // namespace loft::ui
