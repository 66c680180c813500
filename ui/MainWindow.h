#pragma once
// The Loft main window: one document, four tabs (Design, Launch conditions, Flight, Monte Carlo),
// the menus and toolbar. File handling: New / Open / Open Recent / Save / Save As; the title
// shows the file name and "*" while there are unsaved changes; closing or replacing a modified
// design asks first. Motor files (.eng, .rse, .csv) dropped on the window open the import
// dialog; designs (.loft, .ork) dropped on it are opened. An imported .ork is titled and saved
// (Save As proposes) under its own name with .loft.
// Undo and Redo act on the design from anywhere in the window, also with a field focused (a
// field's own typing, not yet committed, is undone first); their toolbar buttons keep a fixed
// label and name the command in the tooltip.
#include "DesignDocument.h"

#include <QMainWindow>
#include <QMessageBox>

#include <functional>

class QTabWidget;
class QMenu;
class QAction;

namespace loft::ui {

class Autosave;
class ConditionsPanel;
class DesignEditorPage;
class FlightPage;
class SimulationsPage;
class MonteCarloPanel;
class RecentFiles;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    enum Tab { EditorTab = 0, ConditionsTab, FlightTab, SimulationsTab, MonteCarloTab };

    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    DesignDocument* document() const { return doc_; }
    DesignEditorPage* editorPage() const { return editor_; }
    ConditionsPanel* conditionsPanel() const { return conditions_; }
    FlightPage* flightPage() const { return flight_; }
    SimulationsPage* simulationsPage() const { return simulations_; }
    MonteCarloPanel* monteCarloPanel() const { return monteCarlo_; }
    QTabWidget* tabs() const { return tabs_; }
    void showTab(Tab t);

    // Opens a design (asks about unsaved changes first); returns false and reports on failure.
    bool openFile(const QString& path);
    bool save();
    bool saveAs(const QString& path = {});
    void newDesign();
    // Opens the thrust-curve import dialog (modal), preloaded with `path` if given.
    void importThrustCurve(const QString& path = {});
    // Reads a flight log (asks for it when `path` is empty) onto the Flight page; false and an
    // error reported when it cannot be read.
    bool importFlightLog(const QString& path = {});

    // What to do with unsaved changes; the default asks with a message box. Tests replace it.
    using UnsavedChangesHandler = std::function<QMessageBox::StandardButton()>;
    void setUnsavedChangesHandler(UnsavedChangesHandler h) { askToSave_ = std::move(h); }
    // Reports a problem: a message box, or stderr when the window is not shown (headless).
    void reportError(const QString& title, const QString& text);
    // True if it is fine to drop the current design (saved, discarded, or unmodified).
    bool maybeSave();
    // false: opening and saving leave File > Open Recent alone (screenshots, tests).
    void setRecordsRecentFiles(bool on) { recordRecent_ = on; }
    QAction* undoAction() const { return undo_; }
    QAction* redoAction() const { return redo_; }
    // At start: offers to restore the design a crash left unsaved (Autosave.h); true if restored.
    // The default asks with a message box; tests replace the question.
    bool offerRecovery();
    using RestoreHandler = std::function<bool(const QString& originalPath)>;
    void setRestoreHandler(RestoreHandler h) { askToRestore_ = std::move(h); }
    Autosave* autosave() const { return autosave_; }

protected:
    void closeEvent(QCloseEvent* e) override;
    void dragEnterEvent(QDragEnterEvent* e) override;
    void dropEvent(QDropEvent* e) override;
    bool eventFilter(QObject* o, QEvent* e) override;

private:
    void buildMenus();
    void updateTitle();
    void exportTimeSeries();
    void exportMonteCarloSamples();
    void exportReport(bool monteCarlo);
    void exportCurrentChart(const QString& format);
    void showPreferences();
    void addRecent(const QString& path);

    DesignDocument* doc_;
    QTabWidget* tabs_;
    DesignEditorPage* editor_;
    ConditionsPanel* conditions_;
    FlightPage* flight_;
    SimulationsPage* simulations_;
    MonteCarloPanel* monteCarlo_;
    RecentFiles* recent_;
    Autosave* autosave_;
    RestoreHandler askToRestore_;
    QMenu* recentMenu_ = nullptr;
    QAction* showSigmas_ = nullptr;
    QAction* undo_ = nullptr;
    QAction* redo_ = nullptr;
    bool recordRecent_ = true;
    UnsavedChangesHandler askToSave_;
};

} // namespace loft::ui
