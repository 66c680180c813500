// The app for staged rockets: "Add stage" (toolbar, menus) inserts a stage with a body tube of
// its neighbour's radius in one undo step, the only stage cannot be deleted, stages move; the
// stage form edits the separation event and delay and greys what the stage's place leaves
// unused; a stage above the aft-most gets its own motor through the motor library filtered to its
// mount (saved in the .loft, one undo step); the stability panel shows every stack, checked
// against a one-stage rocket of the sustainer's parts and a hand sum of the masses; the Flight
// page's banner names what is not simulated as designed.
#include "DesignDocument.h"
#include "MainWindow.h"
#include "NearCompare.h"
#include "UiTestSupport.h"
#include "editor/ComponentActions.h"
#include "editor/DesignEditorPage.h"
#include "editor/LiveAnalysis.h"
#include "editor/LiveFlight.h"
#include "editor/PropertyEditor.h"
#include "editor/StabilityPanel.h"
#include "editor/StageMotorEditor.h"
#include "flight/FlightPage.h"
#include "files/DesignFiles.h"
#include "commands/SetPropertyCommand.h"
#include "model/Assembly.h"
#include "model/InnerParts.h"
#include "model/PodSet.h"
#include "motors/MotorAssignment.h"
#include "motors/MotorBrowser.h"
#include "sim/FlightSetup.h"
#include "sim/MotorSetup.h"
#include "sim/ResolvedDesign.h"
#include "widgets/QuantityField.h"
#include "widgets/UnitSystem.h"
#include "commands/SetMotorCommand.h"
#include "widgets/WarningBanner.h"

#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QToolBar>
#include <QtTest>

using namespace loft;
using namespace loft::ui;

namespace {
// Parallel boosters are read as mass only, with a warning per booster set and motor.
// Read with warnings: its "Cockpit" fin set sits on the nose cone, which Loft carries as mass only.
const char* kWithWarnings = LOFT_SHARED_DIR "/openrocket/examples/Pods--airframes and winglets.ork";

const Stage& stageAt(const DesignDocument& doc, size_t i)
{
    return static_cast<const Stage&>(*doc.rocket().child(i));
}

double aftRadius(const Component& stage)
{
    const Component* last = nullptr;
    for (size_t i = 0; i < stage.childCount(); ++i)
        if (stage.child(i)->isBodyComponent())
            last = stage.child(i);
    return last->outerRadiusAt(last->length());
}

// The example with a booster stage added through the actions, as a user does.
void addBooster(DesignDocument& doc, ComponentActions& actions)
{
    actions.setSelection(doc.rocket().child(0));
    actions.addAction(ComponentType::Stage)->trigger();
}

// Assigns the first motor the library lists for the sustainer's mount, as the stage form's
// "Choose motor..." does; returns its designation.
std::string chooseSustainerMotor(DesignDocument& doc, const ComponentPath& mount)
{
    MotorBrowser b(&doc, nullptr, nullptr, mount);
    if (b.visibleCount() == 0)
        return {};
    b.selectRow(0);
    const std::string designation = b.selectedMotor()->designation;
    b.accept();
    return designation;
}
// The stability panel's launch mass (the full stack's) is the one the flight starts with
// (FlightSetup::massAt(0): every motor loaded at its place).
void checkPanelLaunchMassIsTheFlights(const DesignDocument& doc, const LiveAnalysis& analysis)
{
    QVERIFY(!analysis.current().stacks.empty());
    QVERIFY2(analysis.current().stacks.front().error.empty(), analysis.current().stacks.front().error.c_str());
    const FlightSetup s = makeFlightSetup(resolveDesign(doc.design()));
    QVERIFY(s.motors.size() >= 2);
    LOFT_COMPARE_REL(analysis.current().stacks.front().report.mass_kg, s.massAt(0).mass_kg, 1e-9);
}

} // namespace

class TestStagingEditor : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { uitest::isolateSettings(); }

    void addStageFromToolbarWithTubeInOneStep()
    {
        DesignDocument doc;
        doc.open(uitest::examplePath("l2-dual-deploy.loft"));
        ComponentActions actions(&doc);
        QToolBar bar;
        actions.populateToolBar(&bar);
        QVERIFY(bar.actions().contains(actions.addAction(ComponentType::Stage)));
        actions.setSelection(doc.rocket().child(0));
        QVERIFY2(!actions.deleteAction()->isEnabled(), "the only stage cannot be deleted");

        const double joint = aftRadius(*doc.rocket().child(0));
        const int steps = doc.undoStack()->count();
        addBooster(doc, actions);
        QCOMPARE(doc.rocket().childCount(), size_t(2));
        QCOMPARE(doc.undoStack()->count(), steps + 1);
        const Component& booster = *doc.rocket().child(1);
        QCOMPARE(booster.type(), ComponentType::Stage);
        QCOMPARE(booster.name(), std::string("Stage 2"));
        QCOMPARE(booster.childCount(), size_t(1));
        QCOMPARE(booster.child(0)->type(), ComponentType::BodyTube);
        QCOMPARE(booster.child(0)->prop(BodyTube::OuterRadius), joint);

        // Stages move and delete like parts.
        actions.setSelection(&booster);
        QVERIFY(actions.deleteAction()->isEnabled());
        actions.moveUpAction()->trigger();
        QCOMPARE(doc.rocket().child(0)->name(), std::string("Stage 2"));
        doc.undoStack()->undo();
        QCOMPARE(doc.rocket().child(1)->name(), std::string("Stage 2"));
        actions.setSelection(doc.rocket().child(1));
        actions.deleteAction()->trigger();
        QCOMPARE(doc.rocket().childCount(), size_t(1));
        doc.undoStack()->undo();
        doc.undoStack()->undo();
        QCOMPARE(doc.rocket().childCount(), size_t(1));
    }

    void stageFormEditsSeparationAndGreysUnusedFields()
    {
        DesignDocument doc;
        doc.open(uitest::examplePath("l2-dual-deploy.loft"));
        ComponentActions actions(&doc);
        addBooster(doc, actions);
        PropertyEditor form(&doc);
        form.setTarget(PropertyTarget::component(pathOf(*doc.rocket().child(1))));
        auto* sep = qobject_cast<QComboBox*>(form.editorFor("separation_event"));
        QVERIFY(sep && sep->isEnabled());
        QCOMPARE(sep->count(), 5);  // ejection, burnout, upper ignition, launch, never
        sep->setCurrentIndex(1);
        emit sep->activated(1);
        QCOMPARE(stageAt(doc, 1).separationEvent(), SeparationEvent::Burnout);
        auto* delay = qobject_cast<QuantityField*>(form.editorFor("separation_delay"));
        QVERIFY(delay && delay->isEnabled());
        uitest::typeInto(delay, "1.5");
        QTest::keyClick(delay->lineEdit(), Qt::Key_Return);
        QCOMPARE(stageAt(doc, 1).separationDelay_s(), 1.5);
        // The aft-most stage ignites at launch with the simulation's motor.
        QVERIFY(!form.editorFor("ignition_event")->isEnabled());
        QVERIFY(!form.editorFor("motor_delay")->isEnabled());
        QVERIFY(form.stageMotorEditor());
        doc.undoStack()->undo();
        QCOMPARE(stageAt(doc, 1).separationDelay_s(), 0.0);

        // The sustainer: ignition counts, separation does not (nothing above it).
        form.setTarget(PropertyTarget::component(pathOf(*doc.rocket().child(0))));
        QVERIFY(form.editorFor("ignition_event")->isEnabled());
        QVERIFY(form.editorFor("ignition_delay")->isEnabled());
        QVERIFY(!form.editorFor("separation_event")->isEnabled());
        auto* ign = qobject_cast<QComboBox*>(form.editorFor("ignition_event"));
        ign->setCurrentIndex(static_cast<int>(IgnitionEvent::LowerBurnout));
        emit ign->activated(static_cast<int>(IgnitionEvent::LowerBurnout));
        QCOMPARE(stageAt(doc, 0).ignitionEvent(), IgnitionEvent::LowerBurnout);
    }

    void upperStageMotorFromTheLibraryFilteredToItsMount()
    {
        QTemporaryDir dir;
        DesignDocument doc;
        doc.open(uitest::examplePath("l2-dual-deploy.loft"));
        ComponentActions actions(&doc);
        addBooster(doc, actions);
        const std::string designMotor = doc.design().motorRef;
        PropertyEditor form(&doc);
        form.setTarget(PropertyTarget::component(pathOf(*doc.rocket().child(0))));
        StageMotorEditor* editor = form.stageMotorEditor();
        QVERIFY(editor);
        const ComponentPath mount = editor->mountPath();
        QVERIFY(!mount.isEmpty());
        QVERIFY(editor->chooseButton()->isEnabled());
        QVERIFY(!editor->removeButton()->isEnabled());

        {
            MotorBrowser b(&doc, nullptr, nullptr, mount);
            QCOMPARE(selectedMount(b.mountChoice()), mount);
            QVERIFY(b.fitsMountFilter()->isChecked());
            const double bore = 2 * mountInfo(*doc.component(mount)).innerRadius_m;
            QVERIFY(b.visibleCount() > 0);
            for (int i = 0; i < std::min(b.visibleCount(), 20); ++i) {
                b.selectRow(i);
                QVERIFY2(b.selectedMotor()->diameter_m <= bore + 1e-4, b.selectedMotor()->designation.c_str());
            }
            b.fitsMountFilter()->setChecked(false);
            QVERIFY2(b.visibleCount() > 20, "the filter narrows the list to the mount");
        }
        const int steps = doc.undoStack()->count();
        const std::string chosen = chooseSustainerMotor(doc, mount);
        QVERIFY(!chosen.empty());
        QCOMPARE(doc.undoStack()->count(), steps + 1);
        QVERIFY(!stageAt(doc, 0).motorRef.empty());
        QCOMPARE(doc.design().motorRef, designMotor);  // the booster's (the simulation's) is kept
        QVERIFY(doc.stageMotor(0));
        QCOMPARE(doc.stageMotor(0)->designation, chosen);
        QVERIFY(editor->motorLabel()->text().contains(QString::fromStdString(chosen)));
        QVERIFY(editor->removeButton()->isEnabled());

        // Saved in the .loft and read back.
        const QString path = dir.filePath("two-stage.loft");
        doc.save(path);
        const Design back = openDesign(path.toStdString());
        QCOMPARE(back.rocket->childCount(), size_t(2));
        QCOMPARE(static_cast<const Stage&>(*back.rocket->child(0)).motorRef, stageAt(doc, 0).motorRef);
        QCOMPARE(back.motorRef, designMotor);

        // One step back: no motor in the sustainer.
        doc.undoStack()->undo();
        QVERIFY(stageAt(doc, 0).motorRef.empty());
        QVERIFY(!doc.stageMotor(0));
        doc.undoStack()->redo();
        editor->removeButton()->click();
        QVERIFY(stageAt(doc, 0).motorRef.empty());
    }

    void stabilityOfEveryStack()
    {
        DesignDocument doc;
        doc.open(uitest::examplePath("l2-dual-deploy.loft"));
        LiveAnalysis analysis(&doc);
        StabilityPanel panel(&analysis);
        QVERIFY(panel.stackTable()->isHidden());  // one stage: nothing more to show
        QVERIFY(doc.motor());

        ComponentActions actions(&doc);
        addBooster(doc, actions);
        PropertyEditor form(&doc);
        form.setTarget(PropertyTarget::component(pathOf(*doc.rocket().child(0))));
        QVERIFY(!chooseSustainerMotor(doc, form.stageMotorEditor()->mountPath()).empty());
        const Motor* upperMotor = doc.stageMotor(0);
        QVERIFY(upperMotor);

        QVERIFY(!panel.stackTable()->isHidden());
        QCOMPARE(panel.stackTable()->rowCount(), 2);
        QCOMPARE(panel.stackText(0, 0), QString::fromStdString(doc.rocket().child(0)->name() + " + Stage 2"));
        const UnitSystem& u = UnitSystem::instance();
        // On the pad: every part and both motors loaded (a hand sum of the masses).
        const double full = dryMass(doc.rocket()).mass_kg + doc.motor()->totalMass_kg + upperMotor->totalMass_kg;
        QCOMPARE(panel.stackText(0, 1), u.format(full, Quantity::Mass));
        QCOMPARE(panel.massText(), u.format(full, Quantity::Mass));

        // Above the separation: the one-stage rocket of the sustainer's parts with its own motor.
        std::unique_ptr<Rocket> alone = doc.rocket().cloneRocket();
        alone->takeChild(1);
        const MotorMountInfo m = findDesignMotorMount(*alone);
        const MassProperties motor = motorMassAboutNose(*upperMotor, motorForeX(m, *upperMotor), 0);
        const StabilityReport ref = computeStability(*alone, &motor, analysis.mach(), 0);
        QCOMPARE(panel.stackText(1, 1), u.format(ref.mass_kg, Quantity::Mass));
        QCOMPARE(panel.stackText(1, 2), u.format(ref.cg_m, Quantity::Length));
        QCOMPARE(panel.stackText(1, 3), u.format(ref.cp_m, Quantity::Length));
        QCOMPARE(panel.stackText(1, 4), QStringLiteral("%1\u00a0cal").arg(ref.margin_cal, 0, 'f', 2));
        QVERIFY(panel.stackText(0, 4) != panel.stackText(1, 4));
    }

    void stabilityCarriesTheMountsOwnMotors()
    {
        // Airstart timing.ork: the K550W in the stage's mount and three I211W in a cluster tube
        // of their own (model/InnerParts.h InnerTube::motor). The panel's launch mass is the one
        // the flight starts with (FlightSetup::massAt(0): every motor loaded at its place), not
        // the K550W's alone.
        DesignDocument doc;
        doc.open(QStringLiteral(LOFT_SHARED_DIR "/openrocket/examples/Airstart timing.ork"));
        LiveAnalysis analysis(&doc);
        checkPanelLaunchMassIsTheFlights(doc, analysis);
        if (QTest::currentTestFailed())
            return;

        // The profile draws the tube's own motor inside that tube: one I211W in each of the
        // cluster's three tubes, at the tube's place across the axis (a ring of three about the
        // K550W: their offsets sum to zero), its aft end at the tube's aft end (no overhang in the
        // file); and the K550W once, on the axis, in the stage's mount.
        const InnerTube* tube = nullptr;
        doc.rocket().visit([&](const Component& c) {
            if (c.type() == ComponentType::InnerTube && static_cast<const InnerTube&>(c).hasOwnMotor())
                tube = static_cast<const InnerTube*>(&c);
        });
        QVERIFY(tube);
        const std::vector<LateralOffset> copies = tube->clusterOffsets();
        QCOMPARE(copies.size(), size_t(3));
        std::vector<double> drawnY;
        int k550 = 0;
        for (const DesignAnalysis::ShownMotor& m : analysis.current().motors) {
            if (m.name == "K550W") {
                ++k550;
                QCOMPARE(m.centreY_m, 0.0);
            }
            if (m.name != "I211W")
                continue;
            drawnY.push_back(m.centreY_m);
            LOFT_COMPARE_ABS(m.foreX_m + m.length_m, tube->absoluteX() + tube->length() + tube->prop(InnerTube::MotorOverhang), 1e-9);
            QVERIFY(m.foreX_m > tube->absoluteX() - 1e-9);
        }
        QCOMPARE(drawnY.size(), size_t(3));
        QCOMPARE(k550, 1);
        LOFT_COMPARE_ABS(drawnY[0] + drawnY[1] + drawnY[2], 0.0, 1e-12);
        for (size_t i = 0; i < 3; ++i)
            LOFT_COMPARE_ABS(drawnY[i], copies[i].y_m, 1e-15);
        // The tubes are drawn where their motors are: three entries, the same offsets.
        std::vector<double> tubeY;
        for (const InternalPart& p : analysis.current().internals)
            if (p.component == tube)
                tubeY.push_back(p.centreY_m);
        QCOMPARE(tubeY, drawnY);
    }

    void stabilityAndProfileCarryThePodsMotors()
    {
        // Pods--powered with recovery deployment.ork, its first simulation: motors in the
        // booster's pod set and the sustainer's beside the stages' own. The panel's launch mass
        // is the flight's (FlightSetup::massAt(0), every motor loaded), and the profile draws
        // each set's motor once in each instance, at the instance's place across the axis and
        // its depth (PodSet::instanceOffsets: the side view's y and z), in the set's mount.
        DesignDocument doc;
        doc.open(QStringLiteral(LOFT_SHARED_DIR "/openrocket/examples/Pods--powered with recovery deployment.ork"));
        LiveAnalysis analysis(&doc);
        checkPanelLaunchMassIsTheFlights(doc, analysis);
        if (QTest::currentTestFailed())
            return;
        const ResolvedDesign r = resolveDesign(doc.design());

        int sets = 0;
        visitOwnParts(*r.design.rocket, [&](const Component& c) {
            if (!isInstanceSet(c.type()))
                return;
            const Motor* m = r.refs->setMotor(indexPathOf(c));
            if (!m)
                return;
            ++sets;
            const auto& set = static_cast<const PodSet&>(c);
            const std::vector<LateralOffset> at = set.instanceOffsets();
            const MotorMountInfo mount = findMotorMount(set);
            QVERIFY(mount.instances.empty());  // one tube in each instance
            for (const LateralOffset& place : at) {
                int drawn = 0;
                for (const DesignAnalysis::ShownMotor& shown : analysis.current().motors)
                    drawn += shown.name == QString::fromStdString(m->designation)
                             && std::abs(shown.foreX_m - motorForeX(mount, *m)) < 1e-12
                             && std::abs(shown.centreY_m - place.y_m) < 1e-12 && std::abs(shown.depthZ_m - place.z_m) < 1e-12;
                QCOMPARE(drawn, 1);
            }
            // Beside the body, not on its axis.
            QVERIFY(set.radialDistance_m() > 0);
        });
        QVERIFY(sets >= 1);
    }

    void flightPageBannerNamesWhatIsNotSimulatedAsDesigned()
    {
        // Every warning of reading the file, its part named in the headline.
        Warnings reference;
        openDesign(kWithWarnings, &reference);
        QVERIFY2(!reference.empty(), "the winglets example is read with warnings");
        MainWindow w;
        w.setRecordsRecentFiles(false);
        QVERIFY(w.openFile(kWithWarnings));
        QTRY_VERIFY(!w.editorPage()->liveFlight()->isPending());
        WarningBanner* banner = w.flightPage()->warningBanner();
        QVERIFY(banner);
        QVERIFY(!banner->isHidden());
        QVERIFY(banner->headline()->text().contains(QStringLiteral("Not simulated as designed")));
        for (const Warning& x : reference) {
            if (!x.where.field.empty())
                QVERIFY2(banner->headline()->text().contains(QString::fromStdString(x.where.field)), x.where.field.c_str());
            bool listed = false;
            for (const auto& e : banner->list()->entries())
                listed = listed || e.message == QString::fromStdString(x.message);
            QVERIFY2(listed, x.message.c_str());
        }

        // A design simulated as designed: no banner; an edit that makes it fly otherwise (a motor
        // wider than its mount's bore) brings it, naming the mount, and its undo takes it away.
        QVERIFY(w.openFile(uitest::examplePath("estes-alpha-c6.loft")));
        QTRY_VERIFY(!w.editorPage()->liveFlight()->isPending());
        QVERIFY(banner->isHidden());
        DesignDocument* doc = w.document();
        const MotorMountInfo mount = findDesignMotorMount(doc->rocket());
        QVERIFY(mount.found && mount.tube);
        const int thickness = mount.tube->props().indexOf("thickness");
        doc->undoStack()->push(new SetPropertyCommand(doc, PropertyTarget::component(pathOf(*mount.tube)), thickness,
                                                      false, mount.tube->prop(thickness) + 0.002));
        QTRY_VERIFY(!banner->isHidden());
        QVERIFY(banner->headline()->text().contains(QStringLiteral("motor mount")));
        doc->undoStack()->undo();
        QTRY_VERIFY(!w.editorPage()->liveFlight()->isPending() && banner->isHidden());

        // A flight that does not complete (here: no motor) is the design simulated as designed:
        // the banner says the flight fails, not that anything is simulated otherwise.
        doc->undoStack()->push(new SetMotorCommand(doc, std::string()));
        QTRY_VERIFY(!w.editorPage()->liveFlight()->isPending() && !banner->isHidden());
        QVERIFY2(!banner->headline()->text().contains(QStringLiteral("Not simulated as designed")),
                 qPrintable(banner->headline()->text()));
        QVERIFY2(banner->headline()->text().contains(QStringLiteral("does not complete")),
                 qPrintable(banner->headline()->text()));
        doc->undoStack()->undo();
        QTRY_VERIFY(!w.editorPage()->liveFlight()->isPending() && banner->isHidden());
    }
};

QTEST_MAIN(TestStagingEditor)
#include "test_staging_editor.moc"
