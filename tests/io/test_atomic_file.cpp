// write_text_atomic, ensure_directory and the temp-file rule against the file system: content
// lands whole under the final name, no temp file is left, failures name the path and the
// system's reason, and a restart removes only the temp files whose writer is gone.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "demcal/io/atomic_file.hpp"
#include "demcal/io/exit_code.hpp"
#include "demcal/io/hdf5_file.hpp"
#include "temp_dir.hpp"

namespace demcal::io {
namespace {

namespace fs = std::filesystem;

TEST(AtomicFile, WritesAndReplaces) {
  testing::TempDir tmp;
  const std::string file = tmp.file("report.txt");
  write_text_atomic(file, "first\n");
  write_text_atomic(file, "second\n");
  EXPECT_EQ(read_text_file(file), "second\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(tmp.path()), fs::directory_iterator{}), 1);
}

TEST(AtomicFile, MissingDirectoryThrowsWithPath) {
  testing::TempDir tmp;
  const std::string file = tmp.file("no_such_dir/report.txt");
  try {
    write_text_atomic(file, "x");
    FAIL();
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("cannot write \"" + file + "\"", 0), 0u) << what;
    EXPECT_NE(what.find("No such file or directory"), std::string::npos) << what;
  }
}

// A parent that is a regular file cannot hold the file, for any user including root.
TEST(AtomicFile, ParentIsAFileThrowsWithPath) {
  testing::TempDir tmp;
  const std::string blocker = tmp.file("a_file");
  std::ofstream(blocker) << "x";
  const std::string file = blocker + "/report.txt";
  try {
    write_text_atomic(file, "x");
    FAIL();
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file), std::string::npos) << what;
    EXPECT_NE(what.find("Not a directory"), std::string::npos) << what;
  }
}

// A read-only directory; skipped as root, whom permission bits do not bind.
TEST(AtomicFile, UnwritableDirectoryThrowsWithPath) {
  if (::geteuid() == 0) GTEST_SKIP() << "permission bits do not bind root";
  testing::TempDir tmp;
  const std::string locked = tmp.file("locked");
  fs::create_directory(locked);
  ::chmod(locked.c_str(), 0500);
  try {
    write_text_atomic(locked + "/report.txt", "x");
    ADD_FAILURE() << "expected a throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(locked + "/report.txt"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("Permission denied"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ensure_directory(locked), std::runtime_error);
  ::chmod(locked.c_str(), 0700);
}

// A restart removes the temp files of writers that are gone (exited, or zombies not yet reaped)
// and of its own pid, and keeps a live writer's, every other name, and folders. Reference: the
// states of the three children the test makes: one reaped, one a zombie (waitid with WNOWAIT
// says it has exited and leaves it unreaped), one alive, blocked on a pipe.
TEST(AtomicFile, StaleTempFilesOfGoneWritersAreRemoved) {
  EXPECT_EQ(temp_file_writer(fs::path(temp_path("/x/report.md")).filename().string()), ::getpid());
  EXPECT_EQ(temp_file_writer("a.png.tmp.12345678901"), -1);  // more than 9 digits
  EXPECT_EQ(temp_file_writer("a.png.tmp.12x"), -1);
  EXPECT_EQ(temp_file_writer("a.tmp.123.png"), -1);
  EXPECT_EQ(temp_file_writer("a.png.tmp.0"), -1);    // pid 0 is not a process
  EXPECT_EQ(temp_file_writer("a.png.tmp.0123"), -1);  // temp_path writes no leading zero
  EXPECT_EQ(temp_file_writer("a.png.tmp."), -1);
  EXPECT_EQ(temp_file_writer("a.png"), -1);
  EXPECT_FALSE(process_alive(0));
  EXPECT_FALSE(process_alive(-1));

  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ASSERT_GT(dead, 0);
  ASSERT_EQ(::waitpid(dead, nullptr, 0), dead);
  const pid_t zombie = ::fork();
  if (zombie == 0) ::_exit(0);
  ASSERT_GT(zombie, 0);
  siginfo_t info{};
  ASSERT_EQ(::waitid(P_PID, static_cast<id_t>(zombie), &info, WEXITED | WNOWAIT), 0);
  int pipe_fd[2];
  ASSERT_EQ(::pipe(pipe_fd), 0);
  const pid_t alive = ::fork();
  if (alive == 0) {
    ::close(pipe_fd[1]);
    char c;
    while (::read(pipe_fd[0], &c, 1) > 0) {
    }
    ::_exit(0);
  }
  ASSERT_GT(alive, 0);
  ::close(pipe_fd[0]);
  EXPECT_FALSE(process_alive(dead));
  EXPECT_FALSE(process_alive(zombie));
  EXPECT_TRUE(process_alive(alive));
  EXPECT_TRUE(process_alive(::getpid()));

  testing::TempDir tmp;
  const auto touch = [&](const std::string& name) { std::ofstream(tmp.file(name)) << "x"; };
  const std::string d = std::to_string(dead), z = std::to_string(zombie),
                    a = std::to_string(alive), own = std::to_string(::getpid());
  for (const std::string& name : std::vector<std::string>{
           "a.txt.tmp." + d, "b.h5.tmp." + z, "c.md.tmp." + own, "d.png.tmp." + a, "e.txt",
           "f.tmp.12345678901"})
    touch(name);
  fs::create_directory(tmp.file("g.tmp." + d));
  const std::vector<std::string> removed =
      remove_stale_temp_files({tmp.path().string(), tmp.file("no_such_folder")});
  ::close(pipe_fd[1]);  // the live child ends
  ::waitpid(alive, nullptr, 0);
  ::waitpid(zombie, nullptr, 0);
  std::set<std::string> left, gone;
  for (const auto& e : fs::directory_iterator(tmp.path())) left.insert(e.path().filename());
  for (const auto& p : removed) gone.insert(fs::path(p).filename());
  EXPECT_EQ(gone, (std::set<std::string>{"a.txt.tmp." + d, "b.h5.tmp." + z, "c.md.tmp." + own}));
  EXPECT_EQ(left,
            (std::set<std::string>{"d.png.tmp." + a, "e.txt", "f.tmp.12345678901", "g.tmp." + d}));
}

TEST(AtomicFile, EnsureDirectory) {
  testing::TempDir tmp;
  const std::string dir = tmp.file("a/b/c");
  ensure_directory(dir);
  EXPECT_TRUE(fs::is_directory(dir));
  ensure_directory(dir);  // existing is fine
  const std::string file = tmp.file("plain");
  std::ofstream(file) << "x";
  try {
    ensure_directory(file);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot use \"" + file + "\" as a directory: it is a file");
  }
  EXPECT_THROW(ensure_directory(file + "/sub"), std::runtime_error);
  EXPECT_THROW(read_text_file(tmp.file("absent")), std::runtime_error);
}

// The as-root alternative to the permission test: an output under a regular file. Every
// writer throws IoError (the programs' exit code 3) naming the path and the system's reason.
TEST(AtomicFile, OutputUnderARegularFileIsAnIoErrorForEveryWriter) {
  testing::TempDir tmp;
  const std::string blocker = tmp.file("a_file");
  std::ofstream(blocker) << "x";
  try {
    ensure_directory(blocker + "/run");
    FAIL();
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()),
              "cannot create directory \"" + blocker + "/run\": Not a directory");
    EXPECT_EQ(exit_code_for(e), kExitIoError);
  }
  EXPECT_THROW(write_text_atomic(blocker + "/report.md", "x"), IoError);
  try {
    H5Writer w(blocker + "/log.h5");
    FAIL();
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(blocker + "/log.h5"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_text_file(blocker), "x");  // the blocker itself is untouched
}

TEST(ExitCode, ExceptionsMapToTheDocumentedCodes) {
  EXPECT_EQ(exit_code_for(ConfigError("bad")), kExitBadInput);
  EXPECT_EQ(exit_code_for(IoError("disk")), kExitIoError);
  EXPECT_EQ(exit_code_for(std::runtime_error("unstable")), kExitRunFailed);
  EXPECT_EQ(int(kExitOk), 0);
  EXPECT_EQ(int(kExitCheckFailed), 4);
}

}  // namespace
}  // namespace demcal::io
