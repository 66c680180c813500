#pragma once
// Fitting a design to a measured flight: the factors that make its simulated ascent best match the
// log's altitude in the least-squares sense (`loft-cli calibrate`, the app's "Calibrate to this
// flight").
//
// Factors, each multiplying what the design already has:
//  - "cd_scale": both drag scales of a C_D(Mach) table design (SimulationOptions
//    drag_scale_power_off and drag_scale_power_on), or the constant C_D of a constant-C_D design.
//    The component build-up has no scale factor in a design: fitting it is an InputError.
//  - "thrust_scale": the motor's thrust multiplier (MotorSettings::thrustMultiplier).
// Residuals: ascentResiduals (FlightComparison.h), simulated minus measured altitude at every log
// sample from liftoff to the log's apogee. Method: Levenberg-Marquardt (Marquardt 1963, the
// diagonal of J^T J scaled by lambda), the Jacobian by central differences of step kJacobianStep
// in each factor; the flights fly at rtol = min(the design's, kCalibrationRtol) so that the
// differences are not integrator noise.
// Interval: 95 % from the linearised covariance s^2 (J^T J)^-1, s^2 = SSR / (m - n), with the
// normal quantile 1.96 (m is hundreds to thousands of samples). The residuals of a real log are
// correlated in time (model error, not white noise), so this interval is the fit's precision,
// not the factor's uncertainty: it is too narrow for that.
#include "calibration/FlightComparison.h"
#include "model/Design.h"

#include <string>
#include <vector>

namespace loft {

enum class CalibrationFit { CdScale, ThrustScale, Both };

// Step of the central differences (relative, on a factor near 1): large enough that the change of
// altitude (about 0.1 % of the apogee per 1 % of C_D) dwarfs the integrator's error at
// kCalibrationRtol, small enough that the altitude is still linear in the factor over it.
constexpr double kJacobianStep = 0.005;
constexpr double kCalibrationRtol = 1e-7;

struct FittedFactor {
    std::string key;             // "cd_scale" or "thrust_scale"
    double value = 1;            // multiplies the design's own value
    double halfWidth95 = 0;      // the 95 % interval is value -+ halfWidth95
};

struct CalibrationResult {
    std::vector<FittedFactor> factors;
    double rmsBefore_m = 0, rmsAfter_m = 0;  // ascent RMS of the design as given and as fitted
    int samples = 0, iterations = 0;
    bool converged = false;
    Design calibrated;                        // the design with the factors applied
    std::vector<std::string> notes;
};

// The design with `cd` and `thrust` factors applied as above. Throws InputError for a cd factor
// on a build-up design, or a value outside the option's valid range.
Design withCalibrationFactors(const Design& design, double cdScale, double thrustScale);

// Flies the design (resolveDesign, makeFlightSetup) with its series at the comparison's output
// interval and at rtol = min(the design's, maxRtol). Throws InputError from the design's files.
FlightResult flyForComparison(const Design& design, double maxRtol = 1.0);

// Throws InputError: the log has no altitude, the design cannot be flown, a cd fit of a build-up
// design, or fewer ascent samples than factors + 1.
CalibrationResult calibrateToLog(const Design& design, const FlightLog& log, CalibrationFit fit);

} // namespace loft
