// compare and calibrate (core/calibration) on logs Loft made itself: a design flown with a known
// C_D or thrust scale, written as an altimeter's CSV and read back through the log reader. The
// expected answers are the scales the logs were made with (issue 13 §3: recovered within 1 %),
// and a comparison of a design with its own flight (zero differences; descent rates equal to
// the flight's own).
#include "calibration/FlightCalibration.h"
#include "io/LoftFile.h"

#include "ExpectInputError.h"
#include "SyntheticLog.h"

#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace loft;

namespace {

Design bellaLui()
{
    return readLoftFile(std::string(LOFT_SOURCE_DIR) + "/tests/validation/flights/bella_lui.loft");
}

// The L2 example with a constant C_D (its build-up has no scale to fit) and its two parachutes.
Design l2Constant(double cd)
{
    Design d = readLoftFile(std::string(LOFT_SOURCE_DIR) + "/resources/examples/l2-dual-deploy.loft");
    d.options.props.set(SimulationOptions::DragModel, SimulationOptions::DragConstant);
    d.options.props.set(SimulationOptions::ConstantCd, cd);
    return d;
}

double factor(const CalibrationResult& r, const char* key)
{
    for (const FittedFactor& f : r.factors)
        if (f.key == key)
            return f.value;
    return NAN;
}

} // namespace

class TestFlightCalibration : public QObject {
    Q_OBJECT
private slots:
    void compareWithOwnFlight()
    {
        QTemporaryDir dir;
        const Design d = l2Constant(0.5);
        const FlightLog log = readFlightLog(test::writeSyntheticLog(dir, "own.csv", d));
        const FlightResult r = flyForComparison(d, kCalibrationRtol);
        const FlightComparison c = compareFlight(log, r);
        qInfo("apogee %.2f / %.2f m, rms %.4f m, t_apogee error %.3f s, vmax %.2f / %.2f", c.measuredApogee_m,
              c.simulatedApogee_m, c.ascentRms_m, c.timeToApogeeError_s, c.measuredMaxVelocity_mps,
              c.simulatedMaxVelocity_mps);
        // The log holds the flight sampled at 20 Hz: its apogee is within one interval's rise of
        // the flight's (v ~ g dt near the top: < 0.02 m), its time within one interval.
        QVERIFY(std::abs(c.apogeeError_pct) < 0.01);
        QVERIFY(std::abs(c.timeToApogeeError_s) <= 0.05);
        QVERIFY(c.ascentRms_m < 0.01);
        // Velocity from the altitude's local quadratic: within 1 % of the flight's maximum.
        QVERIFY(std::abs(c.measuredMaxVelocity_mps / c.simulatedMaxVelocity_mps - 1) < 0.01);
        QCOMPARE(c.descentRates.size(), size_t(2));
        for (const DescentRateComparison& rate : c.descentRates) {
            qInfo("%s: %.3f / %.3f m/s", rate.device.c_str(), rate.measured_mps, rate.simulated_mps);
            // The line through the lower half of the band against the rate just before the next
            // event: terminal speed changes with density by about 1.5 % per 250 m.
            QVERIFY(std::abs(rate.measured_mps / rate.simulated_mps - 1) < 0.03);
        }
    }

    void recoversDragScaleOfTable()
    {
        QTemporaryDir dir;
        Design flown = bellaLui();
        flown.options.props.set(SimulationOptions::DragScalePowerOff, 1.15);
        flown.options.props.set(SimulationOptions::DragScalePowerOn, 1.15);
        const FlightLog log = readFlightLog(test::writeSyntheticLog(dir, "cd115.csv", flown));
        const CalibrationResult r = calibrateToLog(bellaLui(), log, CalibrationFit::CdScale);
        qInfo("cd_scale %.5f +- %.5f, rms %.3f -> %.4f m, %d iterations", r.factors[0].value,
              r.factors[0].halfWidth95, r.rmsBefore_m, r.rmsAfter_m, r.iterations);
        QVERIFY(std::abs(factor(r, "cd_scale") / 1.15 - 1) < 0.01);
        QVERIFY(r.rmsAfter_m < 0.1 * r.rmsBefore_m);
        QCOMPARE(r.calibrated.options.get(SimulationOptions::DragScalePowerOff), r.factors[0].value);
        QCOMPARE(r.calibrated.options.get(SimulationOptions::DragScalePowerOn), r.factors[0].value);
    }

    void recoversConstantCdAndThrust()
    {
        QTemporaryDir dir;
        Design flown = l2Constant(0.5 * 1.15);
        flown.motorSettings.thrustMultiplier = 0.95;
        const FlightLog log = readFlightLog(test::writeSyntheticLog(dir, "both.csv", flown));
        const CalibrationResult r = calibrateToLog(l2Constant(0.5), log, CalibrationFit::Both);
        for (const FittedFactor& f : r.factors)
            qInfo("%s %.5f +- %.5f", f.key.c_str(), f.value, f.halfWidth95);
        qInfo("rms %.3f -> %.4f m, %d iterations", r.rmsBefore_m, r.rmsAfter_m, r.iterations);
        QVERIFY(std::abs(factor(r, "cd_scale") / 1.15 - 1) < 0.01);
        QVERIFY(std::abs(factor(r, "thrust_scale") / 0.95 - 1) < 0.01);
        QVERIFY(std::abs(r.calibrated.options.get(SimulationOptions::ConstantCd) / (0.5 * 1.15) - 1) < 0.01);
        QVERIFY(std::abs(r.calibrated.motorSettings.thrustMultiplier / 0.95 - 1) < 0.01);
    }

    void buildUpHasNoScale()
    {
        QTemporaryDir dir;
        const Design d = readLoftFile(std::string(LOFT_SOURCE_DIR) + "/resources/examples/l2-dual-deploy.loft");
        const FlightLog log = readFlightLog(test::writeSyntheticLog(dir, "l2.csv", d));
        const InputError e = test::expectInputError([&] { calibrateToLog(d, log, CalibrationFit::CdScale); });
        QCOMPARE(QString::fromStdString(e.where().field), QString("drag_model"));
        QVERIFY(e.where().file.find("l2-dual-deploy.loft") != std::string::npos);
        // The thrust scale alone still fits it.
        const CalibrationResult r = calibrateToLog(d, log, CalibrationFit::ThrustScale);
        QVERIFY(std::abs(factor(r, "thrust_scale") - 1) < 0.01);
    }
};

QTEST_GUILESS_MAIN(TestFlightCalibration)
#include "test_flight_calibration.moc"
