// The app edits the motors inner tubes hold of their own, beside their stage's mount (issue 11,
// "3. App": per-mount motor choice with its delay and ignition settings, filtered to the mount's
// diameter; the contract in core/model/InnerParts.h):
//  - the motor configurations dialog gives such a tube a row under its stage; a motor set there in
//    configuration "A" is that tube's entry only, one undo step, and the flight of "A" carries it.
//    Reference: AeroTech H220T's own numbers in resources/motors/thrustcurve-library.eng (its
//    only curve): total mass 0.2386 kg, thrust 252.9 N flat from 0.4 s to 0.72 s. The flight's
//    set-up of "A" weighs 0.2386 kg more than the design as built and pushes 252.9 N more at
//    0.5 s (the stage's K550W burns in both);
//  - the part editor's motor section under the tube: Choose/Remove and the ignition and
//    ejection edits change InnerTube::motor, one undo step each; the stage's own mount and a tube
//    inside a pod say why they cannot hold one;
//  - OpenRocket's "Airstart timing" example (../shared/openrocket/examples): its 3-tube cluster
//    "38mm airstart" holds I211W in each of its five configurations, lit at launch + 0, 2, 1, 4
//    and 6 s (the file's <ignitionconfiguration> of each configid, read from the .ork by hand),
//    which the dialog's row shows.
#include "ComponentNamed.h"
#include "DesignDocument.h"
#include "UiTestSupport.h"
#include "editor/PropertyEditor.h"
#include "editor/TubeMotorEditor.h"
#include "files/DesignFiles.h"
#include "model/Assembly.h"
#include "model/InnerParts.h"
#include "model/MotorConfigurations.h"
#include "model/PodSet.h"
#include "motors/MotorAssignment.h"
#include "motors/MotorBrowser.h"
#include "motors/MotorConfigurationsDialog.h"
#include "sim/FlightSetup.h"
#include "sim/ResolvedDesign.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QTableWidget>
#include <QTimer>
#include <QtTest>

#include <cmath>

using namespace loft;
using namespace loft::ui;

namespace {

// H220T, AeroTech (resources/motors/thrustcurve-library.eng, header "H220T 29 238 6-10-14 0.1064
// 0.2386 AT"): 29 mm, 238 mm, total mass 0.2386 kg; its curve holds 252.9 N from 0.4 s to 0.72 s.
const char* kH220T = "AeroTech:H220T";
constexpr double kH220TMass_kg = 0.2386;
constexpr double kH220TThrustAt0_5_n = 252.9;

const char* kSecondTube = "Second mount";
const char* kAirstart = LOFT_SHARED_DIR "/openrocket/examples/Airstart timing.ork";

// A flagged inner tube of 29.6 mm bore, 250 mm long: an H220T fits it.
std::unique_ptr<InnerTube> secondMount()
{
    auto tube = std::make_unique<InnerTube>();
    tube->setName(kSecondTube);
    tube->mutableProps().set(InnerTube::Length, 0.25);
    tube->mutableProps().set(InnerTube::OuterRadius, 0.0155);
    tube->mutableProps().set(InnerTube::Thickness, 0.0007);
    tube->mutableProps().set(InnerTube::MotorMount, 1);
    return tube;
}

// The L2 example (one stage, its 54 mm mount holds the simulation's K550W) with a second
// flagged inner tube of 29.6 mm bore beside the mount, after it (so the stage's mount stays the
// 54 mm tube: findMotorMount takes the first flagged one).
void openWithSecondMount(DesignDocument& doc)
{
    const QString path = uitest::examplePath("l2-dual-deploy.loft");
    Design d = openDesign(path.toStdString());
    auto* mount = const_cast<Component*>(test::componentNamed(*d.rocket, "54 mm motor mount"));
    QVERIFY(mount);
    mount->parent()->addChild(secondMount(), mount->indexInParent() + 1);
    doc.resetDesign(std::move(d), path);
}

const InnerTube& tubeNamed(const DesignDocument& doc, const char* name)
{
    return static_cast<const InnerTube&>(*test::componentNamed(doc.rocket(), name));
}

QString cellText(const QTableWidget* t, int row, int col)
{
    if (const auto* b = qobject_cast<const QPushButton*>(t->cellWidget(row, col)))
        return b->text();
    const QTableWidgetItem* i = t->item(row, col);
    return i ? i->text() : QString();
}

FlightSetup setupOf(const Design& design, const std::string& configuration)
{
    Design d = design;
    d.configuration = configuration;
    return makeFlightSetup(resolveDesign(d));
}

} // namespace

class TestTubeMotors : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { uitest::isolateSettings(); }

    void dialogRowSetsTheTubesEntryAndTheFlightCarriesIt()
    {
        DesignDocument doc;
        openWithSecondMount(doc);
        const ComponentPath tubePath = pathOf(tubeNamed(doc, kSecondTube));
        const ComponentPath mainMount = pathOf(*test::componentNamed(doc.rocket(), "54 mm motor mount"));
        MotorConfigurationsDialog dialog(&doc);
        QVERIFY(dialog.addConfiguration("A"));
        QVERIFY(dialog.addConfiguration("B"));
        QVERIFY(dialog.selectConfiguration("A"));
        const int row = dialog.rowOf(tubePath);
        QVERIFY(row >= 0);
        QVERIFY(row > dialog.rowOf({0}));           // under its stage
        QCOMPARE(dialog.rowOf(mainMount), -1);      // the stage's mount is the stage's row
        const QTableWidget* t = dialog.mountTable();
        QVERIFY2(cellText(t, row, MotorConfigurationsDialog::MotorCol).contains("as built: empty"),
                 qPrintable(cellText(t, row, MotorConfigurationsDialog::MotorCol)));

        const int steps = doc.undoStack()->count();
        QVERIFY(dialog.setMotor(row, kH220T));
        QCOMPARE(doc.undoStack()->count(), steps + 1);
        const InnerTube& tube = tubeNamed(doc, kSecondTube);
        QCOMPARE(tube.configurationMotors.size(), size_t(1));
        QCOMPARE(tube.configurationMotors.at("A").motorRef, std::string(kH220T));
        QVERIFY(tube.motor.empty());  // as built: still none
        QVERIFY(static_cast<const Stage&>(*doc.rocket().child(0)).configurationMotors.empty());
        QCOMPARE(cellText(t, row, MotorConfigurationsDialog::MotorCol), QString(kH220T));
        // Its numbers, each one more step, in the entry.
        QVERIFY(dialog.setIgnition(row, static_cast<int>(IgnitionEvent::Launch), 0.0));
        QVERIFY(dialog.setDelay(row, 6));
        QCOMPARE(doc.undoStack()->count(), steps + 3);
        QCOMPARE(tube.configurationMotors.at("A").ignitionEvent, IgnitionEvent::Launch);
        QCOMPARE(tube.configurationMotors.at("A").ejectionDelay_s, 6.0);
        // The dialog filters the library to the tube's bore: the browser it opens (choosing only)
        // is for the tube.
        {
            MotorBrowser b(&doc, nullptr, nullptr, tubePath);
            b.setChooseOnly();
            QCOMPARE(selectedMount(b.mountChoice()), tubePath);
            QVERIFY(b.fitsMountFilter()->isChecked());
            QVERIFY(b.visibleCount() > 0);
            for (int i = 0; i < std::min(b.visibleCount(), 30); ++i) {
                b.selectRow(i);
                QVERIFY2(b.selectedMotor()->diameter_m <= 2 * tube.innerRadius() + 1e-4,
                         b.selectedMotor()->designation.c_str());
            }
        }

        // The flight of "A" carries the H220T beside the K550W; "B" and as built do not.
        const FlightSetup a = setupOf(doc.design(), "A");
        const FlightSetup b = setupOf(doc.design(), "B");
        QCOMPARE(a.motors.size(), b.motors.size() + 1);
        QVERIFY(std::abs(a.loadedMotorMass().mass_kg - b.loadedMotorMass().mass_kg - kH220TMass_kg) < 1e-9);
        QVERIFY2(std::abs(a.thrust(0.5) - b.thrust(0.5) - kH220TThrustAt0_5_n) < 1e-6,
                 qPrintable(QString::number(a.thrust(0.5) - b.thrust(0.5))));
        const FlightSetup asBuilt = setupOf(doc.design(), "");
        QCOMPARE(asBuilt.motors.size(), b.motors.size());

        // Undo restores: no entry, and the flight of "A" is "B"'s again.
        doc.undoStack()->undo();
        doc.undoStack()->undo();
        doc.undoStack()->undo();
        QVERIFY(tubeNamed(doc, kSecondTube).configurationMotors.empty());
        QCOMPARE(setupOf(doc.design(), "A").motors.size(), b.motors.size());
        doc.undoStack()->redo();
        QCOMPARE(tubeNamed(doc, kSecondTube).configurationMotors.at("A").motorRef, std::string(kH220T));

        // Duplicating "A" copies the tube's entry; "as built" removes it; a stage that does not
        // fly leaves its tube's row not editable.
        QVERIFY(dialog.duplicateSelected("A2"));
        QCOMPARE(tubeNamed(doc, kSecondTube).configurationMotors.at("A2").motorRef, std::string(kH220T));
        QVERIFY(dialog.setAsBuilt(dialog.rowOf(tubePath)));
        QCOMPARE(tubeNamed(doc, kSecondTube).configurationMotors.count("A2"), size_t(0));
        QVERIFY(dialog.selectConfiguration("A"));
        QVERIFY(dialog.setMotor(dialog.rowOf(tubePath), std::string()));  // made empty in "A"
        QVERIFY(tubeNamed(doc, kSecondTube).configurationMotors.at("A").empty());
        QCOMPARE(setupOf(doc.design(), "A").motors.size(), b.motors.size());
    }

    void rowOfATubeWhoseStageDoesNotFlyIsNotEditable()
    {
        // The two-stage example with a flagged tube beside the sustainer's mount.
        DesignDocument doc;
        const QString path = uitest::examplePath("two-stage-hpr.loft");
        Design d = openDesign(path.toStdString());
        Component& sustainer = *d.rocket->child(0);
        const MotorMountInfo mount = findMotorMount(sustainer);
        QVERIFY(mount.found && mount.tube);
        mount.tube->parent()->addChild(secondMount());
        doc.resetDesign(std::move(d), path);
        MotorConfigurationsDialog dialog(&doc);
        QVERIFY(dialog.addConfiguration("Booster only"));
        const int row = dialog.rowOf(pathOf(tubeNamed(doc, kSecondTube)));
        QVERIFY(row > dialog.rowOf({0}) && row < dialog.rowOf({1}));  // under the sustainer
        QVERIFY(dialog.setIgnition(row, static_cast<int>(IgnitionEvent::LowerBurnout), 1.5));
        QCOMPARE(tubeNamed(doc, kSecondTube).configurationMotors.at("Booster only").ignitionDelay_s, 1.5);
        QVERIFY(dialog.setFlies(dialog.rowOf({0}), false));
        const int steps = doc.undoStack()->count();
        QVERIFY(!dialog.setMotor(row, kH220T));
        QCOMPARE(doc.undoStack()->count(), steps);
        QCOMPARE(cellText(dialog.mountTable(), row, MotorConfigurationsDialog::MotorCol), QString("does not fly"));
    }

    void partEditorChoosesAndRemovesTheTubesOwnMotor()
    {
        DesignDocument doc;
        openWithSecondMount(doc);
        const ComponentPath tubePath = pathOf(tubeNamed(doc, kSecondTube));
        PropertyEditor form(&doc);
        form.setTarget(PropertyTarget::component(tubePath));
        TubeMotorEditor* editor = form.tubeMotorEditor();
        QVERIFY(editor);
        QVERIFY(editor->motorLabel()->text().contains("No motor of its own"));
        QVERIFY(editor->chooseButton()->isEnabled());
        QVERIFY(!editor->removeButton()->isEnabled());
        QVERIFY(!editor->ignitionEvent()->isEnabled());

        // Choose...: the library filtered to the tube's bore, choosing only; its first motor.
        const int steps = doc.undoStack()->count();
        std::string picked;
        QTimer::singleShot(0, [&] {
            MotorBrowser* b = nullptr;
            for (QWidget* w : QApplication::topLevelWidgets())
                if (auto* found = qobject_cast<MotorBrowser*>(w); found && found->isVisible())
                    b = found;
            QVERIFY(b);
            if (selectedMount(b->mountChoice()) == tubePath && b->fitsMountFilter()->isChecked() && b->visibleCount() > 0) {
                b->selectRow(0);
                picked = b->selectedMotor()->designation;
                b->accept();
            } else {
                b->reject();
            }
        });
        editor->chooseButton()->click();
        QVERIFY(!picked.empty());
        QCOMPARE(doc.undoStack()->count(), steps + 1);
        const InnerTube& tube = tubeNamed(doc, kSecondTube);
        QVERIFY(!tube.motor.empty());
        QVERIFY(QString::fromStdString(tube.motor.motorRef).contains(QString::fromStdString(picked)));
        QVERIFY(tube.configurationMotors.empty());
        QVERIFY2(editor->motorLabel()->text().contains("ignites at launch"), qPrintable(editor->motorLabel()->text()));
        QVERIFY(editor->removeButton()->isEnabled());
        QVERIFY(editor->ignitionEvent()->isEnabled());

        // Its ignition and ejection, one step each.
        editor->ignitionDelay()->setValue(2);
        emit editor->ignitionDelay()->editingFinished();
        QCOMPARE(doc.undoStack()->count(), steps + 2);
        QCOMPARE(tube.motor.ignitionDelay_s, 2.0);
        QVERIFY2(editor->motorLabel()->text().contains("ignites 2 s after launch"), qPrintable(editor->motorLabel()->text()));
        editor->ejectionDelay()->setValue(8);
        emit editor->ejectionDelay()->editingFinished();
        QCOMPARE(tube.motor.ejectionDelay_s, 8.0);
        QCOMPARE(doc.undoStack()->count(), steps + 3);
        QVERIFY(!editor->setEjectionDelay(8));  // no change: no step
        QCOMPARE(doc.undoStack()->count(), steps + 3);

        // The flight carries it (as built): H220T's numbers from its file when that is the pick.
        QVERIFY(editor->assign({kH220T, std::nullopt, std::nullopt}));
        QCOMPARE(tube.motor.ignitionDelay_s, 2.0);  // a new motor keeps the tube's rule
        QCOMPARE(doc.undoStack()->count(), steps + 4);
        {
            Design without = doc.design();
            static_cast<InnerTube&>(*componentAt(*without.rocket, tubePath)).motor = {};
            const FlightSetup with = makeFlightSetup(resolveDesign(doc.design()));
            const FlightSetup none = makeFlightSetup(resolveDesign(without));
            QVERIFY(std::abs(with.loadedMotorMass().mass_kg - none.loadedMotorMass().mass_kg - kH220TMass_kg) < 1e-9);
            // Lit 2 s after launch: nothing of it at 0.5 s, its 252.9 N at 2.5 s.
            QVERIFY(std::abs(with.thrust(0.5) - none.thrust(0.5)) < 1e-9);
            QVERIFY(std::abs(with.thrust(2.5) - none.thrust(2.5) - kH220TThrustAt0_5_n) < 1e-6);
        }

        // Remove: one step; undo brings it back.
        editor->removeButton()->click();
        QVERIFY(tube.motor.empty());
        QCOMPARE(doc.undoStack()->count(), steps + 5);
        QVERIFY(editor->motorLabel()->text().contains("No motor of its own"));
        doc.undoStack()->undo();
        QCOMPARE(tube.motor.motorRef, std::string(kH220T));
        while (doc.undoStack()->index() > steps)
            doc.undoStack()->undo();
        QVERIFY(tube.motor.empty());
    }

    void stagesOwnMountAndPodTubesSayWhyNot()
    {
        DesignDocument doc;
        openWithSecondMount(doc);
        PropertyEditor form(&doc);
        form.setTarget(PropertyTarget::component(pathOf(*test::componentNamed(doc.rocket(), "54 mm motor mount"))));
        TubeMotorEditor* editor = form.tubeMotorEditor();
        QVERIFY(editor);
        QVERIFY2(editor->motorLabel()->text().contains("motor mount of stage"), qPrintable(editor->motorLabel()->text()));
        QVERIFY(editor->motorLabel()->text().contains("burns the stage's motor"));
        QVERIFY(!editor->chooseButton()->isEnabled());
        QVERIFY(!editor->assign({kH220T, std::nullopt, std::nullopt}));
        QVERIFY(tubeNamed(doc, "54 mm motor mount").motor.empty());

        // A tube inside a pod set.
        Design d = doc.design();
        Component& body = *const_cast<Component*>(test::componentNamed(*d.rocket, "54 mm motor mount")->parent());
        auto pods = std::make_unique<PodSet>();
        pods->setName("Pods");
        auto podTube = std::make_unique<BodyTube>();
        podTube->setName("Pod body");
        podTube->mutableProps().set(BodyTube::Length, 0.3);
        podTube->mutableProps().set(BodyTube::OuterRadius, 0.02);
        auto inner = std::make_unique<InnerTube>();
        inner->setName("Pod tube");
        inner->mutableProps().set(InnerTube::Length, 0.2);
        inner->mutableProps().set(InnerTube::OuterRadius, 0.0155);
        inner->mutableProps().set(InnerTube::MotorMount, 1);
        podTube->addChild(std::move(inner));
        pods->addChild(std::move(podTube));
        body.addChild(std::move(pods));
        doc.resetDesign(std::move(d), doc.filePath());
        form.setTarget(PropertyTarget::component(pathOf(*test::componentNamed(doc.rocket(), "Pod tube"))));
        QVERIFY(form.tubeMotorEditor());
        QVERIFY2(form.tubeMotorEditor()->motorLabel()->text().contains("pod or booster set"),
                 qPrintable(form.tubeMotorEditor()->motorLabel()->text()));
        QVERIFY(!form.tubeMotorEditor()->chooseButton()->isEnabled());
        MotorConfigurationsDialog dialog(&doc);
        QVERIFY(dialog.addConfiguration("A"));
        QCOMPARE(dialog.rowOf(pathOf(*test::componentNamed(doc.rocket(), "Pod tube"))), -1);
    }

    void airstartTimingShowsItsI211WInEveryConfiguration()
    {
        DesignDocument doc;
        doc.open(QString::fromUtf8(kAirstart));
        const auto* airstart = dynamic_cast<const InnerTube*>(test::componentNamed(doc.rocket(), "38mm airstart"));
        QVERIFY(airstart);
        QCOMPARE(airstart->clusterOffsets().size(), size_t(3));  // 3-ring: three I211W
        MotorConfigurationsDialog dialog(&doc);
        const int row = dialog.rowOf(pathOf(*airstart));
        QVERIFY(row >= 0);
        QCOMPARE(dialog.rowOf(pathOf(*test::componentNamed(doc.rocket(), "54mm center"))), -1);
        // The file's delays by configuration (<ignitionconfiguration> of each configid); the
        // unnamed first configuration lights them at launch.
        const std::map<std::string, double> named{
            {"Airstart @2s", 2.0}, {"Airstart @1s", 1.0}, {"airstart @4s", 4.0}, {"airstart @6s", 6.0}};
        QCOMPARE(doc.design().configurations.size(), size_t(5));
        int unnamed = 0;
        for (const MotorConfiguration& c : doc.design().configurations) {
            QVERIFY(dialog.selectConfiguration(QString::fromStdString(c.name)));
            const QTableWidget* t = dialog.mountTable();
            QVERIFY2(cellText(t, row, MotorConfigurationsDialog::MotorCol).contains("I211W"),
                     qPrintable(cellText(t, row, MotorConfigurationsDialog::MotorCol)));
            const auto* delay = qobject_cast<const QDoubleSpinBox*>(t->cellWidget(row, MotorConfigurationsDialog::IgnitionDelayCol));
            QVERIFY(delay);
            const auto* event = qobject_cast<const QComboBox*>(t->cellWidget(row, MotorConfigurationsDialog::IgnitionCol));
            QVERIFY(event);
            QCOMPARE(event->currentIndex(), static_cast<int>(IgnitionEvent::Automatic));
            const auto it = named.find(c.name);
            const double expected = it != named.end() ? it->second : 0.0;
            unnamed += it == named.end() ? 1 : 0;
            QVERIFY2(delay->value() == expected, qPrintable(QString::fromStdString(c.name)));
            QCOMPARE(carriedMotor(*airstart, c.name).ignitionDelay_s, expected);
        }
        QCOMPARE(unnamed, 1);

        // The part editor names the cluster's motor and, for the stage's mount, says why not.
        PropertyEditor form(&doc);
        form.setTarget(PropertyTarget::component(pathOf(*airstart)));
        QVERIFY(form.tubeMotorEditor());
        QVERIFY2(form.tubeMotorEditor()->motorLabel()->text().contains("3 \u00d7"),
                 qPrintable(form.tubeMotorEditor()->motorLabel()->text()));
        QVERIFY(form.tubeMotorEditor()->motorLabel()->text().contains("I211W"));
        form.setTarget(PropertyTarget::component(pathOf(*test::componentNamed(doc.rocket(), "54mm center"))));
        QVERIFY(form.tubeMotorEditor()->motorLabel()->text().contains("burns the stage's motor"));
    }

    void libraryBrowserReplacesATubesOwnMotor()
    {
        // Motor -> Choose from library with Airstart timing's "38mm airstart" (three I211W of
        // its own) chosen as the mount: the chosen motor replaces the tube's I211W, one undo step;
        // the stage's mount stays "54mm center" with its K550W (before, the tube became the
        // stage's mount, and the flight refused a motor of its own in the stage's mount).
        DesignDocument doc;
        doc.open(QString::fromUtf8(kAirstart));
        const ComponentPath tubePath = pathOf(*test::componentNamed(doc.rocket(), "38mm airstart"));
        const loft::MountMotor before = tubeNamed(doc, "38mm airstart").motor;
        QVERIFY(!before.empty());
        const int steps = doc.undoStack()->count();
        MotorBrowser b(&doc, nullptr, nullptr, tubePath);
        QCOMPARE(selectedMount(b.mountChoice()), tubePath);
        b.searchField()->setText("H220T");
        QVERIFY(b.visibleCount() > 0);
        b.selectRow(0);
        QVERIFY(b.selectedMotor());
        QCOMPARE(b.selectedMotor()->designation, std::string("H220T"));
        b.accept();
        QCOMPARE(doc.undoStack()->count(), steps + 1);
        const InnerTube& tube = tubeNamed(doc, "38mm airstart");
        QVERIFY2(tube.motor.motorRef.find("H220T") != std::string::npos, tube.motor.motorRef.c_str());
        QCOMPARE(tube.motor.ignitionEvent, before.ignitionEvent);
        QCOMPARE(tube.motor.ignitionDelay_s, before.ignitionDelay_s);
        QCOMPARE(QString::fromStdString(findDesignMotorMount(doc.rocket()).tube->name()), QString("54mm center"));
        QVERIFY(!tube.isMotorMount() || findDesignMotorMount(doc.rocket()).tube != &tube);
        // As built (the named configurations keep their own entries, the I211W), the H220T
        // flies beside the K550W.
        const FlightSetup s = setupOf(doc.design(), "");
        bool h220t = false;
        for (const auto& m : s.motors)
            h220t = h220t || m.motor.designation == "H220T";
        QVERIFY(h220t);
        doc.undoStack()->undo();
        QCOMPARE(tubeNamed(doc, "38mm airstart").motor.motorRef, before.motorRef);
    }
};

QTEST_MAIN(TestTubeMotors)
#include "test_tube_motors.moc"
