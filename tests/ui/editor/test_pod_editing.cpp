// Pod and booster sets in the editor: "Add pod set" / "Add booster set" place a set with one
// instance's nose cone and tube on the selected tube; the live analysis sees every instance
// (normal force of the pods' noses, Barrowman 2 A_pod/A_ref each, techdoc eq. 3.19); an edit of
// the instance count is one undo step, and undo takes everything back. The window's toolbar
// offers both set types behind its "Parallel" button (issue 11 section 3: from the toolbar too).
#include "DesignDocument.h"
#include "MainWindow.h"
#include "editor/DesignEditorPage.h"
#include "UiTestSupport.h"
#include "commands/SetPropertyCommand.h"
#include "editor/ComponentActions.h"
#include "editor/LiveAnalysis.h"
#include "editor/RocketProfileView.h"
#include "model/PodSet.h"

#include <QMenu>
#include <QToolBar>
#include <QToolButton>
#include <QtTest>
#include <cmath>

using namespace loft;
using namespace loft::ui;

class TestPodEditing : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { uitest::isolateSettings(); }

    void addEditUndo()
    {
        DesignDocument doc;
        doc.resetDesign(uitest::finlessRocket(), QString());
        LiveAnalysis live(&doc);
        const double cnBefore = live.current().stability.cnAlpha;
        const QByteArray before = uitest::designText(doc.design());
        ComponentActions actions(&doc);
        const Component* tube = doc.rocket().child(0)->child(1);
        QVERIFY(actions.addAction(ComponentType::PodSet));
        QVERIFY(actions.addAction(ComponentType::BoosterSet));
        actions.setSelection(tube);
        QVERIFY(actions.addComponent(ComponentType::PodSet));
        QCOMPARE(tube->childCount(), size_t(1));
        const auto* pods = static_cast<const PodSet*>(tube->child(0));
        QCOMPARE(pods->type(), ComponentType::PodSet);
        QCOMPARE(pods->childCount(), size_t(2));  // its nose cone and tube
        QCOMPARE(pods->instanceCount(), 2);

        // Two pods of 0.4 x the body's radius: each nose adds 2 (0.4)^2 = 0.32 to CN_alpha.
        QVERIFY(live.current().valid);
        QCOMPARE(live.current().geometry.pods.size(), size_t(1));
        QVERIFY(std::abs(live.current().stability.cnAlpha - (cnBefore + 2 * 0.32)) < 1e-6);

        // Three instances: one undoable edit.
        doc.undoStack()->push(new SetPropertyCommand(&doc, PropertyTarget::component(pathOf(*pods)),
                                                     PodSet::InstanceCountP, false, 3.0));
        QCOMPARE(pods->instanceCount(), 3);
        QVERIFY(std::abs(live.current().stability.cnAlpha - (cnBefore + 3 * 0.32)) < 1e-6);

        // The profile draws it without complaint.
        RocketProfileView view(&live);
        view.resize(800, 300);
        QVERIFY(!view.grab().isNull());

        actions.setSelection(tube);
        QVERIFY(actions.addComponent(ComponentType::BoosterSet));
        QCOMPARE(tube->childCount(), size_t(2));
        QCOMPARE(doc.undoStack()->count(), 3);
        while (doc.undoStack()->canUndo())
            doc.undoStack()->undo();
        QCOMPARE(tube->childCount(), size_t(0));
        QCOMPARE(uitest::designText(doc.design()), before);
        QVERIFY(std::abs(live.current().stability.cnAlpha - cnBefore) < 1e-12);
    }

    void theToolbarAddsPodAndBoosterSets()
    {
        MainWindow w;
        w.document()->resetDesign(uitest::finlessRocket(), QString());
        auto* bar = w.findChild<QToolBar*>("components");
        QVERIFY(bar);
        auto* button = bar->findChild<QToolButton*>("addParallel");
        QVERIFY(button);
        QVERIFY(button->menu());
        ComponentActions* actions = w.editorPage()->actions();
        QAction* pods = actions->addAction(ComponentType::PodSet);
        QAction* boosters = actions->addAction(ComponentType::BoosterSet);
        QCOMPARE(button->menu()->actions(), (QList<QAction*>{pods, boosters}));

        const Component* tube = w.document()->rocket().child(0)->child(1);
        QCOMPARE(tube->type(), ComponentType::BodyTube);
        w.editorPage()->select(pathOf(*tube));
        QVERIFY(button->isEnabled());
        button->menu()->actions().at(1)->trigger();
        QCOMPARE(tube->childCount(), size_t(1));
        QCOMPARE(tube->child(0)->type(), ComponentType::BoosterSet);
        w.editorPage()->select(pathOf(*tube));
        button->menu()->actions().at(0)->trigger();
        QCOMPARE(tube->childCount(), size_t(2));
        QCOMPARE(tube->child(1)->type(), ComponentType::PodSet);

        // Where neither set can go (the rocket of an empty design holds an empty stage with no
        // tube), the button is disabled with its actions.
        w.document()->resetDesign(Design(), QString());
        w.editorPage()->select({});
        QVERIFY(!pods->isEnabled() && !boosters->isEnabled());
        QVERIFY(!button->isEnabled());
    }
};

QTEST_MAIN(TestPodEditing)
#include "test_pod_editing.moc"
