#include "ResultJson.h"

#include "sim/FlightSummaryFields.h"
#include "util/LoftNumbers.h"

#include <cmath>
#include <cstdio>

namespace loft::cli {

namespace {
void writeEvents(JsonWriter& w, const std::vector<FlightEvent>& events)
{
    w.objectArray("events", events, [&](const FlightEvent& e) {
        w.field("type", e.type);
        if (!e.name.empty())
            w.field("name", e.name);
        w.field("time_s", e.time_s);
        w.field("altitude_m", e.altitude_m);
        w.field("velocity_mps", e.velocity_mps);
    });
}
} // namespace

void writeFlightSummaryFields(JsonWriter& w, const FlightResult& r, const std::vector<double>& delays_s)
{
    for (const FlightSummaryField& f : flightSummaryFields())
        if (f.inJson)
            if (const auto v = f.value(r, delays_s))
                w.field(f.key, *v);
    w.objectArray("deployments", r.deployments, [&](const DeploymentSummary& d) {
        w.field("name", d.name);
        w.field("time_s", d.time_s);
        w.field("altitude_m", d.altitude_m);
        w.field("velocity_mps", d.velocity_mps);
        w.field("descent_rate_mps", d.descentRate_mps);
    });
    writeEvents(w, r.events);
    // Every branch of the flight, the main one (the uppermost stage, whose values the keys
    // above give) first, then each separated part in order of separation.
    std::vector<const FlightResult*> branches{&r};
    for (const FlightResult& b : r.branches)
        branches.push_back(&b);
    w.objectArray("branches", branches, [&](const FlightResult* b) {
        w.field("name", b->branchName);
        if (!b->ok()) {  // never silent: the main branch's failure is also the object's own
            w.field("failure", failureKey(b->failure));
            w.field("failure_message", b->failureMessage);
        }
        w.field("apogee_m", b->apogee_m);
        w.field("time_to_apogee_s", b->timeToApogee_s);
        w.field("max_velocity_mps", b->maxVelocity_mps);
        w.field("landing_east_m", b->landingEast_m);
        w.field("landing_north_m", b->landingNorth_m);
        w.field("ground_hit_velocity_mps", b->groundHitVelocity_mps);
        w.field("flight_time_s", b->flightTime_s);
        writeEvents(w, b->events);
    });
}

namespace {
// Rounds away the sign of values that print as zero ("-0.0 m" at the ground).
double unsignedZero(double v)
{
    return std::abs(v) < 0.005 ? 0.0 : v;
}
} // namespace

void printFlightSummaryTable(std::ostream& out, const FlightResult& r, const std::vector<double>& delays_s)
{
    char line[160];
    const auto row = [&](const char* label, double v, const char* unit, const char* fmt = "%10.2f") {
        char num[40];
        std::snprintf(num, sizeof num, fmt, unsignedZero(v));
        std::snprintf(line, sizeof line, "  %-34s %s %s\n", label, num, unit);
        out << line;
    };
    out << "Flight summary\n";
    row("Apogee (above ground)", r.apogee_m, "m", "%10.1f");
    row("Apogee (above sea level)", r.apogeeMsl_m, "m", "%10.1f");
    row("Time to apogee", r.timeToApogee_s, "s");
    row("Max velocity", r.maxVelocity_mps, "m/s", "%10.1f");
    row("Max Mach", r.maxMach, "", "%10.3f");
    row("Max acceleration", r.maxAcceleration_mps2, "m/s^2", "%10.1f");
    row("Rail exit velocity", r.railExitVelocity_mps, "m/s");
    row("Stability at rail exit", r.stabilityRailExit_cal, "cal");
    row("Min stability (powered)", r.minStabilityPowered_cal, "cal");
    row("Burnout time", r.burnoutTime_s, "s");
    row("Burnout altitude", r.burnoutAltitude_m, "m", "%10.1f");
    row("Optimum ejection delay", r.optimumDelay_s(), "s");
    if (const auto pick = chooseEjectionDelay(delays_s, r.optimumDelay_s())) {
        std::string listed;
        for (double d : delays_s)
            listed += (listed.empty() ? "" : ", ") + formatLoftNumber(d);
        const double early = r.optimumDelay_s() - *pick;
        std::snprintf(line, sizeof line, "  Motor delay to pick: %s s of %s s (%.2f s %s apogee)\n",
                      formatLoftNumber(*pick).c_str(), listed.c_str(), std::abs(early), early >= 0 ? "before" : "after");
        out << line;
    }
    for (const auto& d : r.deployments) {
        std::snprintf(line, sizeof line, "  Deployment: %-22s %10.2f s at %.1f m, %.1f m/s; descent %.1f m/s\n",
                      d.name.c_str(), d.time_s, d.altitude_m, d.velocity_mps, d.descentRate_mps);
        out << line;
    }
    row("Ground hit velocity", r.groundHitVelocity_mps, "m/s");
    row("Landing east", r.landingEast_m, "m", "%10.1f");
    row("Landing north", r.landingNorth_m, "m", "%10.1f");
    row("Drift", r.drift_m, "m", "%10.1f");
    row("Flight time", r.flightTime_s, "s");
    for (const FlightResult& b : r.branches) {
        std::snprintf(line, sizeof line, "  Branch %-20s apogee %.1f m at %.2f s; lands %.1f m east, %.1f m north at %.1f m/s, %.2f s\n",
                      b.branchName.c_str(), b.apogee_m, b.timeToApogee_s, b.landingEast_m, b.landingNorth_m,
                      b.groundHitVelocity_mps, b.flightTime_s);
        out << line;
    }
    for (const std::string& m : branchFailureMessages(r))
        out << "  warning: " << m << "\n";
    out << "\nEvents\n";
    for (const auto& e : r.events) {
        std::snprintf(line, sizeof line, "  %8.3f s  %-12s %-18s %9.1f m  %7.1f m/s\n", e.time_s,
                      e.type.c_str(), e.name.c_str(), unsignedZero(e.altitude_m), e.velocity_mps);
        out << line;
    }
}

} // namespace loft::cli
