// The MPI backend (executor.hpp). A batch starts with a broadcast of the kind and every input.
// Then the root hands out job indices as threads free up: its own threads take the next index
// directly, and each worker rank asks for as many as it has idle threads, sending back the
// results of the jobs it finished in the same message. The root places every result by its
// index, so the order in which jobs ran or finished never shows in the results.
//
// Per batch and worker the messages alternate: request (results + how many more it wants),
// answer (indices; none means the batch has no more work). A worker leaves the batch after an
// empty answer once it has nothing running; the root ends it once every worker has left and
// its own threads are done. Waits poll with short sleeps so that an idle rank leaves its core
// to the busy ones (the machines this runs on are often shared or oversubscribed).
#include "mpi_executor.hpp"

#include <mpi.h>

#include <chrono>
#include <climits>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include "demcal/ens/bytes.hpp"
#include "job_runner.hpp"

namespace demcal::ens {
namespace {

constexpr int kRequest = 1, kAnswer = 2;

void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

void nap() {
  std::this_thread::sleep_for(std::chrono::microseconds(200));
}

void wait(MPI_Request& request) {
  for (int done = 0;;) {
    check(MPI_Test(&request, &done, MPI_STATUS_IGNORE), "MPI_Test");
    if (done) return;
    nap();
  }
}

int as_count(std::size_t n) {
  if (n > static_cast<std::size_t>(INT_MAX))
    throw std::runtime_error("MPI: a batch message above 2 GB");
  return static_cast<int>(n);
}

// Broadcasts `message` from rank 0 (length first); an empty message means stop.
void broadcast(std::string& message, MPI_Comm comm) {
  std::uint64_t n = message.size();
  MPI_Request r;
  check(MPI_Ibcast(&n, 1, MPI_UINT64_T, 0, comm, &r), "MPI_Ibcast");
  wait(r);
  message.resize(n);
  if (n == 0) return;
  check(MPI_Ibcast(message.data(), as_count(n), MPI_BYTE, 0, comm, &r), "MPI_Ibcast");
  wait(r);
}

void send(const std::string& bytes, int to, int tag, MPI_Comm comm) {
  MPI_Request r;
  check(MPI_Isend(bytes.data(), as_count(bytes.size()), MPI_BYTE, to, tag, comm, &r), "MPI_Isend");
  wait(r);
}

// Receives the next message with `tag` from `from` (or any rank); sets `from` to the sender.
// Returns false at once when `poll` is set and none is waiting.
bool receive(std::string& bytes, int& from, int tag, MPI_Comm comm, bool poll) {
  MPI_Status status;
  for (int flag = 0;;) {
    check(MPI_Iprobe(from, tag, comm, &flag, &status), "MPI_Iprobe");
    if (flag) break;
    if (poll) return false;
    nap();
  }
  int count = 0;
  MPI_Get_count(&status, MPI_BYTE, &count);
  bytes.resize(count);
  from = status.MPI_SOURCE;
  check(MPI_Recv(bytes.data(), count, MPI_BYTE, from, tag, comm, MPI_STATUS_IGNORE), "MPI_Recv");
  return true;
}

// A pool of threads running the jobs they are given, collecting what finishes.
class Pool {
 public:
  Pool(int threads, const JobFunction* f, const std::vector<Bytes>& inputs, int job_threads)
      : f_(f), inputs_(inputs), job_threads_(job_threads) {
    for (int t = 0; t < threads; ++t) threads_.emplace_back([this] { loop(); });
  }
  ~Pool() {
    {
      std::lock_guard g(mutex_);
      closed_ = true;
    }
    ready_.notify_all();
    for (auto& t : threads_) t.join();
  }
  void give(std::size_t job) {
    {
      std::lock_guard g(mutex_);
      queue_.push_back(job);
    }
    ready_.notify_one();
  }
  std::vector<Finished> take_finished() {
    std::lock_guard g(mutex_);
    std::vector<Finished> out;
    out.swap(finished_);
    return out;
  }

 private:
  void loop() {
    for (;;) {
      std::size_t job;
      {
        std::unique_lock lock(mutex_);
        ready_.wait(lock, [this] { return closed_ || !queue_.empty(); });
        if (queue_.empty()) return;
        job = queue_.front();
        queue_.pop_front();
      }
      Finished d = f_ ? run_job(*f_, job, inputs_[job], job_threads_)
                      : Finished{job, false, "no such job kind on this rank", 0.0};
      std::lock_guard g(mutex_);
      finished_.push_back(std::move(d));
    }
  }
  const JobFunction* f_;
  const std::vector<Bytes>& inputs_;
  int job_threads_;
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::size_t> queue_;
  std::vector<Finished> finished_;
  bool closed_ = false;
  std::vector<std::thread> threads_;
};

void put(ByteWriter& w, const std::vector<Finished>& done) {
  w.put<std::uint64_t>(done.size());
  for (const auto& d : done) w.put<std::uint64_t>(d.job).put(d.ok).put(d.result).put(d.seconds);
}

std::vector<Finished> get_finished(ByteReader& r) {
  std::vector<Finished> done(r.get<std::uint64_t>());
  for (auto& d : done) {
    d.job = r.get<std::uint64_t>();
    r.get(d.ok);
    r.get(d.result);
    r.get(d.seconds);
  }
  return done;
}

class MpiExecutor final : public Executor {
 public:
  explicit MpiExecutor(int threads) : Executor(threads) {
    int provided = 0;
    // Only the thread that made the executor calls MPI; job threads never do.
    check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
    // A communicator of our own: no message of ours can meet one of another library's.
    MPI_Comm_dup(MPI_COMM_WORLD, &comm_);
    MPI_Comm_rank(comm_, &rank_);
    MPI_Comm_size(comm_, &size_);
    for (int k = 0; k < size_; ++k) work_.push_back({k, 0, 0.0});
  }
  ~MpiExecutor() override {
    try {
      finish();
    } catch (...) {
    }
    MPI_Comm_free(&comm_);
    MPI_Finalize();
  }

  bool is_root() const override { return rank_ == 0; }

  void serve() override {
    if (rank_ == 0) return;
    for (;;) {
      std::string message;
      broadcast(message, comm_);
      if (message.empty()) return;
      serve_batch(message);
    }
  }

  void finish() override {
    if (rank_ != 0 || finished_) return;
    finished_ = true;
    std::string stop;
    broadcast(stop, comm_);
  }

  Backend backend() const override { return Backend::mpi; }
  int ranks() const override { return size_; }
  std::vector<RankWork> work() const override { return work_; }

 protected:
  std::vector<Bytes> run_batch(const std::string& name, const std::vector<Bytes>& inputs,
                               const OnDone& on_done) override {
    if (rank_ != 0) throw std::runtime_error("executor: run() on an MPI worker rank");
    if (finished_) throw std::runtime_error("executor: run() after finish()");
    const JobFunction& f = kind(name);  // an unknown kind fails before any rank is involved
    const std::size_t n = inputs.size();
    if (n == 0) return {};
    {
      ByteWriter w;
      w.put(name).put(inputs);
      std::string message = w.take();
      broadcast(message, comm_);
    }

    std::vector<Finished> done(n);
    std::vector<int> where(n, 0);  // the rank that ran each job, for failure messages
    std::size_t next = 0;          // the next job to hand out (root thread only)
    bool stop = false;             // on_done threw: hand out no more
    std::exception_ptr callback_error;
    const auto take = [&]() -> std::optional<std::size_t> {
      if (stop || next >= n) return std::nullopt;
      return next++;
    };
    const auto record = [&](Finished d, int rank) {
      work_[rank].jobs += 1;
      work_[rank].job_seconds += d.seconds;
      const std::size_t i = d.job;
      where.at(i) = rank;
      done.at(i) = std::move(d);
      if (done[i].ok && on_done && !callback_error) {
        try {
          on_done(i, done[i].result);
        } catch (...) {
          callback_error = std::current_exception();
          stop = true;
        }
      }
    };

    const int per_job = job_threads(threads(), (n + size_ - 1) / size_);
    std::vector<long> running(size_, 0);   // jobs handed to each rank and not yet back
    std::vector<bool> left(size_, false);  // a worker that has left the batch
    left[0] = true;
    int workers_left = 1;
    {
      Pool pool(threads(), &f, inputs, per_job);
      // The root's threads are fed from here too, one job per idle thread.
      for (int t = 0; t < threads(); ++t)
        if (auto i = take()) pool.give(*i), ++running[0];
      while (workers_left < size_ || running[0] > 0) {
        bool busy = false;
        for (Finished& d : pool.take_finished()) {
          --running[0];
          record(std::move(d), 0);
          if (auto i = take()) pool.give(*i), ++running[0];
          busy = true;
        }
        std::string msg;
        int from = MPI_ANY_SOURCE;
        if (receive(msg, from, kRequest, comm_, true)) {
          ByteReader r(msg);
          const std::uint64_t want = r.get<std::uint64_t>();
          for (Finished& d : get_finished(r)) {
            --running[from];
            record(std::move(d), from);
          }
          std::vector<std::uint64_t> give;
          while (give.size() < want)
            if (auto i = take())
              give.push_back(*i);
            else
              break;
          running[from] += static_cast<long>(give.size());
          ByteWriter w;
          w.put(give);
          send(w.take(), from, kAnswer, comm_);
          if (give.empty() && running[from] == 0 && !left[from]) {
            left[from] = true;
            ++workers_left;
          }
          busy = true;
        }
        if (!busy) nap();
      }
    }
    if (callback_error) std::rethrow_exception(callback_error);
    std::vector<Bytes> results(n);
    for (std::size_t i = 0; i < n; ++i) {
      if (!done[i].ok)
        throw std::runtime_error("job " + std::to_string(i) + " of \"" + name +
                                 "\" failed on rank " + std::to_string(where[i]) + ": " +
                                 done[i].result);
      results[i] = std::move(done[i].result);
    }
    return results;
  }

 private:
  // A worker's part of one batch: ask for a job per idle thread, run them, send the results
  // back with the next request, until the root has no more and nothing is running here.
  void serve_batch(const std::string& message) {
    ByteReader r(message);
    std::string name;
    std::vector<Bytes> inputs;
    r.get(name);
    r.get(inputs);
    const JobFunction* f = has_kind(name) ? &kind(name) : nullptr;
    const std::size_t n = inputs.size();
    Pool pool(threads(), f, inputs, job_threads(threads(), (n + size_ - 1) / size_));
    std::uint64_t want = static_cast<std::uint64_t>(threads());
    std::vector<Finished> finished;
    long running = 0;
    bool no_more = false;
    for (;;) {
      ByteWriter w;
      w.put(no_more ? std::uint64_t{0} : want);
      put(w, finished);
      send(w.take(), 0, kRequest, comm_);
      std::string answer;
      int from = 0;
      receive(answer, from, kAnswer, comm_, false);
      ByteReader a(answer);
      const auto jobs = a.get<std::vector<std::uint64_t>>();
      for (auto i : jobs) pool.give(static_cast<std::size_t>(i));
      running += static_cast<long>(jobs.size());
      if (jobs.empty()) no_more = true;
      if (no_more && running == 0) return;
      // Wait for at least one finished job; report it with the next request.
      while ((finished = pool.take_finished()).empty()) nap();
      running -= static_cast<long>(finished.size());
      want = finished.size();
    }
  }

  MPI_Comm comm_ = MPI_COMM_NULL;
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
