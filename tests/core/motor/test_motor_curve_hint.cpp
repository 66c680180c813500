// Motor::thrust and Motor::massState with a MotorCurveHint give the same bits as without: at many
// times in order forward, backward, at random, at the curve's points and outside the burn, with
// one hint carried through every sequence (as a flight carries it), for each mass model (the
// impulse-proportional one, a file's mass and CG columns, a design's propellant-mass curve and
// grains). The hint is a search shortcut, never a change of the answer.
#include "ExpectInputError.h"
#include "motor/Motor.h"
#include "motor/MotorFile.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

using namespace loft;
using loft::test::sharedPath;

namespace {

std::uint64_t bits(double x)
{
    std::uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    return b;
}

// A real curve of many points: AMW L1276 from the bundled library (ThrustCurve.org export).
Motor libraryMotor()
{
    const auto motors = readMotorFile(sharedPath("motors/library/AMW_2730L1276-P_bc5c5779.eng"));
    return motors.front();
}

// The same motor with a mass column and a CG column per point (as a RockSim file gives them).
Motor withMassColumns(Motor m)
{
    const double n = static_cast<double>(m.time_s.size());
    m.mass_kg.clear();
    m.cg_m.clear();
    for (std::size_t i = 0; i < m.time_s.size(); ++i) {
        m.mass_kg.push_back(m.totalMass_kg - m.propellantMass_kg * i / (n - 1));
        m.cg_m.push_back(0.5 * m.length_m + 0.01 * std::sin(static_cast<double>(i)));
    }
    m.finalize();
    return m;
}

// The same motor with a design's detail: a propellant-mass curve on its own time grid and grains.
Motor withDetail(Motor m)
{
    auto d = std::make_shared<MotorDetail>();
    d->dryMass_kg = m.totalMass_kg - m.propellantMass_kg;
    d->dryCg_m = 0.4 * m.length_m;
    d->propellantMass_kg = m.propellantMass_kg;
    d->propellantCg_m = 0.5 * m.length_m;
    const double burn = m.burnTime_s();
    for (int i = 0; i <= 37; ++i) {
        const double t = burn * i / 37.0;
        d->curveTime_s.push_back(t);
        d->curveMass_kg.push_back(m.propellantMass_kg * (1 - std::sqrt(i / 37.0)));
    }
    GrainGeometry g;
    g.count = 3;
    g.outerRadius_m = 0.45 * m.diameter_m;
    g.innerRadius_m = 0.15 * m.diameter_m;
    g.height_m = 0.25 * m.length_m;
    g.separation_m = 0.003;
    g.density_kgm3 = 1;
    g.density_kgm3 = m.propellantMass_kg / g.initialMass_kg();  // the grains hold the propellant
    d->grains = g;
    m.detail = d;
    return m;
}

// The query times: inside the burn (fine and coarse steps), each curve point exactly and just
// beside it, before ignition, past burnout, and non-finite.
std::vector<double> forwardTimes(const Motor& m)
{
    std::vector<double> t;
    const double burn = m.burnTime_s();
    for (int i = -20; i <= 2400; ++i)
        t.push_back(burn * i / 2000.0);
    for (double p : m.time_s) {
        t.push_back(p);
        t.push_back(std::nextafter(p, -1.0));
        t.push_back(std::nextafter(p, 1e9));
    }
    std::sort(t.begin(), t.end());
    t.push_back(std::numeric_limits<double>::infinity());
    return t;
}

// Every query with one hint carried through `times` against the unhinted query, bit for bit.
// Returns the number of values compared.
int compareAlong(const Motor& m, const std::vector<double>& times, MotorCurveHint& hint)
{
    int compared = 0;
    for (double t : times) {
        const double f = m.thrust(t), fh = m.thrust(t, hint);
        if (bits(f) != bits(fh))
            qFatal("thrust at t = %.17g: %.17g unhinted, %.17g hinted", t, f, fh);
        const MotorMassState a = m.massState(t), b = m.massState(t, hint);
        const double av[] = {a.mass_kg, a.cg_m, a.ixx_kgm2, a.iyy_kgm2};
        const double bv[] = {b.mass_kg, b.cg_m, b.ixx_kgm2, b.iyy_kgm2};
        for (int k = 0; k < 4; ++k)
            if (bits(av[k]) != bits(bv[k]))
                qFatal("mass state field %d at t = %.17g: %.17g unhinted, %.17g hinted", k, t, av[k], bv[k]);
        compared += 5;
    }
    return compared;
}

void checkEverySequence(const Motor& m)
{
    QVERIFY(m.time_s.size() > 10);
    MotorCurveHint hint;
    std::vector<double> times = forwardTimes(m);
    times.push_back(std::numeric_limits<double>::quiet_NaN());
    int compared = compareAlong(m, times, hint);
    std::reverse(times.begin(), times.end());
    compared += compareAlong(m, times, hint);
    std::mt19937_64 rng(20261217);
    std::shuffle(times.begin(), times.end(), rng);
    compared += compareAlong(m, times, hint);
    // A stale hint from beyond the curve's end, and one from another motor's longer curve.
    hint.segment = m.time_s.size() + 5;
    hint.detailSegment = 1000;
    compared += compareAlong(m, times, hint);
    QVERIFY(compared > 3 * 5 * 2400);
    // The thrust inside the burn is not trivially zero (the comparison saw the curve).
    QVERIFY(m.thrust(0.5 * m.burnTime_s(), hint) > 0);
}

} // namespace

class TestMotorCurveHint : public QObject {
    Q_OBJECT
private slots:
    void impulseMassModel() { checkEverySequence(libraryMotor()); }
    void massAndCgColumns() { checkEverySequence(withMassColumns(libraryMotor())); }
    void designDetail() { checkEverySequence(withDetail(libraryMotor())); }
    void hintFollowsTheTime();
};

void TestMotorCurveHint::hintFollowsTheTime()
{
    // After a query inside the burn the hint holds that time's segment (what the next query of a
    // flight starts from): time_s[k] <= t < time_s[k + 1].
    const Motor m = libraryMotor();
    MotorCurveHint hint;
    for (double t : {0.37 * m.burnTime_s(), 0.05 * m.burnTime_s(), 0.93 * m.burnTime_s()}) {
        m.thrust(t, hint);
        QVERIFY(hint.segment + 1 < m.time_s.size());
        QVERIFY(m.time_s[hint.segment] <= t);
        QVERIFY(t < m.time_s[hint.segment + 1]);
    }
}

QTEST_APPLESS_MAIN(TestMotorCurveHint)
#include "test_motor_curve_hint.moc"
