// OpenRocket .ork import (ork/OrkFile.h) from bytes (ZIP, gzip or plain XML): only InputError
// naming the file; an imported motor answers every query with finite numbers; the imported
// design can be saved as .loft and read back.
#include "FuzzSupport.h"
#include "io/LoftFile.h"
#include "ork/OrkFile.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    using namespace loft;
    const std::string path = fuzz::scratchFile(fuzz::text(data, size), ".ork");
    fuzz::readExpectingOnlyInputError(path, [&] {
        Warnings warnings;
        const OrkFlight f = readOrkFlight(path, "", &warnings);
        if (f.motor)
            fuzz::checkMotor(*f.motor);
        const std::string once = serializeLoft(f.design);
        try {
            parseLoft(once, "imported.loft");
        } catch (const InputError& e) {
            fuzz::violation(std::string("the imported design, saved as .loft, does not read back: ") + e.what());
        }
    });
    return 0;
}
