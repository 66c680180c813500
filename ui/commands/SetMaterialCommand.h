#pragma once
// Sets a material of a part: the name and value of one of its density properties together
// (model/Materials.h): the part's own "density", or a parachute's "line_density".
#include "../DesignDocument.h"

#include <QUndoCommand>

namespace loft::ui {

class SetMaterialCommand : public QUndoCommand {
public:
    SetMaterialCommand(DesignDocument* doc, const ComponentPath& path, int densityIndex, const std::string& name,
                       double density, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    DesignDocument* doc_;
    ComponentPath path_;
    int index_;
    std::string oldName_, newName_;
    double oldDensity_ = 0, newDensity_;
};

} // namespace loft::ui
