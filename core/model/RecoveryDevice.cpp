#include "model/RecoveryDevice.h"

#include <cmath>

namespace loft {

std::vector<PropertySpec> recoverySpecs(double cd, double surfaceDensity, std::vector<PropertySpec> own)
{
    std::vector<PropertySpec> s{
        {"cd", "Drag coefficient", Quantity::Ratio, cd, 0, 5, true, {}, ""},
        {"deploy_event", "Deploy at", Quantity::Choice, 0, 0, 6, false,
         {"apogee", "altitude", "ejection", "separation", "lower_separation", "launch", "never"},
         "apogee (+ delay); an altitude on the way down; the motor ejection charge of its "
         "stage; its stage's separation, or the separation of the stage below (+ delay); "
         "launch (+ delay); never (stays packed)"},
        {"deploy_delay", "Deploy delay", Quantity::Time, 0, 0, 1000, false, {}, ""},
        {"deploy_altitude", "Deploy altitude", Quantity::Length, 200, 0, 1e5, false, {},
         "Above ground, on the way down (for deploy at altitude)"},
        {"packed_length", "Packed length", Quantity::Length, 0.05, 0, 10, false, {}, ""},
        {"packed_radius", "Packed radius", Quantity::Length, 0.015, 0, 10, false, {}, ""},
    };
    for (auto& o : own)
        s.push_back(std::move(o));
    auto all = withCommonSpecs(surfaceDensity, Quantity::SurfaceDensity, s);
    all[Component::AxialMethodP].defaultValue = static_cast<double>(AxialMethod::Top);
    return all;
}

MassProperties RecoveryDevice::computedMass() const
{
    const double m = materialMass(), L = prop(PackedLength), r = prop(PackedRadius);
    return {m, 0.5 * L, 0.5 * m * r * r, m * (r * r / 4 + L * L / 12)};
}

static const std::vector<PropertySpec>* chuteSpecs()
{
    static const std::vector<PropertySpec> specs = recoverySpecs(0.8, 0.067, {  // ripstop nylon
        {"diameter", "Diameter", Quantity::Length, 0.6, 0, 100, true, {}, ""},
        {"line_count", "Shroud lines", Quantity::Count, 6, 0, 100, false, {}, ""},
        {"line_length", "Line length", Quantity::Length, 0.6, 0, 100, false, {}, ""},
        {"line_density", "Line mass per length", Quantity::LinearDensity, 0.0023, 0, 1, false, {},
         "Linear density of the shroud lines' material"},
    });
    return &specs;
}

Parachute::Parachute() : RecoveryDevice(ComponentType::Parachute, chuteSpecs(), "Parachute") {}

double Parachute::referenceArea() const
{
    return M_PI * 0.25 * diameter() * diameter();
}

double Parachute::materialMass() const
{
    return referenceArea() * prop(DensityP) + prop(LineCount) * prop(LineLength) * prop(LineDensity);
}

static const std::vector<PropertySpec>* streamerSpecs()
{
    static const std::vector<PropertySpec> specs = recoverySpecs(0.6, 0.021, {
        {"strip_length", "Strip length", Quantity::Length, 1.0, 0, 100, true, {}, ""},
        {"strip_width", "Strip width", Quantity::Length, 0.1, 0, 10, true, {}, ""},
    });
    return &specs;
}

Streamer::Streamer() : RecoveryDevice(ComponentType::Streamer, streamerSpecs(), "Streamer") {}

} // namespace loft
