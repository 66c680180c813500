#pragma once
// A simulated flight beside a measured one (core/flightlog): what `loft-cli compare`, the app's
// differences table and the calibration fit (FlightCalibration.h) all use, so the three agree.
//
// Time: both flights are put at t = 0 at liftoff. The log's liftoff is the reader's
// (FlightLog.h); the simulated liftoff is the last output time at which the rocket is still on
// the pad (altitude 0), so the motor's thrust build-up before it moves counts in neither.
// Velocities are vertical (what a barometric altimeter sees).
#include "flightlog/FlightLog.h"
#include "sim/FlightResult.h"

#include <string>
#include <vector>

namespace loft {

// The output interval a comparison flies at (s): linear interpolation between rows then errs by
// at most a dt^2 / 8 = 0.13 mm at a = 10 g, far below any altimeter's resolution.
constexpr double kComparisonOutputInterval_s = 0.01;
// Width of the local quadratic fit that differentiates a log's altitude when it has no velocity
// column (s): 0.5 s spans 10 samples of a 20 Hz barometric altimeter, enough to average its
// metre-level noise; a quadratic (not a line) keeps the peak at burnout unflattened to first order.
constexpr double kVelocityFitWindow_s = 0.5;

// The simulated flight's altitude and vertical velocity against time from its liftoff.
struct SimulatedTrack {
    std::vector<double> time_s, altitude_m, verticalVelocity_mps;
    double liftoffTime_s = 0;  // flight time of the liftoff
    // Linear interpolation; NaN outside the track.
    double altitudeAt(double t) const;
};
// Requires a result with its series recorded; throws InputError (no series, failed flight).
SimulatedTrack simulatedTrack(const FlightResult& result);

// The log's vertical velocity: its velocity column, else the local quadratic fit's derivative of
// its altitude over kVelocityFitWindow_s. `source` says which.
std::vector<double> measuredVerticalVelocity(const FlightLog& log, std::string* source = nullptr);

// Simulated minus measured altitude at every log sample of the ascent (0 <= t <= the log's
// apogee time) that the simulated track covers.
std::vector<double> ascentResiduals(const FlightLog& log, const SimulatedTrack& track);

struct DescentRateComparison {
    std::string device;
    double measured_mps = 0;   // NaN when the log does not cover that part of the descent
    double simulated_mps = 0;  // the flight's rate under the device just before the next event
};

struct FlightComparison {
    double measuredApogee_m = 0, simulatedApogee_m = 0, apogeeError_pct = 0;  // (sim - log) / log
    double measuredTimeToApogee_s = 0, simulatedTimeToApogee_s = 0, timeToApogeeError_s = 0;
    double measuredMaxVelocity_mps = 0, simulatedMaxVelocity_mps = 0;
    std::string measuredVelocitySource;
    double ascentRms_m = 0;
    int ascentSamples = 0;
    double simulatedLiftoffTime_s = 0;
    // One per deployment of the simulated flight, in order. The measured rate is the slope of a
    // least-squares line through the log's descending samples in the lower half of the altitude
    // band the simulated flight spends under the device (from its opening, or the log's apogee if
    // lower, down to the next opening or the ground): the upper half holds the opening transient.
    std::vector<DescentRateComparison> descentRates;
    std::vector<std::string> notes;
};

// Throws InputError when the log has no altitude or the flight failed / has no series.
FlightComparison compareFlight(const FlightLog& log, const FlightResult& result);

} // namespace loft
