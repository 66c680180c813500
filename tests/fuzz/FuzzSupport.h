#pragma once
// Shared by the libFuzzer targets (tests/fuzz/README.md): turning the fuzzer's bytes into text
// or a scratch file, and the contracts every reader must keep beyond "no crash":
//   - the only exception that escapes a reader is loft::InputError, and it names the file it
//     was given (its location's file, and its text starts with it);
//   - a motor that was accepted answers every query with finite numbers;
//   - table lookups at finite arguments are finite.
// A broken contract prints what broke and aborts, which libFuzzer reports as a crash and saves.
#include "motor/Motor.h"
#include "util/InputError.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>

namespace loft::fuzz {

inline std::string text(const uint8_t* data, size_t size)
{
    return std::string(reinterpret_cast<const char*>(data), size);
}

[[noreturn]] inline void violation(const std::string& what)
{
    std::fprintf(stderr, "contract violated: %s\n", what.c_str());
    std::fflush(stderr);
    std::abort();
}

inline void require(bool ok, const std::string& what)
{
    if (!ok)
        violation(what);
}

// Writes `bytes` to a scratch file of this process (in /dev/shm when there is one, so the
// fuzzer does not wear the disk) and returns its path; the name ends in `extension`.
inline std::string scratchFile(const std::string& bytes, const char* extension)
{
    static const std::string dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
    const std::string path = dir + "/loft-fuzz-" + std::to_string(getpid()) + extension;
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
    return path;
}

// The error names `file`.
inline void checkNamesFile(const InputError& e, const std::string& file)
{
    require(e.where().file == file, "InputError names '" + e.where().file + "', not '" + file + "': " + e.what());
    require(std::string(e.what()).rfind(file, 0) == 0, std::string("InputError text does not start with the file: ") + e.what());
}

// Runs a reader; an InputError must name `file`; any other exception escapes to libFuzzer
// (an uncaught exception is a crash there).
template <class Fn>
void readExpectingOnlyInputError(const std::string& file, Fn fn)
{
    try {
        fn();
    } catch (const InputError& e) {
        checkNamesFile(e, file);
    }
}

inline bool finite(double v) { return std::isfinite(v); }

// Every query of an accepted motor is finite, at times before, during and after the burn and
// at non-finite times (which the queries treat as outside the burn).
inline void checkMotor(const Motor& m)
{
    const double burn = m.burnTime_s();
    require(finite(burn) && burn > 0, "burn time " + std::to_string(burn));
    require(finite(m.totalImpulse_ns()) && m.totalImpulse_ns() > 0, "total impulse");
    require(finite(m.averageThrust_n()) && finite(m.maxThrust_n()), "average or maximum thrust");
    require(!m.impulseClass().empty(), "impulse class");
    const double times[] = {-1.0, 0.0, 1e-9, burn / 7, burn / 3, burn / 2, burn * 0.999, burn, burn + 1, 1e9,
                            -1e9, NAN, INFINITY, -INFINITY};
    for (double t : times) {
        const MotorMassState s = m.massState(t);
        const std::string at = " at t = " + std::to_string(t) + " of " + m.id();
        require(finite(m.thrust(t)) && m.thrust(t) >= 0, "thrust" + at);
        require(finite(m.impulse_ns(t)), "impulse" + at);
        require(finite(m.massFlow_kgps(t)) && m.massFlow_kgps(t) >= 0, "mass flow" + at);
        require(finite(s.mass_kg) && s.mass_kg >= 0, "mass" + at);
        require(finite(s.cg_m) && finite(s.ixx_kgm2) && finite(s.iyy_kgm2), "CG or inertia" + at);
    }
}

} // namespace loft::fuzz
