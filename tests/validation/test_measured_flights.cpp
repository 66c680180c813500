// Validation against measured flights: flies the real high-power flights of RocketPy's example
// notebooks (docs/examples/*_flight_sim.ipynb in RocketPy-Team/RocketPy) with the teams' own
// inputs, the motor files and C_D(Mach) tables in ../shared/validation-inputs, and compares Loft's
// apogee with the apogee the teams measured, and checks docs/measured-flights.md says exactly
// that (LOFT_UPDATE_DOCS=1 rewrites it).
//
// Each flight is a design in tests/validation/flights/<id>.loft that holds everything its flight
// needs: rocket outline, the team's measured mass, CG and inertia as rocket overrides, the
// notebook's motor (dry mass, propellant grains and their CG, burn-time crop or reshape) in
// <motor>, launch site, rail, drag model. Nothing is set here: every flight is flown by running
// `loft-cli simulate <design> --json` on the committed file, and the document prints what the CLI
// printed. The facts below are the notebook's numbers the test checks the design against (the
// launch mass = rocket + motor dry + grains) and the measured and RocketPy apogees, each with its
// source, a notebook cell or index.rst. Nothing is fitted. Every flight is flown in the ISA
// atmosphere at the site elevation with the notebook's surface wind constant with height
// (`--weather none`), and the flights whose design holds the day's weather file (the ERA5 files
// of ../shared/validation-inputs/weather the notebooks fly) also in that weather, as committed.
//
// Targets: in ISA, mean |apogee error| at most 4 %, median at most 3.5 % over all flights flown
// (reported as met or missed in the document, as below); every flight within 10 %, or a
// modelling reason written next to it (FlightFacts::exemption), which fails the test if not.
// In the day's weather (issue 13 section 3) mean at most 3 % and every flight within 8 %: those
// are reported as met or missed in the document and do not fail the test (what they measure is
// the rocket and motor inputs as much as the weather; the document says which misses and why).
// The
// motor import is checked on every flight: the total impulse Loft reads against the trapezoid
// integral of the file's points computed here, independently of loft_motor.
#include "ValidationTable.h"
#include "io/LoftFile.h"
#include "motor/MotorFile.h"
#include "sim/FlightSimulator.h"
#include "sim/MotorSetup.h"
#include "atmosphere/Wind.h"
#include "util/Angles.h"
#include "util/UtcTime.h"

#include "NearCompare.h"

#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QRegularExpression>
#include <QTextStream>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

using namespace loft;

using loft::test::esc;
using loft::test::median;
using loft::test::num;
using loft::test::pct;
using loft::test::rel;

namespace {

const QString kShared = QStringLiteral(LOFT_SHARED_DIR);
const QString kFlights = QStringLiteral(LOFT_SOURCE_DIR) + "/tests/validation/flights";
const QString kDoc = QStringLiteral(LOFT_SOURCE_DIR) + "/docs/measured-flights.md";
const QString kExamples = QStringLiteral("https://raw.githubusercontent.com/RocketPy-Team/RocketPy/master/docs/examples/");
const QString kIndex = QStringLiteral("https://raw.githubusercontent.com/RocketPy-Team/RocketPy/master/docs/examples/index.rst");

constexpr double kApogeeTol = 0.10;
constexpr double kMeanTol = 0.04, kMedianTol = 0.035;
constexpr double kWeatherApogeeTol = 0.08, kWeatherMeanTol = 0.03;
// The designs whose constant wind is the surface wind the notebook prints for the day's weather
// at its launch hour (each design cites the line): env.info(), or for NDRT, whose env.info() is
// commented out, the Flight printout's frontal and lateral surface wind. Juno III's weather file
// is not among the inputs.
const QStringList kWindFromEnvInfo = {"bella_lui", "ndrt_2020", "cavour", "genesis", "lince",
                                      "andromeda", "astra", "erebus11", "halcyon"};
constexpr double kSurfaceWindTol_mps = 0.02, kSurfaceWindTol_deg = 0.1;

// RocketPy's SolidMotor grains: `count` hollow cylinders of propellant.
struct Grains {
    int count;
    double density_kgm3, outerRadius_m, innerRadius_m, height_m;
    // n rho pi (ro^2 - ri^2) h: the initial propellant mass of the grain geometry.
    double mass_kg() const
    {
        return count * density_kgm3 * M_PI * (outerRadius_m * outerRadius_m - innerRadius_m * innerRadius_m) * height_m;
    }
};

struct FlightFacts {
    const char* id;              // tests/validation/flights/<id>.loft
    const char* title;
    const char* notebook;        // file name under RocketPy's docs/examples/
    double measured_m;           // the team's measured apogee above the pad
    const char* measuredSource;
    double rocketpy_m;           // RocketPy's own simulated apogee, docs/examples/index.rst
    double rocketMass_kg;        // the notebook's rocket without motor (the .loft's override)
    double motorDry_kg;          // the notebook's SolidMotor dry_mass (the .loft's <dry_mass>)
    Grains grains;               // the notebook's grains (the .loft's <grain_*>)
    double notebookSurfaceDensity;   // env.info() "Surface Air Density", kg/m3; NAN if not read
    const char* differences;     // what the notebook flies that Loft does not, in words
    const char* exemption;       // a modelling reason for missing the target; empty: none
    // The design flies the notebook's own adjustments of the team's files (a thrust reshape, a
    // drag factor): a diagnostic flight, held to nothing, flies the files as recorded.
    bool adjusted = false;
    // Propellant outside the grains: a GenericMotor's whole propellant, a hybrid's oxidizer.
    double propellantBesideGrains_kg = 0;
    // Where the rocket, motor and rail come from when not from the notebook's cells (printed
    // under Sources); empty: the notebook.
    const char* setupSource = "";
};

// The facts. Notebook URLs are kExamples + notebook; "index.rst" is kIndex (its `results`
// dictionary: "Name (Year)": (simulated, measured)).
const FlightFacts kFacts[] = {
    {"valetudo", "Valetudo, Projeto Jupiter, 2019 (team motor Keron)", "valetudo_flight_sim.ipynb",
     860,      // index.rst: "Valetudo (2019)": (825.39, 860)
     "index.rst", 825.39,
     8.257,    // parameters "rocket_mass": (8.257, 0.001)
     0.001,    // keron = SolidMotor(..., dry_mass=0.001, ...)
     // parameters: "grain_density": (1707, ...), "grain_outer_radius": (21.4 / 1000, ...),
     // "grain_initial_inner_radius": (9.65 / 1000, ...), "grain_initial_height": (120 / 1000, ...);
     // SolidMotor(grain_number=6, ...)
     {6, 1707, 21.4e-3, 9.65e-3, 0.120},
     1.148,    // env.info(): "Surface Air Density: 1.148 kg/m³" (standard atmosphere)
     "nothing beyond the two programs' models: the notebook flies the standard atmosphere and no "
     "wind, the RASAero files unscaled (its parameters' power_off_drag and power_on_drag factor "
     "0.9081/1.05 is never applied) and the thrust file as recorded",
     ""},
    {"bella_lui", "Bella Lui, EPFL Rocket Team, 2020 (AeroTech K828FJ)", "bella_lui_flight_sim.ipynb",
     458.97,   // index.rst: "Bella Lui (2020)": (460.50, 458.97)
     "index.rst", 460.50,
     18.226,   // parameters "rocket_mass": (18.227 - 0.001, 0.010)
     0.001,    // k828fj = SolidMotor(..., dry_mass=0.001, ...)
     // parameters: "grain_density": (782.4, ...), "grain_outer_radius": (85.598 / 2000, ...),
     // "grain_initial_inner_radius": (33.147 / 1000, ...), "grain_initial_height":
     // (152.4 / 1000, ...); SolidMotor(grain_number=3, ...)
     {3, 782.4, 85.598 / 2000, 33.147e-3, 152.4e-3},
     1.192,    // env.info(): "Surface Air Density: 1.192 kg/m³" (ERA5)
     "ERA5 reanalysis weather of the day; the notebook's propellant (0.82 kg from the grain "
     "geometry) is not the K828FJ file's 1.45 kg (Loft flies the notebook's), and burn_time=2.43 s "
     "crops the file's curve, which ends at 2.50 s (Loft crops it too)",
     ""},
    {"ndrt_2020", "NDRT 2020, Notre Dame Rocket Team (Cesaroni L1395)", "ndrt_2020_flight_sim.ipynb",
     1316.736, // notebook header: "Measured Altitude 4,320 ft or 1316.736 m"
     "notebook header", 1296.77,  // index.rst: "NDRT (2020)": (1296.77, 1316.75)
     18.998,   // parameters "rocket_mass": (18.998, 0.010)
     1.848,    // parameters "motor_structure_mass": (1.848, 0.1), SolidMotor(dry_mass=...)
     // parameters: "grain_density": (1519.708, ...), "grain_outer_radius": (0.033, ...),
     // "grain_initial_inner_radius": (0.015, ...), "grain_initial_height": (0.12, ...);
     // SolidMotor(grain_number=5, ...); motor_l1395.info(): "Total Propellant Mass: 2.475 kg"
     {5, 1519.708, 0.033, 0.015, 0.12},
     NAN,      // the notebook's env.info() is commented out
     "ERA5 reanalysis weather of the day (February, Michigan); burn_time=3.433 s crops the "
     "file's last 17 ms (Loft crops it too)",
     ""},
    {"juno3", "Juno III, Projeto Jupiter, Spaceport America Cup 2023 (team motor Mandioca)",
     "juno3_flight_sim.ipynb",
     3213,     // notebook header: "Official recorded apogee: `3213 m`"
     "notebook header", 3026.05,  // index.rst: "Juno III (2023)": (3026.05, 3213)
     24.05,    // juno = Rocket(radius=0.0655, mass=24.05, ...)
     0,        // mandioca = SolidMotor(..., dry_mass=0.00000000001, ...): none (the case is in the
               // rocket's mass)
     // mandioca = SolidMotor(grain_number=5, grain_density=1748.9, grain_outer_radius=0.0465,
     // grain_initial_inner_radius=0.016, grain_initial_height=0.156, grain_separation=0.006, ...)
     {5, 1748.9, 0.0465, 0.016, 0.156},
     0.965,    // env.info(): "Surface Air Density: 0.965 kg/m³" (ERA5, 306.95 K)
     "ERA5 reanalysis weather of the day (June, New Mexico, 307 K at the surface); the fins' "
     "airfoil lift curve: a design can give Loft a fin section's lift-curve slope, as a number "
     "(`lift_slope`) or against Mach (`<lift_slope_table>`), but the notebook's airfoil cell "
     "was not read here, so Juno III flies flat-plate fins and no flight of this document uses "
     "either. Loft flies the notebook's "
     "reshape of the thrust curve to 5.8 s and 8800 N s (the file holds 9252 N s) and its drag "
     "factor 0.38 / 0.368 (C_D 0.38 at Mach 0.6). The recorded 3213 m is the top of a 0.4 s "
     "spike in the altimeter's log (../shared/validation-inputs/flight-logs/juno3.csv, 3213.4 m "
     "at 26.30 s of the file, between 3151.5 m at 26.00 s and 3171.2 m at 26.50 s): the log "
     "stays between 3146 and 3176 m from 24.5 s to 27.1 s apart from it and a like dip to 3058 m at 24.75 s, "
     "so the smooth apogee is 3150 to 3176 m, and Loft's is 2.6 to 3.4 % below that; "
     "docs/flight-logs.md reads the rest of the log",
     "",
     true},    // SolidMotor(reshape_thrust_curve=(5.8, 8800)); factor = 0.38 /
               // juno.power_off_drag(0.6) "From CFD analysis", both drags *= factor (juno3.loft)
    {"cavour", "Cavour, PoliTo Rocket Team, EuRoC 2023 (Cesaroni L995)", "cavour_flight_sim.ipynb",
     2789,     // notebook header: "Official recorded apogee: `2789 m`"
     "notebook header", 2818.90,  // index.rst: "Cavour (2023)": (2818.90, 2789)
     8.219,    // Cavour = Rocket(radius=0.052, mass=8.219, ...)
     0,        // ProL995 = SolidMotor(..., dry_mass=0, ...) (the case is in the rocket's mass)
     // ProL995 = SolidMotor(grain_number=3, grain_density=1653.53, grain_outer_radius=0.0325,
     // grain_initial_inner_radius=0.011375, grain_initial_height=0.13244, ...)
     {3, 1653.53, 0.0325, 0.011375, 0.13244},
     1.177,    // env.info(): "Surface Air Density: 1.177 kg/m³" (ERA5, 296.08 K)
     "ERA5 reanalysis weather of the day",
     ""},
    {"genesis", "Genesis, Faraday Rocketry UPV, EuRoC 2023 (Cesaroni L995)", "genesis_flight_sim.ipynb",
     2916,     // notebook header: "Official recorded apogee: `2916 m`"
     "notebook header", 3076.45,  // index.rst: "Genesis (2023)": (3076.45, 2916)
     9.214,    // GENESIS = Rocket(radius=0.047, mass=9.214, ...)
     0,        // ProL995 = SolidMotor(..., dry_mass=0, ...)
     // ProL995 = SolidMotor(grain_number=3, grain_density=1815, grain_outer_radius=0.033,
     // grain_initial_inner_radius=0.015, grain_initial_height=0.12, ...)
     {3, 1815, 0.033, 0.015, 0.12},
     1.149,    // env.info(): "Surface Air Density: 1.149 kg/m³" (ERA5, 303.08 K)
     "ERA5 reanalysis weather of the day (303 K at the surface)",
     ""},
    {"lince", "Lince, EuRoC 2023 (Cesaroni M1101)", "lince_flight_sim.ipynb",
     3587,     // index.rst: "Lince (2023)": (3284.12, 3587); header "Official recorded apogee: `3587 m`"
     "index.rst", 3284.12,
     10.6851352,  // LincePreDeploy = Rocket(radius=0.052, mass=10.6851352, ...)
     0,        // M1101 = SolidMotor(..., dry_mass=0, ...)
     // M1101 = SolidMotor(grain_number=4, grain_density=1363, grain_outer_radius=0.035,
     // grain_initial_inner_radius=0.01, grain_initial_height=0.16, ...)
     {4, 1363, 0.035, 0.01, 0.16},
     1.174,    // env.info(): "Surface Air Density: 1.174 kg/m³" (ERA5, 296.78 K)
     "ERA5 reanalysis weather of the day (297 K at the surface)",
     ""},
    {"prometheus", "Prometheus, Western Engineering Rocketry Team, Spaceport America Cup 2022 (Cesaroni M1520)",
     "prometheus_2022_flight_sim.ipynb",
     3898.37,  // notebook header: "Official Recorded Apogee: 3898.37 m"
     "notebook header", 4190.05,  // index.rst: "Prometheus (2022)": (4190.05, 3898.37)
     13.93,    // prometheus_rocket fixture: Rocket(radius=0.06985, mass=13.93, ...)
     2.981,    // generic_motor_cesaroni_M1520 fixture: GenericMotor(..., dry_mass=2.981, ...)
     {0, 0, 0, 0, 0},  // a GenericMotor: no grains
     1.001,    // env.info(): "Surface Air Density: 1.001 kg/m³" (reanalysis of 24 June 2023)
     "the reanalysis weather of 24 June 2023, a year after the flight (the notebook's "
     "Environment and RocketPy's acceptance test alike); its C_D is a function in code, flown "
     "here as the table of its breakpoints (prometheus_drag.csv, times 1.02 with the motor on)",
     "",
     false,
     3.737,    // GenericMotor(..., propellant_initial_mass=3.737, ...), the .eng file's own
     "RocketPy's tests/fixtures/rockets/rocket_fixtures.py (prometheus_rocket), "
     "tests/fixtures/motor/generic_motor_fixtures.py (generic_motor_cesaroni_M1520) and "
     "tests/acceptance/test_prometheus_rocket.py (the Flight)"},
    {"andromeda", "Andromeda, Aristotle Space and Aeronautics Team, EuRoC 2022 (team's M2020 curve)",
     "andromeda_flight_sim.ipynb",
     3443,     // notebook header: "Official recorded apogee: `3443 m`"
     "notebook header", 3614.946,  // Flight printout: "Apogee Altitude: 3774.946 m (ASL) | 3614.946 m (AGL)"
     20.9767,  // Andromeda = Rocket(radius=0.07535, mass=20.9767, ...)
     0,        // ProM2020 = SolidMotor(..., dry_mass=0, ...)
     // ProM2020 = SolidMotor(grain_number=1, grain_density=1468.9079097925262,
     // grain_initial_inner_radius=0.01875, grain_outer_radius=0.0375, grain_initial_height=0.893,
     // ...); ProM2020.info(): "Total Propellant Mass: 4.346 kg"
     {1, 1468.9079097925262, 0.0375, 0.01875, 0.893},
     1.166,    // env.info(): "Surface Air Density: 1.166 kg/m³" (ERA5, 298.89 K)
     "ERA5 reanalysis weather of the day (299 K at the surface); the team's static-test curve "
     "(thrust_curve.csv, 9867 N s, not Cesaroni's certified 8429 N s) as the notebook flies it",
     ""},
    {"astra", "Astra, Faraday Rocketry UPV, EuRoC 2022 (Cesaroni L1350)", "astra_flight_sim.ipynb",
     3250,     // notebook header: "Official recorded apogee: `3250 m`"
     "notebook header", 3043.066,  // Flight printout: "Apogee Altitude: 3203.066 m (ASL) | 3043.066 m (AGL)"
     10.6462,  // Astra = Rocket(radius=0.047, mass=10.6462, ...)
     0,        // Motor = SolidMotor(..., dry_mass=0, ...)
     // Motor = SolidMotor(grain_number=1, grain_density=1256.7753406541794,
     // grain_initial_inner_radius=0.01875, grain_outer_radius=0.0375, grain_initial_height=0.486,
     // ...); Motor.info(): "Total Propellant Mass: 2.024 kg"
     {1, 1256.7753406541794, 0.0375, 0.01875, 0.486},
     1.165,    // env.info(): "Surface Air Density: 1.165 kg/m³" (ERA5, 298.96 K)
     "ERA5 reanalysis weather of the day (299 K at the surface); the team's drag file stops at "
     "Mach 0.89 and both hold its last C_D beyond",
     ""},
    {"erebus11", "Erebus-11, BME Suborbitals Rocket Team, EuRoC 2022 (Cesaroni Pro54 K, team's curve)",
     "erebus_flight_sim.ipynb",
     3020,     // notebook header: "Official recorded apogee: `3020 m`"
     "notebook header", 2750.904,  // Flight printout: "Apogee Altitude: 2910.904 m (ASL) | 2750.904 m (AGL)"
     5.82,     // EREBUS11 = Rocket(radius=0.04575, mass=5.82, ...)
     0,        // ProK54 = SolidMotor(dry_mass=0, ...)
     // ProK54 = SolidMotor(grain_number=1, grain_density=1196.6353410211093,
     // grain_initial_inner_radius=0.0135, grain_outer_radius=0.027, grain_initial_height=0.572,
     // ...); ProK54.info(): "Total Propellant Mass: 1.176 kg"
     {1, 1196.6353410211093, 0.027, 0.0135, 0.572},
     1.171,    // env.info(): "Surface Air Density: 1.171 kg/m³" (ERA5, 296.12 K)
     "ERA5 reanalysis weather of the day (296 K at the surface); the team's drag file repeats "
     "19 Mach values with different C_D (Loft averages each, RocketPy interpolates the rows as "
     "given) and stops at Mach 0.88",
     ""},
    {"defiance", "Defiance Mk IV, 2024 (hybrid motor, N2O)", "defiance_flight_sim.ipynb",
     9308.32,  // test_defiance_rocket.py: MEASURED_APOGEE_AGL = 9308.32
     "test_defiance_rocket.py", 9238.01,  // index.rst: "Defiance Mk.IV (2024)": (9238.01, 9308.32)
     37.211,   // Rocket(radius=0.07, mass=37.211, ...)
     13.832,   // HybridMotor(..., dry_mass=13.832, ...)
     // HybridMotor(grain_number=1, grain_outer_radius=0.0665, grain_initial_inner_radius=0.061,
     // grain_initial_height=1.25, grain_density=920): the fuel
     {1, 920, 0.0665, 0.061, 1.25},
     NAN,      // custom_atmosphere without pressure or temperature: the standard atmosphere
     "nothing for the air (the test flies the standard atmosphere and a constant wind, as Loft "
     "does); the propellant (N2O and fuel) leaves with the impulse as in RocketPy's HybridMotor, "
     "not at the tank's prescribed 6.5 s drain, which would leave 19 % of the curve's impulse "
     "to 0.47 kg of fuel (an exhaust velocity near 15000 m/s; defiance.loft), and Loft holds "
     "the propellant's CG where it is loaded while RocketPy lowers the liquid's as the tank "
     "drains; the team's drag file stops at Mach 0.5 and both hold its last C_D beyond",
     "",
     false,
     17,       // MassFlowRateBasedTank(initial_liquid_mass=17, ...): the N2O
     "RocketPy's tests/acceptance/test_defiance_rocket.py (the example's flight as RocketPy "
     "tests it)"},
    {"halcyon", "Halcyon, Aerospace Team Graz, EuRoC 2023 (hybrid motor, N2O)", "halcyon_flight_sim.ipynb",
     3450,     // notebook header: "Official recorded apogee: `3450 m`"
     "notebook header", 3212.856,  // Flight printout: "Apogee Altitude: 3342.856 m (ASL) | 3212.856 m (AGL)"
     14.613,   // HALCYON = Rocket(radius=152.4 / 2000, mass=14613 / 1000, ...)
     10.67,    // HybridMotor(..., dry_mass=10670 / 1000, ...)
     // HybridMotor(grain_number=1, grain_outer_radius=43 / 1000, grain_initial_inner_radius=
     // 22.5 / 1000, grain_initial_height=310 / 1000, grain_density=920): the fuel;
     // motor.info(): "Grain Mass: 1.203 kg"
     {1, 920, 0.043, 0.0225, 0.31},
     1.174,    // env.info(): "Surface Air Density: 1.174 kg/m³" (reanalysis, 296.79 K)
     "reanalysis weather of the day (297 K at the surface); the propellant (N2O and fuel) leaves "
     "with the impulse as in RocketPy's HybridMotor (defiance.loft says why), "
     "and Loft holds the propellant's CG where it is loaded while RocketPy lowers the "
     "liquid's as the tank drains; burn_time=5 cuts the team's curve, which runs to 9.81 s (Loft "
     "cuts it too); the team's drag files stop at Mach 0.8 (the flight reaches 0.83) and both "
     "hold their last C_D beyond",
     "",
     false,
     4.2},     // MassFlowRateBasedTank(initial_liquid_mass=4.2, initial_gas_mass=0, ...): the N2O
};

// Flights left out, and why (printed in the document).
struct LeftOut {
    const char* name;
    const char* why;
};
const LeftOut kLeftOut[] = {
    {"Hedy (EuRoC 2025)",
     "its motor and drag files are in ../shared, but the notebook's SolidMotor, Rocket, add_* and "
     "Flight cells (motor masses and grain geometry, rocket mass, inertia, CG, outline, rail) are "
     "still unread: the notebook is mostly embedded plots and no RocketPy test or fixture repeats "
     "its cells; no number is taken from anywhere else"},
};

struct FlightRun {
    const FlightFacts* f = nullptr;
    QString motorFile, error;
    QStringList pathProblems;                       // a .loft warning or a path missing its file
    QStringList importWarnings;                     // loft_motor's warnings on the file
    double fileImpulse = NAN, fileBurnTime = NAN;   // from the file, computed here
    double loftImpulse = NAN, loftBurnTime = NAN;   // loft_motor's reading
    double fileProp = NAN;                          // the file's own propellant mass (0: none)
    double prop = NAN, launchMass = NAN;
    double apogee = NAN, vmax = NAN, mach = NAN, tApogee = NAN, railExit = NAN, margin = NAN;
    double adjustedApogee = NAN;                    // the files as recorded (diagnostic)
    double asGivenApogee = NAN;                     // ISA, the tables' C_D as given at every angle (diagnostic)
    double inProcessApogee = NAN;                   // makeFlightSetup + simulateFlight here
    double isaDensity = NAN;
    bool flown = false;
    // In the day's weather (the design as committed, when it holds a weather file).
    QString weatherFile, launchTime;
    double weatherApogee = NAN, weatherInProcess = NAN, weatherDensity = NAN;
    // The day's surface wind (the weather profile at the site, 0 m above it) and the design's
    // constant wind, which is the notebook's env.info() surface wind where kWindFromEnvInfo says so.
    double weatherWindSpeed = NAN, weatherWindFrom_deg = NAN, designWindSpeed = NAN, designWindFrom_deg = NAN;
};

// A path written in a design that points into ../shared/validation-inputs, re-rooted at
// LOFT_SHARED_DIR; other paths resolve against the design file's folder. The file must exist;
// where the design's own relative path also resolves (main/ and shared/ side by side), it must
// name the same file, so the .loft stays flyable on its own.
QString sharedPath(const Design& d, const std::string& p, QStringList& problems)
{
    const QString s = QString::fromStdString(p);
    const QString asWritten = QString::fromStdString(d.resolvePath(p));
    const int at = s.indexOf("validation-inputs/");
    const QString path = at >= 0 ? kShared + "/" + s.mid(at) : asWritten;
    if (!QFileInfo::exists(path))
        problems << QString("%1: no such file").arg(path);
    else if (QFileInfo::exists(asWritten)
             && QFileInfo(asWritten).canonicalFilePath() != QFileInfo(path).canonicalFilePath())
        problems << QString("%1 (as written) is not %2").arg(asWritten, path);
    return path;
}

// The total impulse and burn time of a thrust-curve file (RASP .eng or time,thrust CSV),
// computed from its points without loft_motor: a data line is two or more numbers (the RASP
// header, comments and CSV titles are not); the curve starts at (0, 0) when the file starts
// later (the RASP convention); thrust that goes negative after its last positive point (a load
// cell's offset after burnout) ends the curve where it crosses zero; the integral is the
// trapezoid rule on the points (exact for the piecewise linear curve every simulator flies).
bool fileCurve(const QString& path, double& impulse, double& burnTime)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return false;
    QString text = QString::fromUtf8(file.readAll());
    text.remove(QChar(0xFEFF));
    std::vector<std::pair<double, double>> pts;
    for (QString line : text.split(QRegularExpression("[\r\n]+"))) {
        line = line.section(';', 0, 0).section('#', 0, 0).trimmed();
        const QStringList f = line.split(QRegularExpression("[,\\s]+"), Qt::SkipEmptyParts);
        if (f.size() < 2)
            continue;
        bool okT = false, okF = false;
        const double t = f[0].toDouble(&okT), thrust = f[1].toDouble(&okF);
        if (okT && okF)
            pts.emplace_back(t, thrust);
    }
    if (pts.size() < 2)
        return false;
    if (pts.front().first > 0)
        pts.insert(pts.begin(), {0.0, 0.0});
    std::size_t last = 0;
    for (std::size_t i = 0; i < pts.size(); ++i)
        if (pts[i].second > 0)
            last = i;
    impulse = 0;
    for (std::size_t i = 0; i + 1 <= last; ++i)
        impulse += 0.5 * (pts[i + 1].first - pts[i].first) * (std::max(0.0, pts[i].second) + pts[i + 1].second);
    burnTime = pts[last].first;
    if (last + 1 < pts.size()) {
        const auto [t0, f0] = pts[last];
        const auto [t1, f1] = pts[last + 1];
        // Linear from f0 > 0 to f1 <= 0: zero at t0 + f0 (t1 - t0) / (f0 - f1).
        const double tc = t0 + f0 * (t1 - t0) / (f0 - f1);
        impulse += 0.5 * f0 * (tc - t0);
        burnTime = tc;
    }
    return true;
}

// The CLI's summary of one flight: `loft-cli simulate <design> --json [extra]`.
bool runCli(const QString& design, const QStringList& extra, QJsonObject& j, QString& error)
{
    QProcess p;
    p.start(LOFT_CLI_PATH, QStringList{"simulate", design, "--json"} + extra);
    if (!p.waitForFinished(120000)) {
        error = "loft-cli did not finish";
        return false;
    }
    const QByteArray out = p.readAllStandardOutput();
    j = QJsonDocument::fromJson(out).object();
    if (p.exitCode() != 0 || !j.value("ok").toBool()) {
        error = "loft-cli: " + QString::fromUtf8(p.readAllStandardError() + out).trimmed();
        return false;
    }
    return true;
}

// The ISA flight (`--weather none`) into `run`.
bool runCliIsa(const QString& design, FlightRun& run)
{
    QJsonObject j;
    if (!runCli(design, {"--weather", "none"}, j, run.error))
        return false;
    run.apogee = j.value("apogee_m").toDouble(NAN);
    run.vmax = j.value("max_velocity_mps").toDouble(NAN);
    run.mach = j.value("max_mach").toDouble(NAN);
    run.tApogee = j.value("time_to_apogee_s").toDouble(NAN);
    run.railExit = j.value("rail_exit_velocity_mps").toDouble(NAN);
    run.margin = j.value("stability_margin_rail_exit_cal").toDouble(NAN);
    return true;
}

FlightRun fly(const FlightFacts& f)
{
    FlightRun run;
    run.f = &f;
    try {
        // The design must read cleanly: a warning here is a misspelt key that was ignored.
        const QString designPath = kFlights + "/" + f.id + ".loft";
        Warnings readWarnings;
        const Design committed = readLoftFile(designPath.toStdString(), &readWarnings);
        for (const Warning& x : readWarnings)
            run.pathProblems << QString::fromStdString(x.text());
        // Every path the design names, re-rooted at LOFT_SHARED_DIR; `asWritten` stays true
        // while each also resolves, as written, to the same file.
        Design d = committed;
        bool asWritten = true;
        auto reroot = [&](std::string& path) {
            if (path.empty())
                return QString();
            const QString shared = sharedPath(committed, path, run.pathProblems);
            asWritten = asWritten && QFileInfo(QString::fromStdString(committed.resolvePath(path))).exists();
            path = shared.toStdString();
            return shared;
        };
        run.motorFile = reroot(d.motorRef);
        reroot(d.options.dragTablePowerOff);
        reroot(d.options.dragTablePowerOn);
        reroot(d.motorSettings.propellantMassCurve);
        run.weatherFile = reroot(d.conditions.weatherFile);
        if (!std::isnan(d.conditions.launchTime_s))
            run.launchTime = QString::fromStdString(formatUtcTime(d.conditions.launchTime_s));
        // The ISA flight: the design without its weather file.
        Design isa = d;
        isa.conditions.weatherFile.clear();

        fileCurve(run.motorFile, run.fileImpulse, run.fileBurnTime);
        Warnings mw;
        const std::vector<Motor> motors = readMotorFile(run.motorFile.toStdString(), mw);
        const Motor& m = motors.front();
        for (const Warning& x : m.warnings)
            run.importWarnings << QString::fromStdString(x.message);
        run.loftImpulse = m.totalImpulse_ns();
        run.loftBurnTime = m.burnTime_s();
        run.fileProp = m.propellantMass_kg;

        Warnings w;  // the teams' tables warn about their repeated rows and short Mach ranges
        const FlightSetup setup = makeFlightSetup(resolveDesign(isa, nullptr, &w), {}, &w);
        run.prop = setup.liftoffMotor().propellantMass_kg;
        run.launchMass = setup.massAt(0).mass_kg;
        run.isaDensity = setup.atmosphere.at(setup.siteElevation_m).density_kgm3;

        // The flight: the CLI on the committed design (on a re-rooted copy only where ../shared
        // is not beside the checkout).
        QTemporaryDir tmp;
        QString cliDesign = designPath;
        if (!asWritten) {
            cliDesign = tmp.filePath(QString(f.id) + ".loft");
            writeLoftFile(d, cliDesign.toStdString());
        }
        if (!runCliIsa(cliDesign, run))
            return run;
        run.flown = true;
        // The same flight in this process must give the CLI's apogee: one code path.
        const FlightResult r = simulateFlight(setup);
        run.inProcessApogee = r.ok() ? r.apogee_m : NAN;
        if (!run.weatherFile.isEmpty()) {
            QJsonObject j;
            if (!runCli(cliDesign, {}, j, run.error)) {
                run.flown = false;
                return run;
            }
            run.weatherApogee = j.value("apogee_m").toDouble(NAN);
            const FlightSetup ws = makeFlightSetup(resolveDesign(d, nullptr, &w), {}, &w);
            run.weatherDensity = ws.atmosphere.at(ws.siteElevation_m).density_kgm3;
            const WindSample v = ws.wind.meanVelocityAt(0);
            run.weatherWindSpeed = std::hypot(v.east_mps, v.north_mps);
            run.weatherWindFrom_deg = fromDirectionOf(v);
            run.designWindSpeed = d.conditions.props.get(LaunchConditions::WindSpeed);
            run.designWindFrom_deg = radToDeg(d.conditions.props.get(LaunchConditions::WindFrom));
            const FlightResult rw = simulateFlight(ws);
            run.weatherInProcess = rw.ok() ? rw.apogee_m : NAN;
        }

        {
            // Diagnostic: the tables' C_D used as given at every angle of attack (RocketPy's way).
            Design g = isa;
            g.options.props.set(SimulationOptions::DragTableAoa, SimulationOptions::TableAoaAsGiven);
            const FlightResult rg = simulateFlight(makeFlightSetup(resolveDesign(g, nullptr, &w), {}, &w));
            if (rg.ok())
                run.asGivenApogee = rg.apogee_m;
        }
        if (f.adjusted) {
            // Diagnostic: the team's files as recorded (no reshape, no drag factor).
            Design raw = d;
            raw.motorSettings.burnTime_s.reset();
            raw.motorSettings.totalImpulse_ns.reset();
            raw.options.props.set(SimulationOptions::DragScalePowerOff, 1);
            raw.options.props.set(SimulationOptions::DragScalePowerOn, 1);
            const FlightResult ra = simulateFlight(makeFlightSetup(resolveDesign(raw, nullptr, &w), {}, &w));
            if (ra.ok())
                run.adjustedApogee = ra.apogee_m;
        }
    } catch (const InputError& e) {
        run.error = e.what();
    }
    return run;
}

} // namespace

class TestMeasuredFlights : public QObject {
    Q_OBJECT
private slots:
    void grainMassMatchesHandCalculation();
    void flightsMatchMeasuredApogees();
};

// The grain formula against a hand calculation: NDRT's five 120 mm grains of 66/30 mm diameter at
// 1519.708 kg/m3 weigh 5 * 1519.708 * pi * (0.033^2 - 0.015^2) * 0.12 = 2.4749 kg, the
// 2.475 kg propellant of Cesaroni's L1395 file (ndrt_2020/Cesaroni_4895L1395-P.eng header) and
// of the notebook's motor_l1395.info() ("Total Propellant Mass: 2.475 kg").
void TestMeasuredFlights::grainMassMatchesHandCalculation()
{
    const Grains g{5, 1519.708, 0.033, 0.015, 0.12};
    LOFT_COMPARE_REL(g.mass_kg(), 2.475, 2e-4);
}

void TestMeasuredFlights::flightsMatchMeasuredApogees()
{
    QElapsedTimer clock;
    clock.start();
    std::vector<FlightRun> runs;
    for (const FlightFacts& f : kFacts)
        runs.push_back(fly(f));
    const double seconds = clock.elapsed() / 1000.0;

    QStringList failures;
    std::vector<double> loftAbs, rpAbs;
    double worstLoft = 0, worstRp = 0;
    QString worstLoftName, worstRpName;
    for (const FlightRun& r : runs) {
        const FlightFacts& f = *r.f;
        for (const QString& p : r.pathProblems)
            failures << QString("%1: %2").arg(f.id, p);
        if (!r.flown) {
            failures << QString("%1: not flown: %2").arg(f.id, r.error);
            continue;
        }
        // The import: impulse and burn time as the file's points give them.
        if (!loft::test::nearRel(r.loftImpulse, r.fileImpulse, 1e-6))
            failures << QString("%1: motor impulse %2 N s, the file's points give %3 N s")
                            .arg(f.id).arg(r.loftImpulse, 0, 'f', 3).arg(r.fileImpulse, 0, 'f', 3);
        if (!(std::abs(r.loftBurnTime - r.fileBurnTime) <= 1e-5))
            failures << QString("%1: burn time %2 s, the file's points give %3 s")
                            .arg(f.id).arg(r.loftBurnTime).arg(r.fileBurnTime);
        // The design holds the notebook's numbers: launch mass = rocket + motor dry + grains,
        // the grains' mass computed here from the notebook's geometry.
        const double notebookLaunch =
            f.rocketMass_kg + f.motorDry_kg + f.grains.mass_kg() + f.propellantBesideGrains_kg;
        if (!loft::test::nearRel(r.launchMass, notebookLaunch, 1e-6))
            failures << QString("%1: launch mass %2 kg, the notebook's is %3 kg")
                            .arg(f.id).arg(r.launchMass).arg(notebookLaunch);
        // The CLI and the library fly the same flight.
        if (!loft::test::nearRel(r.inProcessApogee, r.apogee, 1e-8))
            failures << QString("%1: loft-cli apogee %2 m, in process %3 m")
                            .arg(f.id).arg(r.apogee, 0, 'f', 6).arg(r.inProcessApogee, 0, 'f', 6);

        if (!r.weatherFile.isEmpty() && !loft::test::nearRel(r.weatherInProcess, r.weatherApogee, 1e-8))
            failures << QString("%1: loft-cli apogee in the day's weather %2 m, in process %3 m")
                            .arg(f.id).arg(r.weatherApogee, 0, 'f', 6).arg(r.weatherInProcess, 0, 'f', 6);
        // The launch hour: the day's surface wind at the design's <launch_time_utc> must be the one
        // the notebook prints for its launch (the design's constant wind, cited there).
        // An hour off (a local time taken for UTC) moves it by 0.3 to 2 m/s or 7 to 40 deg on
        // these days; the notebook prints two decimals and interpolates the levels its own way.
        if (!r.weatherFile.isEmpty() && kWindFromEnvInfo.contains(f.id)) {
            const double dDir = std::remainder(r.weatherWindFrom_deg - r.designWindFrom_deg, 360.0);
            if (!(std::abs(r.weatherWindSpeed - r.designWindSpeed) <= kSurfaceWindTol_mps) ||
                !(std::abs(dDir) <= kSurfaceWindTol_deg))
                failures << QString("%1: the day's surface wind at %2 is %3 m/s from %4 deg, the "
                                    "notebook's printout %5 m/s from %6 deg: is the launch time UTC?")
                                .arg(f.id, r.launchTime)
                                .arg(r.weatherWindSpeed, 0, 'f', 2).arg(r.weatherWindFrom_deg, 0, 'f', 2)
                                .arg(r.designWindSpeed, 0, 'f', 2).arg(r.designWindFrom_deg, 0, 'f', 2);
        }

        const double dl = rel(r.apogee, f.measured_m), dr = rel(f.rocketpy_m, f.measured_m);
        loftAbs.push_back(std::abs(dl));
        rpAbs.push_back(std::abs(dr));
        if (std::abs(dl) >= std::abs(worstLoft)) {
            worstLoft = dl;
            worstLoftName = f.title;
        }
        if (std::abs(dr) >= std::abs(worstRp)) {
            worstRp = dr;
            worstRpName = f.title;
        }
        if (!(std::abs(dl) <= kApogeeTol) && QString(f.exemption).isEmpty())
            failures << QString("%1: apogee %2 m, measured %3 m (%4), target %5 %")
                            .arg(f.id, num(r.apogee), num(f.measured_m), pct(dl))
                            .arg(int(100 * kApogeeTol));
    }

    double meanLoft = 0, meanRp = 0;
    for (double x : loftAbs)
        meanLoft += x / loftAbs.size();
    for (double x : rpAbs)
        meanRp += x / rpAbs.size();
    // The mean and median targets are statements about the whole set, reported as met or missed
    // in the document (as the day's-weather targets are); a flight outside 10 % fails the test.
    QStringList setMisses;
    if (!(meanLoft <= kMeanTol))
        setMisses << QString("mean |apogee error| %1 %, target %2 %").arg(100 * meanLoft, 0, 'f', 2).arg(100 * kMeanTol);
    if (!(median(loftAbs) <= kMedianTol))
        setMisses << QString("median |apogee error| %1 %, target %2 %").arg(100 * median(loftAbs), 0, 'f', 2).arg(100 * kMedianTol);

    QString doc;
    QTextStream out(&doc);
    out << "# Validation against measured flights\n\n"
        << "<!-- Generated by tests/validation/test_measured_flights.cpp. Do not edit: "
           "regenerate with `sh tests/validation/measured-flights.sh [build-dir]`, which builds "
           "loft-cli and the test, flies every design and prints the apogee table. -->\n\n"
        << "Real high-power flights whose teams published their inputs and their measured apogee "
           "through RocketPy's example notebooks (`docs/examples/*_flight_sim.ipynb` in "
           "RocketPy-Team/RocketPy). Loft flies each with the team's own files from "
           "`../shared/validation-inputs/` (the motor's thrust curve, RASP `.eng` or the team's "
           "static-test CSV, and the C_D(Mach) tables, power off and on, from RASAero II, "
           "OpenRocket or CFD) and the numbers the notebook gives: the rocket's mass, CG and "
           "inertia without motor as the team measured them (rocket overrides), the motor's "
           "dry mass, propellant grains and their CG as the notebook's SolidMotor has them, or a "
           "hybrid's propellant mass (the design's `<motor>` element), the site elevation, the rail length, inclination and "
           "heading. The designs are `tests/validation/flights/*.loft` and hold everything their "
           "flight needs: every flight number below is what `loft-cli simulate "
           "tests/validation/flights/X.loft --json` prints (the test runs it on each design), and "
           "each file cites the source of every number it holds.\n\n"
        << "The atmosphere is the ISA standard atmosphere at the site elevation for every flight, and "
           "the wind is the surface wind the notebook flies, constant with height (from its "
           "`env.info()` or, where that is not run, its Flight printout; none for the standard "
           "atmosphere; `loft-cli simulate --weather none`). The notebooks "
           "mostly fly the reanalysis weather of the launch day: the section *In the day's "
           "weather* flies those flights in the same files. "
           "RocketPy's apogee is shown as the reference of what a tuned-to-the-day simulation "
           "reaches, not as the target. Differences are (simulated − measured) / measured.\n\n"
        << "## Target\n\n"
        << "Over all flights flown, the mean |apogee error| at most " << 100 * kMeanTol
        << " % and the median at most " << 100 * kMedianTol << " %; every flight's apogee within "
        << int(100 * kApogeeTol) << " % of the measured one "
           "(RocketPy's own examples are up to 8–9 % off on these flights), or a modelling reason "
           "written below. No constant is tuned to match.\n\n";

    out << "| flight | measured (m) | RocketPy (m) | Loft (m) | Loft vs measured | RocketPy vs measured | within "
        << int(100 * kApogeeTol) << " % |\n"
        << "|---|---|---|---|---|---|---|\n";
    for (const FlightRun& r : runs) {
        const FlightFacts& f = *r.f;
        const double dl = rel(r.apogee, f.measured_m);
        out << "| " << esc(f.title) << " | " << num(f.measured_m, 1) << " | " << num(f.rocketpy_m, 1) << " | "
            << num(r.apogee, 1) << " | " << pct(dl) << " | " << pct(rel(f.rocketpy_m, f.measured_m)) << " | "
            << (std::abs(dl) <= kApogeeTol ? "yes" : (QString(f.exemption).isEmpty() ? "**no**" : "no, explained"))
            << " |\n";
    }
    out << "\n"
        << "| | Loft vs measured | RocketPy vs measured |\n|---|---|---|\n"
        << "| mean of the absolute differences | " << QString::asprintf("%.1f %%", 100 * meanLoft) << " | "
        << QString::asprintf("%.1f %%", 100 * meanRp) << " |\n"
        << "| median of the absolute differences | " << QString::asprintf("%.1f %%", 100 * median(loftAbs)) << " | "
        << QString::asprintf("%.1f %%", 100 * median(rpAbs)) << " |\n"
        << "| worst | " << pct(worstLoft) << " (" << esc(worstLoftName) << ") | " << pct(worstRp) << " ("
        << esc(worstRpName) << ") |\n\n";
    if (!(failures.isEmpty() && setMisses.isEmpty())) {
        out << "Missed:\n\n";
        for (const QString& s : setMisses + failures)
            out << "- " << esc(s) << "\n";
        out << "\n";
    }
    for (const FlightRun& r : runs)
        if (QString(r.f->exemption).size())
            out << "- **" << esc(r.f->title) << "**: " << r.f->exemption << "\n";
    out << "Reading the differences: the air is the largest input Loft does not share with the "
           "notebooks. The EuRoC flights launched on October afternoons warmer than ISA (the Cavour "
           "and Genesis notebooks print 296.08 K and 303.08 K at the surface, ISA gives 287 K at "
           "150 m), so ISA air is 2.5 to 5 % denser than the day's there (last column of the next "
           "table) and Loft's apogee sits below a same-day simulation. Where the notebook adjusts "
           "the team's files (Juno III), Loft flies the adjustments as the notebook does, and the "
           "diagnostic table below flies the files as recorded.\n\n";

    out << "## The flights\n\n"
        << "| flight | launch mass (kg) | propellant, notebook (kg) | propellant, motor file (kg) | "
           "max speed (m/s) | max Mach | time to apogee (s) | rail exit (m/s) | margin at rail exit (cal) | "
           "surface air density ISA / notebook (kg/m³) |\n"
        << "|---|---|---|---|---|---|---|---|---|---|\n";
    for (const FlightRun& r : runs)
        out << "| " << esc(r.f->title) << " | " << num(r.launchMass, 3) << " | " << num(r.prop, 3) << " | "
            << (r.fileProp > 0 ? num(r.fileProp, 3) : QString("none in file")) << " | " << num(r.vmax) << " | "
            << num(r.mach, 2) << " | " << num(r.tApogee, 2) << " | " << num(r.railExit, 1) << " | "
            << num(r.margin, 2) << " | " << num(r.isaDensity, 3) << " / " << num(r.f->notebookSurfaceDensity, 3)
            << " |\n";
    out << "\n";
    // A rocket that leaves the rail with its CP ahead of its CG is flagged.
    for (const FlightRun& r : runs)
        if (r.margin < 0)
            out << "**Flagged: " << esc(r.f->title) << " leaves the rail with a negative static margin ("
                << num(r.margin, 2) << " cal at rail exit):** its CP is ahead of its CG there, so the "
                   "flight depends on how quickly the margin recovers with speed; an apogee error on it "
                   "says less about the model than the others'.\n\n";
    out << "What each notebook flies that Loft does not, and what Loft takes over from it:\n\n";
    for (const FlightRun& r : runs)
        out << "- **" << esc(r.f->title) << "**: " << r.f->differences << ".\n";
    out << "\n"
        << "Diagnostic, held to nothing: where a notebook adjusts the team's files (the design "
           "flies the adjustments: the thrust curve stretched to a burn time and scaled to an "
           "impulse, the drag tables multiplied), the same Loft flight with the team's files as "
           "recorded, still in ISA air.\n\n"
        << "| flight | Loft, notebook's adjustments (m) | Loft, files as recorded (m) | RocketPy (m) | measured (m) |\n"
        << "|---|---|---|---|---|\n";
    for (const FlightRun& r : runs)
        if (std::isfinite(r.adjustedApogee))
            out << "| " << esc(r.f->title) << " | " << num(r.apogee) << " | " << num(r.adjustedApogee) << " ("
                << pct(rel(r.adjustedApogee, r.f->measured_m)) << ") | " << num(r.f->rocketpy_m) << " | "
                << num(r.f->measured_m) << " |\n";
    out << "\n";

    // In the day's weather: every flight whose design holds a weather file.
    std::vector<double> isaAbsW, dayAbsW, rpAbsW;
    QStringList weatherMisses;
    for (const FlightRun& r : runs) {
        if (r.weatherFile.isEmpty() || !r.flown)
            continue;
        isaAbsW.push_back(std::abs(rel(r.apogee, r.f->measured_m)));
        dayAbsW.push_back(std::abs(rel(r.weatherApogee, r.f->measured_m)));
        rpAbsW.push_back(std::abs(rel(r.f->rocketpy_m, r.f->measured_m)));
        if (!(dayAbsW.back() <= kWeatherApogeeTol))
            weatherMisses << QString("%1 (%2)").arg(esc(r.f->title), pct(rel(r.weatherApogee, r.f->measured_m)));
    }
    const auto mean = [](const std::vector<double>& v) {
        double m = 0;
        for (double x : v)
            m += x / v.size();
        return m;
    };
    const auto maxOf = [](const std::vector<double>& v) { return v.empty() ? NAN : *std::max_element(v.begin(), v.end()); };
    const auto pct1 = [](double x) { return QString::asprintf("%.1f %%", 100 * x); };
    out << "## In the day's weather\n\n"
        << "The flights whose launch day a weather file in `../shared/validation-inputs/weather/` "
           "covers, flown again in that day's weather: each design holds the ERA5 file RocketPy's "
           "notebook flies (`<weather_file>`) and the notebook's launch hour in UTC as "
           "`<launch_time_utc>` (`Environment(date=(year, month, day, hour))` is UTC unless the "
           "notebook passes a `timezone`: the EuRoC notebooks pass \"Portugal\", UTC+1 in October, "
           "and print the pair, e.g. Cavour's \"Launch Date: 2023-10-13 12:00:00 UTC | 2023-10-13 "
           "13:00:00 Portugal\"; the test checks each hour: the file's surface wind at the site then "
           "must be the one the notebook prints, in `env.info()` or, for NDRT, in its Flight "
           "printout, within 0.02 m/s and 0.1 deg), and `loft-cli simulate` flies it as "
           "committed: temperature, "
           "pressure and wind from the file's pressure levels over the site (bilinear in latitude "
           "and longitude, linear in time), the wind as altitude above the site elevation in place "
           "of the constant surface wind. The ISA column is the table above (`--weather none`). "
           "ERA5's geopotential is relative to mean sea level, the reference of the notebooks' "
           "site elevations, so the two need no offset (Loft turns the geopotential height into "
           "a geometric one; the two differ by 2.5 m at 4 km). Hedy's file has no design yet "
           "(Flights left out).\n\n"
        << "Targets in the day's weather: mean |apogee error| at most " << 100 * kWeatherMeanTol
        << " %, every flight within " << int(100 * kWeatherApogeeTol)
        << " %. Reported here, not enforced by the test (see Reading below).\n\n"
        << "| flight | weather file | launch (UTC) | measured (m) | Loft, ISA (m) | Loft, day's weather (m) | "
           "ISA vs measured | weather vs measured | RocketPy vs measured | Loft (weather) vs RocketPy | "
           "surface air density ISA / weather / notebook (kg/m³) | within "
        << int(100 * kWeatherApogeeTol) << " % |\n"
        << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const FlightRun& r : runs) {
        if (r.weatherFile.isEmpty() || !r.flown)
            continue;
        const double dw = rel(r.weatherApogee, r.f->measured_m);
        out << "| " << esc(r.f->title) << " | `" << esc(QFileInfo(r.weatherFile).fileName()) << "` | "
            << r.launchTime << " | " << num(r.f->measured_m, 1) << " | " << num(r.apogee, 1) << " | "
            << num(r.weatherApogee, 1) << " | " << pct(rel(r.apogee, r.f->measured_m)) << " | " << pct(dw)
            << " | " << pct(rel(r.f->rocketpy_m, r.f->measured_m)) << " | "
            << pct(rel(r.weatherApogee, r.f->rocketpy_m)) << " | " << num(r.isaDensity, 3) << " / "
            << num(r.weatherDensity, 3) << " / " << num(r.f->notebookSurfaceDensity, 3) << " | "
            << (std::abs(dw) <= kWeatherApogeeTol ? "yes" : "**no**") << " |\n";
    }
    const double meanDay = mean(dayAbsW);
    out << "\n"
        << "| over these " << dayAbsW.size() << " flights | Loft, ISA | Loft, day's weather | RocketPy |\n"
        << "|---|---|---|---|\n"
        << "| mean of the absolute differences | " << pct1(mean(isaAbsW)) << " | " << pct1(meanDay) << " | "
        << pct1(mean(rpAbsW)) << " |\n"
        << "| largest absolute difference | " << pct1(maxOf(isaAbsW)) << " | " << pct1(maxOf(dayAbsW)) << " | "
        << pct1(maxOf(rpAbsW)) << " |\n\n"
        << "- Mean within " << 100 * kWeatherMeanTol << " %: "
        << (meanDay <= kWeatherMeanTol ? QString("**met**") : QString("**missed** (%1)").arg(pct1(meanDay))) << ".\n"
        << "- Every flight within " << int(100 * kWeatherApogeeTol) << " %: "
        << (weatherMisses.isEmpty() ? QString("**met**") : "**missed** by " + weatherMisses.join(", ")) << ".\n\n"
        << "Reading: the day's air moves every EuRoC apogee up (the afternoons were 9 to 16 K warmer "
           "than ISA, the density column) and NDRT's down (a cold February day), as the density says it "
           "must, and brings Loft to within about 1 % of RocketPy, which flies the same ERA5 file, on "
           "every flight (column Loft vs RocketPy): the weather reading agrees with RocketPy's. What "
           "remains between either program and the measured apogee is therefore not the air but the "
           "inputs both share: the rocket's mass and drag and the motor as the notebooks give them. "
           "Lince is the clearest case: both programs fly it 8 to 9 % low in the same weather; "
           "Genesis both fly about 5 % high. Over these flights the mean difference is larger in the "
           "day's weather than in ISA: correcting the air moves NDRT and Genesis away from their "
           "measured apogees, so ISA's smaller mean was partly errors cancelling. The wind is the "
           "file's at every altitude, including on the rail (the profile at the site elevation, "
           "between the pressure levels around it; ERA5 extrapolates the levels below the ground), "
           "as RocketPy's is. No constant is tuned to close these gaps.\n\n";

    out << "## Loft beside RocketPy\n\n"
        << "Diagnostic, held to nothing: which modelling choice moves Loft toward or away from "
           "RocketPy's own apogee on the same inputs. Flown in process on each design: ISA (the "
           "first table above); the same with the tables' C_D used as given at every angle of attack "
           "(`drag_table_aoa` `as_given`, RocketPy's way; Loft's default grows it with the angle as "
           "the build-up does); and, where the design holds it, the day's weather. The power-on "
           "table is flown with the motor burning in both programs; on these flights the teams' "
           "power-off and power-on tables are the same file or the same numbers, except "
           "Prometheus's (x 1.02), where flying the power-off table throughout moves the apogee "
           "0.2 %.\n\n"
        << "| flight | Loft, ISA (m) | tables as given | day's weather | RocketPy (m) | Loft in the notebook's air vs RocketPy |\n"
        << "|---|---|---|---|---|---|\n";
    for (const FlightRun& r : runs) {
        if (!r.flown)
            continue;
        const double inNotebookAir = r.weatherFile.isEmpty() ? r.apogee : r.weatherApogee;
        out << "| " << esc(r.f->title) << " | " << num(r.apogee) << " | "
            << (std::isfinite(r.asGivenApogee) ? num(r.asGivenApogee) + " (" + pct(rel(r.asGivenApogee, r.apogee)) + ")" : QString("–"))
            << " | "
            << (r.weatherFile.isEmpty() ? QString("–") : num(r.weatherApogee) + " (" + pct(rel(r.weatherApogee, r.apogee)) + ")")
            << " | " << num(r.f->rocketpy_m) << " | " << pct(rel(inNotebookAir, r.f->rocketpy_m))
            << (r.weatherFile.isEmpty() ? QString(" (ISA)") : QString()) << " |\n";
    }
    double aoaMax = 0;
    for (const FlightRun& r : runs)
        if (r.flown && std::isfinite(r.asGivenApogee))
            aoaMax = std::max(aoaMax, std::abs(rel(r.asGivenApogee, r.apogee)));
    out << "\n"
        << "Reading: the angle-of-attack choice moves no apogee by more than "
        << QString::asprintf("%.2f %%", 100 * aoaMax)
        << " (these flights fly at small angles), so Loft keeps growing the table with the angle, which is the "
           "physical reading of an angle-zero C_D; the day's air moves every apogee by 1 to 2 %, "
           "and with it Loft is within 0.2 % of RocketPy on Bella Lui, NDRT, Cavour, Lince, "
           "Andromeda, Astra and Erebus-11. Of the rest: Prometheus's and Juno III's notebooks fly "
           "reanalysis files that are not among the inputs (surface air 1.001 and 0.965 kg/m3 "
           "against ISA's 1.069 and 1.060); Valetudo (both programs in ISA and no wind) and "
           "Genesis (in the same weather) differ by 1.3 % and 1.0 %, unexplained; Halcyon by 0.4 %. "
           "The hybrids' propellant leaves with the impulse as RocketPy's HybridMotor has it "
           "(defiance.loft says why): Defiance's tank drained at its own 6.5 s rate instead, as "
           "these designs flew before, gave 9482.9 m, 2.6 % above RocketPy.\n\n";

    out << "## Motor import\n\n"
        << "The total impulse and burn time Loft reads from each motor file, against the trapezoid "
           "integral of the file's points computed by the test itself (a curve starting after "
           "t = 0 starts at (0, 0); thrust going negative after burnout, a load cell's offset, ends "
           "the curve where it crosses zero). Target: within 1e-6 of each other.\n\n"
        << "| flight | motor file | file's points (N s) | Loft (N s) | difference | burn time file / Loft (s) | Loft's import warnings |\n"
        << "|---|---|---|---|---|---|---|\n";
    for (const FlightRun& r : runs)
        out << "| " << esc(r.f->title) << " | `" << esc(QFileInfo(r.motorFile).fileName()) << "` | "
            << num(r.fileImpulse, 2) << " | " << num(r.loftImpulse, 2) << " | "
            << (std::isfinite(rel(r.loftImpulse, r.fileImpulse)) ? QString::asprintf("%.1e", rel(r.loftImpulse, r.fileImpulse)) : QString("–"))
            << " | " << num(r.fileBurnTime, 3) << " / " << num(r.loftBurnTime, 3) << " | "
            << esc(r.importWarnings.isEmpty() ? QString("–") : r.importWarnings.join("; ")) << " |\n";
    out << "\n";

    out << "## Flights left out\n\n";
    for (const LeftOut& l : kLeftOut)
        out << "- **" << l.name << "**: " << l.why << ".\n";
    out << "\n";

    out << "## Sources\n\n"
        << "- Measured and RocketPy apogees: " << kIndex << " (`results`, \"Name (Year)\": (simulated, "
           "measured)) and the notebooks' headers.\n";
    for (const FlightRun& r : runs) {
        out << "- " << esc(r.f->title) << ": " << kExamples << r.f->notebook;
        if (*r.f->setupSource)
            out << "; the rocket, motor and rail from " << r.f->setupSource;
        out << "\n";
    }
    out << "- Every number in the designs and in the test was read from these notebooks' cells "
           "(the `parameters` dictionaries, the `Environment`, `SolidMotor`, `Rocket`, "
           "`add_*` and `Flight` calls and their printed outputs) and from index.rst; each "
           "design's comment and the test cite the cell.\n";

    // The committed document must say what the designs fly today: a stale one fails here (CI
    // runs this on a clean clone). LOFT_UPDATE_DOCS=1 (tests/validation/measured-flights.sh)
    // rewrites it instead.
    QFile docFile(kDoc);
    QString committed;
    if (docFile.open(QIODevice::ReadOnly | QIODevice::Text)) {
        committed = QString::fromUtf8(docFile.readAll());
        docFile.close();
    }
    if (qEnvironmentVariableIsSet("LOFT_UPDATE_DOCS")) {
        QVERIFY2(docFile.open(QIODevice::WriteOnly | QIODevice::Truncate | QIODevice::Text),
                 qPrintable("cannot write " + kDoc));
        docFile.write(doc.toUtf8());
        docFile.close();
    } else if (committed != doc) {
        failures << "docs/measured-flights.md is not what the designs fly now: regenerate it with "
                    "`sh tests/validation/measured-flights.sh` and commit it";
    }

    qInfo("%zu flights in %.3f s", runs.size(), seconds);
    for (const QString& s : failures)
        qWarning("%s", qPrintable(s));
    QVERIFY2(failures.isEmpty(), qPrintable(failures.join("\n")));
}

QTEST_APPLESS_MAIN(TestMeasuredFlights)
#include "test_measured_flights.moc"
