// Sounding / atmosphere table (atmosphere/SoundingTable.h, Atmosphere::fromTable) and the wind
// it carries (WindModel::fromSoundingCsv): every lookup at a finite altitude within the
// atmosphere's range is finite and physical (T > 0, p >= 0, rho >= 0). Pressure may underflow to
// 0 far above a cold table top (corpus regression-cold-top-pressure-underflow.csv: 108 K at
// 51 km, about 25 K on the shifted standard profile higher up: a scale height near 730 m, so p
// falls below 1e-308 Pa some 500 km up), which is harmless.
#include "FuzzSupport.h"
#include "atmosphere/Atmosphere.h"
#include "atmosphere/Wind.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    using namespace loft;
    const std::string path = fuzz::scratchFile(fuzz::text(data, size), ".csv");
    const double altitudes[] = {Atmosphere::kMinAltitude_m, -100.0, 0.0, 1.0, 1000.0, 11000.0, 30000.0, 84000.0,
                                Atmosphere::kMaxAltitude_m};
    fuzz::readExpectingOnlyInputError(path, [&] {
        const Atmosphere a = Atmosphere::fromTable(path);
        for (double z : altitudes) {
            const AirState s = a.at(z);
            fuzz::require(fuzz::finite(s.temperature_K) && s.temperature_K > 0 && fuzz::finite(s.pressure_Pa)
                              && s.pressure_Pa >= 0 && fuzz::finite(s.density_kgm3) && s.density_kgm3 >= 0
                              && fuzz::finite(s.speedOfSound_mps) && fuzz::finite(s.dynamicViscosity_Pas),
                          "air state at " + std::to_string(z) + " m");
        }
    });
    fuzz::readExpectingOnlyInputError(path, [&] {
        const WindModel w = WindModel::fromSoundingCsv(path, 100.0);
        for (double z : altitudes) {
            const WindSample v = w.velocityAt(z, 0.0);
            fuzz::require(fuzz::finite(v.east_mps) && fuzz::finite(v.north_mps), "wind at " + std::to_string(z) + " m");
        }
    });
    return 0;
}
