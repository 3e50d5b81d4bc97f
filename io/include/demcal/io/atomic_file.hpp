#pragma once
// Whole-file text output that never leaves a half-written file under its final name, plus the
// directory and whole-file read helpers that go with it. Binary HDF5 output is hdf5_file.hpp.
#include <string>

namespace demcal::io {

// Writes `text` to path + ".tmp.<pid>" in the same directory, flushes it to disk and renames
// it onto `path`. Throws IoError (io_error.hpp) naming the path and the system's reason
// (strerror) on failure, e.g. a missing or unwritable directory; the temp file is removed.
void write_text_atomic(const std::string& path, const std::string& text);

// Creates `dir` and its parents if needed. Throws IoError naming `dir` if it exists
// but is not a directory, cannot be created, or is not writable.
void ensure_directory(const std::string& dir);

// The whole file as text; throws std::runtime_error naming the path and strerror.
std::string read_text_file(const std::string& path);

}  // namespace demcal::io
