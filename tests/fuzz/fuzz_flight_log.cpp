// Flight-log CSV (readFlightLog): an accepted log has at least 2 samples, every number finite,
// time increasing from 0 at liftoff (or the file's own zero for a GNSS track), and every column
// it holds as long as its time.
#include "FuzzSupport.h"
#include "flightlog/FlightLog.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    using namespace loft;
    const std::string path = fuzz::scratchFile(fuzz::text(data, size), ".csv");
    fuzz::readExpectingOnlyInputError(path, [&] {
        const FlightLog log = readFlightLog(path);
        const size_t n = log.time_s.size();
        fuzz::require(n >= 2, "fewer than 2 samples accepted");
        fuzz::require(!log.hasAltitude() || log.time_s.front() == 0.0, "time does not start at liftoff");
        for (size_t i = 0; i < n; ++i) {
            fuzz::require(fuzz::finite(log.time_s[i]), "time " + std::to_string(i));
            fuzz::require(i == 0 || log.time_s[i] > log.time_s[i - 1], "time not increasing at " + std::to_string(i));
        }
        for (const std::vector<double>* column : {&log.altitude_m, &log.velocity_mps, &log.acceleration_mps2,
                                                  &log.latitude_deg, &log.longitude_deg}) {
            fuzz::require(column->empty() || column->size() == n, "a column shorter than the time");
            for (double v : *column)
                fuzz::require(fuzz::finite(v), "a value that is not finite");
        }
        fuzz::require(fuzz::finite(log.liftoffTimeInFile_s), "liftoff time");
    });
    return 0;
}
