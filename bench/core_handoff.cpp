// core_handoff: how long one cache line takes to move between two cores, the cost under
// every line the 2-thread step hands from one core to the other (a crossing slot's
// results, a neighbour's position). Two threads, pinned to CPUs A and B, take turns
// writing one counter: each turn waits for the other's write, so a turn is one line
// handed over. Prints the mean one-way time.
//   core_handoff [--cpus A,B] [--turns N]      (defaults 0,1 and 2,000,000)
// On the 2-vCPU host of reports/bench/profile.md (session 17): 186-193 ns one way in the
// morning, 82-107 ns after the VM's vCPUs had been moved, and the 2-thread step's efficiency
// moved with it (5k: 55 % and 71-80 %).
#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

namespace {

bool pin(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return pthread_setaffinity_np(pthread_self(), sizeof set, &set) == 0;
}

[[noreturn]] void usage(const char* why) {
  std::fprintf(stderr, "core_handoff: %s\nusage: core_handoff [--cpus A,B] [--turns N]\n", why);
  std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
  int cpu_a = 0, cpu_b = 1;
  long turns = 2000000;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--cpus" && k + 1 < argc) {
      if (std::sscanf(argv[++k], "%d,%d", &cpu_a, &cpu_b) != 2 || cpu_a < 0 || cpu_b < 0)
        usage("--cpus wants two CPU numbers, e.g. 0,1");
      if (cpu_a == cpu_b)
        usage("--cpus wants two different CPUs (one CPU only times the scheduler)");
    } else if (a == "--turns" && k + 1 < argc) {
      char* end = nullptr;
      turns = std::strtol(argv[++k], &end, 10);
      if (*end != '\0' || turns < 2 || turns % 2 != 0)
        usage("--turns wants an even number of at least 2");
    } else {
      usage(("unknown argument " + a).c_str());
    }
  }
  alignas(64) static std::atomic<long> counter{0};
  bool pinned_b = false;
  std::thread other([&] {
    pinned_b = pin(cpu_b);
    for (long t = 1; t < turns; t += 2) {
      while (counter.load(std::memory_order_acquire) != t) {
      }
      counter.store(t + 1, std::memory_order_release);
    }
  });
  const bool pinned_a = pin(cpu_a);
  const auto t0 = std::chrono::steady_clock::now();
  for (long t = 0; t < turns; t += 2) {
    while (counter.load(std::memory_order_acquire) != t) {
    }
    counter.store(t + 1, std::memory_order_release);
  }
  other.join();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!pinned_a || !pinned_b)
    std::fprintf(stderr, "core_handoff: warning: could not pin both threads\n");
  std::printf("cpus %d,%d: %ld turns in %.3f s, one-way handoff %.1f ns\n", cpu_a, cpu_b, turns, s,
              1e9 * s / static_cast<double>(turns));
  return 0;
}
