// ComponentTreeModel: structure equals the core tree through every edit (checked continuously by
// QAbstractItemModelTester), only valid children can be added, drag and drop moves parts only
// to places Component::canHaveChild allows, and each move is one undoable step.
#include "editor/ComponentActions.h"
#include "editor/ComponentTreeModel.h"
#include "DesignDocument.h"
#include "UiTestSupport.h"
#include "files/DesignFiles.h"

#include <QAbstractItemModelTester>
#include <QMimeData>
#include <QtTest>

using namespace loft;
using namespace loft::ui;

class TestComponentTreeModel : public QObject {
    Q_OBJECT

    // The model's rows and names match the core tree below `index`.
    static void compareSubtree(const ComponentTreeModel& m, const QModelIndex& index, const Component& c)
    {
        QCOMPARE(m.componentAt(index), &c);
        QCOMPARE(m.data(index).toString(), QString::fromStdString(c.name()));
        QCOMPARE(m.rowCount(index), static_cast<int>(c.childCount()));
        for (size_t i = 0; i < c.childCount(); ++i)
            compareSubtree(m, m.index(static_cast<int>(i), 0, index), *c.child(i));
    }

    static std::unique_ptr<QMimeData> dragOf(const ComponentTreeModel& m, const QModelIndex& i)
    {
        return std::unique_ptr<QMimeData>(m.mimeData({i}));
    }

private slots:
    void initTestCase() { uitest::isolateSettings(); }

    void modelFollowsEveryEdit()
    {
        DesignDocument doc;
        doc.open(uitest::examplePath("l2-dual-deploy.loft"));
        ComponentTreeModel model(&doc);
        QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
        ComponentActions actions(&doc);
        compareSubtree(model, model.index(0, 0), doc.rocket());

        // Add a part to every tube, duplicate, delete, move, then undo and redo all of it.
        const Component* booster = nullptr;
        doc.rocket().visit([&](const Component& c) {
            if (c.name() == "Booster")
                booster = &c;
        });
        QVERIFY(booster);
        actions.setSelection(booster);
        QVERIFY(actions.addComponent(ComponentType::MassComponent));
        QVERIFY(actions.addComponent(ComponentType::EllipticalFinSet));
        actions.setSelection(booster->child(0));
        actions.duplicateAction()->trigger();
        actions.moveDownAction()->trigger();
        actions.setSelection(booster->child(1));
        actions.deleteAction()->trigger();
        compareSubtree(model, model.index(0, 0), doc.rocket());
        const int steps = doc.undoStack()->count();
        QCOMPARE(steps, 5);
        while (doc.undoStack()->canUndo())
            doc.undoStack()->undo();
        compareSubtree(model, model.index(0, 0), doc.rocket());
        while (doc.undoStack()->canRedo())
            doc.undoStack()->redo();
        compareSubtree(model, model.index(0, 0), doc.rocket());

        // Replacing the design resets the model.
        doc.resetDesign(uitest::finlessRocket(), QString());
        compareSubtree(model, model.index(0, 0), doc.rocket());
    }

    void onlyValidChildrenCanBeAdded_data()
    {
        QTest::addColumn<QString>("selected");
        QTest::addColumn<int>("type");
        QTest::addColumn<bool>("enabled");
        using T = ComponentType;
        QTest::newRow("fins on a body tube") << "Body tube" << int(T::TrapezoidalFinSet) << true;
        QTest::newRow("fins on a nose cone") << "Nose cone" << int(T::TrapezoidalFinSet) << true;
        QTest::newRow("lug on a nose cone") << "Nose cone" << int(T::LaunchLug) << false;
        QTest::newRow("mass in a nose cone") << "Nose cone" << int(T::MassComponent) << true;
        // A body tube selected: a new body part goes behind it in the stage.
        QTest::newRow("tube after a tube") << "Body tube" << int(T::BodyTube) << true;
        QTest::newRow("stage from the rocket") << "Rocket" << int(T::Stage) << true;
    }

    void onlyValidChildrenCanBeAdded()
    {
        QFETCH(QString, selected);
        QFETCH(int, type);
        QFETCH(bool, enabled);
        DesignDocument doc;
        doc.resetDesign(uitest::finlessRocket(), QString());
        ComponentActions actions(&doc);
        const Component* sel = nullptr;
        doc.rocket().visit([&](const Component& c) {
            if (QString::fromStdString(c.name()) == selected || (selected == "Rocket" && !c.parent()))
                sel = &c;
        });
        QVERIFY(sel);
        actions.setSelection(sel);
        QCOMPARE(actions.addAction(static_cast<ComponentType>(type))->isEnabled(), enabled);
        ComponentPath parent;
        int row = 0;
        if (enabled) {
            QVERIFY(actions.placementFor(static_cast<ComponentType>(type), &parent, &row));
            QVERIFY(doc.component(parent)->canHaveChild(static_cast<ComponentType>(type)));
        }
    }

    void dragAndDropMovesWhereAllowed()
    {
        DesignDocument doc;
        doc.resetDesign(uitest::finlessRocket(), QString());
        ComponentTreeModel model(&doc);
        QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
        ComponentActions actions(&doc);
        Component& tube = *doc.rocket().child(0)->child(1);
        actions.setSelection(&tube);
        QVERIFY(actions.addComponent(ComponentType::LaunchLug));
        QVERIFY(actions.addComponent(ComponentType::MassComponent));  // after the lug: [lug, mass]
        const QModelIndex tubeIndex = model.indexOf(&tube);
        const QModelIndex noseIndex = model.indexOf(doc.rocket().child(0)->child(0));
        const QModelIndex lugIndex = model.index(0, 0, tubeIndex);
        const QModelIndex massIndex = model.index(1, 0, tubeIndex);
        QCOMPARE(model.componentAt(lugIndex)->type(), ComponentType::LaunchLug);

        // A launch lug cannot go onto a nose cone (nor, redirected, into the stage).
        auto lugDrag = dragOf(model, lugIndex);
        QVERIFY(!model.canDropMimeData(lugDrag.get(), Qt::MoveAction, -1, 0, noseIndex));
        QVERIFY(!model.dropMimeData(lugDrag.get(), Qt::MoveAction, -1, 0, noseIndex));
        QCOMPARE(doc.undoStack()->count(), 2);

        // A mass component can: one undo step, and undo puts it back.
        auto massDrag = dragOf(model, massIndex);
        QVERIFY(model.canDropMimeData(massDrag.get(), Qt::MoveAction, -1, 0, noseIndex));
        QVERIFY(model.dropMimeData(massDrag.get(), Qt::MoveAction, -1, 0, noseIndex));
        QCOMPARE(doc.undoStack()->count(), 3);
        QCOMPARE(doc.rocket().child(0)->child(0)->childCount(), size_t(1));
        QCOMPARE(tube.childCount(), size_t(1));
        doc.undoStack()->undo();
        QCOMPARE(doc.rocket().child(0)->child(0)->childCount(), size_t(0));
        QCOMPARE(tube.child(1)->type(), ComponentType::MassComponent);

        // Reorder within the tube: the mass (row 1) dropped before row 0.
        auto reorder = dragOf(model, model.index(1, 0, tubeIndex));
        QVERIFY(model.dropMimeData(reorder.get(), Qt::MoveAction, 0, 0, tubeIndex));
        QCOMPARE(tube.child(0)->type(), ComponentType::MassComponent);
        QCOMPARE(tube.child(1)->type(), ComponentType::LaunchLug);

        // Dropping a part just behind itself is no move at all.
        auto noop = dragOf(model, model.index(0, 0, tubeIndex));
        QVERIFY(!model.canDropMimeData(noop.get(), Qt::MoveAction, 1, 0, tubeIndex));

        // A tube cannot be dropped into its own subtree.
        auto tubeDrag = dragOf(model, tubeIndex);
        QVERIFY(!model.canDropMimeData(tubeDrag.get(), Qt::MoveAction, -1, 0, model.index(0, 0, tubeIndex)));
    }

    void renameThroughTheModelIsUndoable()
    {
        DesignDocument doc;
        doc.resetDesign(uitest::finlessRocket(), QString());
        ComponentTreeModel model(&doc);
        QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
        const QModelIndex nose = model.index(0, 0, model.index(0, 0, model.index(0, 0)));
        QSignalSpy changed(&model, &QAbstractItemModel::dataChanged);
        QVERIFY(model.setData(nose, "Ogive"));
        QCOMPARE(model.data(nose).toString(), QString("Ogive"));
        QCOMPARE(changed.count(), 1);
        doc.undoStack()->undo();
        QCOMPARE(model.data(nose).toString(), QString("Nose cone"));
    }
};

QTEST_MAIN(TestComponentTreeModel)
#include "test_component_tree_model.moc"
