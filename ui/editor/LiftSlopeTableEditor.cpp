#include "editor/LiftSlopeTableEditor.h"

#include "widgets/PointTable.h"
#include "widgets/QuantityField.h"
#include "commands/SetLiftSlopeTableCommand.h"
#include "model/FinSet.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

namespace loft::ui {

namespace {
// A thin flat plate's section slope, 2 pi per radian: what a new first row starts from.
constexpr double kFlatPlateSlope = 2 * M_PI;
} // namespace

LiftSlopeTableEditor::LiftSlopeTableEditor(DesignDocument* doc, ComponentPath path, QWidget* parent)
    : QWidget(parent), doc_(doc), path_(std::move(path))
{
    auto* l = new QVBoxLayout(this);
    l->setContentsMargins(0, 0, 0, 0);
    auto* title = new QLabel(tr("Lift-curve slope against Mach (replaces the number above when not empty; "
                                "linear between rows, held beyond the ends)"), this);
    title->setWordWrap(true);
    l->addWidget(title);
    table_ = new QTableWidget(0, 2, this);
    table_->setObjectName(QStringLiteral("lift_slope_table"));
    table_->setHorizontalHeaderLabels({tr("Mach"), tr("Slope (per rad)")});
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    table_->setMinimumHeight(90);
    l->addWidget(table_);
    const PointTableControls controls = addPointTableControls(l, this, tr("Add a row after the last, 0.5 Mach further, with the last row's slope"),
                                                              tr("Remove the selected row"));
    add_ = controls.add;
    remove_ = controls.remove;
    error_ = controls.error;

    connect(table_, &QTableWidget::itemChanged, this, [this] {
        if (!filling_)
            applyCells();
    });
    connect(add_, &QPushButton::clicked, this, &LiftSlopeTableEditor::addRow);
    connect(remove_, &QPushButton::clicked, this, &LiftSlopeTableEditor::removeRow);
    connect(doc_, &DesignDocument::changed, this, &LiftSlopeTableEditor::refresh);
    refresh();
}

QString LiftSlopeTableEditor::errorText() const
{
    return error_->text();
}

LiftSlopeTableEditor::Table LiftSlopeTableEditor::designTable() const
{
    const auto* fins = dynamic_cast<const FinSet*>(doc_->component(path_));
    return fins ? fins->liftSlopeTable() : Table{};
}

void LiftSlopeTableEditor::refresh()
{
    filling_ = true;
    fillPointTable(table_, designTable(), [](int, double v) { return QString::number(v, 'g', 6); });
    filling_ = false;
    remove_->setEnabled(table_->rowCount() > 0);
}

void LiftSlopeTableEditor::apply(const Table& table)
{
    auto* cmd = new SetLiftSlopeTableCommand(doc_, path_, table);
    const QString refusal = cmd->error();
    if (!pushPointListCommand(doc_->undoStack(), cmd, refusal, table == designTable(), error_))
        refresh();  // the design kept its table: show it again
}

void LiftSlopeTableEditor::applyCells()
{
    const DisplayUnit plain;  // both columns are plain numbers
    Table t;
    for (int r = 0; r < table_->rowCount(); ++r) {
        double v[2] = {0, 0};
        for (int c = 0; c < 2; ++c) {
            const QTableWidgetItem* item = table_->item(r, c);
            if (!item || !QuantityField::parse(item->text(), plain, false, &v[c]).isEmpty()) {
                setPointTableError(error_, tr("Refused: the %1 of row %2 is not a number")
                                               .arg(c == 0 ? tr("Mach") : tr("slope"))
                                               .arg(r + 1));
                refresh();
                return;
            }
        }
        t.emplace_back(v[0], v[1]);
    }
    apply(t);
}

void LiftSlopeTableEditor::addRow()
{
    Table t = designTable();
    if (t.empty()) {
        // The fins' own number (0 means the flat plate's 2 pi) at Mach 0.
        const auto* fins = dynamic_cast<const FinSet*>(doc_->component(path_));
        const double slope = fins && fins->liftSlope_perRad() > 0 ? fins->liftSlope_perRad() : kFlatPlateSlope;
        t.emplace_back(0.0, slope);
    } else {
        t.emplace_back(t.back().first + 0.5, t.back().second);
    }
    apply(t);
    table_->setCurrentCell(table_->rowCount() - 1, 0);
}

void LiftSlopeTableEditor::removeRow()
{
    Table t = designTable();
    const int r = table_->currentRow() >= 0 ? table_->currentRow() : static_cast<int>(t.size()) - 1;
    if (r < 0 || r >= static_cast<int>(t.size()))
        return;
    t.erase(t.begin() + r);
    apply(t);
}

} // namespace loft::ui
