// Unit tests of the executor (ensemble/): byte encoding round trips bit for bit, and the serial
// and thread backends return the same results in job order. The reference is the plain loop
// over the jobs: every backend must give exactly its bytes. (The MPI backend is compared with
// the serial one by the mpirun tests in tests/ensemble/CMakeLists.txt.)
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <thread>

#include "demcal/ens/bytes.hpp"
#include "demcal/ens/executor.hpp"

namespace ens = demcal::ens;

namespace {

// A job whose result depends on its input only, with floating-point work whose rounding would
// show any mix-up of inputs; it sleeps a little so that the threads really interleave.
ens::Bytes work(const ens::Bytes& input, int threads) {
  ens::ByteReader r(input);
  const long k = r.get<long>();
  const double x = r.get<double>();
  if (k == 13) throw std::runtime_error("thirteen is unlucky");
  EXPECT_GE(threads, 1);
  std::this_thread::sleep_for(std::chrono::microseconds(100 * (k % 3)));
  double s = 0;
  for (int i = 1; i <= 1000; ++i) s += std::sin(x * i) / i;
  ens::ByteWriter w;
  w.put(k).put(s).put(std::string(k % 5, 'a'));
  return w.take();
}

std::vector<ens::Bytes> jobs(long n, bool with_failure = false) {
  std::vector<ens::Bytes> out;
  for (long k = 0; k < n; ++k) {
    ens::ByteWriter w;
    w.put(with_failure || k != 13 ? k : k + 100).put(0.1 * double(k) + 0.37);
    out.push_back(w.take());
  }
  return out;
}

std::vector<ens::Bytes> loop(const std::vector<ens::Bytes>& in) {
  std::vector<ens::Bytes> out;
  for (const auto& b : in) out.push_back(work(b, 1));
  return out;
}

std::unique_ptr<ens::Executor> local(ens::ExecutorOptions::Choice choice, int threads) {
  auto e = ens::make_executor({.choice = choice, .threads = threads});
  e->add_kind("work", work);
  return e;
}

TEST(Bytes, RoundTripIsBitExact) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ens::ByteWriter w;
  w.put(-0.0).put(nan).put(1e-310).put(std::nextafter(1.0, 2.0)).put(true).put(-7L);
  w.put(std::string("a\0b", 3)).put("literal").put(std::vector<double>{1.5, -2.25});
  w.put(std::map<std::string, std::string>{{"x", "1 MPa"}, {"y", ""}});
  const std::string bytes = w.take();
  ens::ByteReader r(bytes);
  const double z = r.get<double>();
  EXPECT_TRUE(std::signbit(z) && z == 0.0);
  EXPECT_TRUE(std::isnan(r.get<double>()));
  EXPECT_EQ(r.get<double>(), 1e-310);
  EXPECT_EQ(r.get<double>(), std::nextafter(1.0, 2.0));
  EXPECT_TRUE(r.get<bool>());
  EXPECT_EQ(r.get<long>(), -7L);
  EXPECT_EQ(r.get<std::string>(), std::string("a\0b", 3));
  EXPECT_EQ(r.get<std::string>(), "literal");
  EXPECT_EQ(r.get<std::vector<double>>(), (std::vector<double>{1.5, -2.25}));
  const auto m = r.get<std::map<std::string, std::string>>();
  EXPECT_EQ(m.at("x"), "1 MPa");
  EXPECT_EQ(m.at("y"), "");
  EXPECT_TRUE(r.done());
  EXPECT_THROW(r.get<double>(), std::runtime_error);
}

TEST(Bytes, CorruptLengthIsAnError) {
  ens::ByteWriter w;
  w.put(std::uint64_t{1000});  // claims 1000 bytes that are not there
  const std::string bytes = w.take();
  ens::ByteReader r(bytes);
  EXPECT_THROW(r.get<std::string>(), std::runtime_error);
}

TEST(Executor, SerialAndThreadsGiveTheLoopsBytesInOrder) {
  const auto in = jobs(40);
  const auto expected = loop(in);
  for (int threads : {1, 2, 3, 8}) {
    auto e = local(ens::ExecutorOptions::Choice::threads, threads);
    EXPECT_EQ(e->backend(), ens::Backend::threads);
    EXPECT_EQ(e->run("work", in), expected) << threads << " threads";
    EXPECT_EQ(e->work().size(), 1u);
    EXPECT_EQ(e->work()[0].jobs, 40);
  }
  auto s = local(ens::ExecutorOptions::Choice::serial, 8);
  EXPECT_EQ(s->backend(), ens::Backend::serial);
  EXPECT_EQ(s->threads(), 1);
  EXPECT_EQ(s->run("work", in), expected);
  EXPECT_TRUE(s->is_root());
  EXPECT_TRUE(s->run("work", {}).empty());
}

TEST(Executor, AFailingJobNamesItselfAndTheKind) {
  auto e = local(ens::ExecutorOptions::Choice::threads, 2);
  try {
    e->run("work", jobs(20, true));
    FAIL() << "no exception";
  } catch (const std::runtime_error& err) {
    const std::string m = err.what();
    EXPECT_NE(m.find("job 13"), std::string::npos) << m;
    EXPECT_NE(m.find("\"work\""), std::string::npos) << m;
    EXPECT_NE(m.find("thirteen is unlucky"), std::string::npos) << m;
  }
  EXPECT_THROW(e->run("no_such_kind", jobs(1)), std::runtime_error);
}

TEST(Executor, OnDoneSeesEveryJobOnceNeverTwoAtATime) {
  const auto in = jobs(30);
  const auto expected = loop(in);
  auto e = local(ens::ExecutorOptions::Choice::threads, 4);
  std::vector<int> seen(in.size(), 0);
  std::atomic<int> inside{0};
  bool overlap = false, right = true;
  e->run("work", in, [&](std::size_t i, const ens::Bytes& result) {
    if (inside++ > 0) overlap = true;
    ++seen.at(i);
    right = right && result == expected[i];
    std::this_thread::sleep_for(std::chrono::microseconds(200));
    --inside;
  });
  EXPECT_FALSE(overlap);
  EXPECT_TRUE(right);
  EXPECT_EQ(seen, std::vector<int>(in.size(), 1));
}

TEST(Executor, AnOnDoneThatThrowsStopsTheBatchAndIsRethrown) {
  auto e = local(ens::ExecutorOptions::Choice::threads, 2);
  int calls = 0;
  EXPECT_THROW(e->run("work", jobs(40),
                      [&](std::size_t, const ens::Bytes&) {
                        ++calls;
                        throw std::logic_error("disk full");
                      }),
               std::logic_error);
  EXPECT_EQ(calls, 1);
  EXPECT_LT(e->work()[0].jobs, 40);                   // no job was started after the callback threw
  EXPECT_EQ(e->run("work", jobs(3)), loop(jobs(3)));  // and the executor still works
}

TEST(Executor, JobsGetTheThreadsLeftOver) {
  auto e = ens::make_executor({.choice = ens::ExecutorOptions::Choice::threads, .threads = 4});
  e->add_kind("threads", [](const ens::Bytes&, int threads) { return std::to_string(threads); });
  EXPECT_EQ(e->run("threads", {"a"}), (std::vector<ens::Bytes>{"4"}));
  EXPECT_EQ(e->run("threads", {"a", "b"}), (std::vector<ens::Bytes>{"2", "2"}));
  EXPECT_EQ(e->run("threads", std::vector<ens::Bytes>(5, "x")), std::vector<ens::Bytes>(5, "1"));
}

TEST(Executor, DefaultThreadsFollowOmpNumThreads) {
  const char* old = std::getenv("OMP_NUM_THREADS");
  const std::string saved = old ? old : "";
  setenv("OMP_NUM_THREADS", "3", 1);
  EXPECT_EQ(ens::default_threads(), 3);
  setenv("OMP_NUM_THREADS", "5,2", 1);
  EXPECT_EQ(ens::default_threads(), 5);
  setenv("OMP_NUM_THREADS", "zero", 1);
  EXPECT_GE(ens::default_threads(), 1);
  if (old)
    setenv("OMP_NUM_THREADS", saved.c_str(), 1);
  else
    unsetenv("OMP_NUM_THREADS");
}

}  // namespace
