// POSIX temp-file + fsync + rename for text output; directory creation with clear errors.
#include "demcal/io/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "demcal/io/io_error.hpp"

namespace demcal::io {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what, int err) {
  throw IoError("cannot write \"" + path + "\": " + what + ": " + std::strerror(err));
}

}  // namespace

std::string temp_path(const std::string& path) {
  return path + ".tmp." + std::to_string(::getpid());
}

long temp_file_writer(const std::string& filename) {
  const auto at = filename.rfind(".tmp.");
  if (at == std::string::npos) return -1;
  const std::string pid = filename.substr(at + 5);
  if (pid.empty() || pid.size() > 9 || pid[0] == '0' ||
      pid.find_first_not_of("0123456789") != std::string::npos)
    return -1;
  return std::stol(pid);
}

bool process_alive(long pid) {
  // 0 and negative pids name process groups for kill(): never a writer.
  if (pid <= 0 || pid > std::numeric_limits<pid_t>::max()) return false;
  if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) return false;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return true;  // no /proc: trust kill()
  const auto name_end = line.rfind(')');       // "pid (name) state ..."
  // Z: a zombie; X: dying.
  return !(name_end != std::string::npos && name_end + 2 < line.size() &&
           (line[name_end + 2] == 'Z' || line[name_end + 2] == 'X'));
}

std::vector<std::string> remove_stale_temp_files(const std::vector<std::string>& dirs) {
  namespace fs = std::filesystem;
  std::vector<std::string> removed;
  for (const std::string& d : dirs) {
    std::error_code ec;
    for (fs::directory_iterator it(d, ec), end; !ec && it != end; it.increment(ec)) {
      const long pid = temp_file_writer(it->path().filename().string());
      std::error_code type;
      if (pid < 0 || !it->is_regular_file(type)) continue;
      if (pid == ::getpid() || !process_alive(pid)) {
        std::error_code rm;
        if (fs::remove(it->path(), rm)) removed.push_back(it->path().string());
      }
    }
  }
  return removed;
}

void write_text_atomic(const std::string& path, const std::string& text) {
  const std::string temp = temp_path(path);
  int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(path, "cannot create temporary file \"" + temp + "\"", errno);
  const char* data = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      std::remove(temp.c_str());
      fail(path, "write to \"" + temp + "\" failed", err);
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const int err = errno;
    std::remove(temp.c_str());
    fail(path, "flushing \"" + temp + "\" failed", err);
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    std::remove(temp.c_str());
    fail(path, "rename from \"" + temp + "\" failed", err);
  }
}

void ensure_directory(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) {
      throw IoError("cannot use \"" + dir + "\" as a directory: it is a file");
    }
  } else if (!fs::create_directories(dir, ec) && ec) {
    throw IoError("cannot create directory \"" + dir + "\": " + ec.message());
  }
  if (::access(dir.c_str(), W_OK | X_OK) != 0) {
    throw IoError("directory \"" + dir + "\" is not writable: " + std::strerror(errno));
  }
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read \"" + path + "\": " + std::strerror(errno));
  std::ostringstream out;
  out << in.rdbuf();
  if (in.bad()) throw std::runtime_error("cannot read \"" + path + "\": " + std::strerror(errno));
  return out.str();
}

}  // namespace demcal::io
