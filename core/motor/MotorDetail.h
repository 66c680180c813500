#pragma once
// What a design knows about its motor beyond the thrust-curve file: where the dry case and the
// propellant sit, the propellant's grains, and a propellant-mass curve for motors whose mass does
// not follow their impulse (hybrids). When a Motor carries a MotorDetail, Motor::massState()
// uses this model instead of the file-only one of Motor.h.
//
// Units: SI. Positions are measured forward from the nozzle end (the motor's aft end), as teams
// and RocketPy give them; Motor converts them to its fore-end convention with its length.
//
// Model (the burn-back of RocketPy's SolidMotor, BATES grains; the method only, written anew):
// - The motor is its dry part (constant mass at dryCg_m, with its own inertia, or a solid
//   cylinder of the motor's diameter and length when none is given) plus the propellant.
// - The propellant left, p(t), is the propellant-mass curve when given (interpolated), else
//   propellant0 * (1 - I(t) / I_total) as in Motor.h.
// - Grains: `count` hollow cylinders of `density`, outer radius R fixed (bonded to the case),
//   burning on the bore and on both ends: a layer of thickness dr on the bore takes the same
//   layer off each end, so the inner radius r and the height h obey dh = -2 dr and
//   p = N rho pi (R^2 - r^2) h. Given p(t), r is solved from that relation (it decreases
//   monotonically in r; bisection to machine precision). The grains' centres stay fixed, one
//   initial height plus one separation apart, around propellantCg_m.
// - Inertia of a hollow grain of mass m about its own centre: roll m (R^2 + r^2) / 2, transverse
//   m (3 (R^2 + r^2) + h^2) / 12; the grains' transverse inertia adds m d^2 of each grain's
//   offset d from the grain set's centre. Without grains the propellant is a solid cylinder of
//   the motor's diameter and length. Everything is combined about the motor's CG (parallel axes).
#include <optional>
#include <vector>

namespace loft {

struct GrainGeometry {
    int count = 0;
    double outerRadius_m = 0, innerRadius_m = 0, height_m = 0, separation_m = 0, density_kgm3 = 0;

    // N rho pi (R^2 - r^2) h, kg.
    double initialMass_kg() const;
    // The inner radius and height once `remaining_kg` of propellant is left (0 .. initial mass),
    // along the burn-back dh = -2 dr.
    struct Burnt { double innerRadius_m, height_m; };
    Burnt burntTo(double remaining_kg) const;
    // Roll and transverse inertia of the grains holding `remaining_kg`, about the grain set's
    // centre, kg m^2.
    void inertia(double remaining_kg, double* ixx, double* iyy) const;
};

struct MotorDetail {
    double dryMass_kg = 0;
    double dryCg_m = 0;                      // from the nozzle end
    std::optional<double> dryIxx_kgm2, dryIyy_kgm2;  // about the dry CG
    double propellantMass_kg = 0;            // loaded
    double propellantCg_m = 0;               // from the nozzle end
    std::optional<GrainGeometry> grains;
    // Optional propellant left against time (s, kg), strictly increasing times.
    std::vector<double> curveTime_s, curveMass_kg;
};

} // namespace loft
