#include "widgets/WarningBanner.h"

#include <QLabel>
#include <QVBoxLayout>

namespace loft::ui {

WarningBanner::WarningBanner(DesignDocument* doc, LiveFlight* live, QWidget* parent) : QFrame(parent)
{
    setObjectName(QStringLiteral("warningBanner"));
    setFrameShape(QFrame::StyledPanel);
    setStyleSheet(QStringLiteral("#warningBanner { background: #fff3e0; border: 1px solid #e65100; border-radius: 3px; }"));
    auto* l = new QVBoxLayout(this);
    l->setContentsMargins(8, 4, 8, 4);
    l->setSpacing(2);
    headline_ = new QLabel(this);
    headline_->setWordWrap(true);
    headline_->setStyleSheet(QStringLiteral("color: #bf360c; font-weight: bold;"));
    list_ = new WarningsList(doc, live, this);
    l->addWidget(headline_);
    l->addWidget(list_);
    connect(list_, &WarningsList::refreshed, this, &WarningBanner::refresh);
    refresh();
}

void WarningBanner::refresh()
{
    // The parts simulated otherwise than designed, named in the headline; a flight that fails
    // (it tumbles, it cannot be set up) is simulated as designed and is said apart.
    QStringList affected;
    int asDesigned = 0;
    for (const WarningsList::Entry& e : list_->entries()) {
        if (e.outcome)
            continue;
        ++asDesigned;
        if (!e.part.isEmpty() && !affected.contains(e.part))
            affected << e.part;
    }
    const int n = static_cast<int>(list_->entries().size());
    if (asDesigned == 0)
        headline_->setText(tr("\u26a0 The flight does not complete (%n warning(s) below)", "", n));
    else if (affected.isEmpty())
        headline_->setText(tr("\u26a0 Not simulated as designed (%n warning(s) below)", "", n));
    else
        headline_->setText(tr("\u26a0 Not simulated as designed: %1 (%n warning(s) below)", "", n)
                               .arg(affected.join(QStringLiteral(", "))));
    setVisible(n > 0);
}

} // namespace loft::ui
