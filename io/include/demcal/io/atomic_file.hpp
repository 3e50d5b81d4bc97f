#pragma once
// Whole-file text output that never leaves a half-written file under its final name, plus the
// directory and whole-file read helpers that go with it. Binary HDF5 output is hdf5_file.hpp.
#include <string>
#include <vector>

namespace demcal::io {

// The temporary name every writer here uses for `path`: path + ".tmp.<pid>" (write_text_atomic,
// H5Writer; the Python report's atomic.py follows the same rule).
std::string temp_path(const std::string& path);

// The pid in a temporary file's name (NAME.tmp.<pid>, 1-9 digits, no leading zero), or -1 for
// any other name.
long temp_file_writer(const std::string& filename);

// Whether process `pid` may still write: alive, not a zombie and not dying. A killed run's
// child stays a zombie until init reaps it, which can take longer than a restart. Where
// /proc/<pid>/stat cannot be read, kill(pid, 0) decides. False for pid <= 0.
bool process_alive(long pid);

// Removes the temporary files (temp_path's names) directly in each of `dirs` whose writer is
// gone, or is this process (a pid reused from an earlier run): so call it before this process
// opens a writer there. A missing folder is skipped, and so is an entry whose type cannot be
// read; an error while listing a folder ends that folder's scan. Returns the paths removed.
// PIDs are this host's: a folder shared with another host is not supported.
std::vector<std::string> remove_stale_temp_files(const std::vector<std::string>& dirs);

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
