#pragma once
// The data-table paths of a design (atmosphere sounding CSV, power-off and power-on C_D(Mach)
// CSVs for the drag-table model, the weather file): a line edit and a Browse... button each. A finished edit or a
// chosen file pushes one SetTablePathCommand (nothing if the path is unchanged); an empty field
// clears the table. Browsed files inside the design's folder are stored relative to it (the
// design then still finds them when the folder moves), others absolute. The fields follow the
// document (undo, redo, open).
//
// Under each field a status line says what the file holds (rows and range) or, in red, why it
// cannot be used (missing, or the reader's message with file, line and field; a weather file:
// the times and the latitude/longitude range it covers), and its first
// warning in orange. A path is stored even when the file is bad: the flight setup reports it
// again, and the user may be about to create the file. The file is read again only when its
// path, size or modification time changed.
#include "DesignDocument.h"

#include <QWidget>

#include <array>

class QLabel;
class QLineEdit;
class QPushButton;

namespace loft::ui {

class TablePathsEditor : public QWidget {
    Q_OBJECT
public:
    // `which` lists the tables shown, in order.
    TablePathsEditor(DesignDocument* doc, std::vector<DesignDocument::TablePath> which, QWidget* parent = nullptr);

    // The field of a table; nullptr if not shown.
    QLineEdit* edit(DesignDocument::TablePath which) const;
    QPushButton* browseButton(DesignDocument::TablePath which) const;

    // The path to store for a chosen file: relative to the design's folder when inside it.
    static QString pathToStore(const DesignDocument& doc, const QString& chosenFile);

    // The status line of a table (empty when its path is empty), and whether it reports an error.
    QString statusText(DesignDocument::TablePath which) const;
    bool statusIsError(DesignDocument::TablePath which) const;

private:
    void refresh();
    void push(DesignDocument::TablePath which, const QString& path);
    void browse(DesignDocument::TablePath which);
    void check(DesignDocument::TablePath which);

    // What the status line of a table was made from.
    struct Checked {
        QString path;  // resolved
        qint64 size = -1;
        qint64 modified = 0;
        bool error = false;
    };

    DesignDocument* doc_;
    std::array<QLineEdit*, 4> edits_{};
    std::array<QPushButton*, 4> browse_{};
    std::array<QLabel*, 4> status_{};
    std::array<Checked, 4> checked_{};
};

} // namespace loft::ui
