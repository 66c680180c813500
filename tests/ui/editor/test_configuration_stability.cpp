// The stability panel's motor configuration choice (issue 11 section 3: live stability per
// configuration): with two simulations of different motors, choosing the second shows the
// rocket with that motor loaded (the reference: core's computeStability of the same rocket with
// that motor's launch mass at its mount, placed as test_live_stability places it), and changes
// neither the design nor the active simulation; choosing the first shows the design's own again.
#include "DesignDocument.h"
#include "UiTestSupport.h"
#include "aero/Stability.h"
#include "editor/LiveAnalysis.h"
#include "editor/StabilityPanel.h"
#include "io/LoftFile.h"
#include "model/Assembly.h"
#include "model/Simulations.h"
#include "motor/ResolveMotor.h"

#include <QComboBox>
#include <QtTest>

#include <cmath>

using namespace loft;
using namespace loft::ui;

namespace {

StabilityReport withMotor(const Rocket& rocket, const Motor& m)
{
    const MotorMountInfo mount = findMotorMount(rocket);
    const MotorMassState s = m.massState(0);
    const MassProperties motor{s.mass_kg, mount.aftX_m - m.length_m + s.cg_m, s.ixx_kgm2, s.iyy_kgm2};
    return computeStability(rocket, &motor, 0.3, 0.0);
}

// The example design with a second simulation flying `motorRef`.
void openWithSecondSimulation(DesignDocument& doc, const std::string& name, const std::string& motorRef)
{
    const QString path = uitest::examplePath("estes-alpha-c6.loft");
    Design d = readLoftFile(path.toStdString());
    storeActiveSimulation(d);
    SimulationCase second = captureSimulation(d, name);
    second.motorRef = motorRef;
    d.simulations.push_back(second);
    doc.resetDesign(d, path);
}

void choose(QComboBox* box, int item)
{
    box->setCurrentIndex(item);
    emit box->activated(item);
}

} // namespace

class TestConfigurationStability : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { uitest::isolateSettings(); }

    void eachSimulationsMotorIsShown()
    {
        DesignDocument doc;
        openWithSecondSimulation(doc, "On a B6", "Estes:B6");
        LiveAnalysis live(&doc);
        StabilityPanel panel(&live);
        QComboBox* box = panel.configurationBox();
        QVERIFY(!box->isHidden());
        QCOMPARE(box->count(), 2);
        QCOMPARE(box->currentIndex(), 0);
        QVERIFY(box->itemText(0).contains("(active)"));
        QVERIFY(box->itemText(1).contains("Estes:B6"));

        const Motor c6 = *doc.motor();
        const Motor b6Motor = resolveMotor("Estes:B6");
        QVERIFY(std::abs(c6.massState(0).mass_kg - b6Motor.massState(0).mass_kg) > 1e-3);
        const StabilityReport onC6 = withMotor(doc.rocket(), c6), onB6 = withMotor(doc.rocket(), b6Motor);
        QVERIFY(std::abs(live.current().stability.mass_kg - onC6.mass_kg) < 1e-12);
        const QByteArray before = uitest::designText(doc.design());
        const int steps = doc.undoStack()->count();

        choose(box, 1);
        QCOMPARE(live.configuration(), 1);
        QVERIFY(live.current().valid);
        QVERIFY(std::abs(live.current().stability.mass_kg - onB6.mass_kg) < 1e-12);
        QVERIFY(std::abs(live.current().stability.cg_m - onB6.cg_m) < 1e-12);
        QVERIFY(std::abs(live.current().stability.margin_cal - onB6.margin_cal) < 1e-9);
        QVERIFY(live.current().motorName.contains("B6"));
        // Nothing in the design changed, and no undo step.
        QCOMPARE(uitest::designText(doc.design()), before);
        QCOMPARE(doc.design().activeSimulation, 0);
        QCOMPARE(doc.undoStack()->count(), steps);

        choose(box, 0);
        QVERIFY(std::abs(live.current().stability.mass_kg - onC6.mass_kg) < 1e-12);

        // One simulation: no choice to make, and the numbers follow the active one.
        choose(box, 1);
        const QString path = uitest::examplePath("estes-alpha-c6.loft");
        doc.resetDesign(readLoftFile(path.toStdString()), path);
        QVERIFY(box->isHidden());
        QCOMPARE(live.configuration(), -1);
        QVERIFY(std::abs(live.current().stability.mass_kg - onC6.mass_kg) < 1e-12);
    }

    // A configuration whose motor cannot be read says why instead of showing numbers.
    void anUnreadableMotorIsAnError()
    {
        DesignDocument doc;
        openWithSecondSimulation(doc, "Missing motor", "no-such-motor.eng");
        LiveAnalysis live(&doc);
        StabilityPanel panel(&live);
        choose(panel.configurationBox(), 1);
        QVERIFY(!live.current().valid);
        QVERIFY2(live.current().error.contains("no-such-motor.eng"), qPrintable(live.current().error));
    }
};

QTEST_MAIN(TestConfigurationStability)
#include "test_configuration_stability.moc"
