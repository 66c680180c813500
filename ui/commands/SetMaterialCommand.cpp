#include "SetMaterialCommand.h"

namespace loft::ui {

SetMaterialCommand::SetMaterialCommand(DesignDocument* doc, const ComponentPath& path, int densityIndex,
                                       const std::string& name, double density, QUndoCommand* parent)
    : QUndoCommand(parent), doc_(doc), path_(path), index_(densityIndex), newName_(name), newDensity_(density)
{
    if (const Component* c = doc->component(path)) {
        oldName_ = c->materialName(densityIndex);
        oldDensity_ = c->prop(densityIndex);
        setText(QObject::tr("Set %1 material to %2")
                    .arg(QString::fromStdString(c->name()), QString::fromStdString(name)));
    }
}

void SetMaterialCommand::redo()
{
    doc_->setMaterial(path_, index_, newName_, newDensity_);
}

void SetMaterialCommand::undo()
{
    doc_->setMaterial(path_, index_, oldName_, oldDensity_);
}

} // namespace loft::ui
