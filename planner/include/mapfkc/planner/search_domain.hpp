// What the SIPP loop knows of a domain (libMultiRobotPlanning's Environment
// idea): dense state ids, successors with the times at which they can be
// reached, a heuristic, a goal test. The kinematic planner and the
// fixed-speed baseline both run this loop; they differ in the domain's
// transition table.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace mapfkc::planner {

class Sipp;

/// A set of times at which the agent can be in one state. A state where the
/// agent can wait (at rest) is reachable at every time in [lo, limit]; the
/// node covers [lo, hi] of it and leaves later times to nodes that reached
/// them first. A moving agent cannot wait: a moving state is reachable
/// exactly at the times in [lo, hi] (each by departing at a different time
/// from the last rest). Section 3's SIPP keeps one node per safe interval;
/// this is the same for states at rest and exact for moving ones.
struct SearchNode {
  double lo = 0.0;        // s, earliest time: the node's g
  double hi = 0.0;        // s
  double limit = 0.0;     // s, end of the safe interval (== hi when moving)
  double duration = 0.0;  // s, from the parent's departure to the arrival here
  std::int32_t parent = -1;
  std::uint32_t state = 0;
  std::uint32_t action = 0;  // the domain's name for how the parent got here
  bool can_wait = false;
};

class SearchDomain {
 public:
  virtual ~SearchDomain() = default;
  virtual std::size_t state_count() const = 0;
  /// The start node; false when the agent cannot even stay at its start.
  virtual bool start(SearchNode& out) const = 0;
  /// Appends the successors of `node` to `out` (their parent is filled in
  /// by the loop). `search` is the loop asking: successors it would drop
  /// unchanged, already reached (Sipp::covers_rest), may be left out, and the
  /// work of finding them saved.
  virtual void successors(const SearchNode& node, const Sipp& search,
                          std::vector<SearchNode>& out) = 0;
  /// An admissible estimate of the time from the node's state to the goal
  /// (s; kInfinity: the goal cannot be reached from there). Asked only
  /// when the loop opens a node of a state it has not opened yet in this
  /// search (it keeps the answer): most successors turn out to be reached
  /// already, and an estimate per successor was a twelfth of the search.
  /// So it must depend on the state alone while a search runs.
  virtual double heuristic(const SearchNode& node) const = 0;
  /// Writes up to out.size() states successors() is likely to return for a
  /// node of `state`, and returns how many. Asked with the state alone
  /// (OPEN keeps it), before the node's record is read, so that the loop
  /// can fetch their search data (and the domain its own) while the record
  /// comes and successors() works. A hint: any subset is correct, none
  /// included.
  virtual std::size_t likely_states(std::uint32_t /*state*/,
                                    std::span<std::uint32_t> /*out*/) const {
    return 0;
  }
  virtual bool is_goal(const SearchNode& node) const = 0;
};

}  // namespace mapfkc::planner
