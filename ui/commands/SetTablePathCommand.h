#pragma once
// Sets the path of one data table of the design (atmosphere sounding, power-off or power-on
// drag table, weather file; see DesignDocument::TablePath) as one undo step. Consecutive edits are separate
// steps: a path is typed or browsed once, not dragged.
#include "../DesignDocument.h"

#include <QUndoCommand>

namespace loft::ui {

class SetTablePathCommand : public QUndoCommand {
public:
    SetTablePathCommand(DesignDocument* doc, DesignDocument::TablePath which, const QString& path,
                        QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

    // "atmosphere table", "power-off drag table", "power-on drag table", "weather file".
    static QString tableName(DesignDocument::TablePath which);

private:
    DesignDocument* doc_;
    DesignDocument::TablePath which_;
    std::string old_, new_;
};

} // namespace loft::ui
