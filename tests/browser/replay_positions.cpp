// The reference positions for the browser test of the review page's replay
// (issue 24): every agent's centre at the given times from the validator's
// own motion model (validator/motion.hpp, AgentPieces and Piece::at), as
// JSON the test compares with the page's. Test-only; not installed.
//   replay_positions PLAN.json T1 [T2 ...]
// prints {"times": [...], "positions": [[x0, y0, x1, y1, ...], ...]} with
// null for an agent not in the world yet (before its first state).
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <vector>

#include "mapfkc/format/plan.hpp"
#include "mapfkc/validator/motion.hpp"

namespace {

using mapfkc::validator::AgentPieces;
using mapfkc::validator::Piece;

/// The piece that holds t: the last one (by start) beginning at or before
/// t, as the page takes it; none before the first state.
const Piece* piece_at(const std::vector<Piece>& pieces, double t) {
  const Piece* found = nullptr;
  for (const Piece& piece : pieces) {
    if (piece.t_begin <= t)
      found = &piece;
    else
      break;
  }
  return found;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: replay_positions PLAN.json T1 [T2 ...]\n");
    return 2;
  }
  try {
    const mapfkc::Plan plan = mapfkc::read_plan(argv[1]);
    std::vector<std::vector<Piece>> pieces(plan.agents.size());
    for (std::size_t i = 0; i < plan.agents.size(); ++i) {
      AgentPieces agent(plan.agents[i], static_cast<int>(i),
                        plan.model_of(plan.agents[i]).radius_m);
      for (; !agent.done(); agent.advance()) pieces[i].push_back(agent.current());
    }
    std::printf("{\"times\": [");
    for (int k = 2; k < argc; ++k) std::printf("%s%.17g", k > 2 ? ", " : "", std::atof(argv[k]));
    std::printf("],\n\"positions\": [");
    for (int k = 2; k < argc; ++k) {
      const double t = std::atof(argv[k]);
      std::printf("%s\n[", k > 2 ? "," : "");
      for (std::size_t i = 0; i < pieces.size(); ++i) {
        const Piece* piece = piece_at(pieces[i], t);
        if (piece == nullptr) {
          std::printf("%snull, null", i ? ", " : "");
        } else {
          const mapfkc::Point p = piece->at(t);
          std::printf("%s%.17g, %.17g", i ? ", " : "", p.x, p.y);
        }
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
