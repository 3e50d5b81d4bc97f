#pragma once
// Named columns of doubles: the in-memory form of an HDF5 table and of a CSV file.
#include <string>
#include <vector>

namespace demcal::io {

struct Table {
  std::vector<std::string> names;            // column order
  std::vector<std::vector<double>> columns;  // columns[i] belongs to names[i]; equal lengths

  // The column called `name`; throws std::out_of_range listing the available names.
  const std::vector<double>& column(const std::string& name) const;
  bool has_column(const std::string& name) const;
  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
};

// Throws std::invalid_argument unless names and columns match in number, every column has the
// same length and names are non-empty and unique. `what` names the table in the message.
void check_table_shape(const std::vector<std::string>& names,
                       const std::vector<std::vector<double>>& columns, const std::string& what);

}  // namespace demcal::io
