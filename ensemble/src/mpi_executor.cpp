// The MPI backend (executor.hpp). One batch is two collectives: the root broadcasts the kind
// and every input, rank r runs inputs r, r + K, r + 2K, ... on its own threads, and the
// results are gathered back on the root, which puts them in input order. A job's result does
// not depend on where it ran, so the order of the gathered results is the serial order.
// Waits poll a non-blocking collective with short sleeps: an idle rank then leaves its core
// to the busy ones (the machines this runs on are often shared or oversubscribed).
#include "mpi_executor.hpp"

#include <mpi.h>

#include <chrono>
#include <climits>
#include <stdexcept>
#include <thread>

#include "demcal/ens/bytes.hpp"

namespace demcal::ens {
namespace {

void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

void wait(MPI_Request& request) {
  for (int done = 0;;) {
    check(MPI_Test(&request, &done, MPI_STATUS_IGNORE), "MPI_Test");
    if (done) return;
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
}

int as_count(std::size_t n) {
  if (n > static_cast<std::size_t>(INT_MAX))
    throw std::runtime_error("MPI: a batch message above 2 GB");
  return static_cast<int>(n);
}

// Broadcasts `message` from rank 0 (length first); an empty message means stop.
void broadcast(std::string& message) {
  std::uint64_t n = message.size();
  MPI_Request r;
  check(MPI_Ibcast(&n, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD, &r), "MPI_Ibcast");
  wait(r);
  message.resize(n);
  if (n == 0) return;
  check(MPI_Ibcast(message.data(), as_count(n), MPI_BYTE, 0, MPI_COMM_WORLD, &r), "MPI_Ibcast");
  wait(r);
}

// Gathers every rank's `part` on rank 0 (in rank order); empty elsewhere.
std::vector<std::string> gather(const std::string& part, int rank, int size) {
  std::uint64_t n = part.size();
  std::vector<std::uint64_t> sizes(rank == 0 ? size : 0);
  MPI_Request r;
  check(MPI_Igather(&n, 1, MPI_UINT64_T, sizes.data(), 1, MPI_UINT64_T, 0, MPI_COMM_WORLD, &r),
        "MPI_Igather");
  wait(r);
  std::vector<int> counts, displs;
  std::string all;
  if (rank == 0) {
    std::size_t total = 0;
    for (auto s : sizes) {
      counts.push_back(as_count(s));
      displs.push_back(as_count(total));
      total += s;
    }
    all.resize(total);
    as_count(total);
  }
  check(MPI_Igatherv(part.data(), as_count(part.size()), MPI_BYTE, all.data(), counts.data(),
                     displs.data(), MPI_BYTE, 0, MPI_COMM_WORLD, &r),
        "MPI_Igatherv");
  wait(r);
  std::vector<std::string> out;
  for (int k = 0; rank == 0 && k < size; ++k) out.push_back(all.substr(displs[k], counts[k]));
  return out;
}

class MpiExecutor final : public Executor {
 public:
  explicit MpiExecutor(int threads) : Executor(threads) {
    int provided = 0;
    // Only the thread that made the executor calls MPI; job threads never do.
    check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    for (int k = 0; k < size_; ++k) work_.push_back({k, 0, 0.0});
  }
  ~MpiExecutor() override {
    try {
      finish();
    } catch (...) {
    }
    MPI_Finalize();
  }

  std::vector<Bytes> run(const std::string& name, const std::vector<Bytes>& inputs) override {
    if (rank_ != 0) throw std::runtime_error("executor: run() on an MPI worker rank");
    if (finished_) throw std::runtime_error("executor: run() after finish()");
    kind(name);  // an unknown kind fails here, before any rank is involved
    if (inputs.empty()) return {};
    ByteWriter w;
    w.put(name).put(inputs);
    std::string message = w.take();
    broadcast(message);
    const std::vector<std::string> parts = gather(run_share(message), rank_, size_);

    std::vector<Bytes> results(inputs.size());
    // The failed job of lowest index (as the serial backend reports it), thrown once every
    // rank's work is counted.
    std::string failure;
    std::size_t failed = inputs.size();
    for (int k = 0; k < size_; ++k) {
      ByteReader r(parts[k]);
      std::vector<Bytes> res;
      std::vector<char> ok;
      RankWork batch;
      r.get(res);
      r.get(ok);
      r.get(batch.jobs);
      r.get(batch.job_seconds);
      work_[k].jobs += batch.jobs;
      work_[k].job_seconds += batch.job_seconds;
      for (std::size_t m = 0; m < res.size(); ++m) {
        const std::size_t i = static_cast<std::size_t>(k) + m * static_cast<std::size_t>(size_);
        if (!ok[m] && i < failed) {
          failed = i;
          failure = "job " + std::to_string(i) + " of \"" + name + "\" failed on rank " +
                    std::to_string(k) + ": " + res[m];
        }
        results.at(i) = std::move(res[m]);
      }
    }
    if (!failure.empty()) throw std::runtime_error(failure);
    return results;
  }

  bool is_root() const override { return rank_ == 0; }

  void serve() override {
    if (rank_ == 0) return;
    for (;;) {
      std::string message;
      broadcast(message);
      if (message.empty()) return;
      gather(run_share(message), rank_, size_);
    }
  }

  void finish() override {
    if (rank_ != 0 || finished_) return;
    finished_ = true;
    std::string stop;
    broadcast(stop);
  }

  Backend backend() const override { return Backend::mpi; }
  int ranks() const override { return size_; }
  std::vector<RankWork> work() const override { return work_; }

 private:
  // Runs this rank's share of a broadcast batch; returns its results, ok flags and work.
  std::string run_share(const std::string& message) const {
    ByteReader r(message);
    std::string name;
    std::vector<Bytes> inputs;
    r.get(name);
    r.get(inputs);
    std::vector<const Bytes*> mine;
    for (std::size_t i = rank_; i < inputs.size(); i += size_) mine.push_back(&inputs[i]);
    std::vector<Bytes> results;
    std::vector<char> ok;
    RankWork batch;
    try {
      run_local(kind(name), mine, results, ok, batch);
    } catch (const std::exception& e) {  // a kind this rank does not know
      results.assign(mine.size(), e.what());
      ok.assign(mine.size(), 0);
    }
    ByteWriter w;
    w.put(results).put(ok).put(batch.jobs).put(batch.job_seconds);
    return w.take();
  }

  int rank_ = 0;
  int size_ = 1;
  bool finished_ = false;
  std::vector<RankWork> work_;
};

bool g_initialised = false;

}  // namespace

bool mpi_available() {
  return true;
}

std::unique_ptr<Executor> make_mpi_executor(int threads) {
  // MPI may be initialised once per process; a second executor would need a second init.
  if (g_initialised) throw std::runtime_error("executor: MPI is already initialised");
  g_initialised = true;
  return std::make_unique<MpiExecutor>(threads);
}

}  // namespace demcal::ens
