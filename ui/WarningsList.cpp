#include "WarningsList.h"

#include "LiveFlight.h"

#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace loft::ui {

namespace {
WarningsList::Entry entryOf(const Warning& w)
{
    QString source = w.where.file.empty() ? QString() : QFileInfo(QString::fromStdString(w.where.file)).fileName();
    if (!source.isEmpty() && w.where.line > 0)
        source += QStringLiteral(":%1").arg(w.where.line);
    return {QString::fromStdString(w.where.field), source, QString::fromStdString(w.message)};
}
} // namespace

WarningsList::WarningsList(DesignDocument* doc, LiveFlight* live, QWidget* parent)
    : QWidget(parent), doc_(doc), live_(live)
{
    auto* l = new QVBoxLayout(this);
    l->setContentsMargins(0, 0, 0, 0);
    l->setSpacing(2);
    title_ = new QLabel(this);
    title_->setStyleSheet(QStringLiteral("color: #e65100; font-weight: bold;"));
    table_ = new QTreeWidget(this);
    table_->setColumnCount(3);
    table_->setHeaderLabels({tr("Part"), tr("Where"), tr("Warning")});
    table_->setRootIsDecorated(false);
    table_->setWordWrap(true);
    table_->setUniformRowHeights(false);
    table_->setSelectionMode(QAbstractItemView::NoSelection);
    table_->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    table_->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    table_->header()->setStretchLastSection(true);
    table_->setMaximumHeight(150);
    l->addWidget(title_);
    l->addWidget(table_);
    connect(doc, &DesignDocument::resetDone, this, &WarningsList::refresh);
    connect(live, &LiveFlight::updated, this, &WarningsList::refresh);
    refresh();
}

void WarningsList::refresh()
{
    entries_.clear();
    for (const Warning& w : doc_->fileWarnings())
        entries_.append(entryOf(w));
    if (live_->hasOutcome()) {
        const SimulationOutcome& o = live_->last();
        for (const Warning& w : o.located)
            entries_.append(entryOf(w));
        if (!o.ran)
            entries_.append({tr("flight"), QString(), tr("cannot be simulated: %1").arg(o.error)});
        else if (!o.result.ok())
            entries_.append({tr("flight"), QString(),
                             tr("fails: %1").arg(QString::fromStdString(o.result.failureMessage.empty()
                                                                           ? failureKey(o.result.failure)
                                                                           : o.result.failureMessage))});
    }
    table_->clear();
    for (const Entry& e : entries_) {
        auto* item = new QTreeWidgetItem(table_, {e.part, e.source, e.message});
        item->setToolTip(2, e.message);
    }
    title_->setText(tr("%n warning(s)", "", static_cast<int>(entries_.size())));
    setVisible(!entries_.isEmpty());
}

} // namespace loft::ui
