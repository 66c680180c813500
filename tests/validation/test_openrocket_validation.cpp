// Validation against OpenRocket: flies every simulation stored in ../shared/openrocket (rows of
// stored-results.csv marked outdated are skipped), compares with the results OpenRocket stored,
// writes its document (docs/validation.md with LOFT_UPDATE_DOCS=1, else validation.md in the
// working directory), and fails when the targets are missed for the single-stage flights
// Loft models completely:
//   apogee within 5 % of OpenRocket for every one, median |difference| at most 2 %;
//   maximum velocity and time to apogee within 5 % for every one;
//   the liftoff state (mass within 1.5 %, CG and CP within 0.5 % of the length) for every one;
//   the landing point's drift, in the wind OpenRocket's flight met, median |difference| at most 3 %.
// Flights that differ from OpenRocket's by construction (simulation
// extensions) are flown as far as possible and listed, but not held to the targets. Which flights
// are held is listed here (kHeld), not decided by the importer, and their count is pinned: a
// flight that drops out of the list, or an importer that starts to call a held flight
// incompletely modelled, fails the test instead of quietly shrinking the set.
//
// Besides the results, each flight shows two checks that tell which model a difference comes
// from: the launch mass against the one OpenRocket stored (the import and the mass model), and
// the zero-lift drag coefficient at OpenRocket's maximum-velocity data point against the one
// OpenRocket stored there (the drag model). Nothing is tuned to match: the numbers are what the
// models give.
#include "NearCompare.h"
#include "ValidationTable.h"
#include "aero/AeroModel.h"
#include "aero/Stability.h"
#include "model/Assembly.h"
#include "ork/OrkFile.h"
#include "sim/FlightSimulator.h"

#include <QDir>
#include <QFile>
#include <QTextStream>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <utility>

using namespace loft;

using loft::test::esc;
using loft::test::median;
using loft::test::num;
using loft::test::pct;
using loft::test::rel;

namespace {

const QString kOr = QStringLiteral(LOFT_SHARED_DIR) + "/openrocket";
const QString kDoc = QStringLiteral(LOFT_SOURCE_DIR) + "/docs/validation.md";

constexpr double kApogeeTol = 0.05, kApogeeMedian = 0.02, kVelocityTol = 0.05, kTimeTol = 0.05;
constexpr double kBranchApogeeTol = 0.10;

// The flights Loft models completely, by (file, stored simulation): the flights held to the
// targets. The single-stage ones were chosen when the targets were set (no staging, pods, tube
// fins or simulation extensions in OpenRocket's file), 35 of the stored simulations; the staged
// ones joined when staging was simulated (issue 11), each within the targets then, and the
// tube fin rocket when tube fin sets were (issue 11).
const std::set<std::pair<QString, QString>> kHeld = {
    {"3D printable nose cone and fins.ork", "Simulation 1"},
    {"3D printable nose cone and fins.ork", "Simulation 2"},
    {"3D printable nose cone and fins.ork", "Simulation 3 - too short delay"},
    {"3D printable nose cone and fins.ork", "Simulation 4"},
    {"3D printable nose cone and fins.ork", "Simulation 5"},
    {"A simple model rocket.ork", "Simulation 1"},
    {"A simple model rocket.ork", "Simulation 2"},
    {"A simple model rocket.ork", "Simulation 3 - too short delay"},
    {"A simple model rocket.ork", "Simulation 4"},
    {"A simple model rocket.ork", "Simulation 5"},
    {"Airstart timing.ork", "Simulation 1"},
    {"Airstart timing.ork", "Simulation 2"},
    {"Airstart timing.ork", "Simulation 3"},
    {"Airstart timing.ork", "Simulation 4"},
    {"Airstart timing.ork", "Simulation 5"},
    {"Clustered motors.ork", "Simulation 1"},
    {"Clustered motors.ork", "Simulation 2"},
    {"Clustered motors.ork", "Simulation 3 - too short delay"},
    {"Clustered motors.ork", "Simulation 4"},
    {"Clustered motors.ork", "Simulation 5"},
    {"Dual parachute deployment.ork", "Simulation 1"},
    {"Dual parachute deployment.ork", "Simulation 2"},
    {"Dual parachute deployment.ork", "Simulation 3"},
    {"Dual parachute deployment.ork", "Simulation 4"},
    {"Dual parachute deployment.ork", "Simulation 5"},
    {"Dual parachute deployment.ork", "Simulation 6"},
    {"Simulation extensions.ork", "No controlling"},
    {"Simulation scripting.ork", "No controlling"},
    {"01.One-stage.ork", "Simulation 1"},
    {"01.One-stage.ork", "Simulation 2"},
    {"asimple.ork", "Simulation 1"},
    {"asimple.ork", "Simulation 2"},
    {"asimple.ork", "Simulation 3 - too short delay"},
    {"asimple.ork", "Simulation 4"},
    {"asimple.ork", "Simulation 5"},
    {"Deployable payload.ork", "Simulation 1"},  // since the part's apogee counts its climb in the stack
    {"Deployable payload.ork", "Simulation 2"},
    {"Deployable payload.ork", "Simulation 4"},
    {"Deployable payload.ork", "Simulation 5"},
    {"Three stage low power rocket.ork", "Simulation 1"},
    {"Three stage low power rocket.ork", "Simulation 2"},
    {"Three stage low power rocket.ork", "Simulation 3"},
    {"Two stage high power rocket.ork", "Simulation 1"},
    {"Two stage high power rocket.ork", "Simulation 2"},
    {"02.Two-stage.ork", "Simulation 1"},
    {"03.Three-stage.ork", "Simulation 1"},
    // Parallel boosters (flown as a branch) and pods, modelled since issue 11's pod and booster sets.
    {"Parallel booster staging.ork", "Simulation 1"},
    {"Parallel booster staging.ork", "Simulation 2"},
    {"Tube fin rocket.ork", "Simulation 1"},  // since tube fin sets are modelled (issue 11)
    // Since fin sets of one or two fins give eq. 3.52 at the cross-flow direction in `stability`
    // and fins on a nose cone have aerodynamics (issue 11).
    {"Pods--airframes and winglets.ork", "Simulation 1"},
    {"Pods--airframes and winglets.ork", "Simulation 2"},
    {"Pods--airframes and winglets.ork", "Simulation 3"},
    {"Pods--airframes and winglets.ork", "Simulation 4"},
    {"Pods--airframes and winglets.ork", "Simulation 5"},
    // Since fin-fin interference counts the sets on the same tube only (eq. 3.54).
    {"Pods--powered with recovery deployment.ork", "Sustainer Only [Turn Off Booster]"},
    {"Pods--powered with recovery deployment.ork", "BoosterOnly [Turn off Sustainer]"},
};
constexpr int kHeldCount = 56;

// Flights Loft flies completely that are still not held, and why (shown in their table); the one
// home of those reasons. `branches`: what their separated stages get and why (under the
// Separated stages table, with Loft's tumble time where the branch tumbled). `axialThrust`: the
// flight is flown again with every motor's thrust on the axis (withAxialThrust, `loft-cli
// --axial-thrust`), and its apogee against OpenRocket's ends the reason. `optimumCoast`: the
// flight is flown again as OpenRocket's optimum coast (below), and Loft's delay so ends it.
struct NotHeld {
    QString why, branches;
    bool axialThrust = false, optimumCoast = false;
};
// What both Pods--powered flights' separated boosters meet (issue 11, read in OpenRocket 24.12's
// BarrowmanCalculator, not copied): its pitch damping multiplier takes the CG's x from the FULL
// rocket's nose tip (0.755 m for this booster) in x^4 + (L - x)^4 with L the booster's own body
// length (~0.1 m), about 1e4 times a self-consistent value, and the damping moment is clamped to
// the static moment's size. So OpenRocket's unstable booster keeps its nose forward (stored angle
// of attack under 0.2 rad until its tumble event), where Loft's turns broadside within 0.15 s of
// the separation (Unpowered Pods: 0.2 deg at 0.86 s, 96 deg at 1.00 s), as a body of ~3e-5 kg m^2 unstable at 24 m/s does (divergence rate
// sqrt(M_alpha / I) about 50 /s): OpenRocket's artifact, so these rows are not targets.
const QString kPodsBoosterDamping =
    "OpenRocket's booster (unstable) keeps its nose forward until its tumble event, because its pitch damping "
    "takes the CG's position from the full rocket's nose tip (0.755 m) with the booster's own ~0.1 m length, "
    "about 10^4 times too strong, clamped to the static moment; Loft's turns broadside within 0.15 s of the "
    "separation, as an unstable body of its inertia does, and so climbs less";
const std::map<std::pair<QString, QString>, NotHeld> kNotHeldWhy = {
    // Apogee, maximum velocity and time to apogee within the targets (-0.3 %, +0.0 %, +0.9 %);
    // the optimum ejection delay is not, by definition: Loft's is burnout to the apogee the
    // stack coasts to unseparated (the delay that would fire at apogee: a later charge would
    // separate the payload later too), OpenRocket's (its OptimumCoastListener ignores the
    // recovery deployments and ends at apogee, read, not copied) keeps this charge's separation
    // at 4.86 s and coasts the payload alone. Flown that way Loft's delay is OpenRocket's to
    // 0.01 s (measured 4.83 s against 4.84 s; Simulations 4 and 5, whose charges fire later:
    // 5.62 and 5.615 s against 5.63 and 5.70 s). Not held: the held set holds the optimum delay
    // too, and an exemption for one flight would be a second list; Loft's definition stays.
    {{"Deployable payload.ork", "Simulation 3 - too short delay"},
     {"optimum ejection delay: Loft's coasts the unseparated stack (the delay that fires at apogee), OpenRocket's "
      "coasts the payload from this charge's separation with the deployment suppressed (its OptimumCoastListener)",
      {}, false, true}},
    // Its booster's B6-0 and the two A3-4 in pods at +-120 deg fly as their own motors, one in
    // each pod, the pair's thrust off the axis: its moment pitches the rocket over during the
    // boost (angle of attack up to 11 deg, 5.9 m east at the separation against OpenRocket's
    // 0.7 m). OpenRocket does not model off-center thrust (its maintainer, PR #3122).
    {{"Pods--powered with recovery deployment.ork", "Powered Pods with Recovery Devices"},
     {"OpenRocket does not model off-center thrust (openrocket PR #3122)",
      "the booster separates at 0.86 s while its pods' A3-4 burn (to 1.01 s) and flies on to the ground after "
      "tumbling; " + kPodsBoosterDamping,
      true}},
    {{"Pods--powered with recovery deployment.ork", "Unpowered Pods"},
     {"the stack within target; its separated booster's apogee is OpenRocket's pitch-damping artifact (Separated stages)",
      kPodsBoosterDamping}},
};

struct Flight {
    QString file, sim, status, orMotors, loftMotor;
    bool gated = false, flown = false;
    QString why;         // why not gated / why it failed
    QString branchWhy;   // what its separated stages get and why (kNotHeldWhy)
    bool singleStage = true;
    double orApogee = NAN, apogee = NAN, orVmax = NAN, vmax = NAN, orTapo = NAN, tapo = NAN;
    double orAcc = NAN, acc = NAN, orFlight = NAN, flightTime = NAN, orGround = NAN, ground = NAN;
    double orRail = NAN, rail = NAN;
    double orDelay = NAN, delay = NAN;           // optimum ejection delay (burnout to apogee)
    double orMass = NAN, mass = NAN;             // launch mass
    double mach = NAN, orCd = NAN, cd = NAN;     // at OpenRocket's max-velocity data point (before separation)
    double orCdF = NAN, orCdP = NAN, orCdB = NAN, cdF = NAN, cdP = NAN, cdB = NAN;
    // Each separated branch: its name and apogee, Loft's and the stored series' (OpenRocket
    // flies its branches as a stack: the part that separated last is stored first after the
    // main branch, so Loft's i-th separated branch is OpenRocket's (n - i)-th).
    // tumble_s: Loft's "tumble" event (NaN: none); axialApogee: with withAxialThrust (NaN: not flown).
    struct Branch { QString name; double orApogee = NAN, apogee = NAN, tumble_s = NAN, axialApogee = NAN; };
    std::vector<Branch> branches;
    // Liftoff state (issue 11 section 4): OpenRocket's mass and CG at its first data point and CP
    // at its first point with an angle of attack under 5 deg, Loft's `stability` there.
    struct Liftoff {
        double orMass = NAN, mass = NAN, orCg = NAN, cg = NAN, orCp = NAN, cp = NAN;
        double length = NAN, mach = NAN, alpha_deg = NAN;
    } liftoff;
    // Landing point east and north of the launch (the last point of the main branch's series).
    double orEast = NAN, orNorth = NAN, east = NAN, north = NAN;
    // Loft's landing point in the mean wind (no turbulence): OpenRocket's stored flight is one
    // draw of its random turbulence, and Loft's is one fixed draw (seed 1) for every flight.
    double meanWindEast = NAN, meanWindNorth = NAN;
    // Loft's landing point in the wind OpenRocket's flight met: the stored series keeps the
    // wind speed of every step (its realised turbulence), and Loft flies that speed history.
    double orWindEast = NAN, orWindNorth = NAN;
};

std::vector<QMap<QString, QString>> csv()
{
    std::vector<QMap<QString, QString>> rows;
    QFile f(kOr + "/stored-results.csv");
    if (!f.open(QIODevice::ReadOnly))
        return rows;
    const QStringList header = QString(f.readLine()).trimmed().split(',');
    while (!f.atEnd()) {
        const QStringList c = QString(f.readLine()).trimmed().split(',');
        QMap<QString, QString> r;
        for (int i = 0; i < header.size() && i < c.size(); ++i)
            r[header[i]] = c[i];
        rows.push_back(r);
    }
    return rows;
}

// Half the last written digit of a value OpenRocket stored in a <datapoint>: it writes three
// decimals, or four significant digits in scientific notation below 0.001 ("0.003", "4.909e-4").
double storedHalfUnit(double v)
{
    v = std::abs(v);
    if (v >= 1e-3 || !(v > 0))
        return 5e-4;
    return 0.5 * std::pow(10.0, std::floor(std::log10(v)) - 3);
}

// Drag coefficients at OpenRocket's maximum-velocity data point before any stage separates (the
// rocket both programs fly there is the same), both referred to OpenRocket's reference area.
// Loft refers to its own largest body radius; the two areas are taken as the same where they
// agree to the digits OpenRocket wrote (a 56.6 mm body stores "0.003" for 0.00252 m^2, and
// scaling by that would move every Loft coefficient by 16 %).
void compareDrag(const OrkFlight& f, const FlightSetup& setup, Flight& out)
{
    const OrkSeries& s = f.stored.series;
    const int iv = s.column("Total velocity");
    if (iv < 0 || s.rows.empty())
        return;
    const double separation = s.eventTime("stageseparation");
    std::size_t best = 0;
    for (std::size_t i = 0; i < s.rows.size(); ++i) {
        if (s.at(i, "Time") >= separation)
            break;
        if (std::isfinite(s.rows[i][static_cast<std::size_t>(iv)]) && s.rows[i][static_cast<std::size_t>(iv)] > s.rows[best][static_cast<std::size_t>(iv)])
            best = i;
    }
    const double aOr = s.at(best, "Reference area");
    if (!(aOr > 0))
        return;
    FlightCondition c;
    c.mach = s.at(best, "Mach number");
    c.speed_mps = s.at(best, "Total velocity");
    c.motorBurning = s.at(best, "Thrust") > 0;
    const double T = s.at(best, "Air temperature"), rho = s.at(best, "Air density");
    if (std::isfinite(T) && rho > 0) {
        // Sutherland's law for air (mu0 1.716e-5 Pa s at 273.15 K, S = 110.4 K).
        const double mu = 1.716e-5 * std::pow(T / 273.15, 1.5) * (273.15 + 110.4) / (T + 110.4);
        c.kinematicViscosity = mu / rho;
    }
    const AeroCoefficients a = setup.aero->evaluate(c);
    const double aLoft = setup.geometry.referenceArea_m2();
    const double k = std::abs(aLoft - aOr) <= storedHalfUnit(aOr) ? 1.0 : aLoft / aOr;
    out.mach = c.mach;
    out.orCd = s.at(best, "Drag coefficient");
    out.orCdF = s.at(best, "Friction drag coefficient");
    out.orCdP = s.at(best, "Pressure drag coefficient");
    out.orCdB = s.at(best, "Base drag coefficient");
    out.cd = a.cd0 * k;
    out.cdF = a.cdFriction * k;
    out.cdP = (a.cdPressure + a.cdParasitic) * k;
    out.cdB = a.cdBase * k;
}

constexpr double kLiftoffMassTol = 0.015, kLiftoffLengthTol = 0.005;  // of the mass; of the length
constexpr double kLiftoffAlpha_rad = 5.0 * M_PI / 180.0;

// The direction of the cross flow about the rocket's axis at liftoff, in OpenRocket's body frame
// (its FlightConditions theta = atan2(v_y, v_x) of the airspeed in the rocket's frame, the angle
// its fin instances' x rotation is measured from; AbstractSimulationStepper): the rocket leaves
// the rail unrolled, its body x and y turned from east and north by 90 deg - rod direction, and
// the lateral airspeed is the wind's, along its direction. So theta = rod direction - wind
// direction (both clockwise from north; modulo pi, which sin^2 does not see). Only sets of one
// or two fins depend on it (FinAero::rollFactor).
double liftoffCrossFlowAngle(const LaunchConditions& c)
{
    return c.get(LaunchConditions::RailAzimuth) - c.get(LaunchConditions::WindFrom);
}

// OpenRocket's stored liftoff state against Loft's `stability` (computeStability with every
// motor loaded, as loft-cli stability) at the Mach and angle of attack of OpenRocket's first data
// point with an angle of attack under 5 deg (before it the rocket sits on the pad in the wind,
// at angles near 90 deg, and OpenRocket stores no CP).
void compareLiftoff(const OrkFlight& f, const FlightSetup& setup, Flight& out)
{
    const OrkSeries& s = f.stored.series;
    if (s.rows.empty() || !f.design.rocket)
        return;
    Flight::Liftoff& l = out.liftoff;
    l.orMass = s.at(0, "Mass");
    l.orCg = s.at(0, "CG location");
    for (std::size_t i = 0; i < s.rows.size(); ++i) {
        const double a = s.at(i, "Angle of attack"), cp = s.at(i, "CP location"), m = s.at(i, "Mach number");
        if (a < kLiftoffAlpha_rad && std::isfinite(cp) && std::isfinite(m)) {
            l.orCp = cp;
            l.mach = m;
            l.alpha_deg = a * 180.0 / M_PI;
            break;
        }
    }
    const MassProperties motors = setup.loadedMotorMass();
    const StabilityReport r = computeStability(*f.design.rocket, &motors, std::isfinite(l.mach) ? l.mach : 0.0,
                                               std::isfinite(l.alpha_deg) ? l.alpha_deg * M_PI / 180.0 : 0.0,
                                               liftoffCrossFlowAngle(f.design.conditions));
    l.mass = r.mass_kg;
    l.cg = r.cg_m;
    l.cp = std::isfinite(l.orCp) ? r.cp_m : NAN;
    l.length = r.length_m;
}

// Mass within 1.5 %, CG and CP within 0.5 % of the rocket's length; NaN (not judged) without
// stored values.
bool liftoffMet(const Flight::Liftoff& l)
{
    return std::abs(rel(l.mass, l.orMass)) <= kLiftoffMassTol && std::abs(l.cg - l.orCg) <= kLiftoffLengthTol * l.length
           && std::abs(l.cp - l.orCp) <= kLiftoffLengthTol * l.length;
}

// OpenRocket's landing point: the last stored point of the main branch's series.
void storedLanding(const OrkSeries& s, Flight& out)
{
    if (s.rows.empty())
        return;
    out.orEast = s.at(s.rows.size() - 1, "Position East of launch");
    out.orNorth = s.at(s.rows.size() - 1, "Position North of launch");
}

// Loft's landing point flown again without turbulence (the mean wind of techdoc 4.1: the
// turbulence has zero mean), for the drift flights only.
void landingInMeanWind(const OrkFlight& f, Flight& out, Warnings& w)
{
    if (!out.gated || !f.singleStage() || !std::isfinite(out.orEast))
        return;
    if (!(f.design.conditions.get(LaunchConditions::Turbulence) > 0)) {
        out.meanWindEast = out.east;
        out.meanWindNorth = out.north;
        return;
    }
    Design calm = f.design;
    calm.conditions.props.set(LaunchConditions::Turbulence, 0.0);
    const FlightResult r = simulateFlight(makeFlightSetup(resolveDesign(calm, f.motor ? &*f.motor : nullptr, &w), {}, &w));
    if (r.ok()) {
        out.meanWindEast = r.landingEast_m;
        out.meanWindNorth = r.landingNorth_m;
    }
}

// `s` with its wind (and that of every set-up it separates into) replaced by `wind`.
FlightSetup withWind(FlightSetup s, const WindModel& wind)
{
    return withEveryBody(std::move(s), [&](FlightSetup& body) { body.wind = wind; });
}

// Loft's landing point flown in the wind OpenRocket's stored flight met, for the drift flights
// in a wind constant with altitude (the "Average" model: direction fixed, speed the stored
// column's; the stored "Wind velocity" is the wind of each step, its integral over the descent
// is the drift under the chute). The history is the stored speed over the set one, linear
// between the stored points as OpenRocket's 20 Hz turbulence is between its samples (techdoc 4.1.2).
void landingInStoredWind(const OrkFlight& f, const FlightSetup& setup, Flight& out)
{
    const OrkSeries& s = f.stored.series;
    const double mean = f.design.conditions.get(LaunchConditions::WindSpeed);
    if (!out.gated || !f.singleStage() || !std::isfinite(out.orEast) || !f.design.conditions.windLevels.empty()
        || !(mean > 0) || s.column("Time") < 0 || s.column("Wind velocity") < 0)
        return;
    std::vector<double> time, factor;
    for (size_t i = 0; i < s.rows.size(); ++i) {
        const double t = s.at(i, "Time"), w = s.at(i, "Wind velocity");
        if (std::isfinite(t) && std::isfinite(w) && (time.empty() || t > time.back())) {
            time.push_back(t);
            factor.push_back(w / mean);
        }
    }
    if (time.empty())
        return;
    const FlightResult r = simulateFlight(withWind(setup, setup.wind.withSpeedHistory(time, factor)));
    if (r.ok()) {
        out.orWindEast = r.landingEast_m;
        out.orWindNorth = r.landingNorth_m;
    }
}

Flight fly(const QString& path, const QMap<QString, QString>& row)
{
    Flight out;
    out.file = QFileInfo(path).fileName();
    out.sim = row["sim"];
    out.status = row["status"];
    out.orMotors = row["motors"];
    Warnings w;
    const OrkFlight f = readOrkFlight(path.toStdString(), row["sim"].toStdString(), &w);
    const OrkStoredSimulation& s = f.stored;
    out.orApogee = s.maxAltitude_m;
    out.orVmax = s.maxVelocity_mps;
    out.orTapo = s.timeToApogee_s;
    out.orAcc = s.maxAcceleration_mps2;
    out.orFlight = s.flightTime_s;
    out.orGround = s.groundHitVelocity_mps;
    out.orRail = s.launchRodVelocity_mps;
    out.orDelay = s.optimumDelay_s;
    out.orMass = s.launchMass_kg;
    out.gated = kHeld.count({out.file, out.sim}) > 0;
    out.singleStage = f.singleStage();
    QStringList why;
    if (out.gated && !f.fullyModelled())
        why << "listed as held, but the importer reports parts Loft does not model";
    for (const auto& n : f.notModelled)
        why << QString::fromStdString(n);
    const auto notHeld = kNotHeldWhy.find({out.file, out.sim});
    if (notHeld != kNotHeldWhy.end()) {
        why << notHeld->second.why;
        out.branchWhy = notHeld->second.branches;
    }
    if (f.motor)
        out.loftMotor = QString::fromStdString(f.motor->designation);
    try {
        // An upper stage's motor is its stage's (Stage::motor): a flight may light none at the
        // bottom (simulateFlight says so when nothing lights at launch).
        const FlightSetup setup = makeFlightSetup(resolveDesign(f.design, f.motor ? &*f.motor : nullptr, &w), {}, &w);
        const MassProperties m0 = setup.massAt(0);
        out.mass = m0.mass_kg;
        compareDrag(f, setup, out);
        compareLiftoff(f, setup, out);
        storedLanding(s.series, out);
        const FlightResult r = simulateFlight(setup);
        out.flown = r.ok();
        if (!r.ok())
            why << QString("Loft: ") + QString::fromStdString(r.failureMessage);
        else {
            out.apogee = r.apogee_m;
            out.vmax = r.maxVelocity_mps;
            out.tapo = r.timeToApogee_s;
            out.acc = r.maxAcceleration_mps2;
            out.flightTime = r.flightTime_s;
            out.ground = r.groundHitVelocity_mps;
            out.rail = r.railExitVelocity_mps;
            out.delay = r.optimumDelay_s();
            out.east = r.landingEast_m;
            out.north = r.landingNorth_m;
            landingInMeanWind(f, out, w);
            landingInStoredWind(f, setup, out);
            // OpenRocket's data branch of a separated part starts at launch (the stack's data up
            // to the separation is copied into it), so its highest altitude is the stack's apogee
            // when the part separates after that apogee (Deployable payload, Simulation 1: the
            // booster at the ejection 0.9 s after apogee). The same for Loft's part: the higher
            // of its own apogee and, if it separated after the stack's apogee, that one.
            std::vector<double> separations;
            for (const FlightEvent& e : r.events)
                if (e.type == "separation")
                    separations.push_back(e.time_s);
            const size_t n = r.branches.size();
            for (size_t i = 0; i < n; ++i) {
                double top = r.branches[i].apogee_m;
                if (i < separations.size() && separations[i] >= r.timeToApogee_s)
                    top = std::max(top, r.apogee_m);
                Flight::Branch b{QString::fromStdString(r.branches[i].branchName), NAN, top};
                if (s.branchApogees_m.size() == n + 1)
                    b.orApogee = s.branchApogees_m[n - i];
                for (const FlightEvent& e : r.branches[i].events)
                    if (e.type == "tumble")
                        b.tumble_s = e.time_s;
                out.branches.push_back(b);
            }
            if (notHeld != kNotHeldWhy.end() && notHeld->second.optimumCoast) {
                // OpenRocket's optimum coast: no recovery device opens, the separations stay.
                const FlightResult c = simulateFlight(
                    withEveryBody(setup, [](FlightSetup& body) { body.recovery.clear(); }));
                if (c.ok())
                    why << QString("Loft's %1 s against OpenRocket's %2 s; flown as OpenRocket's optimum coast Loft's is %3 s")
                               .arg(num(out.delay, 2), num(out.orDelay, 2), num(c.timeToApogee_s - r.burnoutTime_s, 2));
            }
            if (notHeld != kNotHeldWhy.end() && notHeld->second.axialThrust) {
                const FlightResult a = simulateFlight(withAxialThrust(setup));
                if (a.ok()) {
                    why << QString("with `--axial-thrust` Loft gives %1 m (%2)")
                               .arg(num(a.apogee_m), pct(rel(a.apogee_m, out.orApogee)));
                    for (size_t i = 0; i < a.branches.size() && i < out.branches.size(); ++i)
                        out.branches[i].axialApogee = a.branches[i].apogee_m;
                } else {
                    why << QString("with `--axial-thrust` Loft: ") + QString::fromStdString(a.failureMessage);
                }
            }
        }
    } catch (const InputError& e) {
        why << QString("Loft: ") + e.what();
    }
    out.why = why.join("; ");
    return out;
}

// The model a difference points to, from the two checks.
QString cause(const Flight& f)
{
    QStringList c;
    if (std::abs(rel(f.mass, f.orMass)) > 0.015)
        c << "mass";
    if (std::abs(rel(f.cd, f.orCd)) > 0.05)
        c << QString("drag (C_D %1)").arg(pct(rel(f.cd, f.orCd)));
    return c.isEmpty() ? QString("–") : c.join(", ");
}

// The liftoff targets row (every flight with stored data: those Loft does not model completely
// are counted, and named in the table, but only the held ones fail the test) and its table.
QString liftoffRow(const std::vector<Flight>& flights, QStringList& failures)
{
    int checked = 0, within = 0;
    std::vector<double> cpDiffs;
    double worst = 0;
    QString worstName;
    for (const Flight& f : flights) {
        const Flight::Liftoff& l = f.liftoff;
        if (!std::isfinite(l.orMass) || !std::isfinite(l.orCp) || !std::isfinite(l.cp))
            continue;
        ++checked;
        const bool met = liftoffMet(l);
        within += met;
        const double d = (l.cp - l.orCp) / l.length;
        cpDiffs.push_back(std::abs(d));
        if (std::abs(d) >= std::abs(worst)) {
            worst = d;
            worstName = f.file + " / " + f.sim;
        }
        if (f.gated && !liftoffMet(l))
            failures << QString("%1 / %2: liftoff state mass %3 (%4 kg), CG %5 m (%6 m), CP %7 m (%8 m)")
                            .arg(f.file, f.sim, num(l.mass, 3), num(l.orMass, 3), num(l.cg, 3), num(l.orCg, 3),
                                 num(l.cp, 3), num(l.orCp, 3));
    }
    return QString("| Liftoff state | every flight: mass within 1.5 %, CG and CP within 0.5 % of the length | "
                   "CP %1 of the length | CP %2 of the length (%3) | %4 of %5 | %6 |\n")
        .arg(QString::asprintf("%.2f %%", 100 * median(cpDiffs)), pct(worst), esc(worstName))
        .arg(within)
        .arg(checked)
        .arg(within == checked ? "yes" : "**no**");
}

QString liftoffTable(const std::vector<Flight>& flights)
{
    QString t = "## Liftoff state\n\n"
                "OpenRocket's mass and CG at its first stored data point, and its CP at the first point with an "
                "angle of attack under 5 deg (at that point's Mach number and angle), against Loft's `stability` "
                "(every motor loaded) at the same Mach and angle. CG and CP differences are in % of the "
                "rocket's length. Targets: mass within 1.5 %, CG and CP within 0.5 % of the length.\n\n"
                "| file | simulation | mass OR (kg) | Loft | diff | CG OR (m) | Loft | diff | CP OR (m) | Loft | diff | "
                "at Mach | AoA (deg) | met |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const Flight& f : flights) {
        const Flight::Liftoff& l = f.liftoff;
        if (!std::isfinite(l.orMass))
            continue;
        const bool judged = std::isfinite(l.orCp) && std::isfinite(l.cp);
        t += "| " + esc(f.file) + " | " + esc(f.sim) + " | " + num(l.orMass, 3) + " | " + num(l.mass, 3) + " | "
             + pct(rel(l.mass, l.orMass)) + " | " + num(l.orCg, 3) + " | " + num(l.cg, 3) + " | "
             + pct((l.cg - l.orCg) / l.length) + " | " + num(l.orCp, 3) + " | " + num(l.cp, 3) + " | "
             + pct((l.cp - l.orCp) / l.length) + " | " + num(l.mach, 2) + " | " + num(l.alpha_deg, 1) + " | "
             + (judged ? (liftoffMet(l) ? "yes" : "**no**") : "–") + " |\n";
    }
    return t + "\n";
}

// Drift: the landing point's distance from the launch, for the single-stage held flights whose
// stored series ends on the ground. Target: median |difference| at most 3 % of Loft's drift in the
// wind OpenRocket's flight met (its stored speed history: each OpenRocket flight is one random
// draw of its turbulence, and the drift under the chute is the integral of that draw), over the
// flights whose stored drift is at least 5 % of their apogee (below that the upwind travel of the
// ascent and the drift under the chute nearly cancel, and the distance is a small difference of
// large numbers: Airstart timing 2-5, the HyperTEK files).
constexpr double kDriftMedian = 0.03, kDriftMinOfApogee = 0.05;

double drift(double east, double north)
{
    return std::hypot(east, north);
}

bool driftCompared(const Flight& f)
{
    return f.gated && f.singleStage && std::isfinite(f.orEast) && std::isfinite(f.orNorth) && std::isfinite(f.east);
}

bool driftJudged(const Flight& f)
{
    return driftCompared(f) && std::isfinite(f.orWindEast) && drift(f.orEast, f.orNorth) >= kDriftMinOfApogee * f.orApogee;
}

QString driftRow(const std::vector<Flight>& flights, QStringList& failures)
{
    std::vector<double> d, calm, asFlown;
    double worst = 0;
    QString worstName;
    int shorter = 0;
    for (const Flight& f : flights) {
        if (!driftJudged(f))
            continue;
        const double dOr = drift(f.orEast, f.orNorth);
        const double r = rel(drift(f.orWindEast, f.orWindNorth), dOr);
        d.push_back(std::abs(r));
        calm.push_back(std::abs(rel(drift(f.meanWindEast, f.meanWindNorth), dOr)));
        asFlown.push_back(std::abs(rel(drift(f.east, f.north), dOr)));
        shorter += r < 0;
        if (std::abs(r) >= std::abs(worst)) {
            worst = r;
            worstName = f.file + " / " + f.sim;
        }
    }
    const double med = median(d);
    if (!(med <= kDriftMedian))
        failures << QString("median |drift difference| %1 above 3 %").arg(pct(med));
    return QString("| Drift (landing distance from the launch, in OpenRocket's stored wind) | median at most 3 % "
                   "(single-stage flights drifting at least 5 % of their apogee) | %1 (mean wind: %2; as flown "
                   "with turbulence seed 1: %3) | %4 (%5) | %6 of %7 shorter than OpenRocket's | %8 |\n")
        .arg(QString::asprintf("%.2f %%", 100 * med), QString::asprintf("%.2f %%", 100 * median(calm)),
             QString::asprintf("%.2f %%", 100 * median(asFlown)), pct(worst), esc(worstName))
        .arg(shorter)
        .arg(d.size())
        .arg(med <= kDriftMedian ? "yes" : "**no**");
}

QString driftTable(const std::vector<Flight>& flights)
{
    QString t = "## Landing point\n\n"
                "Where the rocket lands, east and north of the launch (m): OpenRocket's last stored point "
                "against Loft's ground hit, for the single-stage flights held to the targets; the drift is the "
                "distance from the launch. *Loft* is the flight as flown (turbulence seed 1, the same gusts "
                "for every flight); *mean wind* is Loft's flight again without turbulence (techdoc 4.1: the "
                "turbulence has zero mean); *OR wind* is Loft's flight in the wind OpenRocket's flight met "
                "(the speed its series stored at each step, one random draw of its turbulence), the one the "
                "target judges.\n\n"
                "| file | simulation | east OR | Loft | north OR | Loft | drift OR (m) | Loft | diff | mean wind | diff | "
                "OR wind | diff | apogee diff | flight time diff | in target |\n"
                "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const Flight& f : flights) {
        if (!driftCompared(f))
            continue;
        const double dOr = drift(f.orEast, f.orNorth), dLoft = drift(f.east, f.north);
        const double dCalm = drift(f.meanWindEast, f.meanWindNorth), dOrWind = drift(f.orWindEast, f.orWindNorth);
        t += "| " + esc(f.file) + " | " + esc(f.sim) + " | " + num(f.orEast) + " | " + num(f.east) + " | "
             + num(f.orNorth) + " | " + num(f.north) + " | " + num(dOr) + " | " + num(dLoft) + " | "
             + pct(rel(dLoft, dOr)) + " | " + num(dCalm) + " | " + pct(rel(dCalm, dOr)) + " | " + num(dOrWind)
             + " | " + pct(rel(dOrWind, dOr)) + " | " + pct(rel(f.apogee, f.orApogee)) + " | "
             + pct(rel(f.flightTime, f.orFlight)) + " | " + (driftJudged(f) ? "yes" : "no") + " |\n";
    }
    return t + "\n";
}

struct Target {
    const char* name;
    double (Flight::*loft);
    double (Flight::*ref);
    double tolerance;
};

} // namespace

class TestOpenRocketValidation : public QObject {
    Q_OBJECT
private slots:
    void flightsMatchOpenRocket();
    void tubeFinRocketLiftoffCp();
};

// The Tube fin rocket's CP at liftoff (docs/staging-notes.md, last paragraph): OpenRocket's
// stored CP at the first data point with an angle of attack under 5 deg, at that point's Mach
// and angle, against Loft's stability CP there; within 0.5 % of the rocket's length.
void TestOpenRocketValidation::tubeFinRocketLiftoffCp()
{
    Warnings w;
    const OrkFlight f = readOrkFlight((kOr + "/examples/Tube fin rocket.ork").toStdString(), "", &w);
    QVERIFY(f.fullyModelled());
    const OrkSeries& s = f.stored.series;
    std::size_t i = 0;
    while (i < s.rows.size() && !(s.at(i, "Angle of attack") < 5 * M_PI / 180))
        ++i;
    QVERIFY(i < s.rows.size());
    const double mach = s.at(i, "Mach number"), alpha = s.at(i, "Angle of attack");
    const StabilityReport r = computeStability(*f.design.rocket, nullptr, mach, alpha);
    const double tol = 0.005 * r.length_m;
    qInfo("Tube fin rocket at t = %.3f s, Mach %.3f, alpha %.3f rad: CP OpenRocket %.4f m, Loft %.4f m",
          s.at(i, "Time"), mach, alpha, s.at(i, "CP location"), r.cp_m);
    LOFT_COMPARE_ABS(r.cp_m, s.at(i, "CP location"), tol + storedHalfUnit(s.at(i, "CP location")));
}

void TestOpenRocketValidation::flightsMatchOpenRocket()
{
    const auto rows = csv();
    QVERIFY2(rows.size() >= 60, "stored-results.csv not found or short");
    std::vector<Flight> flights;
    int skipped = 0;
    for (const auto& row : rows) {
        if (row["status"] == "outdated") {
            ++skipped;
            continue;
        }
        const QString dir = QFile::exists(kOr + "/examples/" + row["file"]) ? "/examples/" : "/test-files/";
        flights.push_back(fly(kOr + dir + row["file"], row));
    }

    const Target targets[] = {
        {"Apogee", &Flight::apogee, &Flight::orApogee, kApogeeTol},
        {"Max velocity", &Flight::vmax, &Flight::orVmax, kVelocityTol},
        {"Time to apogee", &Flight::tapo, &Flight::orTapo, kTimeTol},
    };
    QStringList failures;
    QString summary;
    QTextStream sum(&summary);
    sum << "| quantity | target | median abs. difference | worst difference | flights within | met |\n"
        << "|---|---|---|---|---|---|\n";
    int gatedCount = 0;
    for (const Flight& f : flights)
        gatedCount += f.gated;
    for (const Target& t : targets) {
        std::vector<double> d;
        double worst = 0;
        QString worstName;
        int within = 0;
        for (const Flight& f : flights) {
            if (!f.gated)
                continue;
            const double r = rel(f.*(t.loft), f.*(t.ref));
            const double a = std::isfinite(r) ? std::abs(r) : INFINITY;
            d.push_back(a);
            if (a <= t.tolerance) {
                ++within;
            } else {
                const QString line = QString("%1 / %2: %3 %4 (OpenRocket %5, Loft %6)")
                                         .arg(f.file, f.sim, t.name, pct(r), num(f.*(t.ref), 3), num(f.*(t.loft), 3));
                failures << line;
            }
            if (a > std::abs(worst) || worstName.isEmpty()) {
                worst = std::isfinite(r) ? r : INFINITY;
                worstName = f.file + " / " + f.sim;
            }
        }
        const double med = median(d);
        const bool medianTarget = std::string(t.name) == "Apogee";
        const bool met = within == static_cast<int>(d.size()) && (!medianTarget || med <= kApogeeMedian);
        if (medianTarget && !(med <= kApogeeMedian))
            failures << QString("median |apogee difference| %1 above 2 %").arg(pct(med));
        sum << "| " << t.name << " | every flight within " << QString::number(100 * t.tolerance) << " %"
            << (medianTarget ? ", median at most 2 %" : "") << " | " << QString::asprintf("%.2f %%", 100 * med)
            << " | " << pct(worst) << " (" << esc(worstName) << ") | " << within << " of " << d.size()
            << " | " << (met ? "yes" : "**no**") << " |\n";
    }

    // The optimum ejection delay is burnout to apogee. Burnout is the end of the same thrust
    // curve in both programs, so its error is the time-to-apogee error in seconds: held to the
    // same 5 % of OpenRocket's time to apogee.
    std::vector<double> delayDiffs;
    double worstDelay = 0;
    QString worstDelayName;
    int delayWithin = 0;
    for (const Flight& f : flights) {
        if (!f.gated || !std::isfinite(f.delay) || !std::isfinite(f.orDelay))
            continue;
        const double d = f.delay - f.orDelay;
        delayDiffs.push_back(std::abs(d));
        if (std::abs(d) <= kTimeTol * f.orTapo)
            ++delayWithin;
        else
            failures << QString("%1 / %2: optimum delay %3 s (OpenRocket %4 s)")
                            .arg(f.file, f.sim, num(f.delay, 2), num(f.orDelay, 2));
        if (std::abs(d) >= std::abs(worstDelay)) {
            worstDelay = d;
            worstDelayName = f.file + " / " + f.sim;
        }
    }
    sum << liftoffRow(flights, failures) << driftRow(flights, failures);
    sum << "\nOptimum ejection delay (burnout to apogee, OpenRocket's `optimumdelay`): median |Loft − "
           "OpenRocket| "
        << QString::asprintf("%.2f s", median(delayDiffs)) << ", worst " << QString::asprintf("%+.2f s", worstDelay)
        << " (" << esc(worstDelayName) << "); " << delayWithin << " of " << delayDiffs.size()
        << " within 5 % of OpenRocket's time to apogee.\n";

    QString doc;
    QTextStream out(&doc);
    out << "# Validation against OpenRocket\n\n"
        << "<!-- Generated by tests/validation/test_openrocket_validation.cpp (ctest -L validation). "
           "Do not edit: update it with `LOFT_UPDATE_DOCS=1 ctest -R test_openrocket_validation`. -->\n\n"
        << "Every simulation stored in the OpenRocket designs of `../shared/openrocket/` (OpenRocket's "
           "example designs and test files) is flown by Loft with the design, motor configuration and "
           "launch conditions the file stores, and compared with the results OpenRocket stored with it "
           "(`<flightdata>`). " << skipped << " simulations whose stored results are marked outdated are "
           "skipped. Differences are (Loft − OpenRocket) / OpenRocket.\n\n"
        << "The README of the data notes that the same A8 flight reads 47.3, 48.0 and 50.6 m across "
           "OpenRocket releases: a few percent is the spread between OpenRocket versions themselves.\n\n"
        << "## Targets\n\n"
        << "Held for the " << gatedCount << " flights that Loft models completely (no parts kept as "
           "mass only or simulation extensions; staged flights, pods, booster sets and tube fins included):\n\n"
        << summary << "\n";
    if (!failures.isEmpty()) {
        out << "Missed:\n\n";
        for (const QString& s : failures)
            out << "- " << esc(s) << "\n";
        out << "\n";
    }

    auto table = [&](bool gated) {
        out << "| file | simulation | motor | apogee OR (m) | Loft | diff | v max OR (m/s) | Loft | diff | "
               "t apogee OR (s) | Loft | diff | launch mass diff | C_D OR | C_D Loft | at Mach | points to |"
            << (gated ? "" : " why not held to the targets |") << "\n"
            << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|" << (gated ? "" : "---|") << "\n";
        for (const Flight& f : flights) {
            if (f.gated != gated)
                continue;
            out << "| " << esc(f.file) << " | " << esc(f.sim) << " | " << esc(f.orMotors) << " | "
                << num(f.orApogee) << " | " << num(f.apogee) << " | " << pct(rel(f.apogee, f.orApogee)) << " | "
                << num(f.orVmax) << " | " << num(f.vmax) << " | " << pct(rel(f.vmax, f.orVmax)) << " | "
                << num(f.orTapo, 2) << " | " << num(f.tapo, 2) << " | " << pct(rel(f.tapo, f.orTapo)) << " | "
                << pct(rel(f.mass, f.orMass)) << " | " << num(f.orCd, 3) << " | " << num(f.cd, 3) << " | "
                << num(f.mach, 2) << " | " << cause(f) << " |";
            if (!gated)
                out << " " << esc(f.why.isEmpty() ? QString("–") : f.why) << " |";
            out << "\n";
        }
        out << "\n";
    };
    out << "## Flights Loft models completely\n\n";
    table(true);
    out << "## Other stored simulations\n\n"
        << "Flown as far as Loft can (motors Loft cannot light are not fired; simulation extensions "
           "do not run).\n\n";
    table(false);

    // Separated branches: target 10 % of the apogee of the stored branch's series.
    out << "## Separated stages\n\n"
        << "Each part that separates is flown from its separation to the ground on its own (its mass, "
           "aerodynamics and recovery devices); its apogee against the highest altitude of OpenRocket's "
           "stored data branch. Target: within " << QString::number(100 * kBranchApogeeTol) << " %.\n\n"
        << "| file | simulation | branch | apogee OR (m) | Loft | diff | met |\n|---|---|---|---|---|---|---|\n";
    for (const Flight& f : flights)
        for (const Flight::Branch& b : f.branches) {
            const double r = rel(b.apogee, b.orApogee);
            const bool met = std::abs(r) <= kBranchApogeeTol;
            if (f.gated && std::isfinite(r) && !met)
                failures << QString("%1 / %2: branch %3 apogee %4 (OpenRocket %5, Loft %6)")
                                .arg(f.file, f.sim, b.name, pct(r), num(b.orApogee), num(b.apogee));
            out << "| " << esc(f.file) << " | " << esc(f.sim) << " | " << esc(b.name) << " | " << num(b.orApogee)
                << " | " << num(b.apogee) << " | " << pct(r) << " | "
                << (std::isfinite(r) ? (met ? "yes" : "**no**") : "–") << " |\n";
        }
    out << "\n";
    // Why the separated stages of flights not held get what they get (kNotHeldWhy).
    bool branchNotes = false;
    for (const Flight& f : flights)
        for (const Flight::Branch& b : f.branches) {
            if (f.branchWhy.isEmpty())
                continue;
            branchNotes = true;
            out << "- *" << f.file << "* / " << f.sim << ", " << b.name << ": " << f.branchWhy;
            if (std::isfinite(b.tumble_s))
                out << " (Loft's tumble event at " << num(b.tumble_s, 2) << " s)";
            if (std::isfinite(b.axialApogee))
                out << "; with `--axial-thrust` " << num(b.axialApogee) << " m (" << pct(rel(b.axialApogee, b.orApogee))
                    << ")";
            out << ".\n";
        }
    if (branchNotes)
        out << "\n";

    out << liftoffTable(flights) << driftTable(flights);

    out << "## Drag coefficient parts at the maximum-velocity point\n\n"
        << "OpenRocket's stored friction, pressure and base drag coefficients against Loft's at the "
           "same Mach number, both referred to OpenRocket's reference area (Loft's pressure part "
           "includes the rail guides' parasitic drag, which OpenRocket books as pressure drag).\n\n"
        << "| file | simulation | Mach | friction OR | Loft | pressure OR | Loft | base OR | Loft | total OR | Loft |\n"
        << "|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const Flight& f : flights)
        if (std::isfinite(f.orCd))
            out << "| " << esc(f.file) << " | " << esc(f.sim) << " | " << num(f.mach, 2) << " | " << num(f.orCdF, 3)
                << " | " << num(f.cdF, 3) << " | " << num(f.orCdP, 3) << " | " << num(f.cdP, 3) << " | "
                << num(f.orCdB, 3) << " | " << num(f.cdB, 3) << " | " << num(f.orCd, 3) << " | " << num(f.cd, 3) << " |\n";
    out << "\n";

    out << "## Other quantities\n\n"
        << "| file | simulation | max accel. OR (m/s²) | Loft | diff | flight time OR (s) | Loft | diff | "
           "ground hit OR (m/s) | Loft | diff | rail exit OR (m/s) | Loft | diff |\n"
        << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const Flight& f : flights)
        out << "| " << esc(f.file) << " | " << esc(f.sim) << " | " << num(f.orAcc) << " | " << num(f.acc) << " | "
            << pct(rel(f.acc, f.orAcc)) << " | " << num(f.orFlight) << " | " << num(f.flightTime) << " | "
            << pct(rel(f.flightTime, f.orFlight)) << " | " << num(f.orGround, 2) << " | " << num(f.ground, 2) << " | "
            << pct(rel(f.ground, f.orGround)) << " | " << num(f.orRail, 2) << " | " << num(f.rail, 2) << " | "
            << pct(rel(f.rail, f.orRail)) << " |\n";
    out << "\n";

    // The import check over every flight with stored data.
    int massChecked = 0, massWithin = 0;
    double worstMass = 0;
    QString worstMassName;
    for (const Flight& f : flights) {
        const double r = rel(f.mass, f.orMass);
        if (!std::isfinite(r))
            continue;
        ++massChecked;
        massWithin += std::abs(r) <= 0.015;
        if (std::abs(r) >= std::abs(worstMass)) {
            worstMass = r;
            worstMassName = f.file + " / " + f.sim;
        }
    }
    out << "## Where Loft differs, and why\n\n"
        << "- **Launch mass** (column *launch mass diff*, the import and mass model check): " << massWithin
        << " of " << massChecked << " flights weigh within 1.5 % of the mass OpenRocket stored in its first data "
           "point (OpenRocket stores 3 significant digits); the largest difference is "
        << pct(worstMass) << " (" << esc(worstMassName) << ").\n"
        << "- **Drag** (column *points to*): where the launch mass agrees and the apogee does not, the "
           "zero-lift drag coefficient at the fastest point differs; the drag table splits it into "
           "friction, pressure and base drag.\n"
        << "- **Automatic radii** (import): OpenRocket writes \"auto <value>\" for a radius that "
           "follows its neighbours, the value being the part's own last manual radius (a new tube's "
           "0.025 m default), not the one it flies. Loft resolves every automatic radius from the "
           "neighbouring parts, as OpenRocket does when it loads the file. *Dual parachute "
           "deployment.ork* stores \"auto 0.025\" on a tube between 0.028321 m parts; OpenRocket's "
           "stored base drag there (0.140 at Mach 0.396, 0.12 + 0.13 M^2 over the full base, "
           "techdoc eq. 3.94) has no share for the step a 0.025 m tube would leave, so it flew a "
           "0.028321 m tube, and so does Loft.\n"
        << "- **Rail buttons** (*Dual parachute deployment.ork*, the *pressure* column): Loft "
           "charges each rail button as a launch lug of its own frontal area (techdoc 3.4.6, eq. "
           "3.95–3.96): 0.066 for the two 9.7 mm buttons. OpenRocket's stored pressure drag (0.179 "
           "at Mach 0.40) is almost all the square-edged fins' leading and trailing edges (eq. "
           "3.89–3.93, about 0.172), leaving about 0.007 for the buttons. Loft keeps the techdoc's "
           "method, the one its launch lugs use, rather than a constant chosen to match; this is "
           "most of the 2–5 % lower apogee of that file.\n"
        << "- **Base drag while the motor burns** (the *base* column where the fastest point is "
           "still under thrust): Loft subtracts the motor's exit area from the base area, as techdoc "
           "3.4.5 prescribes (the exhaust fills the base; Fleeman, Tactical missile design, its ref. 18). "
           "OpenRocket's stored base drag at those points is the full-base value, so Loft's is "
           "lower there; after burnout the two agree (eq. 3.94).\n"
        << "- **Drag table reference area**: OpenRocket writes its reference area with three "
           "decimals (\"0.003\" for 0.00252 m^2), so Loft's coefficients are rescaled to it only "
           "where the two areas differ by more than that rounding.\n"
        << "- **Skin friction**: where the *friction* columns differ, Loft's skin-friction model "
           "(techdoc 3.4.1, eq. 3.81–3.85, with its roughness and wetted areas) and OpenRocket's "
           "implementation differ for that rocket.\n"
        << "- **Rail exit**: OpenRocket's launch rod guides the rocket until it has moved one rod length, "
           "wherever its lugs or buttons sit: every stored flight clears the rod when its displacement "
           "reaches the rod length (1.00-1.09 m on the 1 m rods, the last step's overshoot), *01.One-stage.ork*, "
           "whose lug sits 0.35 m ahead of the aft end, included. Loft's own rule is the aft guide passing "
           "the rail's top (seed-errata 7); the .ork reader sets OpenRocket's (`rail_exit` `travel`, "
           "docs/design-format.md), and the .ork writer gives OpenRocket the aft-guide travel as its rod "
           "length. Read with Loft's rule, *01.One-stage.ork* left the rod at 12.4 m/s instead of 16.1 m/s "
           "and weathercocked 4.9 m farther upwind by its parachute's deployment (mean wind).\n"
        << "- **Maximum acceleration**: Loft evaluates the acceleration at every accepted step and "
           "at every point of the thrust curve (where short peaks sit), and agrees with OpenRocket "
           "to about 0.5 % where the launch mass agrees.\n"
        << "- **Ground hit velocity**: Loft reports the speed over ground at touchdown, drift with "
           "the wind included; the values OpenRocket stored are close to the vertical descent rate "
           "in some files (OpenRocket 22, *01.One-stage.ork*) and to the speed over ground in "
           "others, so this column is compared loosely.\n"
        << "- **Liftoff CP** (the *Liftoff state* table): the normal force of a set of one or two fins "
           "depends on the direction of the cross flow about the rocket's axis: techdoc eq. 3.52, the sum "
           "of sin^2 of each fin's angle to it, which OpenRocket 24.12 evaluates fin by fin at the flight's "
           "direction (a pod instance turning its fins with it); three or more evenly spaced fins sum to "
           "N/2 at any direction. The comparison gives Loft's `stability` OpenRocket's direction at "
           "liftoff: the rocket leaves the rail unrolled, so the cross flow lies along the wind, at the "
           "rod direction minus the wind direction from the fins' zero (0 deg in every stored file). That "
           "accounts for the HyperTEK designs (*Simulation extensions.ork*, *Simulation scripting.ork*: "
           "the two-fin canard set at 90 deg sums to 2, not the average 1; CP 1876 mm with the average, "
           "1781 mm at the direction, OpenRocket's 1780 mm) and for the pod designs (*Pods--airframes "
           "and winglets.ork*: wings and horizontal stabiliser at 90 deg count double, the vertical "
           "stabiliser and the cockpit at 0 deg not at all, the ventral fins at 150 deg half: CP -1.9 % "
           "to +0.3 % of the length). *Pods--powered with recovery deployment.ork* also needed the "
           "fin-fin interference of eq. 3.54 counted per tube, as OpenRocket's FinSetCalc counts the fin "
           "sets of the fins' own parent: its strakes on one tube and main fins on the next touch at the "
           "joint, and Loft had counted them as 10 parallel fins (0.75) instead of 5 (0.948) on each tube "
           "(CP -3.7 % to +0.0 %). Loft's flight still takes the roll-angle average N/2 (eq. 3.53) for "
           "sets of one or two fins.\n"
        << "- **Drift** (the *Landing point* table): both programs fly these files' average wind, constant "
           "with altitude (OpenRocket's \"Average\" model, techdoc 4.1.2), with 10 % turbulence, and the "
           "target judges Loft in the wind OpenRocket's flight met. OpenRocket's stored *Wind velocity* is "
           "the wind of each step: under the parachute its rocket moves by the integral of that column "
           "(*A simple model rocket.ork* / Simulation 4 from 17.5 s to 81.4 s: 130.13 m against 130.11 m; "
           "*01.One-stage.ork* / Simulation 1: 192.5 m against 193.0 m). Each stored flight is one draw of "
           "the turbulence, and one draw is not the mean: over those descents the wind averaged 2.03 m/s for "
           "the set 2 m/s, and in the half second after the rod, where the weathercocking is set, "
           "*01.One-stage.ork*'s averaged 1.84 m/s, *A simple model rocket.ork*'s 2.18 m/s. Loft flies that "
           "speed history (the column over the set speed, linear between the stored points), the direction "
           "the set one. Under the parachute both programs drift at the wind speed, so what remains is "
           "mostly the descent's length: a flight time shorter by the apogee's few tenths of a percent to "
           "2 % (the drag and mass columns above) drifts that much less; taking that share out "
           "(2 m/s times the difference of the descent times, measured in the mean wind) leaves a median "
           "difference of about 1 % either way. The rest is the ascent's upwind travel (the weathercocking, within "
           "a few metres either way) and the deployment transient: OpenRocket's descent steps are up to "
           "0.21 s long (its stored time step), and from the same state at deployment an accurate "
           "integration lands *A simple model rocket.ork* / Simulation 4 0.6 m short of OpenRocket's point. "
           "*Dual parachute deployment.ork* opens its main at 152.4 m; OpenRocket opens it at the first "
           "descent step below that, 3.7 to 12.2 m lower on its six flights (143.9 m on Simulation 6, "
           "steps of 0.5 s at 23 m/s under the drogue), Loft at 152.4 m (an event on the dense output), "
           "so Loft's rocket hangs longer under the main: on Simulation 6 1.6 s, 3 % of the flight and "
           "about 3 m of its 8.7 % longer drift.\n"
        << "- **Flights not held to the targets** differ by construction: the last column of their "
           "table says why.\n";

    // The committed document is rewritten only when asked (LOFT_UPDATE_DOCS=1), as the measured
    // flights' is: a plain run (CI, a user's check) leaves the source tree alone and writes its
    // table beside the test, in the working directory. Not compared with the committed one: a
    // run on other stored files (a user's own .ork files) gives another document, not a failure.
    const QString target = qEnvironmentVariableIsSet("LOFT_UPDATE_DOCS") ? kDoc : QStringLiteral("validation.md");
    QFile f(target);
    QVERIFY2(f.open(QIODevice::WriteOnly | QIODevice::Text), qPrintable("cannot write " + target));
    f.write(doc.toUtf8());
    f.close();
    qInfo("wrote %s", qPrintable(QFileInfo(target).absoluteFilePath()));

    QCOMPARE(int(kHeld.size()), kHeldCount);
    QCOMPARE(gatedCount, kHeldCount);  // every listed flight is among the stored simulations
    for (const Flight& f : flights)
        QVERIFY2(!f.gated || f.why.isEmpty(), qPrintable(f.file + " / " + f.sim + ": " + f.why));
    QVERIFY2(failures.isEmpty(), qPrintable("targets missed (see docs/validation.md):\n  " + failures.join("\n  ")));
}

QTEST_APPLESS_MAIN(TestOpenRocketValidation)
#include "test_openrocket_validation.moc"
