#include "calibration/FlightComparison.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace loft {

namespace {

// Slope of the least-squares line through (t, z).
double fittedSlope(const std::vector<double>& t, const std::vector<double>& z)
{
    const double n = static_cast<double>(t.size());
    double st = 0, sz = 0;
    for (size_t i = 0; i < t.size(); ++i) {
        st += t[i];
        sz += z[i];
    }
    const double mt = st / n, mz = sz / n;
    double stt = 0, stz = 0;
    for (size_t i = 0; i < t.size(); ++i) {
        stt += (t[i] - mt) * (t[i] - mt);
        stz += (t[i] - mt) * (z[i] - mz);
    }
    return stt > 0 ? stz / stt : NAN;
}

} // namespace

double SimulatedTrack::altitudeAt(double t) const
{
    if (time_s.empty() || !(t >= time_s.front() && t <= time_s.back()))
        return NAN;
    const auto hi = std::lower_bound(time_s.begin(), time_s.end(), t);
    const size_t j = static_cast<size_t>(hi - time_s.begin());
    if (j == 0)
        return altitude_m.front();
    const double w = (t - time_s[j - 1]) / (time_s[j] - time_s[j - 1]);
    return altitude_m[j - 1] + w * (altitude_m[j] - altitude_m[j - 1]);
}

SimulatedTrack simulatedTrack(const FlightResult& result)
{
    if (!result.ok())
        throw InputError({}, "the simulated flight failed: " + result.failureMessage);
    const FlightTimeSeries& s = result.series;
    const int ct = s.columnIndex("time"), cz = s.columnIndex("altitude"), cv = s.columnIndex("vertical_velocity");
    if (s.rows.size() < 2)
        throw InputError({}, "the simulated flight has no time series");
    // Liftoff: the last row still on the pad before the altitude first rises.
    size_t lift = 0;
    while (lift + 1 < s.rows.size() && s.rows[lift + 1][static_cast<size_t>(cz)] <= 0.0)
        ++lift;
    SimulatedTrack track;
    track.liftoffTime_s = s.rows[lift][static_cast<size_t>(ct)];
    for (size_t i = lift; i < s.rows.size(); ++i) {
        const double t = s.rows[i][static_cast<size_t>(ct)] - track.liftoffTime_s;
        if (!track.time_s.empty() && !(t > track.time_s.back()))
            continue;  // an event row at the same instant as an output row
        track.time_s.push_back(t);
        track.altitude_m.push_back(s.rows[i][static_cast<size_t>(cz)]);
        track.verticalVelocity_mps.push_back(s.rows[i][static_cast<size_t>(cv)]);
    }
    return track;
}

std::vector<double> measuredVerticalVelocity(const FlightLog& log, std::string* source)
{
    if (log.hasVelocity()) {
        if (source)
            *source = "the log's velocity column";
        return log.velocity_mps;
    }
    if (source)
        *source = "the derivative of a local quadratic fit to the log's altitude over "
                  + std::to_string(static_cast<int>(kVelocityFitWindow_s * 1000)) + " ms";
    const std::vector<double>& t = log.time_s;
    const std::vector<double>& z = log.altitude_m;
    std::vector<double> v(t.size(), 0.0);
    size_t lo = 0, hi = 0;
    for (size_t i = 0; i < t.size(); ++i) {
        while (t[lo] < t[i] - kVelocityFitWindow_s / 2)
            ++lo;
        while (hi + 1 < t.size() && t[hi + 1] <= t[i] + kVelocityFitWindow_s / 2)
            ++hi;
        const size_t n = hi - lo + 1;
        if (n < 3) {  // too sparse for a quadratic: the neighbours' difference
            const size_t a = i > 0 ? i - 1 : i, b = i + 1 < t.size() ? i + 1 : i;
            v[i] = b > a ? (z[b] - z[a]) / (t[b] - t[a]) : 0.0;
            continue;
        }
        // z = c0 + c1 (t - t_i) + c2 (t - t_i)^2 by least squares; the slope at t_i is c1.
        Eigen::MatrixXd A(n, 3);
        Eigen::VectorXd y(n);
        for (size_t k = 0; k < n; ++k) {
            const double d = t[lo + k] - t[i];
            A(static_cast<Eigen::Index>(k), 0) = 1;
            A(static_cast<Eigen::Index>(k), 1) = d;
            A(static_cast<Eigen::Index>(k), 2) = d * d;
            y(static_cast<Eigen::Index>(k)) = z[lo + k];
        }
        const double c1 = A.colPivHouseholderQr().solve(y)(1);
        v[i] = std::isfinite(c1) ? c1 : 0.0;
    }
    return v;
}

std::vector<double> ascentResiduals(const FlightLog& log, const SimulatedTrack& track)
{
    std::vector<double> r;
    const size_t apogee = log.apogeeIndex();
    for (size_t i = 0; i <= apogee; ++i) {
        const double sim = track.altitudeAt(log.time_s[i]);
        if (std::isfinite(sim))
            r.push_back(sim - log.altitude_m[i]);
    }
    return r;
}

FlightComparison compareFlight(const FlightLog& log, const FlightResult& result)
{
    if (!log.hasAltitude())
        throw InputError({log.path, 0, "altitude"}, "the log has no altitude to compare (a GNSS track)");
    const SimulatedTrack track = simulatedTrack(result);
    FlightComparison c;
    c.simulatedLiftoffTime_s = track.liftoffTime_s;
    const size_t a = log.apogeeIndex();
    c.measuredApogee_m = log.altitude_m[a];
    c.measuredTimeToApogee_s = log.time_s[a];
    c.simulatedApogee_m = result.apogee_m;
    c.simulatedTimeToApogee_s = result.timeToApogee_s - track.liftoffTime_s;
    c.apogeeError_pct = c.measuredApogee_m > 0 ? 100 * (c.simulatedApogee_m - c.measuredApogee_m) / c.measuredApogee_m
                                               : NAN;
    c.timeToApogeeError_s = c.simulatedTimeToApogee_s - c.measuredTimeToApogee_s;

    const std::vector<double> v = measuredVerticalVelocity(log, &c.measuredVelocitySource);
    c.measuredMaxVelocity_mps = *std::max_element(v.begin(), v.begin() + static_cast<long>(a) + 1);
    c.simulatedMaxVelocity_mps = *std::max_element(track.verticalVelocity_mps.begin(), track.verticalVelocity_mps.end());

    const std::vector<double> r = ascentResiduals(log, track);
    double ss = 0;
    for (double x : r)
        ss += x * x;
    c.ascentSamples = static_cast<int>(r.size());
    c.ascentRms_m = r.empty() ? NAN : std::sqrt(ss / static_cast<double>(r.size()));
    if (static_cast<size_t>(c.ascentSamples) < a + 1)
        c.notes.push_back(std::to_string(a + 1 - static_cast<size_t>(c.ascentSamples))
                          + " ascent samples lie beyond the simulated flight and are not in the RMS");

    for (size_t d = 0; d < result.deployments.size(); ++d) {
        const DeploymentSummary& dep = result.deployments[d];
        const double top = std::min(dep.altitude_m, c.measuredApogee_m);
        const double bottom = d + 1 < result.deployments.size() ? result.deployments[d + 1].altitude_m : 0.0;
        const double upper = bottom + 0.5 * (top - bottom);
        std::vector<double> ts, zs;
        for (size_t i = a; i < log.time_s.size(); ++i)
            if (log.altitude_m[i] >= bottom && log.altitude_m[i] <= upper) {
                ts.push_back(log.time_s[i]);
                zs.push_back(log.altitude_m[i]);
            }
        DescentRateComparison rate{dep.name, NAN, dep.descentRate_mps};
        if (ts.size() >= 3 && top > bottom)
            rate.measured_mps = -fittedSlope(ts, zs);
        else
            c.notes.push_back("the log does not cover the descent under '" + dep.name + "' (between "
                              + std::to_string(static_cast<int>(std::lround(upper))) + " and "
                              + std::to_string(static_cast<int>(std::lround(bottom))) + " m)");
        c.descentRates.push_back(rate);
    }
    return c;
}

} // namespace loft
