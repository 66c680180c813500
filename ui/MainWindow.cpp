#include "MainWindow.h"
#include "Autosave.h"

#include "AboutDialog.h"
#include "charts/ChartExport.h"
#include "editor/ComponentActions.h"
#include "conditions/ConditionsPanel.h"
#include "editor/DesignEditorPage.h"
#include "flight/FlightCharts.h"
#include "flight/FlightPage.h"
#include "flight/SimulationsPage.h"
#include "montecarlo/MonteCarloPanel.h"
#include "motors/MotorBrowser.h"
#include "motors/MotorConfigurationsDialog.h"
#include "motors/MotorImportDialog.h"
#include "PreferencesDialog.h"
#include "editor/PropertyEditor.h"
#include "RecentFiles.h"
#include "ReportExport.h"
#include "editor/RocketProfileView.h"
#include "editor/StabilityPanel.h"
#include "editor/LiveFlight.h"
#include "commands/SetMotorCommand.h"
#include "files/FileKind.h"
#include "report/TimeSeriesCsv.h"
#include "montecarlo/MonteCarlo.h"
#include "report/SamplesCsv.h"
#include "util/InputError.h"

#include <QApplication>
#include <QChartView>
#include <QCloseEvent>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QImage>
#include <QKeyEvent>
#include <QLineEdit>
#include <QMenuBar>
#include <QMimeData>
#include <QScreen>
#include <QPainter>
#include <QSettings>
#include <QStatusBar>
#include <QSvgGenerator>
#include <QTabWidget>
#include <QToolBar>

#include <iostream>

// Resources of a static library must be registered by name, outside any namespace.
static void initLoftUiResources()
{
    Q_INIT_RESOURCE(loft_ui);
}

namespace loft::ui {

namespace {
bool isMotorFile(const QString& p)
{
    const QString s = QFileInfo(p).suffix().toLower();
    return s == "eng" || s == "rse" || s == "csv" || s == "txt";
}
bool isDesignFile(const QString& p)
{
    const QString s = QFileInfo(p).suffix().toLower();
    return s == "loft" || s == "ork";
}
const char* kDesignFilter = QT_TRANSLATE_NOOP("MainWindow", "Rocket designs (*.loft *.ork);;Loft designs (*.loft);;OpenRocket designs (*.ork)");
} // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), doc_(new DesignDocument(this)), recent_(new RecentFiles(this)),
      autosave_(new Autosave(doc_, this))
{
    initLoftUiResources();
    setAcceptDrops(true);
    setWindowIcon(QIcon(QStringLiteral(":/loft/org.loft.Loft.svg")));
    tabs_ = new QTabWidget(this);
    editor_ = new DesignEditorPage(doc_, this);
    conditions_ = new ConditionsPanel(doc_, this);
    flight_ = new FlightPage(doc_, this);
    monteCarlo_ = new MonteCarloPanel(doc_, this);
    simulations_ = new SimulationsPage(doc_, this);
    tabs_->addTab(editor_, tr("&Design"));
    tabs_->addTab(conditions_, tr("&Launch conditions"));
    tabs_->addTab(flight_, tr("&Flight"));
    tabs_->addTab(simulations_, tr("S&imulations"));
    tabs_->addTab(monteCarlo_, tr("&Monte Carlo"));
    setCentralWidget(tabs_);
    flight_->setLiveFlight(editor_->liveFlight());
    buildMenus();
    // Sees the shortcut requests of every widget, to give Undo/Redo to the document (below).
    qApp->installEventFilter(this);
    statusBar()->showMessage(tr("Ready"), 2000);

    connect(doc_, &DesignDocument::modifiedChanged, this, &MainWindow::updateTitle);
    connect(doc_, &DesignDocument::filePathChanged, this, &MainWindow::updateTitle);
    connect(recent_, &RecentFiles::openRequested, this, &MainWindow::openFile);
    connect(autosave_, &Autosave::saveFailed, this,
            [this](const QString& why) { statusBar()->showMessage(tr("Autosave failed: %1").arg(why), 8000); });
    connect(flight_->runner(), &SimulationRunner::finished, this, [this] {
        const SimulationOutcome& o = flight_->runner()->last();
        statusBar()->showMessage(o.ran ? tr("Simulation finished in %1 ms").arg(o.elapsed_s * 1000, 0, 'f', 0)
                                       : tr("Simulation could not run"), 5000);
    });
    connect(monteCarlo_->runner(), &MonteCarloRunner::finished, this, [this] {
        const MonteCarloOutcome& o = monteCarlo_->runner()->last();
        statusBar()->showMessage(o.ran ? tr("Monte Carlo: %1 runs in %2 s%3")
                                             .arg(o.result.runs.size())
                                             .arg(o.result.elapsed_s, 0, 'f', 1)
                                             .arg(o.result.cancelled ? tr(" (cancelled)") : QString())
                                       : tr("Monte Carlo could not run"), 5000);
    });
    // No bigger than the screen: on a 1024 x 700 display the window opens fitting it.
    QSize size(1400, 900);
    if (const QScreen* sc = screen())
        size = size.boundedTo(sc->availableGeometry().size());
    resize(size);
    updateTitle();
}

// The document (a child) is deleted by ~QWidget, after this class's part of the object is gone;
// its undo stack's last signals (indexChanged while it clears) must not reach this window's
// slots then (UBSan: member access on a destroyed MainWindow, packaging/sanitize.sh).
MainWindow::~MainWindow()
{
    doc_->undoStack()->disconnect(this);
    doc_->disconnect(this);
}

void MainWindow::showTab(Tab t)
{
    tabs_->setCurrentIndex(t);
}

void MainWindow::buildMenus()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* newAct = file->addAction(tr("&New"), this, &MainWindow::newDesign);
    newAct->setShortcut(QKeySequence::New);
    QAction* openAct = file->addAction(tr("&Open\u2026"), this, [this] {
        const QString p = QFileDialog::getOpenFileName(this, tr("Open design"), QString(), tr(kDesignFilter));
        if (!p.isEmpty())
            openFile(p);
    });
    openAct->setShortcut(QKeySequence::Open);
    recentMenu_ = file->addMenu(tr("Open &Recent"));
    connect(recentMenu_, &QMenu::aboutToShow, this, [this] { recent_->populate(recentMenu_); });
    file->addAction(tr("&Save"), this, &MainWindow::save)->setShortcut(QKeySequence::Save);
    file->addAction(tr("Save &As\u2026"), this, [this] { saveAs(); })->setShortcut(QKeySequence::SaveAs);
    file->addSeparator();
    file->addAction(tr("&Import thrust curve\u2026"), this, [this] { importThrustCurve(); })
        ->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_I));
    file->addAction(tr("Import flight &log\u2026"), this, [this] { importFlightLog(); });
    QMenu* exp = file->addMenu(tr("&Export"));
    exp->addAction(tr("Flight &time series (CSV)\u2026"), this, &MainWindow::exportTimeSeries);
    exp->addAction(tr("&Monte Carlo samples (CSV)\u2026"), this, &MainWindow::exportMonteCarloSamples);
    exp->addAction(tr("&Flight report (XML)\u2026"), this, [this] { exportReport(false); });
    exp->addAction(tr("M&onte Carlo report (XML)\u2026"), this, [this] { exportReport(true); });
    exp->addSeparator();
    exp->addAction(tr("Current chart as &PNG\u2026"), this, [this] { exportCurrentChart("png"); });
    exp->addAction(tr("Current chart as &SVG\u2026"), this, [this] { exportCurrentChart("svg"); });
    file->addSeparator();
    file->addAction(tr("&Quit"), this, &QWidget::close)->setShortcut(QKeySequence::Quit);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    // Fixed labels (QUndoStack's own actions rename themselves "Undo Set span of Fins" at every
    // edit, which made the toolbar jump); the command is named in the tooltip.
    QUndoStack* stack = doc_->undoStack();
    QAction* undo = undo_ = new QAction(QIcon::fromTheme("edit-undo"), tr("&Undo"), this);
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = redo_ = new QAction(QIcon::fromTheme("edit-redo"), tr("&Redo"), this);
    redo->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
    connect(undo, &QAction::triggered, stack, &QUndoStack::undo);
    connect(redo, &QAction::triggered, stack, &QUndoStack::redo);
    auto syncUndo = [this, stack] {
        undo_->setEnabled(stack->canUndo());
        redo_->setEnabled(stack->canRedo());
        undo_->setToolTip(stack->canUndo() ? tr("Undo %1").arg(stack->undoText()) : tr("Nothing to undo"));
        redo_->setToolTip(stack->canRedo() ? tr("Redo %1").arg(stack->redoText()) : tr("Nothing to redo"));
    };
    connect(stack, &QUndoStack::indexChanged, this, syncUndo);
    connect(stack, &QUndoStack::canUndoChanged, this, syncUndo);
    connect(stack, &QUndoStack::canRedoChanged, this, syncUndo);
    syncUndo();
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    ComponentActions* actions = editor_->actions();
    actions->populateAddMenu(edit->addMenu(tr("&Add component")));
    actions->populateEditMenu(edit);
    edit->addSeparator();
    edit->addAction(tr("&Preferences\u2026"), this, &MainWindow::showPreferences);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    showSigmas_ = view->addAction(tr("Show Monte Carlo &sigmas"));
    showSigmas_->setCheckable(true);
    connect(showSigmas_, &QAction::toggled, this, [this](bool on) {
        editor_->propertyEditor()->setShowSigma(on);
        conditions_->conditionsEditor()->setShowSigma(on);
    });

    QMenu* motor = menuBar()->addMenu(tr("M&otor"));
    motor->addAction(tr("Choose from &library\u2026"), this, [this] {
        MotorBrowser b(doc_, nullptr, this);
        b.exec();
    })->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_M));
    motor->addAction(tr("&Import thrust curve\u2026"), this, [this] { importThrustCurve(); });
    motor->addAction(tr("&Remove motor"), this, [this] {
        if (!doc_->design().motorRef.empty())
            doc_->undoStack()->push(new SetMotorCommand(doc_, std::string()));
    });
    motor->addSeparator();
    motor->addAction(tr("Motor &configurations\u2026"), this,
                     [this] { MotorConfigurationsDialog::showFor(doc_, this); });

    QMenu* sim = menuBar()->addMenu(tr("&Simulation"));
    sim->addAction(tr("&Run flight"), this, [this] {
        showTab(FlightTab);
        flight_->run();
    })->setShortcuts({QKeySequence(Qt::Key_F5), QKeySequence(Qt::CTRL | Qt::Key_R)});
    sim->addAction(tr("&Cancel flight"), this, [this] { flight_->cancel(); });
    sim->addSeparator();
    sim->addAction(tr("Run &Monte Carlo"), this, [this] {
        showTab(MonteCarloTab);
        monteCarlo_->run();
    })->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_F5));
    sim->addAction(tr("Cancel Monte &Carlo"), this, [this] { monteCarlo_->cancel(); });

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About Loft"), this, [this] { showAboutDialog(this); });

    QToolBar* bar = addToolBar(tr("Components"));
    bar->setObjectName("components");
    bar->setToolButtonStyle(Qt::ToolButtonTextUnderIcon);
    bar->setIconSize(QSize(24, 24));
    bar->addAction(undo);
    bar->addAction(redo);
    bar->addSeparator();
    actions->populateToolBar(bar);
}

void MainWindow::updateTitle()
{
    const QString from = doc_->importedFrom();
    setWindowTitle(from.isEmpty() ? tr("%1[*] \u2014 Loft").arg(doc_->displayName())
                                  : tr("%1[*] (imported from %2) \u2014 Loft")
                                        .arg(doc_->displayName(), QFileInfo(from).fileName()));
    setWindowModified(doc_->isModified());
}

void MainWindow::addRecent(const QString& path)
{
    if (recordRecent_)
        recent_->add(path);
}

bool MainWindow::eventFilter(QObject* o, QEvent* e)
{
    // A focused line edit claims Ctrl+Z/Ctrl+Y for its own text history, so the window's Undo
    // never fired while typing in a form. It keeps them only while it holds typing of its own
    // to undo (an uncommitted edit); otherwise the shortcut goes to the document's Undo/Redo.
    if (e->type() == QEvent::ShortcutOverride) {
        auto* k = static_cast<QKeyEvent*>(e);
        const bool isUndo = k->matches(QKeySequence::Undo);
        const bool isRedo = k->matches(QKeySequence::Redo) || k->keyCombination() == QKeyCombination(Qt::ControlModifier, Qt::Key_Y)
                            || k->keyCombination() == QKeyCombination(Qt::ControlModifier | Qt::ShiftModifier, Qt::Key_Z);
        auto* w = qobject_cast<QWidget*>(o);
        if ((isUndo || isRedo) && w && w->window() == this) {
            QLineEdit* edit = qobject_cast<QLineEdit*>(w);
            if (!edit)
                edit = w->findChild<QLineEdit*>(QString(), Qt::FindDirectChildrenOnly);
            const bool ownTyping = edit && edit->isModified()
                                   && (isUndo ? edit->isUndoAvailable() : edit->isRedoAvailable());
            if (!ownTyping) {
                e->ignore();
                return true;
            }
        }
    }
    return QMainWindow::eventFilter(o, e);
}

void MainWindow::reportError(const QString& title, const QString& text)
{
    if (isVisible() && QGuiApplication::platformName() != QLatin1String("offscreen"))
        QMessageBox::warning(this, title, text);
    else
        std::cerr << title.toStdString() << ": " << text.toStdString() << "\n";
    statusBar()->showMessage(text, 8000);
}

bool MainWindow::maybeSave()
{
    if (!doc_->isModified())
        return true;
    const QMessageBox::StandardButton b =
        askToSave_ ? askToSave_()
                   : QMessageBox::warning(this, tr("Unsaved changes"),
                                          tr("%1 has unsaved changes. Save them?").arg(doc_->displayName()),
                                          QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (b == QMessageBox::Save)
        return save();
    return b == QMessageBox::Discard;
}

bool MainWindow::offerRecovery()
{
    return autosave_->offerRestore([this](const QString& original) {
        if (askToRestore_)
            return askToRestore_(original);
        const QString what = original.isEmpty() ? tr("an untitled design") : QFileInfo(original).fileName();
        return QMessageBox::question(this, tr("Restore unsaved changes"),
                                     tr("Loft did not close normally. Restore the unsaved changes to %1?").arg(what),
                                     QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes)
               == QMessageBox::Yes;
    });
}

void MainWindow::newDesign()
{
    if (!maybeSave())
        return;
    doc_->resetDesign(Design(), QString());
}

bool MainWindow::openFile(const QString& path)
{
    // A motor file, recognised by its content whatever its name, goes to the thrust-curve import.
    const FileKind kind = detectFileKind(path.toStdString());
    if (isMotorKind(kind)) {
        statusBar()->showMessage(tr("%1 is %2, not a design: import its thrust curve")
                                     .arg(QFileInfo(path).fileName(), QString::fromStdString(describeFileKind(kind))),
                                 8000);
        importThrustCurve(path);
        return false;
    }
    if (!maybeSave())
        return false;
    try {
        QStringList warnings;
        doc_->open(path, &warnings);
        addRecent(path);
        // Every warning stays listed on the Design and Flight pages (WarningsList).
        if (!warnings.isEmpty())
            statusBar()->showMessage(tr("Opened %1 with %2 warnings (listed on the Design page)")
                                         .arg(QFileInfo(path).fileName()).arg(warnings.size()), 10000);
        else
            statusBar()->showMessage(tr("Opened %1").arg(QFileInfo(path).fileName()), 4000);
        if (!doc_->motorError().isEmpty())
            reportError(tr("Motor not found"), doc_->motorError());
        return true;
    } catch (const InputError& e) {
        reportError(tr("Could not open the design"), QString::fromStdString(e.what()));
        return false;
    }
}

bool MainWindow::save()
{
    if (doc_->filePath().isEmpty())
        return saveAs();
    try {
        doc_->save(doc_->filePath());
        addRecent(doc_->filePath());
        statusBar()->showMessage(tr("Saved %1").arg(doc_->displayName()), 3000);
        return true;
    } catch (const InputError& e) {
        reportError(tr("Could not save"), QString::fromStdString(e.what()));
        return false;
    }
}

bool MainWindow::saveAs(const QString& given)
{
    QString path = given;
    if (path.isEmpty())
        path = QFileDialog::getSaveFileName(this, tr("Save design"), doc_->suggestedPath(), tr("Loft designs (*.loft)"));
    if (path.isEmpty())
        return false;
    if (!path.endsWith(".loft", Qt::CaseInsensitive))
        path += ".loft";
    try {
        doc_->save(path);
        addRecent(path);
        return true;
    } catch (const InputError& e) {
        reportError(tr("Could not save"), QString::fromStdString(e.what()));
        return false;
    }
}

void MainWindow::importThrustCurve(const QString& path)
{
    MotorImportDialog dialog(doc_, this);
    if (!path.isEmpty())
        dialog.loadFile(path);
    dialog.exec();
}

bool MainWindow::importFlightLog(const QString& path)
{
    const QString p = path.isEmpty() ? QFileDialog::getOpenFileName(this, tr("Import flight log"), QString(),
                                                                    tr("Flight logs (*.csv *.txt);;All files (*)"))
                                     : path;
    if (p.isEmpty())
        return false;
    try {
        flight_->importFlightLog(p.toStdString());
    } catch (const InputError& e) {
        reportError(tr("Import flight log"), QString::fromStdString(e.what()));
        return false;
    }
    showTab(FlightTab);
    return true;
}

void MainWindow::closeEvent(QCloseEvent* e)
{
    if (!maybeSave()) {
        e->ignore();
        return;
    }
    flight_->cancel();
    monteCarlo_->cancel();
    autosave_->discard();  // a normal close: nothing to recover
    e->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e)
{
    if (!e->mimeData()->hasUrls())
        return;
    for (const QUrl& u : e->mimeData()->urls())
        if (u.isLocalFile() && (isMotorFile(u.toLocalFile()) || isDesignFile(u.toLocalFile()))) {
            e->acceptProposedAction();
            return;
        }
}

void MainWindow::dropEvent(QDropEvent* e)
{
    for (const QUrl& u : e->mimeData()->urls()) {
        const QString p = u.toLocalFile();
        if (isDesignFile(p)) {
            e->acceptProposedAction();
            // Leave the drop handler before a dialog may open.
            QMetaObject::invokeMethod(this, [this, p] { openFile(p); }, Qt::QueuedConnection);
            return;
        }
        if (isMotorFile(p)) {
            e->acceptProposedAction();
            QMetaObject::invokeMethod(this, [this, p] { importThrustCurve(p); }, Qt::QueuedConnection);
            return;
        }
    }
}

void MainWindow::exportTimeSeries()
{
    if (!flight_->runner()->hasResult()) {
        reportError(tr("Nothing to export"), tr("Run a simulation first."));
        return;
    }
    const QString p = QFileDialog::getSaveFileName(this, tr("Export time series"), QString(), tr("CSV files (*.csv)"));
    if (p.isEmpty())
        return;
    try {
        writeTimeSeriesCsvFile(flight_->runner()->last().result, p.toStdString());
    } catch (const InputError& e) {
        reportError(tr("Could not export"), QString::fromStdString(e.what()));
    }
}

void MainWindow::exportMonteCarloSamples()
{
    const MonteCarloResult* r = monteCarlo_->result();
    if (!r) {
        reportError(tr("Nothing to export"), tr("Run a Monte Carlo analysis first."));
        return;
    }
    const QString p = QFileDialog::getSaveFileName(this, tr("Export Monte Carlo samples"), QString(), tr("CSV files (*.csv)"));
    if (p.isEmpty())
        return;
    try {
        writeSamplesCsvFile(*r, p.toStdString());
    } catch (const InputError& e) {
        reportError(tr("Could not export"), QString::fromStdString(e.what()));
    }
}

void MainWindow::exportReport(bool monteCarlo)
{
    const QString p = QFileDialog::getSaveFileName(this, tr("Export report"), QString(), tr("XML files (*.xml)"));
    if (p.isEmpty())
        return;
    QString error;
    const bool ok = monteCarlo ? exportMonteCarloReport(monteCarlo_->runner()->last(), p, &error)
                               : exportFlightReport(flight_->runner()->last(), p, &error);
    if (!ok)
        reportError(tr("Could not export"), error);
}

void MainWindow::exportCurrentChart(const QString& format)
{
    QChartView* view = nullptr;
    if (tabs_->currentIndex() == FlightTab)
        view = flight_->charts()->currentView();
    else if (tabs_->currentIndex() == MonteCarloTab)
        view = monteCarlo_->currentChartView();
    const QString filter = format == "svg" ? tr("SVG images (*.svg)") : tr("PNG images (*.png)");
    QString p = QFileDialog::getSaveFileName(this, tr("Export chart"), QString(), filter);
    if (p.isEmpty())
        return;
    if (!p.endsWith("." + format, Qt::CaseInsensitive))
        p += "." + format;
    QString error;
    if (view) {
        if (!saveChart(view, p, &error))
            reportError(tr("Could not export"), error);
        return;
    }
    // On the Design tab the "chart" is the rocket's side profile.
    RocketProfileView* profile = editor_->profileView();
    const QSize size = profile->size().expandedTo(QSize(800, 300));
    bool ok = false;
    if (format == "svg") {
        QSvgGenerator gen;
        gen.setFileName(p);
        gen.setSize(size);
        gen.setViewBox(QRect(QPoint(), size));
        QPainter painter;
        if (painter.begin(&gen)) {
            profile->render(painter, QRectF(QPointF(), QSizeF(size)));
            ok = painter.end();
        }
    } else {
        QImage img(size * 2, QImage::Format_ARGB32_Premultiplied);
        img.setDevicePixelRatio(2);
        QPainter painter(&img);
        profile->render(painter, QRectF(QPointF(), QSizeF(size)));
        painter.end();
        ok = img.save(p, "PNG");
    }
    if (!ok)
        reportError(tr("Could not export"), tr("Could not write %1").arg(p));
}

void MainWindow::showPreferences()
{
    PreferencesDialog d(this);
    if (d.exec() == QDialog::Accepted)
        editor_->stabilityPanel()->setUpperThreshold(d.upperThreshold());
}

} // namespace loft::ui
