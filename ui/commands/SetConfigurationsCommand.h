#pragma once
// One undoable edit of the design's named motor configurations (ui/ConfigurationState.h): add,
// rename, duplicate, remove one, switch a stage on or off in one, set a mount's motor, delay,
// plugging or ignition in one, or choose the configuration a simulation flies. The whole state
// before (captured when the command is made) and after.
#include "../ConfigurationState.h"
#include "../DesignDocument.h"

#include <QUndoCommand>

namespace loft::ui {

class SetConfigurationsCommand : public QUndoCommand {
public:
    SetConfigurationsCommand(DesignDocument* doc, ConfigurationState next, const QString& text,
                             QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    DesignDocument* doc_;
    ConfigurationState old_, new_;
};

// Pushes `edit` applied to a copy of the document's design as one undo step named `text`, when
// it returns true (and changes nothing otherwise). Returns what `edit` returned.
template <class Edit>
bool editConfigurations(DesignDocument* doc, const QString& text, Edit&& edit)
{
    Design copy(doc->design());
    if (!edit(copy))
        return false;
    doc->undoStack()->push(new SetConfigurationsCommand(doc, ConfigurationState::of(copy), text));
    return true;
}

} // namespace loft::ui
