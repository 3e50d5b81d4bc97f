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

// One field as written to a CSV line: double-quoted (with "" for a quote) when it holds a
// comma, a quote, a line break (written as a space) or spaces at either end; else as it is.
std::string csv_field(const std::string& text);
// One CSV line into its fields, honouring double quotes ("" is a literal quote).
std::vector<std::string> split_csv_fields(const std::string& line);

// Parses CSV text; `name` stands for the file in messages. Throws std::runtime_error
// "name:line: ..." for a wrong field count or a field that is not a number.
Table parse_csv(const std::string& text, const std::string& name);

// Reads and parses a file; a missing file throws naming the path.
Table read_csv(const std::string& path);

}  // namespace demcal::io
