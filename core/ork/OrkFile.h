#pragma once
// OpenRocket designs (.ork): import of the rocket, its motor configurations and its stored
// simulations, and the flight results OpenRocket saved with them.
//
// Containers: ZIP (entry rocket.ork), gzip and plain XML (OrkContainer.h); format versions 1.0 to
// 1.11 (OpenRocket 1.0 to 24.12). A newer version is read as far as its elements are known, with a
// warning.
//
// What is imported (everything SI; OpenRocket stores SI too, angles in degrees except the wind
// direction, which <winddirection> and <windlevel> store in radians):
//   components: nose cone (a flipped one, a tail cone, becomes a transition), body tube,
//     transition, trapezoidal / elliptical / free-form fin sets (a free-form root on a sloping
//     body is sheared onto y = 0, keeping area and centroid), launch lug, rail button, inner
//     tube, tube coupler (an inner tube), centering ring, engine block (a ring), bulkhead, mass
//     component, shock cord (a mass component of cord length x line density), parachute,
//     streamer; materials (density and name) and finishes.
//   mass and CG overrides with OpenRocket's semantics (MassCalculation): an override of one part
//     replaces its own mass or CG; one covering its subcomponents gives the subtree that mass
//     at its computed CG (every part scaled) or puts the subtree's mass at that CG; stage and
//     rocket overrides cover everything below them. C_D overrides (<overridecd>,
//     <overridesubcomponentscd>, the older <overridesubcomponents>) become the part's own
//     (Component::OverrideCd; a stage's or the rocket's always covers its parts).
//   positions: <axialoffset method=...> and the older <position type=...>, all five methods;
//     OpenRocket's "after" for inner parts (behind the part listed before) becomes an offset
//     from the parent's top.
//   automatic radii: format 1.9+ stores the radius OpenRocket resolved after "auto" and it is
//     kept; older formats are resolved from the neighbouring parts by OpenRocket's rules
//     (OrkRocketReader.cpp). Automatic ring, bulkhead, coupler and engine-block radii follow
//     the parent tube and the inner tubes beside them.
//   shoulders of their own thickness or capped become an inner tube (and a bulkhead) inside
//     the nose cone or transition; fin tabs and fillets become mass components beside the fins
//     (OpenRocket gives them mass and no aerodynamics too); instance counts of rings, lugs and
//     bulkheads become copies; an inner-tube cluster of N weighs N tubes and burns N motors.
//   pod sets and parallel booster sets become PodSet / BoosterSet with their own parts (their
//     instance count, angle, and radial position by OpenRocket's radius method); a booster's
//     motor (one per instance, lit at launch) goes to its set, which separates by its rule.
//   tube fin sets (count, length, radius or "auto", thickness, rotation: TubeFinSet).
//   parts Loft cannot model aerodynamically (fins on a nose cone or transition) become
//     mass-only stand-ins with a warning; the flight is then listed as not fully modelled.
//   motor configuration: the stored simulation's <configid> (else the default one): active
//     stages, each mount's motor (manufacturer + designation, the curve picked by OpenRocket's
//     <digest> among the bundled curves of that designation: OrkMotors.h), ejection delay,
//     ignition event and delay, per-configuration deployment overrides of recovery devices.
//     The first motor the bottom stage lights is the design's motor (OrkFlight::motor); each
//     other one it lights (at launch or after a delay) in an inner tube of its own is that
//     tube's own motor (InnerTube::motor, model/InnerParts.h), with its ignition and delay; what
//     still cannot be placed (motors in pods lit with it) is folded into the design's motor (a
//     pod's once per instance), with a warning; the others (other ignition events) are carried
//     as mass and not fired. A recovery device
//     set to deploy at ejection never deploys if every motor is plugged (delay "none"), as in
//     OpenRocket; one that never deploys ("never", or so plugged) stays packed
//     (DeployEvent::Never), its packed mass aboard. Deployment events Loft does not
//     have ("launch", stage separations) deploy at apogee, with a warning.
//   launch conditions: rod length, angle, direction (into the wind if so stored), average wind,
//     turbulence intensity, direction, multi-level wind (altitudes above the site), site
//     altitude, latitude, longitude, ISA or extended-ISA site temperature and pressure, maximum
//     flight time. Simulation extensions are listed and not run.
//
// Every element that is not read is listed as a warning; nothing in a file makes the reader
// crash. Malformed input that cannot be read at all (not XML, no <rocket>, no body) throws
// InputError naming the file (and the line where one applies).
#include "model/Design.h"
#include "motor/Motor.h"
#include "ork/OrkContainer.h"
#include "util/InputError.h"

#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace loft {

// One data branch's stored time series: OpenRocket's column names ("Time", "Altitude",
// "Mass", "CG location", ...) in its units (SI) and one row per stored data point.
struct OrkSeries {
    struct Event {
        std::string type;  // "launch", "liftoff", "launchrod", "burnout", "stageseparation", "apogee", ...
        double time_s = 0;
    };
    std::string branch;
    std::vector<std::string> columns;
    std::vector<std::vector<double>> rows;
    std::vector<Event> events;
    int column(const std::string& name) const;  // -1 if absent
    // Value of column `name` in row `row`, NaN if either is absent.
    double at(std::size_t row, const std::string& name) const;
    // Time of the first event of this type, NaN if none.
    double eventTime(const std::string& type) const;
};

// A simulation stored in an .ork file and the summary OpenRocket computed (<flightdata>).
// Numbers OpenRocket did not store are NaN.
struct OrkStoredSimulation {
    std::string name;
    int number = 0;                    // 1-based position in the file
    std::string status;                // "uptodate", "loaded", "outdated", "cantrun", ...
    bool outdated = false;             // the stored results are stale (status "outdated")
    std::string configId;              // motor configuration flown
    std::string motorSummary;          // "Estes A8-3", "AeroTech K550W-none + AeroTech I211W-none"
    std::vector<std::string> branches; // data branch names (one per stage that flew separately)
    // The highest "Altitude" of each data branch's stored series (same order; NaN where the
    // branch stores none): a separated stage's apogee.
    std::vector<double> branchApogees_m;
    std::vector<std::string> extensions;  // simulation extension ids (roll control, air-start, ...)

    double rodLength_m = NAN, rodAngle_deg = NAN, rodDirection_deg = NAN;
    double windAverage_mps = NAN, windTurbulence = NAN, windDirection_rad = NAN;
    double launchAltitude_m = NAN, latitude_deg = NAN, longitude_deg = NAN;
    double timeStep_s = NAN;

    bool hasFlightData = false;
    double maxAltitude_m = NAN, maxVelocity_mps = NAN, maxAcceleration_mps2 = NAN, maxMach = NAN;
    double timeToApogee_s = NAN, flightTime_s = NAN, groundHitVelocity_mps = NAN;
    double launchRodVelocity_mps = NAN, deploymentVelocity_mps = NAN, optimumDelay_s = NAN;

    // From the first stored data point of the first branch (when OpenRocket saved the series):
    // launch mass with motors, motor mass, CG and CP from the nose tip. These let the import be
    // checked against OpenRocket's own mass model.
    double launchMass_kg = NAN, launchMotorMass_kg = NAN, launchCg_m = NAN, launchCp_m = NAN;
    OrkSeries series;                  // the first branch; empty if not stored
};

// Everything needed to fly one stored simulation the way OpenRocket did, as far as Loft can.
struct OrkFlight {
    Design design;                     // rocket of the flown configuration, conditions, options
    // The bottom stage's motor: the first it lights (a cluster of N: N times the thrust and
    // mass), with the motors that cannot burn in a mount of their own folded in (the summed
    // curve, mass and CG; motors in other inner tubes are those tubes' own). Empty if the
    // configuration holds no motor that Loft found.
    std::optional<Motor> motor;
    const Motor* libraryMotor = nullptr;  // the primary motor's curve in the bundled library
    int burnCount = 0;                 // motors in the combined motor (a cluster of 4: 4)
    OrkStoredSimulation stored;        // the selected simulation (number 0: the file has none)
    int activeStages = 1;              // stages in the flown configuration
    std::vector<int> stageNumbers;     // OpenRocket's number of each stage of the tree, top first
    std::vector<int> boosterSetNumbers;  // and of each booster set, in the tree's visiting order
    std::string configId;              // the motor configuration flown (empty: none)
    // Why this flight cannot equal OpenRocket's by construction (staging not simulated, pods,
    // simulation extensions, motors not found). Empty: fully modelled.
    std::vector<std::string> notModelled;
    std::string formatVersion;         // "1.10"
    std::string creator;               // "OpenRocket 24.12"
    OrkContainerType container = OrkContainerType::PlainXml;

    bool fullyModelled() const { return notModelled.empty(); }
    bool singleStage() const { return activeStages == 1; }
};

// Reads the design and the stored simulation `simulation` (1-based number or exact name;
// empty = the first, or the default motor configuration if the file stores none). Throws
// InputError for an unreadable file or an unknown simulation (the message lists the names).
OrkFlight readOrkFlight(const std::string& path, const std::string& simulation, Warnings* warnings);

// The whole design (what openDesign and the .ork -> .loft conversion read; OrkDesignReader.cpp):
//  - the rocket with every stage, its mounts holding the motors of the configuration the
//    selected simulation flies (`simulation` as readOrkFlight's);
//  - Design::configurations: every motor configuration OpenRocket lists, named as OpenRocket
//    shows it (its <name>, else "[C6-7; B6-0]", made unique), the stages it switches off;
//  - per configuration, each stage above the aft-most and each pod/booster set holds its
//    MountMotor (model/MotorConfiguration.h): the curve by digest, delay, plugged ("none"),
//    ignition event and delay; each stage, booster set and recovery device whose separation
//    or deployment differs from its as-built one (the selected configuration's) holds its
//    SeparationRule / Deployment; the stages and booster sets it switches off are its
//    inactive stages;
//  - Design::simulations: every stored simulation with OpenRocket's results, its
//    configuration, and its motor that of the aft-most stage its configuration flies (the
//    first motor that stage lights, Design::motor, as readOrkFlight's; each other mount's own
//    motor is that inner tube's, per configuration);
//    the selected one active.
// Flying simulation N of it (simulationDesign, then resolveDesign) flies readOrkFlight(N)'s
// rocket except for the per-flight substitutes OrkDesignReader.cpp lists.
// Its motorRef names the primary motor ("Estes:A8"); a configuration of several motors keeps
// only the first there (warned).
Design readOrkFile(const std::string& path, Warnings* warnings, const std::string& simulation = {});

// Every stored simulation with OpenRocket's results, in file order.
std::vector<OrkStoredSimulation> listOrkSimulations(const std::string& path, Warnings* warnings);

} // namespace loft
