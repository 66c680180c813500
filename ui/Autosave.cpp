#include "Autosave.h"

#include "io/LoftFile.h"
#include "util/AtomicFile.h"
#include "util/InputError.h"

#include <QDir>
#include <QFile>
#include <QStandardPaths>
#include <QTimer>

namespace loft::ui {

namespace {
QString pathFile() { return Autosave::recoveryDir() + "/design.path"; }
} // namespace

Autosave::Autosave(DesignDocument* doc, QObject* parent) : QObject(parent), doc_(doc), timer_(new QTimer(this))
{
    timer_->setInterval(intervalMs());
    connect(timer_, &QTimer::timeout, this, &Autosave::saveNow);
    // The timer runs only while there are unsaved changes; becoming clean (saved, or replaced by
    // a design from a file) makes the recovery file stale.
    connect(doc_, &DesignDocument::modifiedChanged, this, [this](bool modified) {
        if (modified) {
            if (!timer_->isActive())
                timer_->start();
        } else {
            timer_->stop();
            discard();
        }
    });
}

QString Autosave::recoveryDir()
{
    const QString env = qEnvironmentVariable("LOFT_RECOVERY_DIR");
    if (!env.isEmpty())
        return env;
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/recovery";
}

QString Autosave::recoveryFile() { return recoveryDir() + "/design.loft"; }

int Autosave::intervalMs() const
{
    bool ok = false;
    const int ms = qEnvironmentVariableIntValue("LOFT_AUTOSAVE_INTERVAL_MS", &ok);
    return ok && ms > 0 ? ms : kDefaultIntervalMs;
}

void Autosave::saveNow()
{
    if (!doc_->isModified())
        return;
    try {
        QDir().mkpath(recoveryDir());
        // The original path first: a design file without its path is still recoverable, the
        // reverse is not.
        writeFileAtomically(pathFile().toStdString(), doc_->filePath().toStdString());
        writeFileAtomically(recoveryFile().toStdString(), serializeLoft(doc_->design()));
        wrote_ = true;
    } catch (const InputError& e) {
        emit saveFailed(QString::fromStdString(e.what()));
    }
}

void Autosave::discard()
{
    // Only this session's file: a file left by a crash waits for offerRestore().
    if (!wrote_)
        return;
    QFile::remove(recoveryFile());
    QFile::remove(pathFile());
    wrote_ = false;
}

bool Autosave::offerRestore(const std::function<bool(const QString& original)>& accept)
{
    if (!QFile::exists(recoveryFile()))
        return false;
    QFile pf(pathFile());
    const QString original = pf.open(QIODevice::ReadOnly) ? QString::fromUtf8(pf.readAll()) : QString();
    if (!accept(original)) {
        wrote_ = true;  // declined: the file is removed
        discard();
        return false;
    }
    try {
        Design d = readLoftFile(recoveryFile().toStdString());
        // Relative paths in the design (motor files, tables) are relative to where it came from.
        d.sourcePath = original.toStdString();
        wrote_ = false;  // keep the file while the document is reset (it becomes clean first)
        doc_->resetDesign(std::move(d), original);
        // Unsaved until the user saves it; the recovery file stays until then.
        doc_->undoStack()->resetClean();
        wrote_ = true;
        return true;
    } catch (const InputError& e) {
        emit saveFailed(QString::fromStdString(e.what()));
        wrote_ = true;
        discard();
        return false;
    }
}

} // namespace loft::ui
