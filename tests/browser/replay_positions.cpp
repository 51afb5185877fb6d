// The reference positions for the browser test of the review page's replay
//: every agent's centre at the given times from the validator's
// own motion model (validator/sample.hpp, over the pieces of motion.hpp), as
// JSON the test compares with the page's. Test-only; not installed.
//   replay_positions PLAN.json T1 [T2 ...]
// prints {"times": [...], "positions": [[x0, y0, x1, y1, ...], ...]} with
// null for an agent not in the world yet (before its first state).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <vector>

#include "mapfkc/format/plan.hpp"
#include "mapfkc/validator/sample.hpp"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: replay_positions PLAN.json T1 [T2 ...]\n");
    return 2;
  }
  try {
    const mapfkc::Plan plan = mapfkc::read_plan(argv[1]);
    std::vector<double> times;
    for (int k = 2; k < argc; ++k) times.push_back(std::atof(argv[k]));
    const std::size_t agents = plan.agents.size();
    constexpr std::size_t kFields = mapfkc::validator::kSampleFields;
    std::vector<double> sampled(times.size() * agents * kFields);
    mapfkc::validator::sample_plan(plan, times, sampled);

    std::printf("{\"times\": [");
    for (std::size_t k = 0; k < times.size(); ++k) std::printf("%s%.17g", k ? ", " : "", times[k]);
    std::printf("],\n\"positions\": [");
    for (std::size_t k = 0; k < times.size(); ++k) {
      std::printf("%s\n[", k ? "," : "");
      for (std::size_t i = 0; i < agents; ++i) {
        const double* at = &sampled[(k * agents + i) * kFields];
        if (std::isnan(at[0]))
          std::printf("%snull, null", i ? ", " : "");
        else
          std::printf("%s%.17g, %.17g", i ? ", " : "", at[0], at[1]);
      }
      std::printf("]");
    }
    std::printf("]}\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "replay_positions: %s\n", e.what());
    return 2;
  }
  return 0;
}
