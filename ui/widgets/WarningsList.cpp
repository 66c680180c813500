#include "widgets/WarningsList.h"

#include "editor/LiveFlight.h"

#include <QFileInfo>
#include <QLabel>
#include <QScrollArea>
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
    text_ = new QLabel(this);
    text_->setWordWrap(true);
    text_->setTextFormat(Qt::RichText);
    text_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    text_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    auto* scroll = new QScrollArea(this);
    scroll->setWidget(text_);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setMaximumHeight(110);
    l->addWidget(title_);
    l->addWidget(scroll);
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
            entries_.append({tr("flight"), QString(), tr("cannot be simulated: %1").arg(o.error), true});
        else if (!o.result.ok())
            entries_.append({tr("flight"), QString(),
                             tr("fails: %1").arg(QString::fromStdString(o.result.failureMessage.empty()
                                                                           ? failureKey(o.result.failure)
                                                                           : o.result.failureMessage)),
                             true});
    }
    QStringList lines;
    for (const Entry& e : entries_) {
        QString where = e.part.toHtmlEscaped();
        if (!e.source.isEmpty())
            where += QStringLiteral(" <span style='color:#777'>(%1)</span>").arg(e.source.toHtmlEscaped());
        lines << QStringLiteral("<b>%1</b>: %2").arg(where, e.message.toHtmlEscaped());
    }
    text_->setText(lines.join(QStringLiteral("<br>")));
    title_->setText(tr("%n warning(s)", "", static_cast<int>(entries_.size())));
    setVisible(!entries_.isEmpty());
    emit refreshed();
}

} // namespace loft::ui
