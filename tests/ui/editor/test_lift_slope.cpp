// The fin lift-curve slope in the fin set editor (issue 12): the `lift_slope` number is a field
// of the form and the `<lift_slope_table>` against Mach a table below it, each edit one undo
// step; a table core refuses is never applied, and while the table has rows the number is
// greyed (the table replaces it, FinSet.h). References: the values typed are read back
// exactly as the .loft writes them (docs/design-format.md, "lift_slope_table"); 2 pi per radian
// is a thin flat plate's section slope (the first row's starting value when the number is 0).
#include "DesignDocument.h"
#include "editor/LiftSlopeTableEditor.h"
#include "editor/PropertyEditor.h"
#include "UiTestSupport.h"
#include "widgets/QuantityField.h"
#include "widgets/UnitSystem.h"
#include "io/LoftFile.h"
#include "model/FinSet.h"

#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QtTest>

#include <cmath>

using namespace loft;
using namespace loft::ui;

namespace {
using Table = std::vector<std::pair<double, double>>;

const ComponentPath kFins{0, 1, 0};

// Nose, tube and a trapezoidal fin set on the tube, at kFins.
Design rocketWithFins()
{
    Design d = uitest::finlessRocket();
    auto fins = std::make_unique<TrapezoidalFinSet>();
    fins->setName("Fins");
    d.rocket->child(0)->child(1)->addChild(std::move(fins));
    return d;
}

const FinSet& fins(const DesignDocument& doc)
{
    return dynamic_cast<const FinSet&>(*doc.component(kFins));
}

void typeAndCommit(QuantityField* f, const QString& text)
{
    uitest::typeInto(f, text);
    QTest::keyClick(f->lineEdit(), Qt::Key_Return);
}
} // namespace

class TestLiftSlope : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        uitest::isolateSettings();
        UnitSystem::instance().setSystem(UnitSystem::Metric);
    }

    void numberIsAFieldWithUndo()
    {
        DesignDocument doc;
        doc.resetDesign(rocketWithFins(), QString());
        PropertyEditor editor(&doc);
        editor.setTarget(PropertyTarget::component(kFins));
        editor.show();
        auto* field = qobject_cast<QuantityField*>(editor.editorFor("lift_slope"));
        QVERIFY(field);
        QCOMPARE(fins(doc).liftSlope_perRad(), 0.0);
        typeAndCommit(field, "5.8");
        QCOMPARE(fins(doc).liftSlope_perRad(), 5.8);
        QVERIFY(serializeLoft(doc.design()).find("<lift_slope>5.8</lift_slope>") != std::string::npos);
        // Out of range (0 ... 20): refused, the design keeps 5.8.
        typeAndCommit(field, "25");
        QCOMPARE(fins(doc).liftSlope_perRad(), 5.8);
        QVERIFY(field->error().contains("20"));
        doc.undoStack()->undo();
        QCOMPARE(fins(doc).liftSlope_perRad(), 0.0);
    }

    void tableRowsAreUndoSteps()
    {
        DesignDocument doc;
        doc.resetDesign(rocketWithFins(), QString());
        PropertyEditor editor(&doc);
        editor.setTarget(PropertyTarget::component(kFins));
        LiftSlopeTableEditor* t = editor.liftSlopeTableEditor();
        QVERIFY(t);
        QCOMPARE(t->table()->rowCount(), 0);
        QWidget* number = editor.editorFor("lift_slope");
        QVERIFY(number->isEnabled());

        // The first row starts at Mach 0 with the flat plate's 2 pi (the number is 0) ...
        t->addButton()->click();
        QCOMPARE(fins(doc).liftSlopeTable(), (Table{{0.0, 2 * M_PI}}));
        QVERIFY(!number->isEnabled());  // the table replaces the number
        // ... the next 0.5 Mach further with the last slope; then the cells are typed.
        t->addButton()->click();
        QCOMPARE(fins(doc).liftSlopeTable(), (Table{{0.0, 2 * M_PI}, {0.5, 2 * M_PI}}));
        t->table()->item(0, 1)->setText("5.9");
        t->table()->item(1, 0)->setText("0.8");
        t->table()->item(1, 1)->setText("5.2");
        const Table typed{{0.0, 5.9}, {0.8, 5.2}};
        QCOMPARE(fins(doc).liftSlopeTable(), typed);
        QVERIFY(t->errorText().isEmpty());

        // A Mach number that does not increase, and a cell that is not a number: refused.
        const int steps = doc.undoStack()->count();
        t->table()->item(1, 0)->setText("0");
        QCOMPARE(fins(doc).liftSlopeTable(), typed);
        QVERIFY(t->errorText().contains("increase"));
        QCOMPARE(t->table()->item(1, 0)->text(), QString("0.8"));
        t->table()->item(1, 1)->setText("steep");
        QCOMPARE(fins(doc).liftSlopeTable(), typed);
        QVERIFY(t->errorText().contains("not a number"));
        QCOMPARE(doc.undoStack()->count(), steps);

        // Written as <lift_slope_table> and read back the same.
        const Design back = parseLoft(serializeLoft(doc.design()), "fins.loft");
        QCOMPARE(dynamic_cast<const FinSet&>(*componentAt(*back.rocket, kFins)).liftSlopeTable(), typed);

        // Remove the selected row, then undo everything back to the number.
        t->table()->setCurrentCell(0, 0);
        t->removeButton()->click();
        QCOMPARE(fins(doc).liftSlopeTable(), (Table{{0.8, 5.2}}));
        doc.undoStack()->undo();
        QCOMPARE(fins(doc).liftSlopeTable(), typed);
        QCOMPARE(t->table()->rowCount(), 2);
        QCOMPARE(t->table()->item(1, 1)->text(), QString("5.2"));
        while (doc.undoStack()->canUndo())
            doc.undoStack()->undo();
        QVERIFY(fins(doc).liftSlopeTable().empty());
        QCOMPARE(t->table()->rowCount(), 0);
        QVERIFY(number->isEnabled());
    }
};

QTEST_MAIN(TestLiftSlope)
#include "test_lift_slope.moc"
