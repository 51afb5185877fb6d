#include "mapfkc/planner/sipp.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "mapfkc/planner/time_interval.hpp"

namespace mapfkc::planner {
namespace {

// Min-heap on f; among equal f the later (deeper) node first; then the
// older node, so that the order is total and runs are reproducible.
struct Later {
  template <class E>
  bool operator()(const E& a, const E& b) const {
    if (a.f != b.f) return a.f > b.f;
    if (a.g != b.g) return a.g < b.g;
    return a.node > b.node;
  }
};

constexpr std::uint64_t kDeadlineCheckEvery = 256;

}  // namespace

void Sipp::reset(std::size_t state_count) {
  if (stamp_.size() < state_count) {
    stamp_.assign(state_count, 0);
    first_window_.assign(state_count, -1);
    search_ = 0;
  }
  if (++search_ == 0) {  // wrapped: clear the stamps once every 2^32 searches
    std::fill(stamp_.begin(), stamp_.end(), 0);
    search_ = 1;
  }
  nodes_.clear();
  open_.clear();
  windows_.clear();
}

void Sipp::push(const Successor& s, std::int32_t parent) {
  if (!std::isfinite(s.h)) return;
  const std::uint32_t state = s.node.state;
  if (stamp_[state] != search_) {
    stamp_[state] = search_;
    first_window_[state] = -1;
  }
  // The part of [lo, hi] no earlier node of this state has reached. Pieces
  // thinner than kTimeEps count as reached.
  pieces_.clear();
  pieces_.push_back(Window{s.node.lo, s.node.hi, -1});
  for (std::int32_t w = first_window_[state]; w >= 0 && !pieces_.empty(); w = windows_[w].next) {
    const double c = windows_[w].lo;
    const double d = windows_[w].hi;
    kept_.clear();
    for (const Window& p : pieces_) {
      if (p.hi < c - kTimeEps || p.lo > d + kTimeEps) {  // disjoint
        kept_.push_back(p);
        continue;
      }
      if (p.lo < c - kTimeEps) kept_.push_back(Window{p.lo, c, -1});
      if (p.hi > d + kTimeEps) kept_.push_back(Window{d, p.hi, -1});
    }
    std::swap(pieces_, kept_);
  }
  for (const Window& piece : pieces_) {
    SearchNode node = s.node;
    // A node at rest only ever loses the end of its window: the earlier
    // window of the same safe interval runs to the interval's end.
    assert(!node.can_wait || piece.lo == node.lo);
    node.lo = piece.lo;
    node.hi = piece.hi;
    node.parent = parent;
    const auto index = static_cast<std::int32_t>(nodes_.size());
    nodes_.push_back(node);
    open_.push_back(OpenEntry{node.lo + s.h, node.lo, index});
    std::push_heap(open_.begin(), open_.end(), Later{});
    // Record the window, joining one it touches (the usual case at rest).
    bool joined = false;
    for (std::int32_t w = first_window_[state]; w >= 0; w = windows_[w].next) {
      Window& win = windows_[w];
      if (std::abs(win.lo - node.hi) <= kTimeEps || std::abs(win.hi - node.lo) <= kTimeEps) {
        win.lo = std::min(win.lo, node.lo);
        win.hi = std::max(win.hi, node.hi);
        joined = true;
        break;
      }
    }
    if (!joined) {
      windows_.push_back(Window{node.lo, node.hi, first_window_[state]});
      first_window_[state] = static_cast<std::int32_t>(windows_.size() - 1);
    }
  }
}

SearchResult Sipp::search(SearchDomain& domain, std::optional<Clock::time_point> deadline) {
  reset(domain.state_count());
  SearchResult result;
  Successor start;
  if (!domain.start(start)) return result;
  push(start, -1);
  while (!open_.empty()) {
    std::pop_heap(open_.begin(), open_.end(), Later{});
    const std::int32_t index = open_.back().node;
    open_.pop_back();
    if (domain.is_goal(nodes_[static_cast<std::size_t>(index)])) {
      result.status = SearchStatus::found;
      result.path = path_to(index);
      return result;
    }
    ++result.expansions;
    if (deadline && result.expansions % kDeadlineCheckEvery == 0 && Clock::now() > *deadline) {
      result.status = SearchStatus::timed_out;
      return result;
    }
    successors_.clear();
    const SearchNode node = nodes_[static_cast<std::size_t>(index)];  // push() may reallocate
    domain.successors(node, successors_);
    for (const Successor& s : successors_) push(s, index);
  }
  return result;
}

std::vector<PathStep> Sipp::path_to(std::int32_t goal) const {
  std::vector<std::int32_t> chain;
  for (std::int32_t n = goal; n >= 0; n = nodes_[static_cast<std::size_t>(n)].parent)
    chain.push_back(n);
  std::reverse(chain.begin(), chain.end());
  std::vector<PathStep> path(chain.size());
  // Backwards from the earliest arrival at the goal: a moving state is left
  // when it is reached; at rest the agent arrives at the node's lo and waits.
  double next_departure = 0.0;
  for (std::size_t k = chain.size(); k-- > 0;) {
    const SearchNode& n = nodes_[static_cast<std::size_t>(chain[k])];
    PathStep& step = path[k];
    step.state = n.state;
    step.action = n.action;
    if (k + 1 == chain.size()) {
      step.arrival_s = step.departure_s = n.lo;
    } else {
      step.departure_s = next_departure;
      step.arrival_s = n.can_wait ? n.lo : next_departure;
      assert(step.departure_s >= n.lo - 1e-6 && (n.can_wait || step.departure_s <= n.hi + 1e-6));
    }
    next_departure = step.arrival_s - n.duration;
  }
  return path;
}

}  // namespace mapfkc::planner
