#include "model/Design.h"

#include "util/PhysicalConstants.h"
#include "util/Angles.h"
#include "util/RelativePath.h"

#include <cmath>

namespace loft {

const std::vector<PropertySpec>& LaunchConditions::specs()
{
    constexpr double deg = kRadiansPerDegree;
    static const std::vector<PropertySpec> s{
        {"rail_length", "Rail length", Quantity::Length, 1.5, 0, 100, false, {}, ""},
        {"rail_angle", "Rail inclination", Quantity::Angle, 0, 0, 45 * deg, false, {},
         "Tilt from vertical"},
        {"rail_azimuth", "Rail azimuth", Quantity::Angle, 0, -360 * deg, 360 * deg, false, {},
         "Direction the rail leans toward, clockwise from north"},
        {"site_elevation", "Site elevation", Quantity::Length, 0, -500, 9000, false, {},
         "Above sea level"},
        {"latitude", "Latitude", Quantity::Angle, 45 * deg, -90 * deg, 90 * deg, false, {}, ""},
        {"longitude", "Longitude", Quantity::Angle, 0, -180 * deg, 180 * deg, false, {}, ""},
        {"use_site_atmosphere", "Use site temperature and pressure", Quantity::Flag, 0, 0, 1,
         false, {}, "Otherwise the standard atmosphere at the site elevation"},
        {"site_temperature", "Site temperature", Quantity::Temperature, kIsaSeaLevelTemperature_K, 150, 350, false,
         {}, ""},
        {"site_pressure", "Site pressure", Quantity::Pressure, kIsaSeaLevelPressure_Pa, 30000, 120000, false, {}, ""},
        {"wind_speed", "Wind speed", Quantity::Speed, 0, 0, 100, false, {}, "Average, at ground"},
        {"wind_from", "Wind from", Quantity::Angle, 0, -360 * deg, 360 * deg, false, {},
         "Direction the wind blows from, clockwise from north"},
        {"turbulence", "Turbulence intensity", Quantity::Ratio, 0, 0, 1, false, {},
         "Standard deviation of wind speed / mean wind speed"},
        {"turbulence_seed", "Turbulence seed", Quantity::Count, 1, 0, 4294967295.0, false, {}, ""},
        {"rail_exit", "Rail exit", Quantity::Choice, 0, 0, 1, false, {"aft_guide", "travel"},
         "aft_guide: when the aft rail guide passes the rail's top (the aft end starts at the rail's "
         "foot); travel: when the rocket has moved one rail length (OpenRocket's launch rod)"},
    };
    return s;
}

const std::vector<PropertySpec>& SimulationOptions::specs()
{
    static const std::vector<PropertySpec> s{
        {"rtol", "Integrator tolerance", Quantity::Ratio, 1e-4, 1e-12, 1e-2, false, {},
         "Relative error per step of the Dormand-Prince integrator"},
        {"max_step", "Maximum time step", Quantity::Time, 0.1, 1e-4, 10, false, {}, ""},
        {"output_interval", "Output interval", Quantity::Time, 0.05, 1e-4, 100, false, {},
         "Spacing of the time-series rows"},
        {"max_time", "Maximum flight time", Quantity::Time, 3600, 1, 1e5, false, {}, ""},
        {"drag_model", "Drag model", Quantity::Choice, 0, 0, 2, false,
         {"buildup", "constant", "table"},
         "Component build-up (OpenRocket techdoc 3.4), a constant C_D, or C_D(Mach) tables"},
        {"constant_cd", "Constant C_D", Quantity::Ratio, 0.5, 0, 10, true, {}, ""},
        {"motor_delay", "Motor ejection delay", Quantity::Time, 0, 0, 100, false, {},
         "After burnout, for recovery set to deploy at ejection"},
        {"drag_scale_power_off", "Power-off drag scale", Quantity::Ratio, 1, 0, 10, true, {},
         "Multiplies the power-off C_D(Mach) table"},
        {"drag_scale_power_on", "Power-on drag scale", Quantity::Ratio, 1, 0, 10, true, {},
         "Multiplies the power-on C_D(Mach) table"},
        {"drag_table_aoa", "Table C_D at angle of attack", Quantity::Choice, 0, 0, 1, false,
         {"grow", "as_given"},
         "grow: the table's C_D grows with angle of attack as the build-up's does; as_given: the "
         "table's C_D at every angle"},
        {"motor_plugged", "Motor plugged", Quantity::Flag, 0, 0, 1, false, {},
         "No ejection charge (OpenRocket's delay 'P'): recovery set to deploy at ejection never "
         "deploys"},
    };
    return s;
}

const std::vector<PropertySpec>& DispersionSettings::specs()
{
    constexpr double deg = kRadiansPerDegree;
    static const std::vector<PropertySpec> s{
        {"enabled", "Default dispersions", Quantity::Flag, 1, 0, 1, false, {},
         "Apply the dispersions below in addition to per-value sigmas"},
        {"runs", "Runs", Quantity::Count, 1000, 1, 1e7, false, {}, ""},
        {"seed", "Seed", Quantity::Count, 1, 0, 4294967295.0, false, {}, ""},
        {"thrust_scale_rel", "Thrust scale", Quantity::Ratio, 0.02, 0, 1, false, {},
         "1-sigma relative thrust error"},
        {"burn_time_scale_rel", "Burn time scale", Quantity::Ratio, 0.02, 0, 1, false, {}, ""},
        {"motor_mass_rel", "Motor mass", Quantity::Ratio, 0.01, 0, 1, false, {}, ""},
        {"rocket_mass_rel", "Rocket mass", Quantity::Ratio, 0.01, 0, 1, false, {}, ""},
        {"rocket_cg", "Rocket CG", Quantity::Length, 0.005, 0, 1, false, {}, ""},
        {"cd_scale_rel", "Drag scale", Quantity::Ratio, 0.05, 0, 1, false, {}, ""},
        {"cna_scale_rel", "Normal force scale", Quantity::Ratio, 0.05, 0, 1, false, {}, ""},
        {"cp_shift", "CP shift", Quantity::Length, 0.005, 0, 1, false, {}, ""},
        {"chute_cd_rel", "Parachute C_D", Quantity::Ratio, 0.05, 0, 1, false, {}, ""},
        {"rail_angle", "Rail inclination", Quantity::Angle, 1 * deg, 0, 10 * deg, false, {}, ""},
        {"rail_azimuth", "Rail azimuth", Quantity::Angle, 5 * deg, 0, 180 * deg, false, {}, ""},
        {"wind_speed", "Wind speed", Quantity::Speed, 1.0, 0, 20, false, {}, ""},
        {"wind_direction", "Wind direction", Quantity::Angle, 10 * deg, 0, 180 * deg, false, {}, ""},
        {"turbulence_realisation", "New turbulence per run", Quantity::Flag, 1, 0, 1, false, {}, ""},
        {"site_temperature", "Site temperature", Quantity::Temperature, 2.0, 0, 50, false, {}, ""},
        {"site_pressure", "Site pressure", Quantity::Pressure, 200, 0, 5000, false, {}, ""},
    };
    return s;
}

Design::Design() : rocket(std::make_unique<Rocket>())
{
    rocket->addChild(std::make_unique<Stage>());
    simulations.push_back(SimulationCase{});
    simulations.back().name = "Simulation 1";
}

Design::Design(const Design& o)
    : rocket(o.rocket ? o.rocket->cloneRocket() : std::make_unique<Rocket>()),
      motorRef(o.motorRef), motor(o.motor), motorSettings(o.motorSettings),
      configuration(o.configuration), configurations(o.configurations), conditions(o.conditions), options(o.options),
      dispersion(o.dispersion), sourcePath(o.sourcePath), simulations(o.simulations),
      activeSimulation(o.activeSimulation)
{
}

Design& Design::operator=(const Design& o)
{
    if (this != &o) {
        Design copy(o);
        *this = std::move(copy);
    }
    return *this;
}

std::string Design::resolvePath(const std::string& p) const
{
    return resolveBeside(p, sourcePath);
}

} // namespace loft
