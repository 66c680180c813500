#pragma once
// A flight log made by Loft itself: a design's simulated flight written as an altimeter's CSV
// (time and altitude, the rows of its series at a given rate), for tests whose expected answer is
// the design's own numbers.
#include "calibration/FlightCalibration.h"

#include <QTemporaryDir>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

namespace loft::test {

// Writes the flight of `design` as "time (s),altitude (m)" every `interval_s`, from 1 s before
// the launch (pad samples at 0 m, as an altimeter records them) to the ground hit.
inline std::string writeSyntheticLog(const QTemporaryDir& dir, const char* name, const Design& design,
                                     double interval_s = 0.05)
{
    const FlightResult r = flyForComparison(design, kCalibrationRtol);
    const std::string path = dir.filePath(name).toStdString();
    std::ofstream out(path);
    out << "time (s),altitude (m)\n";
    char line[64];
    for (double t = -1.0; t < 0; t += interval_s) {
        std::snprintf(line, sizeof line, "%.4f,0\n", t);
        out << line;
    }
    const SimulatedTrack track = simulatedTrack(r);
    for (double t = 0; t <= track.time_s.back(); t += interval_s) {
        std::snprintf(line, sizeof line, "%.4f,%.4f\n", t + track.liftoffTime_s, track.altitudeAt(t));
        out << line;
    }
    return path;
}

} // namespace loft::test
