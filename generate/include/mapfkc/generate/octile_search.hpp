// MovingAI's optimal length of a scenario line (the `.scen`'s last column):
// the shortest 8-connected path, diagonals √2 long and never cutting a
// blocked corner, found by A* with the octile distance as its heuristic,
// run from either end in turn (whichever finishes first answers).
#pragma once

#include <cstdint>
#include <vector>

#include "mapfkc/format/grid.hpp"

namespace mapfkc::generate {

/// Searches per (start, goal) pair on one grid, reusing its buffers, so a
/// thousand agents cost a thousand searches of the cells between their ends
/// rather than a thousand passes over the whole map. The octile distance
/// never overestimates and is consistent, so the first time the goal leaves
/// the queue its length is the shortest: the value of a Dijkstra search
/// (octile_shortest_length in format/movingai.hpp), computed once as
/// straight + diagonal·√2 rather than summed step by step.
class OctileSearch {
 public:
  /// A length as its steps, straight·1 + diagonal·√2, compared exactly.
  struct Length {
    int straight = 0;
    int diagonal = 0;
    double metres() const;
  };

  explicit OctileSearch(const Grid& grid);

  /// The shortest length from `start` to `goal`; −1 when the goal is
  /// unreachable (or either end is blocked).
  double length(Cell start, Cell goal);

  /// Cells taken off the queue by the last call, over all its searches (for
  /// tests and measurements).
  std::size_t expanded() const { return expanded_; }

 private:
  enum class Status { found, unreachable, over_budget };
  struct Outcome {
    Status status;
    Length length;
  };
  /// One A* from `start` to `goal` that gives up after `budget` openings.
  Outcome search(Cell start, Cell goal, std::size_t budget);

  const Grid& grid_;
  std::vector<Length> g_;            // per cell, the best length found in this search
  std::vector<std::uint32_t> seen_;  // per cell, the search that set g_ (0: none yet)
  std::vector<char> closed_;
  std::uint32_t search_ = 0;
  std::size_t expanded_ = 0;
};

}  // namespace mapfkc::generate
