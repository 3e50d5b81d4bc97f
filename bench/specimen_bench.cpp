// specimen_bench: the engine's step on a triaxial specimen as the test runs it (the cell's
// walls, the scene's laws and bonds), for the sizes where dem_bench's small packings say
// nothing: the full level's 197k balls. Reads a specimen kept by `triaxial --save-specimen`.
//   specimen_bench --scene configs/scenes/weng2013_groupB.yaml --fidelity full
//       --set numerics.density_scaling=3 --specimen spec.h5 [--threads 1,2] [--warmup 250]
//       [--steps 300]      (one command line)
// Per thread count: a fresh world from the specimen, `warmup` steps with the test's laws (the
// protocol's first equilibration block), bonds installed as the protocol does, then `steps`
// timed steps with the walls at rest. Prints ms per step, ball-steps per second, the slots
// per ball and what they hold, the rebuilds in the timed part, and a state hash (equal hashes:
// bitwise equal states, e.g. at 1 and 2 threads). --rebuild-every K forces a rebuild every K
// timed steps (World::invalidate): against K = steps, what a rebuild costs.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "demcal/dem/neighbor_search.hpp"
#include "demcal/exp/scene.hpp"
#include "demcal/exp/specimen.hpp"
#include "demcal/exp/specimen_file.hpp"
#include "demcal/exp/triaxial.hpp"
#include "demcal/io/exit_code.hpp"
#include "state_hash.hpp"

namespace {

using namespace demcal;

using bench::state_hash;

int usage(const std::string& why) {
  std::cerr << "specimen_bench: " << why << "\n"
            << "usage: specimen_bench --scene FILE --specimen FILE.h5 [--fidelity LEVEL] "
               "[--set PATH=VALUE]... [--threads 1,2] [--warmup 250] [--steps 300] [--resort] [--search N] "
               "[--rebuild-every K]\n";
  return io::kExitBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  std::string scene_file, specimen_file, fidelity;
  std::map<std::string, std::string> sets;
  std::vector<int> threads{1, 2};
  long warmup = 250, steps = 300;
  bool resort = false;  // --resort: exp::morton_sort_specimen on the read specimen
  long searches = 0;    // --search N: time N neighbour searches on the specimen instead
  long rebuild_every = 0;  // --rebuild-every K: the timed steps remake the lists every K steps
  try {
    for (int k = 1; k < argc; ++k) {
      const std::string a = argv[k];
      auto value = [&]() -> std::string {
        if (k + 1 >= argc) throw std::runtime_error(a + " needs a value");
        return argv[++k];
      };
      auto positive = [&](const std::string& v) {
        std::size_t used = 0;
        const long n = std::stol(v, &used);
        if (used != v.size() || n < 1) throw std::runtime_error(a + ": needs an integer >= 1, got " + v);
        return n;
      };
      if (a == "--scene") scene_file = value();
      else if (a == "--specimen") specimen_file = value();
      else if (a == "--fidelity") fidelity = value();
      else if (a == "--set") {
        const std::string kv = value();
        const auto eq = kv.find('=');
        if (eq == std::string::npos || eq == 0) throw std::runtime_error("--set needs PATH=VALUE, got " + kv);
        sets[kv.substr(0, eq)] = kv.substr(eq + 1);
      } else if (a == "--threads") {
        threads.clear();
        std::stringstream ss(value());
        for (std::string t; std::getline(ss, t, ',');) threads.push_back(static_cast<int>(positive(t)));
      } else if (a == "--warmup") warmup = positive(value());
      else if (a == "--steps") steps = positive(value());
      else if (a == "--resort") resort = true;
      else if (a == "--search") searches = positive(value());
      else if (a == "--rebuild-every") rebuild_every = positive(value());
      else return usage("unknown argument " + a);
    }
  } catch (const std::exception& e) {
    return usage(e.what());
  }
  if (scene_file.empty() || specimen_file.empty()) return usage("--scene and --specimen are required");
  exp::Scene scene;
  std::shared_ptr<const exp::Specimen> spec;
  try {
    if (!fidelity.empty()) sets["specimen.fidelity"] = fidelity;
    scene = exp::load_scene(scene_file, sets);
    spec = exp::read_specimen_file(specimen_file, exp::specimen_key(scene));
  } catch (const std::exception& e) {
    std::cerr << "specimen_bench: " << e.what() << "\n";
    return io::kExitBadInput;
  }
  if (resort) {  // what generate_specimen now does, for a file written before it did
    auto sorted = std::make_shared<exp::Specimen>(*spec);
    exp::morton_sort_specimen(*sorted);
    spec = sorted;
  }
  if (searches > 0) {
    // The rebuild's neighbour search alone, on the specimen's positions with the test's skin
    // (numerics.skin_fraction of the smallest radius): ms per search, the pairs found and a
    // hash of the sorted pair list (any change to the search must keep it).
    const double r_min = *std::min_element(spec->radius.begin(), spec->radius.end());
    const double skin = scene.numerics.skin_fraction * r_min;
    std::printf("scene %s, fidelity %s, %zu balls, skin %.3g mm, %ld searches\n",
                scene.name.c_str(), scene.specimen.fidelity.name.c_str(), spec->pos.size(),
                1e3 * skin, searches);
    std::printf("%7s %12s %10s %18s\n", "threads", "ms/search", "pairs", "pairs hash");
    for (int nt : threads) {
      dem::NeighborSearch search;
      std::vector<std::uint64_t> pairs;
      search.find_pairs(spec->pos, spec->radius, skin, pairs, nt);  // warm-up
      const auto t0 = std::chrono::steady_clock::now();
      for (long k = 0; k < searches; ++k) search.find_pairs(spec->pos, spec->radius, skin, pairs, nt);
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::uint64_t h = 1469598103934665603ull;
      for (const std::uint64_t key : pairs) h = (h ^ key) * 1099511628211ull;
      std::printf("%7d %12.2f %10zu   %016llx\n", nt, 1e3 * s / static_cast<double>(searches),
                  pairs.size(), static_cast<unsigned long long>(h));
    }
    return io::kExitOk;
  }
  std::printf("scene %s, fidelity %s, %zu balls, %ld warm-up + %ld timed steps\n",
              scene.name.c_str(), scene.specimen.fidelity.name.c_str(), spec->pos.size(), warmup,
              steps);
  std::printf("%7s %9s %12s %8s %10s %10s %10s %8s %18s\n", "threads", "ms/step", "Mball-st/s",
              "slots/b", "touching", "bonded", "listed", "rebuilds", "state");
  try {
    for (int nt : threads) {
      scene.numerics.threads = nt;
      dem::World w = exp::build_triaxial_world(scene, *spec);
      w.stage = "equilibrate";
      w.step(warmup);
      if (scene.materials.bonded) {
        w.bond_law = scene.materials.bond;
        w.install_bonds(exp::installed_bond_gap(scene));
      }
      w.stage = "timed";
      const long r0 = w.rebuilds();
      const auto t0 = std::chrono::steady_clock::now();
      if (rebuild_every > 0) {  // a forced rebuild (lists, step, masses, walls) every K steps
        for (long done = 0; done < steps; done += rebuild_every) {
          w.invalidate();
          w.step(std::min(rebuild_every, steps - done));
        }
      } else {
        w.step(steps);
      }
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const dem::BallContacts& C = w.contacts();
      std::size_t touching = 0, bonded = 0, listed = 0;
      for (std::size_t c = 0; c < C.size(); ++c) {
        const bool t = C.fn[c] != 0.0, b = C.has_bonds() && C.bonded[c];
        touching += t;
        bonded += b;
        listed += t || b;
      }
      const double n = static_cast<double>(w.bodies.size());
      const double nc = static_cast<double>(C.size());
      std::printf("%7d %9.2f %12.3f %8.2f %9.1f%% %9.1f%% %9.1f%% %8ld   %016llx\n", nt,
                  1e3 * s / steps, n * steps / s / 1e6, nc / n, 100.0 * touching / nc,
                  100.0 * bonded / nc, 100.0 * listed / nc, w.rebuilds() - r0,
                  static_cast<unsigned long long>(state_hash(w.bodies)));
      std::fflush(stdout);
    }
  } catch (const std::exception& e) {
    std::cerr << "specimen_bench: " << e.what() << "\n";
    return io::kExitRunFailed;
  }
  return io::kExitOk;
}
