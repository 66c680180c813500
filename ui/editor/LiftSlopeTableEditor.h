#pragma once
// A fin set's section lift-curve slope against Mach (FinSet::liftSlopeTable, the .loft's
// <lift_slope_table>): a two-column table (Mach, slope per radian) with Add row / Remove row.
// When it has rows it replaces the fins' lift_slope number (the property editor then greys that
// field); removing every row returns to it.
//
// Every edit (a cell, Add, Remove) applies the whole table through one
// SetLiftSlopeTableCommand; a table core refuses (Mach not increasing from 0 or more, a slope
// outside (0, 20]) or a cell that is not a number is not pushed: the message appears in red
// under the table and the table shows the design's again. It follows the document (undo, redo).
#include "DesignDocument.h"

#include <QWidget>

class QLabel;
class QPushButton;
class QTableWidget;

namespace loft::ui {

class LiftSlopeTableEditor : public QWidget {
    Q_OBJECT
public:
    LiftSlopeTableEditor(DesignDocument* doc, ComponentPath path, QWidget* parent = nullptr);

    QTableWidget* table() const { return table_; }
    QPushButton* addButton() const { return add_; }
    QPushButton* removeButton() const { return remove_; }
    // The last refusal message (empty after a successful edit).
    QString errorText() const;

    // Re-reads the table from the design.
    void refresh();

private:
    using Table = std::vector<std::pair<double, double>>;
    void applyCells();
    void apply(const Table& table);
    void addRow();
    void removeRow();
    Table designTable() const;

    DesignDocument* doc_;
    ComponentPath path_;
    QTableWidget* table_;
    QPushButton* add_;
    QPushButton* remove_;
    QLabel* error_;
    bool filling_ = false;
};

} // namespace loft::ui
