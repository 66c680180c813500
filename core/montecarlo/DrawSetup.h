#pragma once
// The flight setup of one Monte Carlo draw.
//
// Full path: a copy of the nominal design with the draw written into it (DispersionPlan::
// applyToDesign) goes through makeFlightSetup with the nominal's references (motor, tables: read
// once by resolveDesign, no file is opened per draw), so a drawn fin span changes aerodynamics
// and mass exactly as an edited one would.
// Reuse path, taken when the plan changes only launch conditions and setup factors
// (!plan.changesRocketOrOptions()), allowReuse, and the draw does not move the flight's timing
// (a drawn burn-time scale on a flight with a separation or a motor lit after launch: its
// staging plan, "at burnout + delay", is made again with the drawn burn times on the full
// path; a thrust scale changes no burnout): the nominal setup is copied, sharing its
// aerodynamic model (immutable, a few ms to build), and only the fields makeFlightSetup derives
// from the launch conditions are rebuilt (site, atmosphere, wind and turbulence, rail), the same
// way. Both paths give the same setup for the same draw (a test flies both and compares).
// On the full path the rocket is built in calm air and the draw's conditions are then applied
// as on the reuse path, so that the turbulence series is generated once per flight (not once per
// body of a staged flight) and may be shortened (turbulenceDuration_s) on both paths.
// Then the setup factors (SetupDispersion) are applied: thrust, burn-time, drag, normal-force,
// CP and parachute perturbations; motor mass scale (total, propellant and mass curve, motor
// re-finalized); rocket dry mass and inertia scale and CG shift.
//
// turbulenceDuration_s (<= 0 means what makeFlightSetup uses, see
// applyLaunchConditions): the length of the turbulence series generated. The series is generated
// sample by sample from its seed, so a shorter one is the same series cut short: a flight that
// ends (including the integrator's last step) before turbulenceDuration_s - 3 samples meets
// exactly the wind it would meet with the full series (generating ten minutes of pink noise
// is a large part of the cost of a short flight).
//
// Throws InputError when the draw makes an invalid rocket or atmosphere (Monte Carlo records it
// as a failed run "invalid_draw").
#include "montecarlo/DispersionPlan.h"
#include "sim/FlightSetup.h"

#include <vector>

namespace loft {

FlightSetup setupForDraw(const ResolvedDesign& nominal, const FlightSetup& nominalSetup, const DispersionPlan& plan,
                         const std::vector<double>& values, bool allowReuse = true,
                         double turbulenceDuration_s = 0);

} // namespace loft
