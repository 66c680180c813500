// Editing in the main window as a user does: Ctrl+Z and Ctrl+Y undo and redo the design while a
// form field has focus; the toolbar's Undo/Redo keep their labels (the command is in the tooltip);
// add-part actions are disabled where no part of that type can go; an imported .ork is titled
// and saved as its name with .loft; screenshots leave the recent files alone and show the run
// count that was run.
#include "editor/ComponentActions.h"
#include "editor/DesignEditorPage.h"
#include "MainWindow.h"
#include "montecarlo/MonteCarloPanel.h"
#include "editor/PropertyEditor.h"
#include "widgets/QuantityField.h"
#include "RecentFiles.h"
#include "Screenshot.h"
#include "UiTestSupport.h"
#include "files/DesignFiles.h"
#include "model/BodyTube.h"

#include <QLineEdit>
#include <QSettings>
#include <QTemporaryDir>
#include <QToolBar>
#include <QToolButton>
#include <QtTest>

#include <cmath>
#include <filesystem>

namespace fs = std::filesystem;

using namespace loft;
using namespace loft::ui;

namespace {
const char* kSimpleOrk = LOFT_SHARED_DIR "/openrocket/examples/A simple model rocket.ork";

} // namespace

class TestWindowEditing : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { uitest::isolateSettings(); }

    void undoAndRedoWorkWithAFieldFocused()
    {
        MainWindow w;
        w.document()->resetDesign(uitest::finlessRocket(), QString());
        w.show();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        const Component* tube = w.document()->rocket().child(0)->child(1);
        w.editorPage()->select(pathOf(*tube));
        auto* length = qobject_cast<QuantityField*>(w.editorPage()->propertyEditor()->editorFor("length"));
        QVERIFY(length);
        uitest::typeInto(length, "700");
        QTest::keyClick(length->lineEdit(), Qt::Key_Return);
        tube = w.document()->rocket().child(0)->child(1);
        QCOMPARE(tube->prop(BodyTube::Length), 0.7);
        QVERIFY(length->lineEdit()->hasFocus());

        // The toolbar label stays "Undo"; the tooltip names the command.
        QCOMPARE(w.undoAction()->iconText().remove('&'), QString("Undo"));
        QVERIFY2(w.undoAction()->toolTip().contains("length"), qPrintable(w.undoAction()->toolTip()));

        QTest::keyClick(length->lineEdit(), Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(w.document()->rocket().child(0)->child(1)->prop(BodyTube::Length), 0.6);
        QCOMPARE(length->lineEdit()->text(), QString("600"));  // the field follows
        QTest::keyClick(length->lineEdit(), Qt::Key_Y, Qt::ControlModifier);
        QCOMPARE(w.document()->rocket().child(0)->child(1)->prop(BodyTube::Length), 0.7);
        QTest::keyClick(length->lineEdit(), Qt::Key_Z, Qt::ControlModifier);
        QTest::keyClick(length->lineEdit(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        QCOMPARE(w.document()->rocket().child(0)->child(1)->prop(BodyTube::Length), 0.7);
        QCOMPARE(w.undoAction()->iconText().remove('&'), QString("Undo"));
        QCOMPARE(w.redoAction()->iconText().remove('&'), QString("Redo"));

        // Typing not yet committed is the field's own to undo; the design is untouched.
        uitest::typeInto(length, "8");
        QTest::keyClick(length->lineEdit(), Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(w.document()->rocket().child(0)->child(1)->prop(BodyTube::Length), 0.7);
        QCOMPARE(w.document()->undoStack()->index(), 1);

        // With the name field focused too.
        QLineEdit* name = w.editorPage()->propertyEditor()->nameEdit();
        name->setFocus();
        name->selectAll();
        QTest::keyClicks(name, "Airframe");
        QTest::keyClick(name, Qt::Key_Return);
        QCOMPARE(QString::fromStdString(w.document()->rocket().child(0)->child(1)->name()), QString("Airframe"));
        QTest::keyClick(name, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(QString::fromStdString(w.document()->rocket().child(0)->child(1)->name()), QString("Body tube"));
    }

    // Not overridden, a part's mass and CG fields show what Loft computes, greyed (disabled);
    // the rocket's show the whole rocket's.
    void computedMassAndCgAreShownGreyed()
    {
        MainWindow w;
        w.document()->resetDesign(uitest::finlessRocket(), QString());
        const Component* tube = w.document()->rocket().child(0)->child(1);
        w.editorPage()->select(pathOf(*tube));
        PropertyEditor* form = w.editorPage()->propertyEditor();
        auto* mass = qobject_cast<QuantityField*>(form->editorFor("mass"));
        auto* cg = qobject_cast<QuantityField*>(form->editorFor("cg"));
        QVERIFY(mass && cg);
        QVERIFY(!mass->isEnabled() && !cg->isEnabled());
        // A thin-walled tube: rho * pi * (Ro^2 - Ri^2) * L, its CG at half its length.
        const double ro = tube->prop(BodyTube::OuterRadius), ri = ro - tube->prop(BodyTube::Thickness);
        const double expected = tube->prop(Component::DensityP) * M_PI * (ro * ro - ri * ri) * tube->prop(BodyTube::Length);
        QVERIFY(expected > 0);
        QVERIFY2(std::abs(mass->value() - expected) < 1e-9, qPrintable(QString::number(mass->value())));
        QVERIFY(std::abs(cg->value() - 0.3) < 1e-12);
        QCOMPARE(mass->lineEdit()->text(), QString::number(expected * 1000, 'g', 6));  // grams

        // The rocket: nose cone and tube together, CG from the nose tip.
        w.editorPage()->select({});
        mass = qobject_cast<QuantityField*>(form->editorFor("mass"));
        QVERIFY(mass && !mass->isEnabled());
        const Component* nose = w.document()->rocket().child(0)->child(0);
        const double total = nose->computedMass().mass_kg + expected;
        QVERIFY(std::abs(mass->value() - total) < 1e-9);
    }

    void addActionsAreDisabledWhereTheyCannotAct()
    {
        MainWindow w;
        ComponentActions* a = w.editorPage()->actions();
        // A new design's empty stage holds body parts only: no fins, no inner parts anywhere.
        QVERIFY(a->addAction(ComponentType::NoseCone)->isEnabled());
        QVERIFY(!a->addAction(ComponentType::TrapezoidalFinSet)->isEnabled());
        QVERIFY(!a->addAction(ComponentType::InnerTube)->isEnabled());
        QVERIFY(!a->addAction(ComponentType::Parachute)->isEnabled());
        // Toolbar buttons follow their actions.
        auto* bar = w.findChild<QToolBar*>("components");
        QVERIFY(bar);
        auto* fins = qobject_cast<QToolButton*>(bar->widgetForAction(a->addAction(ComponentType::TrapezoidalFinSet)));
        QVERIFY(fins);
        QVERIFY(!fins->isEnabled());
        a->addAction(ComponentType::BodyTube)->trigger();
        QVERIFY(a->addAction(ComponentType::TrapezoidalFinSet)->isEnabled());
        QVERIFY(fins->isEnabled());
    }

    void theToolbarFitsA1024PixelWindow()
    {
        MainWindow w;
        w.resize(1024, 700);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        auto* bar = w.findChild<QToolBar*>("components");
        // Every action's button is shown: none is pushed into the overflow menu.
        for (QAction* act : bar->actions()) {
            if (act->isSeparator())
                continue;
            QWidget* b = bar->widgetForAction(act);
            QVERIFY(b);
            QVERIFY2(b->isVisible(), qPrintable(act->text()));
            QVERIFY2(b->geometry().right() <= bar->width(), qPrintable(act->text()));
        }
    }

    void anImportedOrkIsNamedAfterItsFile()
    {
        MainWindow w;
        w.setRecordsRecentFiles(false);
        QVERIFY(w.openFile(kSimpleOrk));
        QVERIFY2(w.windowTitle().startsWith("A simple model rocket.loft[*]"), qPrintable(w.windowTitle()));
        QVERIFY(w.windowTitle().contains("A simple model rocket.ork"));
        QCOMPARE(w.document()->filePath(), QString());  // Save must not overwrite the .ork
        QCOMPARE(w.document()->suggestedPath(),
                 QString(LOFT_SHARED_DIR "/openrocket/examples/A simple model rocket.loft"));
        QTemporaryDir dir;
        QVERIFY(w.saveAs(dir.filePath("mine.loft")));
        QVERIFY(w.windowTitle().startsWith("mine.loft[*]"));
        QVERIFY(!w.windowTitle().contains("imported"));
    }

    // Save As into another folder: the document names its motor file, drag tables and weather
    // file from there (files/DesignPaths.h), so both it and the saved file read the same files.
    void saveAsElsewhereKeepsTheDesignsFiles()
    {
        MainWindow w;
        w.setRecordsRecentFiles(false);
        const QString bella = QString(LOFT_SOURCE_DIR) + "/tests/validation/flights/bella_lui.loft";
        QVERIFY(w.openFile(bella));
        const Design& d = w.document()->design();
        const std::string weather = fs::weakly_canonical(d.resolvePath(d.conditions.weatherFile)).string();
        const std::string drag = fs::weakly_canonical(d.resolvePath(d.options.dragTablePowerOff)).string();
        QTemporaryDir dir;
        QVERIFY(w.saveAs(dir.filePath("moved.loft")));
        QCOMPARE(fs::weakly_canonical(d.resolvePath(d.conditions.weatherFile)).string(), weather);
        QCOMPARE(fs::weakly_canonical(d.resolvePath(d.options.dragTablePowerOff)).string(), drag);
        QVERIFY(!w.document()->isModified());
        const Design saved = openDesign(dir.filePath("moved.loft").toStdString());
        QCOMPARE(fs::weakly_canonical(saved.resolvePath(saved.conditions.weatherFile)).string(), weather);
        QCOMPARE(saved.motorRef, d.motorRef);
    }

    void screenshotsLeaveRecentFilesAlone()
    {
        RecentFiles recent;
        QSettings().remove("files/recent");
        QTemporaryDir dir;
        MainWindow w;
        ScreenshotRequest r;
        r.file = dir.filePath("shot.png");
        r.design = uitest::examplePath("estes-alpha-c6.loft");
        r.monteCarloRuns = 20;
        r.size = QSize(1024, 700);
        QCOMPARE(takeScreenshot(w, r), 0);
        QVERIFY(recent.paths().isEmpty());
        // The settings show the count that was run, and the design is not marked modified.
        QCOMPARE(w.document()->design().dispersion.get(DispersionSettings::Runs), 20.0);
        QCOMPARE(long(w.monteCarloPanel()->runner()->last().result.runs.size()), 20L);
        QVERIFY(!w.document()->isModified());
        // Opening a file as a user does is remembered.
        MainWindow user;
        QVERIFY(user.openFile(uitest::examplePath("estes-alpha-c6.loft")));
        QCOMPARE(recent.paths().size(), 1);
    }
};

QTEST_MAIN(TestWindowEditing)
#include "test_window_editing.moc"
