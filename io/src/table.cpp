// Column look-up and shape checks shared by the HDF5 and CSV table code.
#include "demcal/io/table.hpp"

#include <algorithm>
#include <stdexcept>

namespace demcal::io {

bool Table::has_column(const std::string& name) const {
  return std::find(names.begin(), names.end(), name) != names.end();
}

const std::vector<double>& Table::column(const std::string& name) const {
  auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    std::string all;
    for (const std::string& n : names) all += (all.empty() ? "" : ", ") + n;
    throw std::out_of_range("no column \"" + name + "\" (columns: " + all + ")");
  }
  return columns[static_cast<std::size_t>(it - names.begin())];
}

void check_table_shape(const std::vector<std::string>& names,
                       const std::vector<std::vector<double>>& columns, const std::string& what) {
  if (names.size() != columns.size()) {
    throw std::invalid_argument(what + ": " + std::to_string(names.size()) + " column names for " +
                                std::to_string(columns.size()) + " columns");
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i].empty())
      throw std::invalid_argument(what + ": column " + std::to_string(i) + " has an empty name");
    if (std::find(names.begin(), names.begin() + static_cast<long>(i), names[i]) !=
        names.begin() + static_cast<long>(i)) {
      throw std::invalid_argument(what + ": duplicate column name \"" + names[i] + "\"");
    }
    if (columns[i].size() != columns.front().size()) {
      throw std::invalid_argument(what + ": column \"" + names[i] + "\" has " +
                                  std::to_string(columns[i].size()) + " rows, \"" + names[0] +
                                  "\" has " + std::to_string(columns.front().size()));
    }
  }
}

}  // namespace demcal::io
