// The app's motor configurations editor (issue 11 section 1, named motor configurations), on the
// bundled two-stage example (booster: the simulation's K550W; sustainer: its own J350W):
//  - the list: add, rename, duplicate, remove, each one undo step; empty and taken names refused;
//    rename and remove reach the mounts' entries and the simulations that fly the configuration;
//  - the table: one row per stage and per recovery device; the aft-most stage that flies says it
//    burns the simulation's motor; switching the booster off makes the sustainer that stage; not
//    every stage can go; a mount's motor, delay, plugging and ignition, a stage's separation and a
//    recovery device's deployment in a configuration, each one undo step;
//  - the Simulations tab's choice of the configuration a simulation flies (and that activating a
//    simulation flies its configuration);
//  - the stability panel's configuration choice. References: "Sustainer only" against core's
//    computeStability of the sustainer alone (the booster stage taken out of a copy of the
//    rocket by hand) with the simulation's motor's launch mass at the sustainer's mount (placed
//    as test_live_stability places it); a sustainer motor swapped in a configuration against the
//    hand sum: the as-built mass - J350W's launch mass + I600R's.
#include "ComponentNamed.h"
#include "DesignDocument.h"
#include "commands/RenameComponentCommand.h"
#include "MainWindow.h"
#include "UiTestSupport.h"
#include "aero/Stability.h"
#include "commands/SetSimulationsCommand.h"
#include "editor/LiveAnalysis.h"
#include "editor/StabilityPanel.h"
#include "flight/SimulationsPage.h"
#include "model/Assembly.h"
#include "model/MotorConfigurations.h"
#include "model/Simulations.h"
#include "motor/ResolveMotor.h"
#include "motors/MotorBrowser.h"
#include "motors/MotorConfigurationsDialog.h"
#include "widgets/QuantityField.h"

#include <QAction>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenuBar>
#include <QPushButton>
#include <QTableWidget>
#include <QtTest>

#include <cmath>

using namespace loft;
using namespace loft::ui;

namespace {

void openTwoStage(DesignDocument& doc)
{
    const QString path = uitest::examplePath("two-stage-hpr.loft");
    doc.open(path);
}

const std::map<std::string, loft::MountMotor>& entriesOf(const DesignDocument& doc, size_t stage)
{
    return static_cast<const Stage&>(*doc.rocket().child(stage)).configurationMotors;
}

StabilityReport withMotor(const Rocket& rocket, const Motor& m)
{
    const MotorMountInfo mount = findMotorMount(rocket);
    const MotorMassState s = m.massState(0);
    const MassProperties motor{s.mass_kg, mount.aftX_m - m.length_m + s.cg_m, s.ixx_kgm2, s.iyy_kgm2};
    return computeStability(rocket, &motor, 0.3, 0.0);
}

QString cellText(const QTableWidget* t, int row, int col)
{
    if (const auto* b = qobject_cast<const QPushButton*>(t->cellWidget(row, col)))
        return b->text();
    const QTableWidgetItem* i = t->item(row, col);
    return i ? i->text() : QString();
}

void choose(QComboBox* box, int item)
{
    box->setCurrentIndex(item);
    emit box->activated(item);
}

} // namespace

class TestMotorConfigurationsEditor : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { uitest::isolateSettings(); }

    void listEditsAreUndoSteps()
    {
        DesignDocument doc;
        openTwoStage(doc);
        MotorConfigurationsDialog dialog(&doc);
        QCOMPARE(dialog.list()->count(), 0);
        QCOMPARE(dialog.mountTable()->rowCount(), 0);
        const int start = doc.undoStack()->count();

        QVERIFY(dialog.addConfiguration("Sustainer only"));
        QCOMPARE(doc.undoStack()->count(), start + 1);
        QCOMPARE(doc.design().configurations.size(), size_t(1));
        QCOMPARE(dialog.selectedConfiguration(), QString("Sustainer only"));
        // Names are unique and not empty: refused with a message, no step.
        QVERIFY(!dialog.addConfiguration("Sustainer only"));
        QVERIFY(dialog.message().contains("already"));
        QVERIFY(!dialog.addConfiguration("   "));
        QVERIFY(!dialog.renameSelected(""));
        QCOMPARE(doc.undoStack()->count(), start + 1);

        // A mount entry and a simulation flying it, so that rename and remove have things to reach.
        const int sustainer = dialog.rowOf({0});
        QVERIFY(dialog.setMotor(sustainer, "AeroTech:I600R"));
        SimulationsPage page(&doc);
        QVERIFY(page.setRowConfiguration(doc.design().activeSimulation, "Sustainer only"));
        QCOMPARE(doc.design().configuration, std::string("Sustainer only"));

        QVERIFY(dialog.renameSelected("Upper only"));
        QCOMPARE(doc.design().configurations.front().name, std::string("Upper only"));
        QCOMPARE(doc.design().configuration, std::string("Upper only"));
        QVERIFY(entriesOf(doc, 0).count("Upper only") == 1 && entriesOf(doc, 0).count("Sustainer only") == 0);
        QCOMPARE(dialog.selectedConfiguration(), QString("Upper only"));

        QVERIFY(dialog.duplicateSelected("Upper copy"));
        QCOMPARE(doc.design().configurations.size(), size_t(2));
        QCOMPARE(entriesOf(doc, 0).at("Upper copy").motorRef, std::string("AeroTech:I600R"));
        QVERIFY(!dialog.duplicateSelected("Upper only"));  // taken

        QVERIFY(dialog.selectConfiguration("Upper only"));
        const int beforeRemove = doc.undoStack()->count();
        QVERIFY(dialog.removeSelected());
        QCOMPARE(doc.undoStack()->count(), beforeRemove + 1);
        QCOMPARE(doc.design().configurations.size(), size_t(1));
        QVERIFY(doc.design().configuration.empty());  // the simulation flies as built
        QCOMPARE(entriesOf(doc, 0).count("Upper only"), size_t(0));
        QCOMPARE(dialog.list()->count(), 1);

        // Undo brings back the removed configuration with its entry and its simulation.
        doc.undoStack()->undo();
        QCOMPARE(doc.design().configurations.size(), size_t(2));
        QCOMPARE(doc.design().configuration, std::string("Upper only"));
        QCOMPARE(entriesOf(doc, 0).at("Upper only").motorRef, std::string("AeroTech:I600R"));
        // ... and back to the start, one step at a time.
        while (doc.undoStack()->index() > start)
            doc.undoStack()->undo();
        QVERIFY(doc.design().configurations.empty());
        QVERIFY(entriesOf(doc, 0).empty());
        QVERIFY(doc.design().configuration.empty());
        QCOMPARE(dialog.list()->count(), 0);
    }

    void tableRowsAndStagesThatFly()
    {
        DesignDocument doc;
        openTwoStage(doc);
        MotorConfigurationsDialog dialog(&doc);
        QVERIFY(dialog.addConfiguration("Sustainer only"));
        // The two stages and the three parachutes (main and drogue in the sustainer, one in the
        // booster); the example has no pod or booster set.
        QCOMPARE(dialog.rowCount(), 5);
        const int sustainer = dialog.rowOf({0}), booster = dialog.rowOf({1});
        QVERIFY(sustainer >= 0 && booster >= 0);
        const QTableWidget* t = dialog.mountTable();
        QVERIFY(cellText(t, booster, MotorConfigurationsDialog::MotorCol).contains("simulation's motor"));
        QVERIFY(cellText(t, booster, MotorConfigurationsDialog::MotorCol).contains("K550W"));
        QVERIFY2(cellText(t, sustainer, MotorConfigurationsDialog::MotorCol).contains("as built: AeroTech:J350W"),
                 qPrintable(cellText(t, sustainer, MotorConfigurationsDialog::MotorCol)));

        const int steps = doc.undoStack()->count();
        QVERIFY(dialog.setFlies(booster, false));
        QCOMPARE(doc.undoStack()->count(), steps + 1);
        QCOMPARE(doc.design().configurations.front().inactiveStages, std::vector<std::string>{"Booster"});
        // The sustainer is now the aft-most stage that flies: it burns the simulation's motor.
        QVERIFY(cellText(t, sustainer, MotorConfigurationsDialog::MotorCol).contains("simulation's motor"));
        // ... the 54 mm K550W, which the sustainer's 38 mm mount cannot take: said in its row.
        QVERIFY(cellText(t, sustainer, MotorConfigurationsDialog::MotorCol).contains("does not fit"));
        QCOMPARE(cellText(t, booster, MotorConfigurationsDialog::MotorCol), QString("does not fly"));
        QVERIFY(!dialog.setMotor(sustainer, "AeroTech:I600R"));
        QCOMPARE(doc.undoStack()->count(), steps + 1);
        // Not every stage can be switched off.
        QVERIFY(!dialog.setFlies(sustainer, false));
        QVERIFY(dialog.message().contains("At least one stage"));
        QCOMPARE(doc.undoStack()->count(), steps + 1);
        // The design flies it: configuredDesign has the sustainer only.
        Design flown = doc.design();
        flown.configuration = "Sustainer only";
        QCOMPARE(configuredDesign(flown).rocket->childCount(), size_t(1));

        doc.undoStack()->undo();
        QVERIFY(doc.design().configurations.front().inactiveStages.empty());
        QVERIFY(cellText(t, booster, MotorConfigurationsDialog::MotorCol).contains("simulation's motor"));

        // A mount's entry: motor, then delay, plugging, ignition, each one step; empty allowed;
        // "as built" removes the entry.
        const int base = doc.undoStack()->index();  // the undone step above is dropped by the next push
        QVERIFY(dialog.setMotor(sustainer, "AeroTech:I600R"));
        QVERIFY(dialog.setDelay(sustainer, 6));
        QVERIFY(dialog.setPlugged(sustainer, false));
        QVERIFY(dialog.setIgnition(sustainer, static_cast<int>(IgnitionEvent::LowerEjection), 0.5));
        QCOMPARE(doc.undoStack()->index(), base + 4);
        const loft::MountMotor m = entriesOf(doc, 0).at("Sustainer only");
        QCOMPARE(m.motorRef, std::string("AeroTech:I600R"));
        QCOMPARE(m.ejectionDelay_s, 6.0);
        QVERIFY(!m.plugged);
        QVERIFY(m.ignitionEvent == IgnitionEvent::LowerEjection);
        QCOMPARE(m.ignitionDelay_s, 0.5);
        QCOMPARE(cellText(t, sustainer, MotorConfigurationsDialog::MotorCol), QString("AeroTech:I600R"));
        // The stage's own motor (as built) is untouched.
        QCOMPARE(static_cast<const Stage&>(*doc.rocket().child(0)).motorRef, std::string("AeroTech:J350W"));
        QVERIFY(dialog.setMotor(sustainer, std::string()));
        QVERIFY(entriesOf(doc, 0).at("Sustainer only").empty());
        QCOMPARE(cellText(t, sustainer, MotorConfigurationsDialog::MotorCol), QString("empty"));
        QVERIFY(dialog.setAsBuilt(sustainer));
        QVERIFY(entriesOf(doc, 0).empty());
        doc.undoStack()->undo();
        QVERIFY(entriesOf(doc, 0).at("Sustainer only").empty());
    }

    void separationPerConfiguration()
    {
        // The booster's separation in a configuration: an entry on the stage, one undo step; its
        // own rule (as built) removes the entry; configuredDesign flies it. The uppermost stage
        // does not separate: no editor there.
        DesignDocument doc;
        openTwoStage(doc);
        MotorConfigurationsDialog dialog(&doc);
        QVERIFY(dialog.addConfiguration("Late separation"));
        const int sustainer = dialog.rowOf({0}), booster = dialog.rowOf({1});
        const QTableWidget* t = dialog.mountTable();
        QVERIFY(!t->cellWidget(sustainer, MotorConfigurationsDialog::SeparationCol));
        QVERIFY(!dialog.setSeparation(sustainer, static_cast<int>(SeparationEvent::Burnout), 1));
        auto* event = qobject_cast<QComboBox*>(t->cellWidget(booster, MotorConfigurationsDialog::SeparationCol));
        QVERIFY(event);
        auto stage = [&doc]() -> const Stage& { return static_cast<const Stage&>(*doc.rocket().child(1)); };
        const SeparationEvent own = stage().separationEvent();
        const double ownDelay = stage().separationDelay_s();
        QCOMPARE(event->currentIndex(), static_cast<int>(own));
        const SeparationEvent other = own == SeparationEvent::Burnout ? SeparationEvent::Ejection : SeparationEvent::Burnout;

        const int steps = doc.undoStack()->count();
        QVERIFY(dialog.setSeparation(booster, static_cast<int>(other), ownDelay + 1.5));
        QCOMPARE(doc.undoStack()->count(), steps + 1);
        QCOMPARE(stage().configurationSeparations.size(), size_t(1));
        const SeparationRule set = stage().configurationSeparations.at("Late separation");
        QVERIFY(set.event == other);
        QCOMPARE(set.delay_s, ownDelay + 1.5);
        QVERIFY(stage().separationEvent() == own);  // the stage's own rule is untouched
        event = qobject_cast<QComboBox*>(t->cellWidget(booster, MotorConfigurationsDialog::SeparationCol));
        QCOMPARE(event->currentIndex(), static_cast<int>(other));
        // The flown design separates by it.
        Design flown = doc.design();
        flown.configuration = "Late separation";
        const Design c = configuredDesign(flown);
        const auto& flownBooster = static_cast<const Stage&>(*c.rocket->child(1));
        QVERIFY(flownBooster.separationEvent() == other);
        QCOMPARE(flownBooster.separationDelay_s(), ownDelay + 1.5);
        // Choosing it again changes nothing; the own rule is "as built": no entry.
        QVERIFY(!dialog.setSeparation(booster, static_cast<int>(other), ownDelay + 1.5));
        QVERIFY(dialog.setSeparation(booster, static_cast<int>(own), ownDelay));
        QVERIFY(stage().configurationSeparations.empty());
        doc.undoStack()->undo();
        QCOMPARE(stage().configurationSeparations.at("Late separation"), set);
        doc.undoStack()->undo();
        QVERIFY(stage().configurationSeparations.empty());
        // A stage that does not fly takes none.
        QVERIFY(dialog.setFlies(booster, false));
        QVERIFY(!dialog.setSeparation(booster, static_cast<int>(other), 0));
    }

    void deploymentPerConfiguration()
    {
        // A recovery device's deployment in a configuration, in its own row and the separation's
        // columns (event, delay) plus the altitude: an entry on the device, one undo step; its own
        // deployment (as built) removes the entry; values outside the device's own ranges are
        // refused; configuredDesign deploys by it; a duplicate of the configuration carries it.
        DesignDocument doc;
        openTwoStage(doc);
        MotorConfigurationsDialog dialog(&doc);
        QVERIFY(dialog.addConfiguration("Low main"));
        auto device = [&doc](const char* name) -> const RecoveryDevice& {
            return static_cast<const RecoveryDevice&>(*test::componentNamed(doc.rocket(), name));
        };
        const int main = dialog.rowOf(pathOf(device("Main 60 in")));
        const int drogue = dialog.rowOf(pathOf(device("Drogue 18 in")));
        const int boosterChute = dialog.rowOf(pathOf(device("Booster chute 36 in")));
        QVERIFY(main >= 0 && drogue >= 0 && boosterChute >= 0);
        const QTableWidget* t = dialog.mountTable();
        // The example's own: main at 250 m on the way down, drogue at apogee + 1 s.
        auto eventBox = [t](int row) {
            return qobject_cast<QComboBox*>(t->cellWidget(row, MotorConfigurationsDialog::SeparationCol));
        };
        auto altitudeField = [t](int row) {
            return qobject_cast<QuantityField*>(t->cellWidget(row, MotorConfigurationsDialog::DeployAltitudeCol));
        };
        QVERIFY(eventBox(main) && altitudeField(main) && eventBox(drogue) && altitudeField(drogue));
        QCOMPARE(eventBox(main)->currentIndex(), static_cast<int>(DeployEvent::Altitude));
        QCOMPARE(altitudeField(main)->value(), 250.0);
        QVERIFY(altitudeField(main)->isEnabled());
        QCOMPARE(eventBox(drogue)->currentIndex(), static_cast<int>(DeployEvent::Apogee));
        QVERIFY(!altitudeField(drogue)->isEnabled());  // kept, used only "at altitude"
        QVERIFY(!t->cellWidget(main, MotorConfigurationsDialog::MotorCol));  // no motor in a chute's row
        QVERIFY(!dialog.setMotor(main, "AeroTech:I600R"));
        QVERIFY(!dialog.setSeparation(main, static_cast<int>(SeparationEvent::Burnout), 0));

        const int steps = doc.undoStack()->count();
        QVERIFY(dialog.setDeployment(main, static_cast<int>(DeployEvent::Altitude), 150, 0));
        QCOMPARE(doc.undoStack()->count(), steps + 1);
        const Deployment low{DeployEvent::Altitude, 150, 0};
        QCOMPARE(device("Main 60 in").configurationDeployments.size(), size_t(1));
        QVERIFY(device("Main 60 in").configurationDeployments.at("Low main") == low);
        QCOMPARE(device("Main 60 in").deployAltitude_m(), 250.0);  // its own is untouched
        QCOMPARE(altitudeField(main)->value(), 150.0);
        // The same again, and values outside the device's ranges: no step.
        QVERIFY(!dialog.setDeployment(main, static_cast<int>(DeployEvent::Altitude), 150, 0));
        QVERIFY(!dialog.setDeployment(main, static_cast<int>(DeployEvent::Altitude), -1, 0));
        QVERIFY(!dialog.setDeployment(main, static_cast<int>(DeployEvent::Altitude), std::nan(""), 0));
        QVERIFY(!dialog.setDeployment(main, static_cast<int>(DeployEvent::Never) + 1, 150, 0));
        QVERIFY(!dialog.setDeployment(main, static_cast<int>(DeployEvent::Apogee), 150, -1));
        QVERIFY(!dialog.setDeployment(dialog.rowOf({0}), static_cast<int>(DeployEvent::Apogee), 150, 0));
        QCOMPARE(doc.undoStack()->count(), steps + 1);

        // Through the row's widgets: the drogue at ejection (its delay and altitude as shown),
        // then the main's altitude typed in.
        choose(eventBox(drogue), static_cast<int>(DeployEvent::Ejection));
        QCOMPARE(doc.undoStack()->count(), steps + 2);
        QVERIFY((device("Drogue 18 in").configurationDeployments.at("Low main") == Deployment{DeployEvent::Ejection, 200, 1}));
        QuantityField* typed = altitudeField(main);
        typed->lineEdit()->selectAll();
        QTest::keyClicks(typed->lineEdit(), "120 m");
        QTest::keyClick(typed->lineEdit(), Qt::Key_Return);
        QCOMPARE(doc.undoStack()->count(), steps + 3);
        QVERIFY((device("Main 60 in").configurationDeployments.at("Low main") == Deployment{DeployEvent::Altitude, 120, 0}));

        // The flown design deploys by them.
        Design flown = doc.design();
        flown.configuration = "Low main";
        const Design c = configuredDesign(flown);
        const auto& flownMain = static_cast<const RecoveryDevice&>(*test::componentNamed(*c.rocket, "Main 60 in"));
        const auto& flownDrogue = static_cast<const RecoveryDevice&>(*test::componentNamed(*c.rocket, "Drogue 18 in"));
        QCOMPARE(flownMain.deployAltitude_m(), 120.0);
        QVERIFY(flownMain.deployEvent() == DeployEvent::Altitude);
        QVERIFY(flownDrogue.deployEvent() == DeployEvent::Ejection);
        QCOMPARE(flownDrogue.deployDelay_s(), 1.0);

        // A duplicate of the configuration carries its deployments.
        QVERIFY(dialog.duplicateSelected("Low main copy"));
        QVERIFY((device("Main 60 in").configurationDeployments.at("Low main copy") == Deployment{DeployEvent::Altitude, 120, 0}));
        doc.undoStack()->undo();
        QVERIFY(dialog.selectConfiguration("Low main"));

        // Its own deployment is "as built": the entry goes; undo brings it back.
        QVERIFY(dialog.setDeployment(main, static_cast<int>(DeployEvent::Altitude), 250, 0));
        QVERIFY(device("Main 60 in").configurationDeployments.empty());
        doc.undoStack()->undo();
        QVERIFY((device("Main 60 in").configurationDeployments.at("Low main") == Deployment{DeployEvent::Altitude, 120, 0}));

        // A device in a stage that does not fly takes none.
        QVERIFY(eventBox(boosterChute));
        QVERIFY(dialog.setFlies(dialog.rowOf({1}), false));
        QVERIFY(!eventBox(boosterChute));
        QVERIFY(!dialog.setDeployment(boosterChute, static_cast<int>(DeployEvent::Apogee), 200, 3));
    }

    void renamingAStageKeepsItSwitchedOff()
    {
        DesignDocument doc;
        openTwoStage(doc);
        MotorConfigurationsDialog dialog(&doc);
        QVERIFY(dialog.addConfiguration("Sustainer only"));
        QVERIFY(dialog.setFlies(dialog.rowOf({1}), false));
        // The tree's rename, one undo step, reaches the configurations that switch it off.
        doc.undoStack()->push(new RenameComponentCommand(&doc, {1}, "First stage"));
        QCOMPARE(doc.rocket().child(1)->name(), std::string("First stage"));
        QCOMPARE(doc.design().configurations.front().inactiveStages, std::vector<std::string>{"First stage"});
        doc.undoStack()->undo();
        QCOMPARE(doc.design().configurations.front().inactiveStages, std::vector<std::string>{"Booster"});
    }

    void simulationsFlyTheirConfiguration()
    {
        DesignDocument doc;
        openTwoStage(doc);
        MotorConfigurationsDialog dialog(&doc);
        QVERIFY(dialog.addConfiguration("Sustainer only"));
        QVERIFY(dialog.setFlies(dialog.rowOf({1}), false));
        SimulationsPage page(&doc);
        // A second simulation (a copy of the active one), flying the configuration.
        std::vector<SimulationCase> list = SetSimulationsCommand::currentList(&doc);
        list.push_back(captureSimulation(doc.design(), "Upper alone"));
        doc.undoStack()->push(new SetSimulationsCommand(&doc, list, doc.design().activeSimulation, "add"));
        const int other = static_cast<int>(doc.design().simulations.size()) - 1;
        QComboBox* box = page.configurationChoice(other);
        QVERIFY(box);
        QCOMPARE(box->count(), 2);
        QCOMPARE(box->itemText(0), QString("as built"));
        const int steps = doc.undoStack()->count();
        choose(box, 1);
        QCOMPARE(doc.undoStack()->count(), steps + 1);
        QCOMPARE(doc.design().simulations[static_cast<size_t>(other)].configuration, std::string("Sustainer only"));
        QVERIFY(doc.design().configuration.empty());  // the active one still flies as built
        QCOMPARE(page.configurationChoice(other)->currentIndex(), 1);
        QVERIFY(!page.setRowConfiguration(other, "No such configuration"));
        // Activating it flies its configuration.
        page.activateRow(other);
        QCOMPARE(doc.design().activeSimulation, other);
        QCOMPARE(doc.design().configuration, std::string("Sustainer only"));
        QCOMPARE(page.configurationChoice(other)->currentIndex(), 1);
    }

    void stabilityOfAConfiguration()
    {
        DesignDocument doc;
        openTwoStage(doc);
        LiveAnalysis live(&doc);
        StabilityPanel panel(&live);
        QVERIFY(panel.namedConfigurationBox()->isHidden());
        QVERIFY(panel.flightNote()->isHidden());
        QVERIFY(live.current().valid);
        const StabilityReport asBuilt = live.current().stability;

        MotorConfigurationsDialog dialog(&doc);
        QVERIFY(dialog.addConfiguration("Sustainer only"));
        QVERIFY(dialog.setFlies(dialog.rowOf({1}), false));
        QVERIFY(dialog.addConfiguration("Sustainer I600R"));
        QVERIFY(dialog.setMotor(dialog.rowOf({0}), "AeroTech:I600R"));

        QComboBox* box = panel.namedConfigurationBox();
        QVERIFY(!box->isHidden());
        QCOMPARE(box->count(), 3);
        QVERIFY(box->itemText(0).startsWith("as built"));
        QVERIFY(box->itemText(0).contains("(simulation's)"));
        QCOMPARE(box->itemText(1), QString("Sustainer only"));

        // The reference: the sustainer alone, by hand, with the simulation's motor in its mount.
        std::unique_ptr<Rocket> sustainer = doc.rocket().cloneRocket();
        sustainer->takeChild(1);
        const StabilityReport alone = withMotor(*sustainer, *doc.motor());
        choose(box, 1);
        QCOMPARE(live.shownConfiguration(), std::string("Sustainer only"));
        QVERIFY2(live.current().valid, qPrintable(live.current().error));
        QCOMPARE(live.current().stacks.size(), size_t(1));
        QVERIFY(std::abs(live.current().stability.mass_kg - alone.mass_kg) < 1e-12);
        QVERIFY(std::abs(live.current().stability.cg_m - alone.cg_m) < 1e-12);
        QVERIFY(std::abs(live.current().stability.cp_m - alone.cp_m) < 1e-12);
        QVERIFY(std::abs(live.current().stability.margin_cal - alone.margin_cal) < 1e-9);
        QVERIFY(std::abs(alone.margin_cal - asBuilt.margin_cal) > 0.1);  // the stability changes
        QVERIFY(doc.design().configuration.empty());  // the design is not changed
        // The live flight is the active simulation's (as built): said beside its numbers.
        QVERIFY(!panel.flightNote()->isHidden());

        // The sustainer's motor swapped in a configuration: the full stack's mass by hand.
        const double j350 = doc.stageMotor(0)->massState(0).mass_kg;
        const double i600 = resolveMotor("AeroTech:I600R").massState(0).mass_kg;
        QVERIFY(std::abs(j350 - i600) > 0.01);
        choose(box, 2);
        QVERIFY2(live.current().valid, qPrintable(live.current().error));
        QCOMPARE(live.current().stacks.size(), size_t(2));
        QVERIFY(std::abs(live.current().stability.mass_kg - (asBuilt.mass_kg - j350 + i600)) < 1e-9);

        choose(box, 0);
        QVERIFY(std::abs(live.current().stability.margin_cal - asBuilt.margin_cal) < 1e-12);
        QVERIFY(panel.flightNote()->isHidden());

        // Removing the shown configuration falls back to the simulation's (as built).
        choose(box, 1);
        QVERIFY(dialog.selectConfiguration("Sustainer only"));
        QVERIFY(dialog.removeSelected());
        QVERIFY(live.shownConfiguration().empty());
        QVERIFY(std::abs(live.current().stability.margin_cal - asBuilt.margin_cal) < 1e-12);
        QCOMPARE(box->count(), 2);
    }

    // The library chooser of a mount's entry picks without assigning.
    void theBrowserChoosesOnly()
    {
        DesignDocument doc;
        openTwoStage(doc);
        const MotorMountInfo mount = findMotorMount(*doc.rocket().child(0));
        QVERIFY(mount.found && mount.tube);
        MotorBrowser b(&doc, nullptr, nullptr, pathOf(*mount.tube));
        b.setChooseOnly();
        QVERIFY(!b.mountChoice()->isEnabled());
        QVERIFY(b.visibleCount() > 0);
        b.selectRow(0);
        const QByteArray before = uitest::designText(doc.design());
        b.accept();
        QVERIFY(b.chosen().has_value());
        QVERIFY(!b.chosen()->motorRef.empty());
        QCOMPARE(uitest::designText(doc.design()), before);
        QCOMPARE(doc.undoStack()->count(), 0);
    }

    void reachedFromTheMotorMenu()
    {
        MainWindow w;
        QAction* found = nullptr;
        for (QAction* menu : w.menuBar()->actions())
            if (menu->menu())
                for (QAction* a : menu->menu()->actions())
                    if (a->text().contains("configurations"))
                        found = a;
        QVERIFY(found);
        found->trigger();
        auto* dialog = w.findChild<MotorConfigurationsDialog*>();
        QVERIFY(dialog && dialog->isVisible());
        found->trigger();  // the same one again
        QCOMPARE(w.findChildren<MotorConfigurationsDialog*>().size(), 1);
    }
};

QTEST_MAIN(TestMotorConfigurationsEditor)
#include "test_motor_configurations_editor.moc"
