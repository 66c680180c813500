#pragma once
// The one CSV tokenizer: splits a line of a user's table (NumericCsv: drag, wind, sounding and
// thrust-mass tables) or of a thrust-curve CSV (motor/ThrustCsvParser.cpp) into fields.
//
// The separator is chosen per line, so that a file mixing "a, b" and "a,b" still reads:
// ';' if the line has one (then ',' is the decimal mark of a European spreadsheet export,
// "0,5;0,45", and is turned into '.' in a field without a '.'), else ',', else tab, else runs
// of blanks (space, tab, \v, \f). Fields are trimmed of blanks and of one pair of surrounding
// double quotes; trailing empty fields ("0.5,0.45,") are dropped, an empty field between others
// is kept (the caller reports it). Comment lines and line ends are the caller's business.
#include <string>
#include <string_view>
#include <vector>

namespace loft {

std::vector<std::string> splitCsvFields(std::string_view line);

// The whole text of a CSV file as UTF-8 without its byte-order mark. Throws InputError naming
// the file if it cannot be opened or is UTF-16 (line 1).
std::string readCsvText(const std::string& path);
// The text split into lines at \n, \r\n or a lone \r; line i of the file is element i - 1.
std::vector<std::string> splitCsvLines(const std::string& text);
// `s` as one field of a CSV Loft writes: as it is, or, if it holds a comma, quote or line end,
// in double quotes with its quotes doubled (RFC 4180).
std::string quoteCsvField(const std::string& s);

} // namespace loft
