#include "conditions/TablePathsEditor.h"

#include "commands/SetTablePathCommand.h"
#include "aero/DragTable.h"
#include "atmosphere/SoundingTable.h"
#include "util/UtcTime.h"
#include "weather/WeatherProfile.h"

#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>

namespace loft::ui {

namespace {
QString label(DesignDocument::TablePath which)
{
    switch (which) {
    case DesignDocument::AtmosphereTable: return QObject::tr("Atmosphere table");
    case DesignDocument::DragTablePowerOff: return QObject::tr("Drag table (power off)");
    case DesignDocument::DragTablePowerOn: return QObject::tr("Drag table (power on)");
    case DesignDocument::WeatherFile: return QObject::tr("Weather file");
    }
    return {};
}

QString help(DesignDocument::TablePath which)
{
    switch (which) {
    case DesignDocument::AtmosphereTable:
        return QObject::tr("CSV sounding replacing the standard atmosphere; empty = standard atmosphere");
    case DesignDocument::DragTablePowerOff:
        return QObject::tr("C_D(Mach) CSV used by the drag-table drag model");
    case DesignDocument::DragTablePowerOn:
        return QObject::tr("C_D(Mach) CSV while the motor burns (optional; empty = the power-off table)");
    case DesignDocument::WeatherFile:
        return QObject::tr("The day's weather: ERA5/GFS NetCDF, Wyoming sounding or sounding CSV; it replaces "
                           "the atmosphere table, the site values and the wind");
    }
    return {};
}
// What a weather file covers: a model grid's times and latitude/longitude range, or a
// sounding's levels.
QString weatherFileSummary(const std::string& path, Warnings* warnings)
{
    if (detectWeatherSource(path) != WeatherSourceKind::ModelGrid) {
        const SoundingData d = readWeatherProfile(path, NAN, NAN, NAN, warnings).levels;
        return QObject::tr("Sounding, %1 levels, %2 to %3 m above sea level")
            .arg(d.altitude_m.size())
            .arg(d.altitude_m.front(), 0, 'f', 0)
            .arg(d.altitude_m.back(), 0, 'f', 0);
    }
    const WeatherCoverage c = WeatherFile::open(path).coverage();
    return QObject::tr("%1 times, %2 to %3; latitude %4 to %5, longitude %6 to %7")
        .arg(c.times_s.size())
        .arg(QString::fromStdString(formatUtcTime(c.times_s.front())),
             QString::fromStdString(formatUtcTime(c.times_s.back())))
        .arg(c.latitudeMin_deg)
        .arg(c.latitudeMax_deg)
        .arg(c.longitudeMin_deg)
        .arg(c.longitudeMax_deg);
}
} // namespace

TablePathsEditor::TablePathsEditor(DesignDocument* doc, std::vector<DesignDocument::TablePath> which, QWidget* parent)
    : QWidget(parent), doc_(doc)
{
    auto* grid = new QGridLayout(this);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->setColumnStretch(1, 1);
    int row = 0;
    for (const DesignDocument::TablePath w : which) {
        auto* l = new QLabel(label(w), this);
        l->setToolTip(help(w));
        grid->addWidget(l, row, 0);
        auto* e = new QLineEdit(this);
        e->setToolTip(help(w));
        e->setPlaceholderText(tr("none"));
        e->setClearButtonEnabled(true);
        grid->addWidget(e, row, 1);
        auto* b = new QPushButton(tr("Browse\u2026"), this);
        grid->addWidget(b, row, 2);
        auto* st = new QLabel(this);
        st->setObjectName(QStringLiteral("table_status"));
        st->setWordWrap(true);
        st->setTextInteractionFlags(Qt::TextSelectableByMouse);
        st->hide();
        grid->addWidget(st, row + 1, 1, 1, 2);
        edits_[static_cast<size_t>(w)] = e;
        browse_[static_cast<size_t>(w)] = b;
        status_[static_cast<size_t>(w)] = st;
        connect(e, &QLineEdit::editingFinished, this, [this, w, e] { push(w, e->text().trimmed()); });
        connect(b, &QPushButton::clicked, this, [this, w] { browse(w); });
        row += 2;
    }
    connect(doc_, &DesignDocument::changed, this, &TablePathsEditor::refresh);
    refresh();
}

QLineEdit* TablePathsEditor::edit(DesignDocument::TablePath which) const
{
    return edits_[static_cast<size_t>(which)];
}

QPushButton* TablePathsEditor::browseButton(DesignDocument::TablePath which) const
{
    return browse_[static_cast<size_t>(which)];
}

void TablePathsEditor::refresh()
{
    for (size_t i = 0; i < edits_.size(); ++i) {
        const auto which = static_cast<DesignDocument::TablePath>(i);
        if (QLineEdit* e = edits_[i]; e && !e->hasFocus())
            e->setText(QString::fromStdString(doc_->tablePath(which)));
        if (status_[i])
            check(which);
    }
}

QString TablePathsEditor::statusText(DesignDocument::TablePath which) const
{
    const QLabel* l = status_[static_cast<size_t>(which)];
    return l && !l->isHidden() ? l->text() : QString();
}

bool TablePathsEditor::statusIsError(DesignDocument::TablePath which) const
{
    return checked_[static_cast<size_t>(which)].error && !statusText(which).isEmpty();
}

void TablePathsEditor::check(DesignDocument::TablePath which)
{
    QLabel* label = status_[static_cast<size_t>(which)];
    Checked& last = checked_[static_cast<size_t>(which)];
    const std::string stored = doc_->tablePath(which);
    if (stored.empty()) {
        last = Checked{};
        label->hide();
        return;
    }
    const QString path = QString::fromStdString(doc_->design().resolvePath(stored));
    const QFileInfo info(path);
    Checked now{path, info.exists() ? info.size() : -1,
                info.exists() ? info.lastModified().toMSecsSinceEpoch() : 0, false};
    if (now.path == last.path && now.size == last.size && now.modified == last.modified && !label->isHidden())
        return;

    QString text;
    Warnings warnings;
    if (!info.isFile()) {
        now.error = true;
        text = (info.exists() ? tr("%1: not a file") : tr("%1: no such file")).arg(QDir::toNativeSeparators(path));
    } else {
        try {
            if (which == DesignDocument::WeatherFile) {
                text = weatherFileSummary(path.toStdString(), &warnings);
            } else if (which == DesignDocument::AtmosphereTable) {
                // What the flight reads (it needs temperature and pressure, two levels or more).
                const SoundingTable table = SoundingTable::fromCsv(path.toStdString(), &warnings);
                const std::vector<double>& z = table.altitude_m();
                const auto n = static_cast<qulonglong>(z.size());
                text = tr("%1 %2, %3 to %4 m above sea level")
                           .arg(n)
                           .arg(n == 1 ? tr("level") : tr("levels"))
                           .arg(z.front(), 0, 'f', 0)
                           .arg(z.back(), 0, 'f', 0);
            } else {
                const DragTable t = DragTable::fromCsv(path.toStdString(), &warnings);
                const auto n = static_cast<qulonglong>(t.mach().size());
                text = tr("%1 %2, Mach %3 to %4")
                           .arg(n)
                           .arg(n == 1 ? tr("row") : tr("rows"))
                           .arg(t.minMach(), 0, 'f', 2)
                           .arg(t.maxMach(), 0, 'f', 2);
            }
        } catch (const std::exception& e) {
            now.error = true;
            text = QString::fromStdString(e.what());
        }
    }
    if (!now.error && !warnings.empty())
        text += QStringLiteral("<br><span style=\"color:#e65100\">%1</span>")
                    .arg(QString::fromStdString(warnings.front().text()).toHtmlEscaped());
    label->setTextFormat(now.error ? Qt::PlainText : Qt::RichText);
    label->setStyleSheet(now.error ? QStringLiteral("color: #c62828; font-size: small;")
                                   : QStringLiteral("color: #555; font-size: small;"));
    label->setText(text);
    label->show();
    last = now;
}

void TablePathsEditor::push(DesignDocument::TablePath which, const QString& path)
{
    if (path.toStdString() == doc_->tablePath(which))
        return;
    doc_->undoStack()->push(new SetTablePathCommand(doc_, which, path));
}

QString TablePathsEditor::pathToStore(const DesignDocument& doc, const QString& chosenFile)
{
    const QString abs = QFileInfo(chosenFile).absoluteFilePath();
    if (doc.filePath().isEmpty())
        return abs;
    const QDir folder = QFileInfo(doc.filePath()).absoluteDir();
    const QString rel = folder.relativeFilePath(abs);
    return rel.startsWith(QLatin1String("..")) || QDir::isAbsolutePath(rel) ? abs : rel;
}

void TablePathsEditor::browse(DesignDocument::TablePath which)
{
    const std::string current = doc_->tablePath(which);
    QString start = current.empty() ? QString() : QString::fromStdString(doc_->design().resolvePath(current));
    if (start.isEmpty() && !doc_->filePath().isEmpty())
        start = QFileInfo(doc_->filePath()).absolutePath();
    const QString file = QFileDialog::getOpenFileName(this, tr("Choose the %1").arg(SetTablePathCommand::tableName(which)),
                                                      start, which == DesignDocument::WeatherFile
                                                                 ? tr("Weather files (*.nc *.txt *.csv);;All files (*)")
                                                                 : tr("CSV tables (*.csv);;All files (*)"));
    if (!file.isEmpty())
        push(which, pathToStore(*doc_, file));
}

} // namespace loft::ui
