#include "SetTablePathCommand.h"

namespace loft::ui {

QString SetTablePathCommand::tableName(DesignDocument::TablePath which)
{
    switch (which) {
    case DesignDocument::AtmosphereTable: return QObject::tr("atmosphere table");
    case DesignDocument::DragTablePowerOff: return QObject::tr("power-off drag table");
    case DesignDocument::DragTablePowerOn: return QObject::tr("power-on drag table");
    case DesignDocument::WeatherFile: return QObject::tr("weather file");
    }
    return {};
}

SetTablePathCommand::SetTablePathCommand(DesignDocument* doc, DesignDocument::TablePath which,
                                         const QString& path, QUndoCommand* parent)
    : QUndoCommand(parent), doc_(doc), which_(which), old_(doc->tablePath(which)), new_(path.toStdString())
{
    setText(new_.empty() ? QObject::tr("Clear %1").arg(tableName(which)) : QObject::tr("Set %1").arg(tableName(which)));
}

void SetTablePathCommand::redo()
{
    doc_->setTablePath(which_, new_);
}

void SetTablePathCommand::undo()
{
    doc_->setTablePath(which_, old_);
}

} // namespace loft::ui
