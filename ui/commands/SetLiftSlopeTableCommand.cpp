#include "SetLiftSlopeTableCommand.h"

#include "model/FinSet.h"
#include "util/InputError.h"

namespace loft::ui {

QString SetLiftSlopeTableCommand::check(const Table& table)
{
    // Ask core on a scratch fin set rather than repeating its rules here.
    TrapezoidalFinSet probe;
    try {
        probe.setLiftSlopeTable(table);
    } catch (const InputError& e) {
        return QString::fromStdString(e.what());
    }
    return {};
}

SetLiftSlopeTableCommand::SetLiftSlopeTableCommand(DesignDocument* doc, ComponentPath path, Table table,
                                                   QUndoCommand* parent)
    : QUndoCommand(parent), doc_(doc), path_(std::move(path)), new_(std::move(table))
{
    const auto* fins = dynamic_cast<const FinSet*>(doc_->component(path_));
    if (!fins) {
        error_ = QObject::tr("no fin set at this place in the rocket");
    } else {
        old_ = fins->liftSlopeTable();
        error_ = check(new_);
    }
    setText(QObject::tr("Set lift-slope table of %1").arg(fins ? QString::fromStdString(fins->name()) : QString()));
    if (!error_.isEmpty())
        setObsolete(true);
}

void SetLiftSlopeTableCommand::redo()
{
    if (isValid())
        doc_->setLiftSlopeTable(path_, new_);
}

void SetLiftSlopeTableCommand::undo()
{
    if (isValid())
        doc_->setLiftSlopeTable(path_, old_);
}

} // namespace loft::ui
