#pragma once
// Replaces a fin set's lift-curve slope table (Mach, slope per radian; FinSet::setLiftSlopeTable)
// as one undo step labelled "Set lift-slope table of <name>"; an empty table returns the fins to
// their `lift_slope` number. A table core would refuse makes the command invalid (error() says
// why): it is marked obsolete and QUndoStack::push discards it, so nothing changes.
#include "../DesignDocument.h"

#include <QUndoCommand>

#include <utility>
#include <vector>

namespace loft::ui {

class SetLiftSlopeTableCommand : public QUndoCommand {
public:
    using Table = std::vector<std::pair<double, double>>;

    SetLiftSlopeTableCommand(DesignDocument* doc, ComponentPath path, Table table, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

    bool isValid() const { return error_.isEmpty(); }
    QString error() const { return error_; }
    // Why FinSet would refuse `table` (empty if it accepts it).
    static QString check(const Table& table);

private:
    DesignDocument* doc_;
    ComponentPath path_;
    Table old_, new_;
    QString error_;
};

} // namespace loft::ui
