// Wind-profile CSV (WindModel::fromCsv): an accepted profile gives finite wind at every finite
// altitude and time, with and without turbulence.
#include "FuzzSupport.h"
#include "atmosphere/Wind.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    using namespace loft;
    const std::string path = fuzz::scratchFile(fuzz::text(data, size), ".csv");
    fuzz::readExpectingOnlyInputError(path, [&] {
        Warnings warnings;
        const WindModel w = WindModel::fromCsv(path, &warnings);
        const WindModel gusty = w.withTurbulence(0.2, 7, 30);
        for (double z : {-10.0, 0.0, 5.0, 300.0, 2000.0, 1e5})
            for (double t : {0.0, 1.3, 29.9, 100.0}) {
                const WindSample a = w.velocityAt(z, t), b = gusty.velocityAt(z, t);
                fuzz::require(fuzz::finite(a.east_mps) && fuzz::finite(a.north_mps) && fuzz::finite(b.east_mps)
                                  && fuzz::finite(b.north_mps),
                              "wind at " + std::to_string(z) + " m, " + std::to_string(t) + " s");
            }
    });
    return 0;
}
