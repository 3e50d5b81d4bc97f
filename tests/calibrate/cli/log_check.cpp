// calibration_log_check: compares a calibration log (log.h5) with the log of an uninterrupted
// run of the same calibration, for the kill-and-resume test (kill_resume.sh).
//   calibration_log_check REFERENCE_LOG LOG [--partial]
// Checks that LOG opens and reads whole (no corrupt file), that no evaluation key appears twice,
// that no index appears twice (a point lost in a killed batch is redone under a later index),
// and that every evaluation of LOG is bitwise the evaluation of REFERENCE_LOG with the same key
// (parameters, residuals, objective, outcome, whether it counted against the budget).
// Without --partial the two logs must also hold the same set of keys. Exit 0 when all hold,
// 1 with one line per violation otherwise.
#include <cstdio>
#include <cstring>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "demcal/cal/evaluation_log.hpp"
#include "demcal/io/hdf5_file.hpp"

using namespace demcal;

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string item;
  for (char ch : s) {
    if (ch == sep) {
      out.push_back(item);
      item.clear();
    } else {
      item += ch;
    }
  }
  if (!s.empty()) out.push_back(item);
  return out;
}

// The log's own header, so that the reader checks the file against itself.
cal::LogHeader header_of(const std::string& path) {
  io::H5Reader r(path);
  cal::LogHeader h;
  h.parameter_paths = split(r.read_attr_string("", "parameter_paths"), ';');
  h.residual_names = split(r.read_string("", "residual_names"), '\n');
  h.n_tests = static_cast<std::size_t>(r.read_attr_int("", "n_tests"));
  return h;
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: calibration_log_check REFERENCE_LOG LOG [--partial]\n");
    return 2;
  }
  const bool partial = argc > 3 && std::string(argv[3]) == "--partial";
  std::vector<cal::Evaluation> ref, log;
  try {
    ref = cal::read_evaluation_log(argv[1], header_of(argv[1]));
    log = cal::read_evaluation_log(argv[2], header_of(argv[1]));
  } catch (const std::exception& e) {
    std::printf("cannot read the logs: %s\n", e.what());
    return 1;
  }
  std::map<std::string, const cal::Evaluation*> by_key;
  for (const auto& e : ref) by_key[cal::evaluation_key(e.x, e.fidelity, e.seed)] = &e;
  int bad = 0;
  std::set<std::string> keys;
  std::set<long> indices;
  for (const auto& e : log) {
    const std::string key = cal::evaluation_key(e.x, e.fidelity, e.seed);
    if (!keys.insert(key).second) {
      std::printf("evaluation %ld: duplicated (its key is already in the log)\n", e.index);
      ++bad;
    }
    if (!indices.insert(e.index).second) {
      std::printf("index %ld appears twice\n", e.index);
      ++bad;
    }
    const auto it = by_key.find(key);
    if (it == by_key.end()) {
      std::printf("evaluation %ld: not in the uninterrupted run\n", e.index);
      ++bad;
      continue;
    }
    const cal::Evaluation& r = *it->second;
    bool same = e.ok == r.ok && e.counted == r.counted && e.failure == r.failure &&
                same_bits(e.objective, r.objective) && e.residuals.size() == r.residuals.size() &&
                e.seed == r.seed;
    for (std::size_t k = 0; same && k < e.residuals.size(); ++k)
      same = same_bits(e.residuals[k], r.residuals[k]);
    for (std::size_t j = 0; same && j < e.macro.tests.size(); ++j)
      same = same_bits(e.macro.tests[j].q_f, r.macro.tests[j].q_f);
    if (!same) {
      std::printf(
          "evaluation %ld differs from the uninterrupted run's (objective %.17g vs %.17g)\n",
          e.index, e.objective, r.objective);
      ++bad;
    }
  }
  if (!partial && keys.size() != by_key.size()) {
    std::printf("%zu distinct evaluations, the uninterrupted run has %zu\n", keys.size(),
                by_key.size());
    ++bad;
  }
  std::printf("%zu evaluations checked against %zu of the uninterrupted run: %s\n", log.size(),
              ref.size(), bad ? "FAILED" : "ok");
  return bad ? 1 : 0;
}
