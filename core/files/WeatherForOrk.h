#pragma once
// What an OpenRocket design can hold of a design's day's weather. OpenRocket has no weather file
// and no launch time; it holds a multi-level wind (altitude, speed, direction) and the
// temperature and pressure at the site under its extended standard atmosphere. So before an
// .ork is written (saveDesign, files/DesignFiles.h) the weather file's profile over the site at
// the launch time (WeatherSeries, the reader a flight uses) becomes those: the wind at the site
// (the profile's own extrapolation below its lowest level) and at every level above it, and the
// air's temperature and pressure at the site elevation. The weather file, launch time and
// Monte Carlo window are then cleared from the conditions, and one warning says what was written
// instead. A weather file that cannot be read leaves the conditions as they are, with a warning
// naming the reader's error (the .ork writer then warns the file is not written).
#include "model/Design.h"
#include "util/InputError.h"

#include <string>

namespace loft {

// `designPath` anchors a relative weather file (the design's sourcePath); `what` names the
// simulation in the warning.
void weatherAsOrkConditions(LaunchConditions& c, const std::string& designPath, const std::string& what,
                            Warnings* warnings);

} // namespace loft
