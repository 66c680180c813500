#pragma once
// The air (Atmosphere::at) and the mean wind (WindModel::meanVelocityAt) of one flight as
// functions of the altitude above the foot of the rail, sampled on a fixed grid of kStep_m and
// interpolated linearly between nodes (issue 16: one lookup per right-hand-side evaluation
// instead of the ISA layer search, its exp and log, two square roots and the wind-level search).
//
// The grid is filled lazily: a node is computed, exactly, the first time an altitude next to it
// is asked for, so the flight pays only for the altitudes it visits (a few hundred nodes for a
// 2 km flight), and a value depends only on the altitude, never on the order of the calls or the
// step sequence (results stay deterministic).
//
// Error of the interpolation, against the exact functions: pressure and density vary as
// exp(-z/H) with H >= 6 km in the standard atmosphere (the scale height RT/(Mg) at 200 K or
// more), so linear interpolation over 5 m errs by at most (5 m)^2 / (8 H^2) < 1e-7 relatively;
// temperature, speed of sound and viscosity are linear or nearly so in altitude within a layer.
// Within the one cell that holds a wind level, a temperature-layer boundary or a sounding level
// (where the exact profile has a kink) the error is at most a quarter of the change of slope
// times 5 m: 0.01 m/s for a shear change of 0.01 (m/s)/m; 8 mK, and 4e-5 relatively in density
// and 2e-5 in the speed of sound, at the tropopause (tests/core/sim/test_altitude_table.cpp
// checks these bounds). Below kMinAltitude_m or above
// kMaxAltitude_m, and for a non-finite altitude, the exact functions are called.
//
// One object per flight (FlightDynamics): it fills itself while being read, so it must not be
// shared between threads.
#include "atmosphere/Atmosphere.h"
#include "atmosphere/Wind.h"

#include <memory>
#include <vector>

namespace loft {

class AltitudeTable {
public:
    static constexpr double kStep_m = 5.0;
    static constexpr double kMinAltitude_m = -1000.0;  // a node (0 m, the wind's floor, is one too)
    static constexpr double kMaxAltitude_m = 100000.0;

    // Holds references: the atmosphere and the wind must outlive the table (temporaries are
    // refused).
    AltitudeTable(const Atmosphere& atmosphere, const WindModel& wind, double siteElevation_m);
    AltitudeTable(Atmosphere&&, const WindModel&, double) = delete;
    AltitudeTable(const Atmosphere&, WindModel&&, double) = delete;

    // Air at siteElevation + z and the mean wind at max(0, z), z above the foot of the rail.
    void at(double z_m, AirState& air, WindSample& meanWind);
    // As at(), only the air the equations of motion read: density, speed of sound and dynamic
    // viscosity (the same values); temperature and pressure are left as they are (the hot path
    // of every right-hand side: two interpolations fewer).
    void motionAt(double z_m, AirState& air, WindSample& meanWind);

private:
    struct Node {
        AirState air;
        WindSample wind;
        bool filled = false;
    };
    void exact(double z_m, AirState& air, WindSample& meanWind) const;
    // Nodes in blocks, allocated when first touched: a block never moves once made.
    static constexpr size_t kBlock = 128;
    struct Block {
        Node nodes[kBlock];
    };
    Node& node(size_t k);  // node k at kMinAltitude_m + k kStep_m, computed if not yet done
    template <bool AllFields>
    void lookup(double z_m, AirState& air, WindSample& meanWind);

    const Atmosphere& atmosphere_;
    const WindModel& wind_;
    double siteElevation_m_;
    std::vector<std::unique_ptr<Block>> blocks_;
};

} // namespace loft
