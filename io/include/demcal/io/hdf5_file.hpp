#pragma once
// HDF5 results files: series, tables, attributes and long text, written atomically (a temp file
// renamed onto the final name at commit) and read back by the mirror-image reader.
// Uses the HDF5 C API; the HDF5 library is not thread-safe here: one thread per file at a time.
#include <concepts>
#include <cstddef>
#include <string>
#include <vector>

#include "demcal/io/table.hpp"

namespace demcal::io {

// Layout (what H5Reader expects; also readable from h5py):
//   series          1-D dataset of float64 (int64 for int series, float32 for float series)
//                   at group_path/name
//   matrix          2-D dataset rows x cols (row-major), float64 or float32
//   table           group group_path/name with one 1-D float64 dataset per column and a
//                   string-array attribute "columns" giving the column order
//   text            scalar fixed-length string dataset
//   attributes      scalar string, float64 or int64 attributes on a group or dataset
// Paths are "/"-separated and relative to the file root ("" or "/" is the root). Groups are
// created on demand, including intermediate ones. Writing an existing name throws.
//
// Nothing appears under the final path until commit(): data goes to path + ".tmp.<pid>", which
// commit() closes, flushes to disk and renames onto path (replacing any previous file). A
// writer destroyed without commit() removes its temp file. Errors throw std::runtime_error
// naming the file and the object; failing to create, close or rename the file throws IoError
// (io_error.hpp), a runtime_error too.
class H5Writer {
 public:
  explicit H5Writer(std::string path);
  ~H5Writer();
  H5Writer(H5Writer&& other) noexcept;
  H5Writer& operator=(H5Writer&&) = delete;
  H5Writer(const H5Writer&) = delete;
  H5Writer& operator=(const H5Writer&) = delete;

  void write_series(const std::string& group_path, const std::string& name,
                    const std::vector<double>& values);
  void write_int_series(const std::string& group_path, const std::string& name,
                        const std::vector<long long>& values);
  // float32 on disk: bulk particle data (snapshots), where half the size matters more than
  // the digits.
  void write_float_series(const std::string& group_path, const std::string& name,
                          const std::vector<float>& values);
  // A rows x cols 2-D dataset from row-major `data` (size rows * cols, else throws): float64
  // for double data, float32 for float data. E.g. positions as N x 3.
  void write_matrix(const std::string& group_path, const std::string& name, std::size_t rows,
                    std::size_t cols, const std::vector<double>& data);
  void write_matrix(const std::string& group_path, const std::string& name, std::size_t rows,
                    std::size_t cols, const std::vector<float>& data);
  void write_table(const std::string& group_path, const std::string& name,
                   const std::vector<std::string>& column_names,
                   const std::vector<std::vector<double>>& columns);
  void write_table(const std::string& group_path, const std::string& name, const Table& table) {
    write_table(group_path, name, table.names, table.columns);
  }
  // Long text (verbatim YAML, reports). Use this rather than an attribute beyond ~60 kB.
  void write_string(const std::string& group_path, const std::string& name,
                    const std::string& text);

  // Attribute `key` on the group or dataset at object_path (a missing group is created).
  // An existing attribute of that name is replaced.
  void write_attr(const std::string& object_path, const std::string& key, const std::string& value);
  void write_attr(const std::string& object_path, const std::string& key, const char* value) {
    write_attr(object_path, key, std::string(value));
  }
  void write_attr(const std::string& object_path, const std::string& key, double value);
  void write_attr(const std::string& object_path, const std::string& key, long long value);
  template <std::integral T>
  requires(!std::same_as<T, bool> &&
           !std::same_as<T, long long>) void write_attr(const std::string& object_path,
                                                        const std::string& key, T value) {
    write_attr(object_path, key, static_cast<long long>(value));
  }

  void create_group(const std::string& group_path);

  // Closes the file, flushes it to disk and renames it onto path(). Once only.
  void commit();

  const std::string& path() const { return path_; }
  const std::string& temp_path() const { return temp_path_; }

 private:
  long long open_group(const std::string& group_path);    // returns an hid_t, creates groups
  // The checks every dataset write starts with (file open, valid name), then open_group;
  // sets `full` to the dataset's path.
  long long open_member_group(const std::string& group_path, const std::string& name,
                              std::string& full);
  long long open_object(const std::string& object_path);  // group or dataset, for attributes
  void check_open(const std::string& what) const;
  void write_scalar_attr(const std::string& object_path, const std::string& key,
                         long long file_type, long long mem_type, const void* data);

  std::string path_;
  std::string temp_path_;
  long long file_ = -1;  // hid_t, kept as a plain integer so this header needs no hdf5.h
  bool committed_ = false;
};

// A 2-D dataset read back: row-major data of rows x cols values.
struct Matrix {
  std::size_t rows = 0;
  std::size_t cols = 0;
  std::vector<double> data;
  double operator()(std::size_t r, std::size_t c) const { return data[r * cols + c]; }
};

// Read-only access to a file written by H5Writer (or any file with the same layout).
class H5Reader {
 public:
  explicit H5Reader(std::string path);
  ~H5Reader();
  H5Reader(H5Reader&& other) noexcept;
  H5Reader& operator=(H5Reader&&) = delete;
  H5Reader(const H5Reader&) = delete;
  H5Reader& operator=(const H5Reader&) = delete;

  std::vector<double> read_series(const std::string& group_path, const std::string& name) const;
  std::vector<long long> read_int_series(const std::string& group_path,
                                         const std::string& name) const;
  Table read_table(const std::string& group_path, const std::string& name) const;
  // A 2-D numeric dataset (float32 data comes back exactly as double).
  Matrix read_matrix(const std::string& group_path, const std::string& name) const;
  std::string read_string(const std::string& group_path, const std::string& name) const;

  std::string read_attr_string(const std::string& object_path, const std::string& key) const;
  double read_attr_double(const std::string& object_path, const std::string& key) const;
  long long read_attr_int(const std::string& object_path, const std::string& key) const;
  bool has_attr(const std::string& object_path, const std::string& key) const;

  // Whether a group or dataset exists at `object_path` ("a/b/c").
  bool exists(const std::string& object_path) const;
  // Names of the members of a group, in creation order for files written by H5Writer.
  std::vector<std::string> list(const std::string& group_path) const;

  const std::string& path() const { return path_; }

 private:
  std::string path_;
  long long file_ = -1;
};

}  // namespace demcal::io
