// The SIPP search loop (Section 3, Algorithm 1 "Function SIPP"): A* over
// (state, time window) nodes, ordered by f = earliest time + h, with
// duplicates detected by the time windows already reached per state rather
// than by exact times. Domain-agnostic; buffers are reused between agents.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "mapfkc/planner/open_list.hpp"
#include "mapfkc/planner/search_domain.hpp"

namespace mapfkc::planner {

/// One state of a found path, with when the agent gets there and leaves.
struct PathStep {
  std::uint32_t state = 0;
  std::uint32_t action = 0;  // how it was reached (unused for the first)
  double arrival_s = 0.0;
  double departure_s = 0.0;  // the last step: its arrival
};

enum class SearchStatus { found, no_path, timed_out };

struct SearchResult {
  SearchStatus status = SearchStatus::no_path;
  std::vector<PathStep> path;  // start to goal when found
  std::uint64_t expansions = 0;
};

class Sipp {
 public:
  using Clock = std::chrono::steady_clock;

  /// Earliest arrival at a goal node; optimal for an admissible heuristic
  /// when arrival_resolution_s is 0. Above 0, an arrival at a moving state
  /// within that many seconds of one already reached is dropped: the paths
  /// found stay feasible, their arrivals may be later by about that much.
  SearchResult search(SearchDomain& domain,
                      std::optional<Clock::time_point> deadline = std::nullopt,
                      double arrival_resolution_s = 0.0);

 private:
  enum Status : std::uint8_t { kOpen, kClosed, kDead };
  struct Record {
    SearchNode node;
    Status status;
  };
  struct Window {
    double lo, hi;
    std::int32_t node;  // the node that reached it
  };
  // Per state, one cache line: up to two windows inline (the usual case),
  // else a list of them. Valid where stamp == search_, so nothing is
  // cleared between searches.
  static constexpr int kInline = 2;
  struct alignas(64) Slot {
    Window inline_windows[kInline];
    std::uint32_t stamp;
    std::int32_t count;     // inline windows in use
    std::int32_t overflow;  // index into lists_, -1: the windows are inline
  };

  void reset(std::size_t state_count);
  void push(const Successor& s, std::int32_t parent);
  void splice(Slot& slot, std::span<const Window> list, std::size_t from, std::size_t to);
  std::vector<PathStep> path_to(std::int32_t goal) const;

  std::vector<Record> nodes_;
  OpenList open_;
  std::vector<Successor> successors_;
  // Slots in pages allocated on first use: memory follows what the
  // searches touch, not the size of the state space.
  static constexpr unsigned kPageBits = 12;
  Slot& slot(std::uint32_t state);
  std::vector<std::unique_ptr<Slot[]>> pages_;
  std::vector<std::vector<Window>> lists_;  // sorted, disjoint; reused
  std::size_t lists_used_ = 0;
  std::uint32_t search_ = 0;
  double resolution_s_ = 0.0;
  std::vector<Window> pieces_, kept_, merged_;  // scratch of push() and splice()
};

}  // namespace mapfkc::planner
