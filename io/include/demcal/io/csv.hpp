#pragma once
// Comma-separated tables of doubles: measured target curves in, small result tables out.
// One header line of column names, then one row per line; '#' lines and blank lines are skipped.
#include <string>
#include <vector>

#include "demcal/io/table.hpp"

namespace demcal::io {

// Header line plus rows, numbers as %.9g, "\n" line ends. Names containing ',', '"' or spaces
// at either end are double-quoted. Throws std::invalid_argument on mismatched column lengths.
std::string to_csv(const std::vector<std::string>& header,
                   const std::vector<std::vector<double>>& columns);

// to_csv written with write_text_atomic.
void write_csv(const std::string& path, const std::vector<std::string>& header,
               const std::vector<std::vector<double>>& columns);

// Parses CSV text; `name` stands for the file in messages. Throws std::runtime_error
// "name:line: ..." for a wrong field count or a field that is not a number.
Table parse_csv(const std::string& text, const std::string& name);

// Reads and parses a file; a missing file throws naming the path.
Table read_csv(const std::string& path);

}  // namespace demcal::io
