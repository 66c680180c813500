#pragma once
// Replacing a file's contents so that a failure never destroys what was there: every file Loft
// writes for the user (designs, reports, CSV exports, .ork) goes through here.
#include <functional>
#include <string>

namespace loft {

// Writes `text` to a temporary file in the same folder, flushes it to disk, then renames it over
// `path` (POSIX rename() is atomic on one file system), so the old file survives any failure.
// An existing file's permissions are kept; a symbolic link is followed (its target is replaced,
// the link stays). A target that exists and is neither a regular file nor a folder (a pipe, a
// terminal, /dev/stdout, /dev/null) is written to directly instead. Throws InputError (file =
// path, field "file") naming what failed and why.
void writeFileAtomically(const std::string& path, const std::string& text);
// The same with the text made piece by piece, so that a large file (100,000 Monte Carlo samples)
// is never held in memory whole: `next` sets its argument to the next piece and returns true, or
// returns false when there is no more.
void writeFileAtomically(const std::string& path, const std::function<bool(std::string& piece)>& next);

} // namespace loft
