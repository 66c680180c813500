// Thrust-curve CSV reader (motor/MotorFile.h) from bytes, and readMotorFile's dispatch on the
// content of a file without a known extension.
#include "FuzzSupport.h"
#include "motor/MotorFile.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    using namespace loft;
    const std::string in = fuzz::text(data, size);
    const std::string file = "fuzz.csv";
    fuzz::readExpectingOnlyInputError(file, [&] { fuzz::checkMotor(parseThrustCsv(in, file)); });
    const std::string path = fuzz::scratchFile(in, ".motor");
    fuzz::readExpectingOnlyInputError(path, [&] {
        for (const Motor& m : readMotorFile(path))
            fuzz::checkMotor(m);
    });
    return 0;
}
