#pragma once
// What one simulated flight produces: the summary a flyer reads, the event list, and (optionally)
// a time series on a fixed interval. Values are SI; heights are above the launch site unless
// the name says msl.
#include <string>
#include <vector>

namespace loft {

struct FlightEvent {
    // "launch", "rail_exit", "ignition", "burnout", "separation", "apogee", "deployment",
    // "tumble" (a separated part whose angle of attack passed the tumble angle under power, at
    // the end of the step where it is seen: it flies on, where the main branch's flight fails as
    // FlightFailure::Tumbled), "ground_hit"
    std::string type;
    // The recovery device for "deployment"; the stage for "ignition", "separation" and, in a
    // staged flight, "burnout"; else empty.
    std::string name;
    double time_s = 0;
    double altitude_m = 0;
    double velocity_mps = 0;  // speed at the event
};

struct DeploymentSummary {
    std::string name;
    double time_s = 0, altitude_m = 0, velocity_mps = 0;
    double descentRate_mps = 0;  // vertical speed under this device just before the next event
};

// One row per output time; columns in FlightTimeSeries::columns() order.
struct FlightTimeSeries {
    struct Column { const char* key; const char* unit; const char* label; };
    static const std::vector<Column>& columns();
    std::vector<std::vector<double>> rows;
    int columnIndex(const std::string& key) const;
};

enum class FlightFailure { None, NoMotor, NeverLeftRail, Tumbled, IntegratorFailed, Timeout, Cancelled };
const char* failureKey(FlightFailure f);  // "never_left_rail", ...

struct FlightResult {
    bool ok() const { return failure == FlightFailure::None; }
    FlightFailure failure = FlightFailure::None;
    std::string failureMessage;

    double apogee_m = 0, apogeeMsl_m = 0, timeToApogee_s = 0;
    double maxVelocity_mps = 0, maxMach = 0, maxAcceleration_mps2 = 0;
    double railExitVelocity_mps = 0, railExitTime_s = 0;
    double stabilityRailExit_cal = 0, minStabilityPowered_cal = 0;
    double burnoutTime_s = 0, burnoutAltitude_m = 0;
    double maxRollRate_radps = 0;  // largest |roll rate| before the first deployment, with its sign
    double groundHitVelocity_mps = 0;
    double landingEast_m = 0, landingNorth_m = 0, drift_m = 0;
    double flightTime_s = 0;
    // The apogee the rocket coasts to with no recovery device open: the apogee unless a device
    // opened on the way up (an ejection delay too short), when the free flight is continued on
    // its own from that instant. OpenRocket's "optimum altitude".
    double ballisticApogee_m = 0, timeToBallisticApogee_s = 0;
    // The motor ejection delay that fires at that apogee: from burnout (the end of the thrust
    // curve) to timeToBallisticApogee_s, 0 if the motor still burns there. OpenRocket's
    // "optimum delay".
    double optimumDelay_s() const
    {
        return timeToBallisticApogee_s > burnoutTime_s ? timeToBallisticApogee_s - burnoutTime_s : 0.0;
    }
    // The branch: the uppermost stage's name for the flight from the pad (the main branch).
    std::string branchName;
    // Each part that separated, flown from its separation to the ground, in order of
    // separation (their own branches empty: a part that separates again adds its parts here).
    std::vector<FlightResult> branches;
    std::vector<DeploymentSummary> deployments;
    std::vector<FlightEvent> events;
    FlightTimeSeries series;
    long integratorSteps = 0, rhsEvaluations = 0;
};

// One line for each separated part (r.branches) whose flight failed, naming it, the failure and
// its message; empty when every part flew to the ground. The CLI prints them as warnings: a
// branch's failure is never silent.
std::vector<std::string> branchFailureMessages(const FlightResult& r);

} // namespace loft
