// .loft reader (io/LoftFile.h) from bytes, with a round trip: a design that was read is written,
// the text read again must give a design that writes the same text (the writer's output is
// always readable, and nothing read is lost or changed by a second save).
#include "FuzzSupport.h"
#include "io/LoftFile.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    using namespace loft;
    const std::string file = "fuzz.loft";
    fuzz::readExpectingOnlyInputError(file, [&] {
        Warnings warnings;
        const Design d = parseLoft(fuzz::text(data, size), file, &warnings);
        const std::string once = serializeLoft(d);
        try {
            const std::string twice = serializeLoft(parseLoft(once, "written.loft"));
            fuzz::require(twice == once, "writing the design read back gives another text:\n" + once + "\n---\n" + twice);
        } catch (const InputError& e) {
            fuzz::violation(std::string("the written design does not read back: ") + e.what() + "\n" + once);
        }
    });
    return 0;
}
