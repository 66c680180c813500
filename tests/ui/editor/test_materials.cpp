// Materials in the property editor: a part's density row has a materials list of the kind the
// part needs (bulk for a body tube, surface for a parachute) and "Custom"; choosing one sets the
// part's material name and density in one undo step, and the mass follows.
// References: OpenRocket's material database figures (Kraft phenolic 950 kg/m^3, Ripstop nylon
// 0.067 kg/m^2: model/Materials.h), the tube mass pi (R^2 - r^2) L rho in closed form, and the
// .ork example's material names and densities as its XML stores them.
#include "DesignDocument.h"
#include "editor/PropertyEditor.h"
#include "widgets/QuantityField.h"
#include "UiTestSupport.h"
#include "commands/SetPropertyCommand.h"
#include "files/DesignFiles.h"
#include "model/BodyTube.h"
#include "model/Materials.h"
#include "model/RecoveryDevice.h"

#include <QComboBox>
#include <QtTest>

#include <cmath>

using namespace loft;
using namespace loft::ui;

namespace {
// The finless test rocket with a default parachute in its tube; returns the parachute's path.
ComponentPath withParachute(DesignDocument& doc)
{
    Design d = uitest::finlessRocket();
    d.rocket->child(0)->child(1)->addChild(std::make_unique<Parachute>());
    doc.resetDesign(std::move(d), QString());
    return pathOf(*doc.rocket().child(0)->child(1)->child(0));
}
} // namespace

class TestMaterials : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { uitest::isolateSettings(); }

    void bulkMaterialSetsNameDensityAndMass()
    {
        DesignDocument doc;
        doc.resetDesign(uitest::finlessRocket(), QString());
        const ComponentPath tubePath = pathOf(*doc.rocket().child(0)->child(1));
        PropertyEditor editor(&doc);
        editor.setTarget(PropertyTarget::component(tubePath));
        QComboBox* combo = editor.materialCombo();
        QVERIFY(combo);
        QCOMPARE(combo->count(), int(materials(MaterialKind::Bulk).size()) + 1);
        QCOMPARE(combo->itemText(combo->count() - 1), QString("Custom"));
        const int kraft = combo->findData(QString("Kraft phenolic"));
        QVERIFY(kraft >= 0);
        combo->setCurrentIndex(kraft);
        emit combo->activated(kraft);

        const Component* tube = doc.component(tubePath);
        QCOMPARE(tube->materialName(), std::string("Kraft phenolic"));
        QCOMPARE(tube->prop(Component::DensityP), 950.0);
        const double R = tube->prop(BodyTube::OuterRadius), L = tube->prop(BodyTube::Length);
        const double r = R - tube->prop(BodyTube::Thickness);
        QVERIFY(std::abs(tube->computedMass().mass_kg - M_PI * (R * R - r * r) * L * 950.0) < 1e-9);
        QCOMPARE(combo->currentIndex(), kraft);
        // The density field below shows the material's.
        auto* density = qobject_cast<QuantityField*>(editor.editorFor("density"));
        QVERIFY(density);
        QVERIFY(std::abs(density->value() - 950.0) < 1e-9);

        // A density typed by hand is a custom material.
        doc.undoStack()->push(new SetPropertyCommand(&doc, PropertyTarget::component(tubePath), Component::DensityP,
                                                     false, 1000.0));
        QCOMPARE(combo->currentIndex(), combo->count() - 1);
        QCOMPARE(combo->currentText(), QString("Custom: Kraft phenolic"));

        doc.undoStack()->undo();
        QCOMPARE(combo->currentIndex(), kraft);
        doc.undoStack()->undo();
        QCOMPARE(tube->materialName(), std::string());
    }

    void parachuteGetsSurfaceMaterials()
    {
        DesignDocument doc;
        const ComponentPath chute = withParachute(doc);
        PropertyEditor editor(&doc);
        editor.setTarget(PropertyTarget::component(chute));
        QComboBox* combo = editor.materialCombo();
        QVERIFY(combo);
        QCOMPARE(combo->count(), int(materials(MaterialKind::Surface).size()) + 1);
        const int ripstop = combo->findData(QString("Ripstop nylon"));
        QVERIFY(ripstop >= 0);
        emit combo->activated(ripstop);
        QCOMPARE(doc.component(chute)->prop(Component::DensityP), 0.067);
        QCOMPARE(doc.component(chute)->materialName(), std::string("Ripstop nylon"));
    }

    void parachuteLinesGetLineMaterials()
    {
        // A parachute's shroud lines: their own "Line material" list above the line density;
        // choosing "Tubular nylon (11 mm, 7/16 in)" (0.013 kg/m, model/Materials.h) sets the lines'
        // material name and density in one undo step, the canopy's untouched. Mass by hand:
        // pi/4 d^2 x 0.067 + count x length x 0.013 kg.
        DesignDocument doc;
        const ComponentPath chute = withParachute(doc);
        PropertyEditor editor(&doc);
        editor.setTarget(PropertyTarget::component(chute));
        emit editor.materialCombo()->activated(editor.materialCombo()->findData(QString("Ripstop nylon")));
        QComboBox* lines = editor.materialCombo("line_density");
        QVERIFY(lines);
        QVERIFY(lines != editor.materialCombo());
        QCOMPARE(lines->objectName(), QString("line_material"));
        QCOMPARE(lines->count(), int(materials(MaterialKind::Line).size()) + 1);
        QCOMPARE(lines->currentIndex(), lines->count() - 1);  // the default 0.0023 kg/m is no listed line
        const int tubular = lines->findData(QString("Tubular nylon (11 mm, 7/16 in)"));
        QVERIFY(tubular >= 0);
        QVERIFY(lines->itemText(tubular).contains(QString("13.00")));  // g/m, the metric display
        emit lines->activated(tubular);
        const Component* c = doc.component(chute);
        QCOMPARE(c->prop(Parachute::LineDensity), 0.013);
        QCOMPARE(c->materialName(Parachute::LineDensity), std::string("Tubular nylon (11 mm, 7/16 in)"));
        QCOMPARE(c->materialName(), std::string("Ripstop nylon"));
        QCOMPARE(c->prop(Component::DensityP), 0.067);
        QCOMPARE(lines->currentIndex(), tubular);
        const double dia = c->prop(Parachute::Diameter);
        const double mass = M_PI / 4 * dia * dia * 0.067
                            + c->prop(Parachute::LineCount) * c->prop(Parachute::LineLength) * 0.013;
        QVERIFY(std::abs(c->computedMass().mass_kg - mass) < 1e-12);
        auto* field = qobject_cast<QuantityField*>(editor.editorFor("line_density"));
        QVERIFY(field);
        QVERIFY(std::abs(field->value() - 0.013) < 1e-12);

        doc.undoStack()->undo();
        QCOMPARE(c->prop(Parachute::LineDensity), 0.0023);
        QCOMPARE(c->materialName(Parachute::LineDensity), std::string());
        QCOMPARE(c->materialName(), std::string("Ripstop nylon"));
        QCOMPARE(lines->currentIndex(), lines->count() - 1);
    }

    void orkMaterialsAreRecognised()
    {
        // "A simple model rocket": a polystyrene nose cone (1050 kg/m^3 in the file, a listed
        // material) is shown as that material.
        DesignDocument doc;
        doc.open(QStringLiteral(LOFT_SHARED_DIR "/openrocket/examples/A simple model rocket.ork"));
        const Component* nose = doc.rocket().child(0)->child(0);
        QCOMPARE(nose->materialName(), std::string("Polystyrene"));
        PropertyEditor editor(&doc);
        editor.setTarget(PropertyTarget::component(pathOf(*nose)));
        QVERIFY(editor.materialCombo());
        QCOMPARE(editor.materialCombo()->currentData().toString(), QString("Polystyrene"));
    }
};

QTEST_MAIN(TestMaterials)
#include "test_materials.moc"
