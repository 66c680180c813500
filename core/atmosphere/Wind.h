#pragma once
// Wind: the horizontal velocity of the air in the launch-site east-north-up frame.
// OpenRocket techdoc 4.1.2.
//
// Direction convention (meteorological): fromDirection_deg is where the wind blows FROM,
// degrees clockwise from north. A wind from 0 deg (north) blows toward the south:
// north component = -speed. A wind from 270 deg (west) blows toward the east: east = +speed.
//     east = -speed sin(from),  north = -speed cos(from).
//
// Profiles: constant, or a table by altitude ABOVE GROUND LEVEL. Between table levels the east
// and north components are interpolated linearly (not speed and angle, which would be wrong
// when the direction wraps through north); below the first and above the last level the end
// level is held. meanSpeedAt() is the magnitude of that interpolated mean vector.
//
// Turbulence (withTurbulence): the wind speed fluctuates along the local mean direction,
//     v(h, t) = vmean(h) (1 + intensity n(t)),
// so the standard deviation of the speed is intensity x mean speed. n(t) is unit-variance pink
// noise (1/f^(5/3) as techdoc 4.1.2 chooses after the Kolmogorov spectrum, Kasdin filter with 2 poles as in techdoc 4.1.2: flat below roughly 0.3-0.5 Hz, so
// gusts longer than a few seconds are rare), generated at a fixed 20 Hz (dt = 0.05 s) for duration_s
// seconds, and interpolated in t with a C1 cubic (Catmull-Rom), so the wind is a smooth,
// deterministic function of time that does not depend on the integrator's step sequence.
// Outside [0, duration_s] the series is mirrored (continuous, same statistics). A speed can
// momentarily reverse when intensity n(t) < -1, as for a real gusty light wind.
//
// Speed history (withSpeedHistory): instead of generated turbulence, the speed factor is a
// recorded one, v(h, t) = vmean(h) f(t), linear in t between the samples and held beyond the
// ends (a wind measured at the pad, or the realised wind a simulator stored with its flight:
// OpenRocket's time series keep the wind speed of each step, tests/validation).
//
// WindModel is immutable after construction and cheap to copy (shared data). velocityAt() and
// meanSpeedAt() do not allocate or throw; NaN altitude or time gives NaN components.
// Factories throw InputError for: negative, non-finite or > 200 m/s speed, a direction outside
// -360..360 deg (or NaN), non-finite altitude, mismatched table lengths, empty tables (a CSV
// with a header and no rows names its file), repeated altitudes, intensity outside 0..1,
// duration outside (0, 86400] s.
#include "util/InputError.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace loft {

struct SoundingData;

struct WindSample {
    double east_mps = 0;
    double north_mps = 0;
};

// east/north air velocity components for a wind of `speed_mps` from `fromDirection_deg`.
WindSample windFromDirection(double speed_mps, double fromDirection_deg);
// The meteorological FROM direction (deg clockwise from north, 0..360) of an air velocity;
// 0 for calm air.
double fromDirectionOf(const WindSample& airVelocity);

class WindModel {
public:
    static constexpr double kTurbulenceStep_s = 0.05;   // 20 Hz, techdoc 4.1.2
    static constexpr int kTurbulencePoles = 2;          // techdoc 4.1.2
    static constexpr double kTurbulenceAlpha = 5.0 / 3.0; // 1/f^(5/3), Kolmogorov (techdoc 4.1.2)

    WindModel() = default; // no wind, same as none()
    static WindModel none();
    static WindModel constant(double speed_mps, double fromDirection_deg);
    static WindModel table(std::vector<double> altitude_m, std::vector<double> speed_mps,
                           std::vector<double> fromDirection_deg); // altitude above ground level
    // CSV with columns altitude (AGL), speed, from-direction. Header optional; without one the
    // columns are altitude_m,speed_mps,direction_deg in that order. Header names accepted
    // (case-insensitive): altitude_m | altitude_agl_m | height_m | altitude_ft;
    // speed_mps | wind_speed_mps | speed_kt | wind_speed_kt | speed_kmh | wind_speed_kmh;
    // direction_deg | wind_direction_deg | wind_from_deg | from_deg. Other columns: Warning.
    static WindModel fromCsv(const std::string& path, Warnings* warnings = nullptr);
    // The wind columns of a sounding (SoundingTable.h format: altitude above MSL) converted to
    // altitude above the site: AGL = MSL - siteElevation_m.
    static WindModel fromSoundingCsv(const std::string& path, double siteElevation_m,
                                     Warnings* warnings = nullptr);
    // The same from levels read by another sounding reader (core/weather).
    static WindModel fromSounding(const SoundingData& levels, double siteElevation_m);

    WindModel withTurbulence(double intensity /*0..1*/, uint64_t seed, double duration_s = 600) const;
    // The speed factor f(t) from samples (time_s strictly increasing and finite, factor finite and
    // within -10..10); replaces any turbulence. InputError naming the sample otherwise.
    WindModel withSpeedHistory(std::vector<double> time_s, std::vector<double> factor) const;

    WindSample velocityAt(double altitudeAgl_m, double time_s) const; // m/s, air velocity
    double meanSpeedAt(double altitudeAgl_m) const;
    WindSample meanVelocityAt(double altitudeAgl_m) const;

    double turbulenceIntensity() const { return intensity_; }
    // Unit-variance turbulence factor n(t) (0 without turbulence).
    double turbulenceAt(double time_s) const;
    // What the mean wind is multiplied by at time_s: the speed history's f(t), else
    // 1 + intensity n(t) (1 exactly in a steady wind).
    double gustFactorAt(double time_s) const;

private:
    struct Profile {
        std::vector<double> altitude_m, east_mps, north_mps;
    };

    std::shared_ptr<const Profile> profile_;          // null: no wind
    std::shared_ptr<const std::vector<double>> noise_; // null: no turbulence
    struct SpeedHistory {
        std::vector<double> time_s, factor;
    };
    std::shared_ptr<const SpeedHistory> history_;      // null: none
    double intensity_ = 0;
};

} // namespace loft
