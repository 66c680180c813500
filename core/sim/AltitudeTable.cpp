#include "sim/AltitudeTable.h"

#include <algorithm>
#include <cmath>

namespace loft {

namespace {
const size_t kNodes = static_cast<size_t>(
    std::lround((AltitudeTable::kMaxAltitude_m - AltitudeTable::kMinAltitude_m) / AltitudeTable::kStep_m)) + 1;

double lerp(double a, double b, double f) { return a + f * (b - a); }
} // namespace

AltitudeTable::AltitudeTable(const Atmosphere& atmosphere, const WindModel& wind, double siteElevation_m)
    : atmosphere_(atmosphere), wind_(wind), siteElevation_m_(siteElevation_m)
{
}

void AltitudeTable::exact(double z, AirState& air, WindSample& meanWind) const
{
    air = atmosphere_.at(siteElevation_m_ + z);
    meanWind = wind_.meanVelocityAt(std::max(0.0, z));
}

AltitudeTable::Node& AltitudeTable::node(size_t k)
{
    const size_t b = k / kBlock;
    if (b >= blocks_.size())
        blocks_.resize(b + 1);
    if (!blocks_[b])
        blocks_[b] = std::make_unique<Block>();
    Node& n = blocks_[b]->nodes[k % kBlock];
    if (!n.filled) {
        exact(kMinAltitude_m + static_cast<double>(k) * kStep_m, n.air, n.wind);
        n.filled = true;
    }
    return n;
}

template <bool AllFields>
void AltitudeTable::lookup(double z, AirState& air, WindSample& meanWind)
{
    const double u = (z - kMinAltitude_m) * (1.0 / kStep_m);
    if (!(u >= 0.0 && u < static_cast<double>(kNodes - 1))) {
        exact(z, air, meanWind);
        return;
    }
    const size_t k = static_cast<size_t>(u);
    const double f = u - static_cast<double>(k);
    // Fast path: both nodes in one block that exists, both filled.
    const size_t b = k / kBlock, i = k % kBlock;
    const Node* a0 = b < blocks_.size() && blocks_[b] && i + 1 < kBlock ? &blocks_[b]->nodes[i] : nullptr;
    if (!a0 || !a0[0].filled || !a0[1].filled) {
        node(k);
        node(k + 1);
        a0 = nullptr;
    }
    const Node& a = a0 ? a0[0] : node(k);
    const Node& n1 = a0 ? a0[1] : node(k + 1);
    if constexpr (AllFields) {
        air.temperature_K = lerp(a.air.temperature_K, n1.air.temperature_K, f);
        air.pressure_Pa = lerp(a.air.pressure_Pa, n1.air.pressure_Pa, f);
    }
    air.density_kgm3 = lerp(a.air.density_kgm3, n1.air.density_kgm3, f);
    air.speedOfSound_mps = lerp(a.air.speedOfSound_mps, n1.air.speedOfSound_mps, f);
    air.dynamicViscosity_Pas = lerp(a.air.dynamicViscosity_Pas, n1.air.dynamicViscosity_Pas, f);
    meanWind.east_mps = lerp(a.wind.east_mps, n1.wind.east_mps, f);
    meanWind.north_mps = lerp(a.wind.north_mps, n1.wind.north_mps, f);
}

void AltitudeTable::at(double z, AirState& air, WindSample& meanWind)
{
    lookup<true>(z, air, meanWind);
}

void AltitudeTable::motionAt(double z, AirState& air, WindSample& meanWind)
{
    lookup<false>(z, air, meanWind);
}

} // namespace loft
