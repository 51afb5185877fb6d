#include "mapfkc/planner/sipp.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <span>

#include "mapfkc/planner/time_interval.hpp"

namespace mapfkc::planner {
namespace {

constexpr std::uint64_t kDeadlineCheckEvery = 256;

}  // namespace

Sipp::Slot& Sipp::slot(std::uint32_t state) {
  std::unique_ptr<Slot[]>& page = pages_[state >> kPageBits];
  if (!page) page = std::make_unique<Slot[]>(std::size_t{1} << kPageBits);  // stamps 0: empty
  return page[state & ((1U << kPageBits) - 1)];
}

void Sipp::reset(std::size_t state_count) {
  const std::size_t pages = (state_count >> kPageBits) + 1;
  if (pages_.size() < pages) pages_.resize(pages);
  if (++search_ == 0) {  // wrapped: clear the stamps once every 2^32 searches
    for (auto& page : pages_) {
      if (!page) continue;
      for (std::size_t i = 0; i < (std::size_t{1} << kPageBits); ++i) page[i].stamp = 0;
    }
    search_ = 1;
  }
  nodes_.clear();
  open_.clear();
  lists_used_ = 0;
}

void Sipp::push(const Successor& s, std::int32_t parent) {
  if (!std::isfinite(s.h) || !std::isfinite(s.node.lo)) return;
  Slot& slot = this->slot(s.node.state);
  if (slot.stamp != search_) {
    slot.stamp = search_;
    slot.count = 0;
    slot.overflow = -1;
  }
  const double lo = s.node.lo;
  const double hi = s.node.hi;
  // A moving state's arrivals within `gap` of one already reached count as
  // reached (see arrival_resolution_s). At rest the window only ever loses
  // its end, so there is no gap.
  const double gap = s.node.can_wait ? 0.0 : resolution_s_;
  const double near = gap + kTimeEps;
  // The state's windows are disjoint and sorted; find those near [lo, hi].
  const std::span<const Window> list =
      slot.overflow >= 0
          ? std::span<const Window>(lists_[static_cast<std::size_t>(slot.overflow)])
          : std::span<const Window>(slot.inline_windows, static_cast<std::size_t>(slot.count));
  const auto first = std::lower_bound(list.begin(), list.end(), lo - near,
                                      [](const Window& w, double t) { return w.hi < t; });
  auto last = first;
  while (last != list.end() && last->lo <= hi + near) ++last;
  // An open node whose window lies inside the new one is superseded (A*'s
  // decrease-key); the rest of what is already reached is cut away.
  // Pieces thinner than kTimeEps count as reached.
  auto superseded = [&](const Window& w) {
    return lo <= w.lo + kTimeEps && w.hi <= hi + kTimeEps &&
           nodes_[static_cast<std::size_t>(w.node)].status == kOpen;
  };
  pieces_.clear();
  pieces_.push_back(Window{lo, hi, -1});
  for (auto w = first; w != last && !pieces_.empty(); ++w) {
    if (superseded(*w)) continue;
    kept_.clear();
    for (const Window& p : pieces_) {
      if (p.hi < w->lo - near || p.lo > w->hi + near) {  // disjoint
        kept_.push_back(p);
        continue;
      }
      if (p.lo < w->lo - near) kept_.push_back(Window{p.lo, w->lo - gap, -1});
      if (p.hi > w->hi + near) kept_.push_back(Window{w->hi + gap, p.hi, -1});
    }
    std::swap(pieces_, kept_);
  }
  if (pieces_.empty()) return;

  // One superseded node and one piece (the usual decrease-key): reuse it.
  int superseded_count = 0;
  std::int32_t superseded_node = -1;
  for (auto w = first; w != last; ++w) {
    if (superseded(*w)) {
      ++superseded_count;
      superseded_node = w->node;
    }
  }
  const bool reuse = superseded_count == 1 && pieces_.size() == 1;
  for (Window& piece : pieces_) {
    SearchNode node = s.node;
    // A node at rest only ever loses the end of its window: what was
    // reached before in the same safe interval runs to the interval's end.
    assert(!node.can_wait || piece.lo == node.lo);
    node.lo = piece.lo;
    node.hi = piece.hi;
    node.parent = parent;
    if (reuse) {
      piece.node = superseded_node;
      nodes_[static_cast<std::size_t>(piece.node)].node = node;
      open_.update(piece.node, node.lo + s.h, node.lo);
    } else {
      piece.node = static_cast<std::int32_t>(nodes_.size());
      nodes_.push_back(Record{node, kOpen});
      open_.push(piece.node, node.lo + s.h, node.lo);
    }
  }
  // The windows of [first, last) that stay, merged in order with the pieces,
  // replace that range. A superseded node leaves OPEN (or, alone, was
  // overwritten in place).
  merged_.clear();
  auto p = pieces_.begin();
  for (auto w = first; w != last; ++w) {
    if (superseded(*w)) {
      if (!reuse) {
        nodes_[static_cast<std::size_t>(w->node)].status = kDead;
        open_.remove(w->node);
      }
      continue;
    }
    for (; p != pieces_.end() && p->lo < w->lo; ++p) merged_.push_back(*p);
    merged_.push_back(*w);
  }
  merged_.insert(merged_.end(), p, pieces_.end());
  splice(slot, list, static_cast<std::size_t>(first - list.begin()),
         static_cast<std::size_t>(last - list.begin()));
}

// Replaces windows [from, to) of the slot's list by merged_. A state reached
// again and again (an agent held up for long) collects thousands of windows,
// and new ones come near the end (A* reaches later times later), so the list
// is edited in place: only its tail moves, never the whole of it.
void Sipp::splice(Slot& slot, std::span<const Window> list, std::size_t from, std::size_t to) {
  const std::size_t size = list.size() - (to - from) + merged_.size();
  if (slot.overflow < 0 && size <= kInline) {
    Window out[kInline];
    Window* end = std::copy(list.begin(), list.begin() + static_cast<std::ptrdiff_t>(from), out);
    end = std::copy(merged_.begin(), merged_.end(), end);
    std::copy(list.begin() + static_cast<std::ptrdiff_t>(to), list.end(), end);
    std::copy(out, out + size, slot.inline_windows);
    slot.count = static_cast<std::int32_t>(size);
    return;
  }
  if (slot.overflow < 0) {
    if (lists_used_ == lists_.size()) lists_.emplace_back();
    slot.overflow = static_cast<std::int32_t>(lists_used_++);
    lists_[static_cast<std::size_t>(slot.overflow)].assign(list.begin(), list.end());
  }
  std::vector<Window>& target = lists_[static_cast<std::size_t>(slot.overflow)];
  const auto at = target.begin() + static_cast<std::ptrdiff_t>(from);
  const std::size_t replaced = to - from;
  if (merged_.size() >= replaced) {
    const auto split = merged_.begin() + static_cast<std::ptrdiff_t>(replaced);
    std::copy(merged_.begin(), split, at);
    target.insert(at + static_cast<std::ptrdiff_t>(replaced), split, merged_.end());
  } else {
    std::copy(merged_.begin(), merged_.end(), at);
    target.erase(at + static_cast<std::ptrdiff_t>(merged_.size()),
                 at + static_cast<std::ptrdiff_t>(replaced));
  }
}

SearchResult Sipp::search(SearchDomain& domain, std::optional<Clock::time_point> deadline,
                          double arrival_resolution_s) {
  reset(domain.state_count());
  resolution_s_ = arrival_resolution_s;
  SearchResult result;
  Successor start;
  if (!domain.start(start)) return result;
  push(start, -1);
  while (!open_.empty()) {
    const std::int32_t index = open_.pop();
    Record& record = nodes_[static_cast<std::size_t>(index)];
    assert(record.status == kOpen);
    record.status = kClosed;
    const SearchNode node = record.node;  // push() may reallocate nodes_
    if (domain.is_goal(node)) {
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
    domain.successors(node, successors_);
    // The successors' slots are scattered over memory: fetch them together.
    for (const Successor& s : successors_) __builtin_prefetch(&slot(s.node.state));
    for (const Successor& s : successors_) push(s, index);
  }
  return result;
}

std::vector<PathStep> Sipp::path_to(std::int32_t goal) const {
  std::vector<std::int32_t> chain;
  for (std::int32_t n = goal; n >= 0; n = nodes_[static_cast<std::size_t>(n)].node.parent)
    chain.push_back(n);
  std::reverse(chain.begin(), chain.end());
  std::vector<PathStep> path(chain.size());
  // Backwards from the earliest arrival at the goal: a moving state is left
  // when it is reached; at rest the agent arrives at the node's lo and waits.
  double next_departure = 0.0;
  for (std::size_t k = chain.size(); k-- > 0;) {
    const SearchNode& n = nodes_[static_cast<std::size_t>(chain[k])].node;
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
