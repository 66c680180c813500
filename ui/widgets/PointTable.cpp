#include "widgets/PointTable.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QObject>
#include <QTableWidget>
#include <QUndoStack>

namespace loft::ui {

void fillPointTable(QTableWidget* table, const PointList& points,
                    const std::function<QString(int column, double value)>& text)
{
    const int current = table->currentRow();
    table->setRowCount(static_cast<int>(points.size()));
    for (int r = 0; r < table->rowCount(); ++r) {
        const auto& p = points[static_cast<size_t>(r)];
        const double v[2] = {p.first, p.second};
        for (int c = 0; c < 2; ++c) {
            const QString t = text(c, v[c]);
            if (QTableWidgetItem* item = table->item(r, c)) {
                item->setText(t);
            } else {
                item = new QTableWidgetItem(t);
                item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
                table->setItem(r, c, item);
            }
        }
    }
    if (current >= 0 && current < table->rowCount())
        table->setCurrentCell(current, table->currentColumn() < 0 ? 0 : table->currentColumn());
}

PointTableControls addPointTableControls(QVBoxLayout* layout, QWidget* parent, const QString& addTip,
                                         const QString& removeTip)
{
    PointTableControls c;
    auto* buttons = new QHBoxLayout;
    c.add = new QPushButton(QObject::tr("Add row"), parent);
    c.remove = new QPushButton(QObject::tr("Remove row"), parent);
    c.add->setToolTip(addTip);
    c.remove->setToolTip(removeTip);
    buttons->addWidget(c.add);
    buttons->addWidget(c.remove);
    buttons->addStretch(1);
    layout->addLayout(buttons);
    c.error = new QLabel(parent);
    c.error->setStyleSheet(QStringLiteral("color: #c62828; font-size: small;"));
    c.error->setWordWrap(true);
    c.error->hide();
    layout->addWidget(c.error);
    return c;
}

void setPointTableError(QLabel* label, const QString& message)
{
    label->setText(message);
    label->setVisible(!message.isEmpty());
}

bool pushPointListCommand(QUndoStack* stack, QUndoCommand* command, const QString& refusal, bool unchanged,
                          QLabel* errorLabel)
{
    if (!refusal.isEmpty()) {
        setPointTableError(errorLabel, QObject::tr("Refused: %1").arg(refusal));
        delete command;
        return false;
    }
    setPointTableError(errorLabel, {});
    if (unchanged)
        delete command;
    else
        stack->push(command);
    return true;
}

} // namespace loft::ui
