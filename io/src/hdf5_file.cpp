// H5Writer and H5Reader over the HDF5 C API: path handling, handle lifetimes, string types,
// and the temp-file-then-rename commit.
#include "demcal/io/hdf5_file.hpp"

#include <fcntl.h>
#include <hdf5.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "demcal/io/atomic_file.hpp"
#include "demcal/io/io_error.hpp"

namespace demcal::io {
namespace {

// HDF5's default handler prints a stack for every failed call, including the probing ones we
// do on purpose; errors reach the caller as exceptions instead.
void silence_hdf5_errors() {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

// Owns one HDF5 identifier and closes it with the matching function.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

[[noreturn]] void fail(const std::string& file, const std::string& what) {
  throw std::runtime_error("HDF5 file \"" + file + "\": " + what);
}

std::vector<std::string> split(const std::string& path) {
  std::vector<std::string> parts;
  std::size_t i = 0;
  while (i <= path.size()) {
    std::size_t j = path.find('/', i);
    if (j == std::string::npos) j = path.size();
    if (j > i) parts.push_back(path.substr(i, j - i));
    i = j + 1;
  }
  return parts;
}

// "a//b/" -> "/a/b"; "" -> "/".
std::string absolute(const std::string& path) {
  std::string out;
  for (const std::string& p : split(path)) out += "/" + p;
  return out.empty() ? "/" : out;
}

std::string member(const std::string& group_path, const std::string& name) {
  std::string g = absolute(group_path);
  return g == "/" ? "/" + name : g + "/" + name;
}

void check_name(const std::string& file, const std::string& name) {
  if (name.empty() || name == "." || name.find('/') != std::string::npos) {
    fail(file, "invalid object name \"" + name + "\" (must be non-empty without '/')");
  }
}

bool path_exists(hid_t file, const std::string& path) {
  std::string prefix;
  for (const std::string& p : split(path)) {
    prefix += "/" + p;
    if (H5Lexists(file, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
  }
  return true;
}

hid_t string_type(std::size_t size) {
  hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, size == 0 ? 1 : size);
  H5Tset_strpad(t, H5T_STR_NULLPAD);
  H5Tset_cset(t, H5T_CSET_UTF8);
  return t;
}

hid_t variable_string_type() {
  hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, H5T_VARIABLE);
  H5Tset_cset(t, H5T_CSET_UTF8);
  return t;
}

// Reads a scalar string from a dataset (is_attr false) or attribute, fixed or variable length.
std::string read_scalar_string(hid_t obj, bool is_attr, const std::string& file,
                               const std::string& what) {
  Handle type(is_attr ? H5Aget_type(obj) : H5Dget_type(obj), H5Tclose);
  if (!type.valid() || H5Tget_class(type.get()) != H5T_STRING)
    fail(file, what + " is not a string");
  std::string out;
  if (H5Tis_variable_str(type.get()) > 0) {
    Handle mem(variable_string_type(), H5Tclose);
    char* buf = nullptr;
    herr_t rc = is_attr ? H5Aread(obj, mem.get(), &buf)
                        : H5Dread(obj, mem.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &buf);
    if (rc < 0) fail(file, "cannot read " + what);
    if (buf) {
      out = buf;
      H5free_memory(buf);
    }
    return out;
  }
  const std::size_t size = H5Tget_size(type.get());
  std::string buf(size, '\0');
  Handle mem(string_type(size), H5Tclose);
  herr_t rc = is_attr ? H5Aread(obj, mem.get(), buf.data())
                      : H5Dread(obj, mem.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data());
  if (rc < 0) fail(file, "cannot read " + what);
  std::size_t end = buf.find('\0');
  if (end != std::string::npos) buf.resize(end);
  return buf;
}

std::vector<std::string> read_string_array_attr(hid_t obj, const char* key, const std::string& file,
                                                const std::string& what) {
  Handle attr(H5Aopen(obj, key, H5P_DEFAULT), H5Aclose);
  if (!attr.valid()) fail(file, what + " has no attribute \"" + key + "\"");
  Handle type(H5Aget_type(attr.get()), H5Tclose);
  Handle space(H5Aget_space(attr.get()), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (H5Tget_class(type.get()) != H5T_STRING || n < 0) {
    fail(file, "attribute \"" + std::string(key) + "\" of " + what + " is not a list of strings");
  }
  std::vector<std::string> out;
  if (H5Tis_variable_str(type.get()) > 0) {
    Handle mem(variable_string_type(), H5Tclose);
    std::vector<char*> buf(static_cast<std::size_t>(n), nullptr);
    if (n > 0 && H5Aread(attr.get(), mem.get(), buf.data()) < 0)
      fail(file, "cannot read attribute \"" + std::string(key) + "\" of " + what);
    for (char* s : buf) {
      out.emplace_back(s ? s : "");
      if (s) H5free_memory(s);
    }
  } else {
    const std::size_t size = H5Tget_size(type.get());
    std::string buf(size * static_cast<std::size_t>(n), '\0');
    Handle mem(string_type(size), H5Tclose);
    if (n > 0 && H5Aread(attr.get(), mem.get(), buf.data()) < 0)
      fail(file, "cannot read attribute \"" + std::string(key) + "\" of " + what);
    for (hssize_t i = 0; i < n; ++i) {
      std::string s = buf.substr(static_cast<std::size_t>(i) * size, size);
      std::size_t end = s.find('\0');
      if (end != std::string::npos) s.resize(end);
      out.push_back(s);
    }
  }
  return out;
}

template <typename T>
std::vector<T> read_1d(hid_t file, const std::string& path, hid_t mem_type,
                       const std::string& file_name) {
  const std::string what = "dataset \"" + path + "\"";
  if (!path_exists(file, path)) fail(file_name, "no " + what);
  Handle ds(H5Dopen2(file, path.c_str(), H5P_DEFAULT), H5Dclose);
  if (!ds.valid()) fail(file_name, what + " is not a dataset");
  Handle space(H5Dget_space(ds.get()), H5Sclose);
  if (H5Sget_simple_extent_ndims(space.get()) != 1) fail(file_name, what + " is not 1-D");
  Handle type(H5Dget_type(ds.get()), H5Tclose);
  const H5T_class_t cls = H5Tget_class(type.get());
  if (cls != H5T_FLOAT && cls != H5T_INTEGER) fail(file_name, what + " is not numeric");
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  std::vector<T> out(static_cast<std::size_t>(n));
  if (n > 0 && H5Dread(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0) {
    fail(file_name, "cannot read " + what);
  }
  return out;
}

void fsync_path(const std::string& path, int flags) {
  int fd = ::open(path.c_str(), flags);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// H5Writer

H5Writer::H5Writer(std::string path)
    : path_(std::move(path)), temp_path_(io::temp_path(path_)) {
  silence_hdf5_errors();
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  // STRONG: closing the file closes every object still open in it, so commit never renames a
  // file HDF5 is still writing.
  H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_STRONG);
  Handle fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
  H5Pset_link_creation_order(fcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
  file_ = H5Fcreate(temp_path_.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get());
  if (file_ < 0) {
    throw IoError("HDF5 file \"" + path_ + "\": cannot create temporary file \"" + temp_path_ +
                  "\"");
  }
}

H5Writer::H5Writer(H5Writer&& other) noexcept
    : path_(std::move(other.path_)),
      temp_path_(std::move(other.temp_path_)),
      file_(other.file_),
      committed_(other.committed_) {
  other.file_ = -1;
  other.committed_ = true;  // the moved-from writer owns no temp file
}

H5Writer::~H5Writer() {
  if (file_ >= 0) H5Fclose(static_cast<hid_t>(file_));
  if (!committed_ && !temp_path_.empty()) std::remove(temp_path_.c_str());
}

void H5Writer::check_open(const std::string& what) const {
  if (file_ < 0) fail(path_, "cannot write " + what + ": file already committed");
}

long long H5Writer::open_member_group(const std::string& group_path, const std::string& name,
                                      std::string& full) {
  full = member(group_path, name);
  check_open("\"" + full + "\"");
  check_name(path_, name);
  return open_group(group_path);
}

long long H5Writer::open_group(const std::string& group_path) {
  const hid_t file = static_cast<hid_t>(file_);
  std::string prefix;
  for (const std::string& p : split(group_path)) {
    prefix += "/" + p;
    if (H5Lexists(file, prefix.c_str(), H5P_DEFAULT) > 0) continue;
    Handle gcpl(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
    H5Pset_link_creation_order(gcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
    hid_t g = H5Gcreate2(file, prefix.c_str(), H5P_DEFAULT, gcpl.get(), H5P_DEFAULT);
    if (g < 0) fail(path_, "cannot create group \"" + prefix + "\"");
    H5Gclose(g);
  }
  const std::string abs = absolute(group_path);
  hid_t g = H5Gopen2(file, abs.c_str(), H5P_DEFAULT);
  if (g < 0) fail(path_, "\"" + abs + "\" is not a group");
  return g;
}

void H5Writer::create_group(const std::string& group_path) {
  check_open("group \"" + group_path + "\"");
  H5Gclose(static_cast<hid_t>(open_group(group_path)));
}

namespace {

template <typename T>
void write_1d(hid_t group, const std::string& file, const std::string& full, const char* name,
              hid_t file_type, hid_t mem_type, const std::vector<T>& values) {
  if (H5Lexists(group, name, H5P_DEFAULT) > 0) fail(file, "\"" + full + "\" already exists");
  const hsize_t dims[1] = {values.size()};
  Handle space(H5Screate_simple(1, dims, nullptr), H5Sclose);
  Handle ds(H5Dcreate2(group, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
            H5Dclose);
  if (!ds.valid()) fail(file, "cannot create dataset \"" + full + "\"");
  if (!values.empty() &&
      H5Dwrite(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0) {
    fail(file, "cannot write dataset \"" + full + "\"");
  }
}

template <typename T>
void write_2d(hid_t group, const std::string& file, const std::string& full, const char* name,
              hid_t file_type, hid_t mem_type, std::size_t rows, std::size_t cols,
              const std::vector<T>& data) {
  if (rows * cols != data.size()) {
    fail(file, "matrix \"" + full + "\" is declared " + std::to_string(rows) + " x " +
                   std::to_string(cols) + " but has " + std::to_string(data.size()) + " values");
  }
  if (H5Lexists(group, name, H5P_DEFAULT) > 0) fail(file, "\"" + full + "\" already exists");
  const hsize_t dims[2] = {rows, cols};
  Handle space(H5Screate_simple(2, dims, nullptr), H5Sclose);
  Handle ds(H5Dcreate2(group, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
            H5Dclose);
  if (!ds.valid()) fail(file, "cannot create dataset \"" + full + "\"");
  if (!data.empty() &&
      H5Dwrite(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0) {
    fail(file, "cannot write dataset \"" + full + "\"");
  }
}

}  // namespace

void H5Writer::write_float_series(const std::string& group_path, const std::string& name,
                                  const std::vector<float>& values) {
  std::string full;
  Handle g(static_cast<hid_t>(open_member_group(group_path, name, full)), H5Gclose);
  write_1d(g.get(), path_, full, name.c_str(), H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, values);
}

void H5Writer::write_matrix(const std::string& group_path, const std::string& name,
                            std::size_t rows, std::size_t cols, const std::vector<double>& data) {
  std::string full;
  Handle g(static_cast<hid_t>(open_member_group(group_path, name, full)), H5Gclose);
  write_2d(g.get(), path_, full, name.c_str(), H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, rows, cols, data);
}

void H5Writer::write_matrix(const std::string& group_path, const std::string& name,
                            std::size_t rows, std::size_t cols, const std::vector<float>& data) {
  std::string full;
  Handle g(static_cast<hid_t>(open_member_group(group_path, name, full)), H5Gclose);
  write_2d(g.get(), path_, full, name.c_str(), H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, rows, cols, data);
}

void H5Writer::write_series(const std::string& group_path, const std::string& name,
                            const std::vector<double>& values) {
  std::string full;
  Handle g(static_cast<hid_t>(open_member_group(group_path, name, full)), H5Gclose);
  write_1d(g.get(), path_, full, name.c_str(), H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, values);
}

void H5Writer::write_int_series(const std::string& group_path, const std::string& name,
                                const std::vector<long long>& values) {
  std::string full;
  Handle g(static_cast<hid_t>(open_member_group(group_path, name, full)), H5Gclose);
  write_1d(g.get(), path_, full, name.c_str(), H5T_STD_I64LE, H5T_NATIVE_LLONG, values);
}

void H5Writer::write_table(const std::string& group_path, const std::string& name,
                           const std::vector<std::string>& column_names,
                           const std::vector<std::vector<double>>& columns) {
  const std::string full = member(group_path, name);
  check_open("\"" + full + "\"");
  check_name(path_, name);
  check_table_shape(column_names, columns, "HDF5 file \"" + path_ + "\": table \"" + full + "\"");
  if (column_names.empty()) fail(path_, "table \"" + full + "\" has no columns");
  for (const std::string& c : column_names) check_name(path_, c);
  {
    Handle parent(static_cast<hid_t>(open_group(group_path)), H5Gclose);
    if (H5Lexists(parent.get(), name.c_str(), H5P_DEFAULT) > 0)
      fail(path_, "\"" + full + "\" already exists");
  }
  Handle g(static_cast<hid_t>(open_group(full)), H5Gclose);
  for (std::size_t i = 0; i < columns.size(); ++i) {
    write_1d(g.get(), path_, full + "/" + column_names[i], column_names[i].c_str(), H5T_IEEE_F64LE,
             H5T_NATIVE_DOUBLE, columns[i]);
  }
  std::vector<const char*> ptrs;
  for (const std::string& c : column_names) ptrs.push_back(c.c_str());
  const hsize_t dims[1] = {ptrs.size()};
  Handle space(H5Screate_simple(1, dims, nullptr), H5Sclose);
  Handle type(variable_string_type(), H5Tclose);
  Handle attr(H5Acreate2(g.get(), "columns", type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
              H5Aclose);
  if (!attr.valid() || H5Awrite(attr.get(), type.get(), ptrs.data()) < 0) {
    fail(path_, "cannot write column list of table \"" + full + "\"");
  }
}

void H5Writer::write_string(const std::string& group_path, const std::string& name,
                            const std::string& text) {
  std::string full;
  Handle g(static_cast<hid_t>(open_member_group(group_path, name, full)), H5Gclose);
  if (H5Lexists(g.get(), name.c_str(), H5P_DEFAULT) > 0)
    fail(path_, "\"" + full + "\" already exists");
  Handle type(string_type(text.size()), H5Tclose);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle ds(H5Dcreate2(g.get(), name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT,
                       H5P_DEFAULT),
            H5Dclose);
  std::string buf = text.empty() ? std::string(1, '\0') : text;
  if (!ds.valid() ||
      H5Dwrite(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) < 0) {
    fail(path_, "cannot write text dataset \"" + full + "\"");
  }
}

long long H5Writer::open_object(const std::string& object_path) {
  const std::string abs = absolute(object_path);
  if (abs != "/" && !path_exists(static_cast<hid_t>(file_), abs)) {
    H5Gclose(static_cast<hid_t>(open_group(object_path)));
  }
  return H5Oopen(static_cast<hid_t>(file_), abs.c_str(), H5P_DEFAULT);
}

namespace {

// Appends rather than chaining operator+, which trips GCC 12's -Wrestrict false positive.
std::string quoted(const std::string& s) {
  std::string out;
  out.reserve(s.size() + 2);
  out += '"';
  out += s;
  out += '"';
  return out;
}

}  // namespace

void H5Writer::write_scalar_attr(const std::string& object_path, const std::string& key,
                                 long long file_type, long long mem_type, const void* data) {
  const std::string what = quoted(absolute(object_path));
  check_open("attribute " + quoted(key) + " on " + what);
  Handle obj(static_cast<hid_t>(open_object(object_path)), H5Oclose);
  if (!obj.valid()) fail(path_, "cannot open " + what + " for attributes");
  if (H5Aexists(obj.get(), key.c_str()) > 0) H5Adelete(obj.get(), key.c_str());
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attr(H5Acreate2(obj.get(), key.c_str(), static_cast<hid_t>(file_type), space.get(),
                         H5P_DEFAULT, H5P_DEFAULT),
              H5Aclose);
  if (!attr.valid() || H5Awrite(attr.get(), static_cast<hid_t>(mem_type), data) < 0) {
    fail(path_, "cannot write attribute " + quoted(key) + " on " + what);
  }
}

void H5Writer::write_attr(const std::string& object_path, const std::string& key,
                          const std::string& value) {
  if (value.size() > 60000) {
    fail(path_, "attribute " + quoted(key) + " on " + quoted(absolute(object_path)) + " is " +
                    std::to_string(value.size()) + " bytes; store long text with write_string");
  }
  Handle type(string_type(value.size()), H5Tclose);
  std::string buf = value.empty() ? std::string(1, '\0') : value;
  write_scalar_attr(object_path, key, type.get(), type.get(), buf.data());
}

void H5Writer::write_attr(const std::string& object_path, const std::string& key, double value) {
  write_scalar_attr(object_path, key, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
}

void H5Writer::write_attr(const std::string& object_path, const std::string& key, long long value) {
  write_scalar_attr(object_path, key, H5T_STD_I64LE, H5T_NATIVE_LLONG, &value);
}

void H5Writer::commit() {
  check_open("commit");
  herr_t rc = H5Fclose(static_cast<hid_t>(file_));
  file_ = -1;
  if (rc < 0)
    throw IoError("HDF5 file \"" + path_ + "\": cannot close temporary file \"" + temp_path_ +
                  "\"");
  fsync_path(temp_path_, O_RDONLY);
  if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(temp_path_.c_str());
    committed_ = true;
    throw IoError("HDF5 file \"" + path_ + "\": cannot rename \"" + temp_path_ +
                  "\" onto it: " + why);
  }
  committed_ = true;
  std::filesystem::path dir = std::filesystem::path(path_).parent_path();
  fsync_path(dir.empty() ? "." : dir.string(), O_RDONLY | O_DIRECTORY);
}

// ---------------------------------------------------------------------------------------------
// H5Reader

H5Reader::H5Reader(std::string path) : path_(std::move(path)) {
  silence_hdf5_errors();
  std::error_code ec;
  if (!std::filesystem::exists(path_, ec)) fail(path_, "cannot open: no such file");
  file_ = H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file_ < 0) fail(path_, "cannot open: not a readable HDF5 file");
}

H5Reader::H5Reader(H5Reader&& other) noexcept : path_(std::move(other.path_)), file_(other.file_) {
  other.file_ = -1;
}

H5Reader::~H5Reader() {
  if (file_ >= 0) H5Fclose(static_cast<hid_t>(file_));
}

std::vector<double> H5Reader::read_series(const std::string& group_path,
                                          const std::string& name) const {
  return read_1d<double>(static_cast<hid_t>(file_), member(group_path, name), H5T_NATIVE_DOUBLE,
                         path_);
}

std::vector<long long> H5Reader::read_int_series(const std::string& group_path,
                                                 const std::string& name) const {
  return read_1d<long long>(static_cast<hid_t>(file_), member(group_path, name), H5T_NATIVE_LLONG,
                            path_);
}

Table H5Reader::read_table(const std::string& group_path, const std::string& name) const {
  const hid_t file = static_cast<hid_t>(file_);
  const std::string full = member(group_path, name);
  const std::string what = "table \"" + full + "\"";
  if (!path_exists(file, full)) fail(path_, "no " + what);
  Handle g(H5Gopen2(file, full.c_str(), H5P_DEFAULT), H5Gclose);
  if (!g.valid()) fail(path_, what + " is not a group");
  Table t;
  t.names = read_string_array_attr(g.get(), "columns", path_, what);
  for (const std::string& c : t.names) t.columns.push_back(read_series(full, c));
  return t;
}

Matrix H5Reader::read_matrix(const std::string& group_path, const std::string& name) const {
  const hid_t file = static_cast<hid_t>(file_);
  const std::string full = member(group_path, name);
  const std::string what = "dataset \"" + full + "\"";
  if (!path_exists(file, full)) fail(path_, "no " + what);
  Handle ds(H5Dopen2(file, full.c_str(), H5P_DEFAULT), H5Dclose);
  if (!ds.valid()) fail(path_, what + " is not a dataset");
  Handle space(H5Dget_space(ds.get()), H5Sclose);
  if (H5Sget_simple_extent_ndims(space.get()) != 2) fail(path_, what + " is not 2-D");
  Handle type(H5Dget_type(ds.get()), H5Tclose);
  const H5T_class_t cls = H5Tget_class(type.get());
  if (cls != H5T_FLOAT && cls != H5T_INTEGER) fail(path_, what + " is not numeric");
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  Matrix m;
  m.rows = static_cast<std::size_t>(dims[0]);
  m.cols = static_cast<std::size_t>(dims[1]);
  m.data.resize(m.rows * m.cols);
  if (!m.data.empty() &&
      H5Dread(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, m.data.data()) < 0) {
    fail(path_, "cannot read " + what);
  }
  return m;
}

std::string H5Reader::read_string(const std::string& group_path, const std::string& name) const {
  const hid_t file = static_cast<hid_t>(file_);
  const std::string full = member(group_path, name);
  const std::string what = "dataset \"" + full + "\"";
  if (!path_exists(file, full)) fail(path_, "no " + what);
  Handle ds(H5Dopen2(file, full.c_str(), H5P_DEFAULT), H5Dclose);
  if (!ds.valid()) fail(path_, what + " is not a dataset");
  return read_scalar_string(ds.get(), false, path_, what);
}

namespace {

// Opens attribute `key` of the object at `path`; throws naming both if either is missing.
hid_t open_attr(hid_t file, const std::string& file_name, const std::string& path,
                const std::string& key) {
  const std::string abs = absolute(path);
  if (abs != "/" && !path_exists(file, abs)) fail(file_name, "no object \"" + abs + "\"");
  Handle obj(H5Oopen(file, abs.c_str(), H5P_DEFAULT), H5Oclose);
  if (!obj.valid() || H5Aexists(obj.get(), key.c_str()) <= 0) {
    fail(file_name, "\"" + abs + "\" has no attribute \"" + key + "\"");
  }
  return H5Aopen(obj.get(), key.c_str(), H5P_DEFAULT);
}

}  // namespace

bool H5Reader::has_attr(const std::string& object_path, const std::string& key) const {
  const hid_t file = static_cast<hid_t>(file_);
  const std::string abs = absolute(object_path);
  if (abs != "/" && !path_exists(file, abs)) return false;
  Handle obj(H5Oopen(file, abs.c_str(), H5P_DEFAULT), H5Oclose);
  return obj.valid() && H5Aexists(obj.get(), key.c_str()) > 0;
}

std::string H5Reader::read_attr_string(const std::string& object_path,
                                       const std::string& key) const {
  Handle attr(open_attr(static_cast<hid_t>(file_), path_, object_path, key), H5Aclose);
  return read_scalar_string(attr.get(), true, path_,
                            "attribute \"" + key + "\" of \"" + absolute(object_path) + "\"");
}

double H5Reader::read_attr_double(const std::string& object_path, const std::string& key) const {
  const std::string what = "attribute \"" + key + "\" of \"" + absolute(object_path) + "\"";
  Handle attr(open_attr(static_cast<hid_t>(file_), path_, object_path, key), H5Aclose);
  Handle type(H5Aget_type(attr.get()), H5Tclose);
  const H5T_class_t cls = H5Tget_class(type.get());
  if (cls != H5T_FLOAT && cls != H5T_INTEGER) fail(path_, what + " is not a number");
  double v = 0.0;
  if (H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &v) < 0) fail(path_, "cannot read " + what);
  return v;
}

long long H5Reader::read_attr_int(const std::string& object_path, const std::string& key) const {
  const std::string what = "attribute \"" + key + "\" of \"" + absolute(object_path) + "\"";
  Handle attr(open_attr(static_cast<hid_t>(file_), path_, object_path, key), H5Aclose);
  Handle type(H5Aget_type(attr.get()), H5Tclose);
  if (H5Tget_class(type.get()) != H5T_INTEGER) fail(path_, what + " is not an integer");
  long long v = 0;
  if (H5Aread(attr.get(), H5T_NATIVE_LLONG, &v) < 0) fail(path_, "cannot read " + what);
  return v;
}

bool H5Reader::exists(const std::string& object_path) const {
  return path_exists(static_cast<hid_t>(file_), object_path);
}

std::vector<std::string> H5Reader::list(const std::string& group_path) const {
  const hid_t file = static_cast<hid_t>(file_);
  const std::string abs = absolute(group_path);
  if (abs != "/" && !path_exists(file, abs)) fail(path_, "no group \"" + abs + "\"");
  Handle g(H5Gopen2(file, abs.c_str(), H5P_DEFAULT), H5Gclose);
  if (!g.valid()) fail(path_, "\"" + abs + "\" is not a group");
  H5G_info_t info;
  if (H5Gget_info(g.get(), &info) < 0) fail(path_, "cannot list group \"" + abs + "\"");
  std::vector<std::string> names;
  // Creation order when the file tracks it (H5Writer files do), else alphabetical.
  H5_index_t index = H5_INDEX_CRT_ORDER;
  if (info.nlinks > 0 &&
      H5Lget_name_by_idx(g.get(), ".", index, H5_ITER_INC, 0, nullptr, 0, H5P_DEFAULT) < 0) {
    index = H5_INDEX_NAME;
  }
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    ssize_t len = H5Lget_name_by_idx(g.get(), ".", index, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (len < 0) fail(path_, "cannot list group \"" + abs + "\"");
    std::string name(static_cast<std::size_t>(len) + 1, '\0');
    H5Lget_name_by_idx(g.get(), ".", index, H5_ITER_INC, i, name.data(), name.size(), H5P_DEFAULT);
    name.resize(static_cast<std::size_t>(len));
    names.push_back(name);
  }
  return names;
}

}  // namespace demcal::io
