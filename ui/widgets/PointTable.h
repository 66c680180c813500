#pragma once
// What the two-column point tables of the fin set editor share (the free-form outline,
// FinPointsEditor; the lift slope against Mach, LiftSlopeTableEditor): writing the points into
// the cells, the red refusal line under the table, and pushing a whole-list command that core may
// refuse.
#include <QString>

#include <functional>
#include <utility>
#include <vector>

class QLabel;
class QPushButton;
class QVBoxLayout;
class QTableWidget;
class QUndoCommand;
class QUndoStack;
class QWidget;

namespace loft::ui {

using PointList = std::vector<std::pair<double, double>>;

// Writes `points` into the table's two columns, `text(column, value)` formatting each cell.
// Existing items are updated in place (a refresh also runs from inside the itemChanged() of a
// cell edit, when that item must stay alive); the current row is kept while it exists.
void fillPointTable(QTableWidget* table, const PointList& points,
                    const std::function<QString(int column, double value)>& text);

// What goes under the table: "Add row" and "Remove row" (with these tooltips) and the refusal
// line (red, small, word-wrapped, hidden while empty: setPointTableError), added to `layout`.
struct PointTableControls {
    QPushButton* add;
    QPushButton* remove;
    QLabel* error;
};
PointTableControls addPointTableControls(QVBoxLayout* layout, QWidget* parent, const QString& addTip,
                                         const QString& removeTip);
void setPointTableError(QLabel* label, const QString& message);

// Pushes `command` onto `stack` unless `refusal` is not empty (then "Refused: ..." is shown and
// the command deleted) or the list is unchanged (deleted); clears the refusal line otherwise.
// Returns false when refused, so that the caller shows the design's list again.
bool pushPointListCommand(QUndoStack* stack, QUndoCommand* command, const QString& refusal, bool unchanged,
                          QLabel* errorLabel);

} // namespace loft::ui
