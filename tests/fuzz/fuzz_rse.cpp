// RockSim .rse reader (motor/MotorFile.h) from bytes, strict and lenient.
#include "FuzzSupport.h"
#include "motor/MotorFile.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    using namespace loft;
    const std::string in = fuzz::text(data, size);
    const std::string file = "fuzz.rse";
    fuzz::readExpectingOnlyInputError(file, [&] {
        for (const Motor& m : parseRse(in, file))
            fuzz::checkMotor(m);
    });
    fuzz::readExpectingOnlyInputError(file, [&] {
        Warnings warnings;
        for (const Motor& m : parseRse(in, file, warnings))
            fuzz::checkMotor(m);
    });
    return 0;
}
