#pragma once
// No lost work after a crash: while the open design has unsaved changes it is written, every
// interval (two minutes), to a recovery file through core's atomic writer (util/AtomicFile.h),
// so a crash or a kill loses at most that much work. The recovery file is removed when the
// design is saved, replaced by a clean one, or the window closes normally; one that is still
// there at the next start is left by a crash, and the app offers to restore it (offerRestore()).
//
// Where: $LOFT_RECOVERY_DIR if set, else the app's data folder (QStandardPaths::AppDataLocation)
// + "/recovery": design.loft (the design, .loft format) and design.path (the file it was
// edited from, empty for an untitled or imported design).
// Interval: $LOFT_AUTOSAVE_INTERVAL_MS if set to a positive number (tests), else 120000 ms.
// A failed write (disk full, no folder) is reported once on the status bar and retried at the
// next interval; it never interrupts editing.
#include "DesignDocument.h"

#include <QObject>
#include <QString>

#include <functional>

class QTimer;

namespace loft::ui {

class Autosave : public QObject {
    Q_OBJECT
public:
    static constexpr int kDefaultIntervalMs = 120000;

    Autosave(DesignDocument* doc, QObject* parent = nullptr);

    static QString recoveryDir();
    static QString recoveryFile();   // recoveryDir() + "/design.loft"
    int intervalMs() const;

    // Writes the recovery file now if there are unsaved changes (the timer calls this).
    void saveNow();
    // Removes the recovery file (after a save, a normal close, or a declined restore).
    void discard();

    // If a recovery file is left from a crash: asks `accept` (given the original file path, or
    // empty) whether to restore it; yes loads it into the document, marked as unsaved and
    // with its original path; no removes it. Returns true if a design was restored.
    bool offerRestore(const std::function<bool(const QString& original)>& accept);

signals:
    void saveFailed(const QString& message);

private:
    DesignDocument* doc_;
    QTimer* timer_;
    bool wrote_ = false;
};

} // namespace loft::ui
