#pragma once
// Every warning about the current design, in sight on the Design and Flight pages: the warnings
// of reading its file (DesignDocument::fileWarnings(), until another design is opened) and those
// of setting up and flying its current state (LiveFlight: a motor wider or longer than its
// mount, a table column ignored, a failed flight), which go away with the edit that removes their
// cause. One line per warning, word-wrapped to the page's width: the part (or field) it concerns,
// where it comes from (file and line, when known) and the message. Hidden while there is nothing
// to say.
#include "DesignDocument.h"

#include <QWidget>

class QLabel;

namespace loft::ui {

class LiveFlight;

class WarningsList : public QWidget {
    Q_OBJECT
public:
    WarningsList(DesignDocument* doc, LiveFlight* live, QWidget* parent = nullptr);

    struct Entry {
        QString part;     // the part or field named by the warning; may be empty
        QString source;   // "rocket.ork:42", "rocket.ork" or "" (set in the UI)
        QString message;
        // The flight's own outcome (it fails or cannot be set up), not a part simulated otherwise
        // than designed: the banner's headline says so apart.
        bool outcome = false;
    };
    const QList<Entry>& entries() const { return entries_; }
    // The shown text (one paragraph per entry).
    QLabel* textLabel() const { return text_; }

signals:
    void refreshed();  // the entries were recomputed

private:
    void refresh();

    DesignDocument* doc_;
    LiveFlight* live_;
    QLabel* title_;
    QLabel* text_;
    QList<Entry> entries_;
};

} // namespace loft::ui
