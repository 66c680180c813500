#include "editor/FinPointsEditor.h"

#include "editor/FinPlanformView.h"
#include "widgets/PointTable.h"
#include "widgets/UnitSystem.h"
#include "commands/SetFinPointsCommand.h"
#include "model/FinSet.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

namespace loft::ui {

FinPointsEditor::FinPointsEditor(DesignDocument* doc, ComponentPath path, QWidget* parent)
    : QWidget(parent), doc_(doc), path_(std::move(path))
{
    auto* l = new QVBoxLayout(this);
    l->setContentsMargins(0, 0, 0, 0);
    l->addWidget(new QLabel(tr("Fin points (from the root leading edge)"), this));
    view_ = new FinPlanformView(this);
    view_->setMinimumHeight(150);
    l->addWidget(view_);
    table_ = new QTableWidget(0, 2, this);
    table_->setObjectName(QStringLiteral("fin_points"));
    table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setMinimumHeight(140);
    l->addWidget(table_);
    const PointTableControls controls = addPointTableControls(l, this, tr("Insert a point half-way between the selected point and the next"),
                                                              tr("Remove the selected point"));
    add_ = controls.add;
    remove_ = controls.remove;
    error_ = controls.error;

    connect(table_, &QTableWidget::itemChanged, this, [this] {
        if (!filling_)
            applyTable();
    });
    connect(view_, &FinPlanformView::pointsEdited, this, [this](const Points& pts) { apply(pts); });
    connect(view_, &FinPlanformView::currentPointChanged, this, [this](int i) {
        if (i >= 0 && i < table_->rowCount())
            table_->setCurrentCell(i, table_->currentColumn() < 0 ? 0 : table_->currentColumn());
    });
    connect(table_, &QTableWidget::currentCellChanged, this, [this](int row) { view_->setCurrentPoint(row); });
    connect(add_, &QPushButton::clicked, this, &FinPointsEditor::addRow);
    connect(remove_, &QPushButton::clicked, this, &FinPointsEditor::removeRow);
    connect(doc_, &DesignDocument::changed, this, &FinPointsEditor::refresh);
    connect(&UnitSystem::instance(), &UnitSystem::changed, this, &FinPointsEditor::refresh);
    refresh();
}

QString FinPointsEditor::errorText() const
{
    return error_->text();
}

FinPointsEditor::Points FinPointsEditor::designPoints() const
{
    const auto* fins = dynamic_cast<const FreeformFinSet*>(doc_->component(path_));
    return fins ? fins->planformPoints() : Points{};
}

void FinPointsEditor::refresh()
{
    const DisplayUnit u = UnitSystem::instance().unit(Quantity::Length, LengthScale::Part);
    const Points pts = designPoints();
    filling_ = true;
    table_->setHorizontalHeaderLabels({tr("x (%1)").arg(u.symbol), tr("y (%1)").arg(u.symbol)});
    fillPointTable(table_, pts, [&u](int, double v) { return QString::number(u.toDisplay(v), 'f', u.decimals); });
    filling_ = false;
    view_->setPoints(pts);
    view_->setCurrentPoint(table_->currentRow());
    remove_->setEnabled(table_->rowCount() > 0);
}

void FinPointsEditor::showError(const QString& message)
{
    setPointTableError(error_, message);
}

void FinPointsEditor::apply(const Points& points)
{
    auto* cmd = new SetFinPointsCommand(doc_, path_, points);
    const QString refusal = cmd->error();
    if (!pushPointListCommand(doc_->undoStack(), cmd, refusal, points == designPoints(), error_))
        refresh();  // the design kept its points: show them again
}

void FinPointsEditor::applyTable()
{
    const DisplayUnit u = UnitSystem::instance().unit(Quantity::Length, LengthScale::Part);
    Points pts;
    for (int r = 0; r < table_->rowCount(); ++r) {
        double v[2] = {0, 0};
        for (int c = 0; c < 2; ++c) {
            const QTableWidgetItem* item = table_->item(r, c);
            const QString text = item ? item->text().trimmed() : QString();
            // The user's locale first ("12,5" in German), then the C form the table shows.
            bool ok = false;
            double shown = QLocale().toDouble(text, &ok);
            if (!ok)
                shown = text.toDouble(&ok);
            if (!ok || !std::isfinite(shown)) {
                showError(tr("Refused: %1 of point %2 is not a number").arg(c == 0 ? "x" : "y").arg(r + 1));
                refresh();
                return;
            }
            v[c] = u.fromDisplay(shown);
        }
        pts.emplace_back(v[0], v[1]);
    }
    apply(pts);
}

void FinPointsEditor::addRow()
{
    Points pts = designPoints();
    if (pts.size() < 2)
        return;
    // Between the selected point and the next; the last point (root TE) has no next, so the new
    // point goes before it.
    int r = table_->currentRow();
    if (r < 0 || r >= static_cast<int>(pts.size()) - 1)
        r = static_cast<int>(pts.size()) - 2;
    const auto& a = pts[static_cast<size_t>(r)];
    const auto& b = pts[static_cast<size_t>(r) + 1];
    pts.insert(pts.begin() + r + 1, {(a.first + b.first) / 2, (a.second + b.second) / 2});
    apply(pts);
    table_->setCurrentCell(r + 1, 0);
}

void FinPointsEditor::removeRow()
{
    Points pts = designPoints();
    const int r = table_->currentRow();
    if (r < 0 || r >= static_cast<int>(pts.size())) {
        showError(tr("Select the point to remove"));
        return;
    }
    pts.erase(pts.begin() + r);
    apply(pts);
}

} // namespace loft::ui
