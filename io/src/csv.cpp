// CSV formatting and parsing for numeric tables.
#include "demcal/io/csv.hpp"

#include <cstdio>
#include <stdexcept>

#include "demcal/io/atomic_file.hpp"
#include "demcal/io/units.hpp"

namespace demcal::io {
namespace {

std::string trim(const std::string& s) {
  std::size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  std::size_t e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

}  // namespace

std::string csv_field(const std::string& text) {
  const bool needs = text.find_first_of(",\"\n") != std::string::npos ||
                     (!text.empty() && (text.front() == ' ' || text.back() == ' '));
  if (!needs) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c == '\n' ? ' ' : c;
  }
  return out + "\"";
}

// Splits one line into fields, honouring double quotes ("" is a literal quote).
std::vector<std::string> split_csv_fields(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(field);
      field.clear();
    } else {
      field += c;
    }
  }
  out.push_back(field);
  return out;
}

std::string to_csv(const std::vector<std::string>& header,
                   const std::vector<std::vector<double>>& columns) {
  check_table_shape(header, columns, "CSV table");
  std::string out;
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (i > 0) out += ',';
    out += csv_field(header[i]);
  }
  out += '\n';
  const std::size_t rows = columns.empty() ? 0 : columns.front().size();
  char buf[32];
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      if (c > 0) out += ',';
      std::snprintf(buf, sizeof buf, "%.9g", columns[c][r]);
      out += buf;
    }
    out += '\n';
  }
  return out;
}

void write_csv(const std::string& path, const std::vector<std::string>& header,
               const std::vector<std::vector<double>>& columns) {
  write_text_atomic(path, to_csv(header, columns));
}

Table parse_csv(const std::string& text, const std::string& name) {
  Table t;
  bool have_header = false;
  std::size_t line_no = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string trimmed = trim(line);
    if (trimmed.empty() || trimmed.front() == '#') continue;
    std::vector<std::string> fields = split_csv_fields(line);
    const std::string where = name + ":" + std::to_string(line_no) + ": ";
    if (!have_header) {
      for (std::string& f : fields) t.names.push_back(trim(f));
      try {
        check_table_shape(t.names, std::vector<std::vector<double>>(t.names.size()),
                          where + "header");
      } catch (const std::invalid_argument& e) {
        throw std::runtime_error(e.what());
      }
      t.columns.resize(t.names.size());
      have_header = true;
      continue;
    }
    if (fields.size() != t.names.size()) {
      throw std::runtime_error(where + "expected " + std::to_string(t.names.size()) +
                               " fields, got " + std::to_string(fields.size()));
    }
    for (std::size_t i = 0; i < fields.size(); ++i) {
      auto v = parse_number(fields[i]);
      if (!v) {
        throw std::runtime_error(where + "field " + std::to_string(i + 1) + " (\"" + t.names[i] +
                                 "\") is not a number: \"" + trim(fields[i]) + "\"");
      }
      t.columns[i].push_back(*v);
    }
  }
  if (!have_header) throw std::runtime_error(name + ": no header line (empty CSV)");
  return t;
}

Table read_csv(const std::string& path) {
  return parse_csv(read_text_file(path), path);
}

}  // namespace demcal::io
