#include "sim/FlightResult.h"

namespace loft {

const std::vector<FlightTimeSeries::Column>& FlightTimeSeries::columns()
{
    static const std::vector<Column> c{
        {"time", "s", "Time"},
        {"altitude", "m", "Altitude"},
        {"vertical_velocity", "m/s", "Vertical velocity"},
        {"total_velocity", "m/s", "Total velocity"},
        {"vertical_acceleration", "m/s2", "Vertical acceleration"},
        {"total_acceleration", "m/s2", "Total acceleration"},
        {"mach", "", "Mach number"},
        {"angle_of_attack", "deg", "Angle of attack"},
        {"thrust", "N", "Thrust"},
        {"mass", "kg", "Mass"},
        {"cg", "m", "CG from nose tip"},
        {"cp", "m", "CP from nose tip"},
        {"stability_margin", "cal", "Stability margin"},
        {"cd", "", "Drag coefficient"},
        {"drag_force", "N", "Drag force"},
        {"east", "m", "Position east"},
        {"north", "m", "Position north"},
        {"downrange", "m", "Downrange distance"},
        {"wind_speed", "m/s", "Wind speed"},
        {"air_density", "kg/m3", "Air density"},
    };
    return c;
}

int FlightTimeSeries::columnIndex(const std::string& key) const
{
    const auto& c = columns();
    for (size_t i = 0; i < c.size(); ++i)
        if (key == c[i].key)
            return static_cast<int>(i);
    return -1;
}

const char* failureKey(FlightFailure f)
{
    switch (f) {
    case FlightFailure::None: return "none";
    case FlightFailure::NoMotor: return "no_motor";
    case FlightFailure::NeverLeftRail: return "never_left_rail";
    case FlightFailure::Tumbled: return "tumbled";
    case FlightFailure::IntegratorFailed: return "integrator_failed";
    case FlightFailure::Timeout: return "timeout";
    case FlightFailure::Cancelled: return "cancelled";
    }
    return "unknown";
}

std::vector<std::string> branchFailureMessages(const FlightResult& r)
{
    std::vector<std::string> out;
    for (const FlightResult& b : r.branches)
        if (!b.ok())
            out.push_back("the separated part '" + b.branchName + "' was not flown to the ground ("
                          + failureKey(b.failure) + "): " + b.failureMessage);
    return out;
}

} // namespace loft
