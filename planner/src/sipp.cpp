#include "mapfkc/planner/sipp.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <span>

#include "first_not_before.hpp"
#include "mapfkc/planner/time_interval.hpp"

namespace mapfkc::planner {
namespace {

constexpr std::uint64_t kDeadlineCheckEvery = 256;

// A node's record, written where it stays, not built aside and copied: a
// block copy of fields just written waits for those stores (see
// Sipp::Window).
[[gnu::always_inline]] inline void write_node(SearchNode& node, const SearchNode& s, double lo,
                                              double hi, std::int32_t parent) {
  node = s;
  node.lo = lo;
  node.hi = hi;
  node.parent = parent;
}

}  // namespace

// The small steps of push() (slot, slot_for_search, windows_of (in the header),
// near_range, superseded, open_first) and prefetch_windows are forced
// inline: each runs for every successor, and as calls they cost
// more than their bodies (docs/performance-history.md). So are the steps that take a Near
// (cut_reached, single_superseded, merge_windows): passed in memory, its
// fields, just stored one by one, were loaded as a pair, which waits for
// the stores (store forwarding fails).

[[gnu::always_inline]] inline void Sipp::prefetch_windows(std::uint32_t state) const {
  const Slot* s = slots_.find(state);
  if (s == nullptr || s->stamp != search_ || !s->listed()) return;
  // Searched from its end (near_range), galloping back: its last lines.
  const Window* last = s->list.data + s->list.size - 1;
  __builtin_prefetch(last);
  if (s->list.size > 3) __builtin_prefetch(last - 3);
}

void Sipp::reset(std::size_t state_count) {
  if (slots_.size() < state_count || ++search_ == 0) {
    // A larger space, or the stamps wrapped (once every 2^32 searches):
    // all slots empty again.
    slots_.reset(state_count);
    search_ = 1;
  }
  nodes_.clear();
  open_.clear();
  block_ = 0;
  filled_ = 0;
}

// Push, step by step: find the state's windows near the new one, cut away
// what is already reached, open a node per remaining piece (or update the
// one node it supersedes), and write the windows back in order. The
// heuristic is asked only once something is to be opened, and only for a
// state's first window (the slot keeps it). A successor it rules out
// (kInfinity) changes nothing: cutting only reads the windows. Inlined
// into the loop, all but the cutting, which push_few() leaves to a few in
// a hundred pushes.
[[gnu::always_inline]] inline void Sipp::push(const SearchDomain& domain, const SearchNode& s,
                                              std::int32_t parent) {
  if (!std::isfinite(s.lo)) return;
  Slot& slot = slot_for_search(s.state);
  if (!slot.reached()) {  // the state's first arrival: nothing to cut
    const double h = domain.heuristic(s);
    if (std::isfinite(h)) open_first(s, h, parent, slot);
    return;
  }
  // A moving state's arrivals within `gap` of one already reached count as
  // reached (see arrival_resolution_s). At rest the window only ever loses
  // its end, so there is no gap.
  const Near near{s.lo, s.hi, s.can_wait ? 0.0 : resolution_s_};
  const std::span<const Window> list = windows_of(slot);
  const auto [first, last] = near_range(list, near);
  if (first != last && covered_by(*first, near)) return;  // four in ten pushes
  if (last - first <= 2 && push_few(s, parent, slot, list, first, last, near)) return;
  push_cut(s, parent, slot, list, first, last, near);
}

[[gnu::noinline]] void Sipp::push_cut(const SearchNode& s, std::int32_t parent, Slot& slot,
                                      std::span<const Window> list, WindowIt first, WindowIt last,
                                      const Near& near) {
  cut_reached(first, last, near);
  if (pieces_.empty()) return;
  const double h = slot.h;  // finite: the state has a window
  const std::int32_t reused = single_superseded(first, last, near);
  open_pieces(s, h, parent, reused);
  merge_windows(first, last, near, reused);
  splice(slot, list, static_cast<std::size_t>(first - list.begin()),
         static_cast<std::size_t>(last - list.begin()));
}

// What push() does for a state not reached yet: open_apart() without the
// tests of where its window goes (about a quarter of the pushes take it).
[[gnu::always_inline]] inline void Sipp::open_first(const SearchNode& s, double h,
                                                    std::int32_t parent, Slot& slot) {
  const auto index = static_cast<std::int32_t>(nodes_.size());
  nodes_.push_back(s);
  nodes_.back().parent = parent;
  open_.push(index, s.lo + weight_ * h, s.lo, s.state);
  slot.inline_windows[0] = Window{s.lo, s.hi, index};
  slot.set_inline_count(1);
  slot.h = h;
}

// What the steps of push() do when the new window meets at most two others
// and is left in at most one piece, superseding at most one node (at a
// fixed speed all but a few of the pushes that change something; at 300
// agents of the kinematic table three in four): the same nodes, windows
// and OPEN, without the piece lists. False, having changed nothing, when
// the steps are needed.
[[gnu::always_inline]] inline bool Sipp::push_few(const SearchNode& s, std::int32_t parent,
                                                  Slot& slot, std::span<const Window> list,
                                                  WindowIt first, WindowIt last, const Near& n) {
  // cut_reached and single_superseded, for one piece [lo, hi].
  const double reach = n.gap + kTimeEps;
  double lo = n.lo;
  double hi = n.hi;
  WindowIt reused = last;
  for (auto w = first; w != last; ++w) {
    if (superseded(*w, n)) {
      if (reused != last) return false;  // two superseded
      reused = w;
      continue;
    }
    if (hi < w->lo - reach || lo > w->hi + reach) continue;  // disjoint
    const bool below = lo < w->lo - reach;
    const bool above = hi > w->hi + reach;
    if (below && above) return false;   // cut in two
    if (!below && !above) return true;  // reached whole
    if (below) {
      hi = w->lo - n.gap;
    } else {
      lo = w->hi + n.gap;
    }
  }
  // merge_windows and splice: the piece goes before the first window that
  // stays and starts after it.
  const auto at = static_cast<std::size_t>(first - list.begin());
  const double h = slot.h;  // finite: the state has a window
  if (reused == last) {
    std::size_t place = at;
    for (auto w = first; w != last && !(lo < w->lo); ++w) ++place;
    open_apart(s, lo, hi, parent, slot, place);
    return true;
  }
  // open_pieces reusing the superseded node, whose window is replaced.
  const std::int32_t index = reused->node;
  write_node(nodes_[static_cast<std::size_t>(index)], s, lo, hi, parent);
  open_.update(index, lo + weight_ * h, lo, s.state);
  Window merged[2];
  std::size_t count = 0;
  bool placed = false;
  for (auto w = first; w != last; ++w) {
    if (w == reused) continue;
    if (!placed && lo < w->lo) {
      merged[count++] = Window{lo, hi, index};
      placed = true;
    }
    merged[count++] = *w;
  }
  if (!placed) merged[count++] = Window{lo, hi, index};
  Window* windows = slot.listed() ? slot.list.data : slot.inline_windows;
  std::copy(merged, merged + count, windows + at);
  return true;
}

// A piece [lo, hi] of the new window that meets no other of its state: one
// node and its window, put in order among them at `at`.
[[gnu::always_inline]] inline void Sipp::open_apart(const SearchNode& s, double lo, double hi,
                                                    std::int32_t parent, Slot& slot,
                                                    std::size_t at) {
  const auto index = static_cast<std::int32_t>(nodes_.size());
  write_node(nodes_.emplace_back(), s, lo, hi, parent);
  open_.push(index, lo + weight_ * slot.h, lo, s.state);
  const Window w{lo, hi, index};
  if (!slot.listed()) {
    if (slot.inline_count() < kInline) {
      Window* windows = slot.inline_windows;
      for (std::size_t k = slot.inline_count(); k > at; --k) windows[k] = windows[k - 1];
      windows[at] = w;
      slot.set_inline_count(slot.inline_count() + 1);
      return;
    }
    list_windows(slot);
  }
  *open_room(slot, at, 1) = w;
}

// The slot's inline windows moved to a list of their own, with room for
// eight windows at first, so that a new list does not grow again at once.
void Sipp::list_windows(Slot& slot) {
  constexpr std::size_t kFirstCapacity = 8;
  const std::size_t count = slot.inline_count();
  Window* storage = take_windows(kFirstCapacity);
  // Copied before the list view takes the inline windows' place.
  std::copy(slot.inline_windows, slot.inline_windows + count, storage);
  slot.where = 0;
  slot.list = ListView{storage, static_cast<std::uint32_t>(count),
                       static_cast<std::uint32_t>(kFirstCapacity)};
}

// `count` places after the last taken, in the first block from there with
// room (a new one, of at least that many, past the last block).
Sipp::Window* Sipp::take_windows(std::size_t count) {
  while (block_ < blocks_.size() && filled_ + count > blocks_[block_].size) {
    ++block_;
    filled_ = 0;
  }
  if (block_ == blocks_.size()) {
    const std::size_t size = std::max(kBlockWindows, count);
    blocks_.push_back(WindowBlock{std::make_unique_for_overwrite<Window[]>(size), size});
  }
  Window* taken = blocks_[block_].windows.get() + filled_;
  filled_ += count;
  return taken;
}

// Room for `count` windows at `at` in a listed slot, the windows from
// there on moved up (the storage doubled if it is full); where they go.
Sipp::Window* Sipp::open_room(Slot& slot, std::size_t at, std::size_t count) {
  ListView& list = slot.list;
  const std::size_t size = list.size + count;
  if (size > list.capacity) {
    const std::size_t capacity = std::max<std::size_t>(size, 2 * list.capacity);
    const std::size_t more = capacity - list.capacity;
    const bool last = blocks_[block_].windows.get() + filled_ == list.data + list.capacity;
    if (last && filled_ + more <= blocks_[block_].size) {
      filled_ += more;  // the last list taken: it grows in place
    } else {
      Window* moved = take_windows(capacity);
      std::copy(list.data, list.data + list.size, moved);
      list.data = moved;
    }
    list.capacity = static_cast<std::uint32_t>(capacity);
  }
  for (std::size_t k = list.size; k-- > at;) list.data[k + count] = list.data[k];
  list.size = static_cast<std::uint32_t>(size);
  return list.data + at;
}

// The `count` windows at `at` of a listed slot taken out, the later ones
// moved down.
void Sipp::close_room(Slot& slot, std::size_t at, std::size_t count) {
  ListView& list = slot.list;
  for (std::size_t k = at + count; k < list.size; ++k) list.data[k - count] = list.data[k];
  list.size -= static_cast<std::uint32_t>(count);
}

[[gnu::always_inline]] inline Sipp::Slot& Sipp::slot_for_search(std::uint32_t state) {
  Slot& s = slot(state);
  if (s.stamp != search_) {
    s.stamp = search_;
    s.set_inline_count(0);
  }
  return s;
}

// The state's windows are disjoint and sorted; those near [lo, hi].
[[gnu::always_inline]] inline std::pair<Sipp::WindowIt, Sipp::WindowIt> Sipp::near_range(
    std::span<const Window> list, const Near& n) const {
  const double reach = n.gap + kTimeEps;
  // From the end: A* reaches later times later, so new windows come near
  // it and the probes stay in the list's last, recently written lines.
  const auto first =
      list.begin() +
      static_cast<std::ptrdiff_t>(first_not_before_from(
          list, n.lo - reach, [](const Window& w, double t) { return w.hi < t; }, list.size()));
  auto last = first;
  while (last != list.end() && last->lo <= n.hi + reach) ++last;
  return {first, last};
}

// An open node whose window lies inside the new one is superseded (A*'s
// decrease-key). Pieces thinner than kTimeEps count as reached.
[[gnu::always_inline]] inline bool Sipp::superseded(const Window& w, const Near& n) const {
  return n.lo <= w.lo + kTimeEps && w.hi <= n.hi + kTimeEps && open_.contains(w.node);
}

// The usual reached successor, without cutting: the first window near it
// takes all of it. Then cut_reached would cut its one piece away whole,
// with these same tests.
[[gnu::always_inline]] inline bool Sipp::covered_by(const Window& w, const Near& n) const {
  const double reach = n.gap + kTimeEps;
  const bool disjoint = n.hi < w.lo - reach || n.lo > w.hi + reach;
  return !superseded(w, n) && !disjoint && !(n.lo < w.lo - reach) && !(n.hi > w.hi + reach);
}

// pieces_ = [lo, hi] minus the windows of [first, last) that are not
// superseded (each widened by the gap).
[[gnu::always_inline]] inline void Sipp::cut_reached(WindowIt first, WindowIt last, const Near& n) {
  const double reach = n.gap + kTimeEps;
  pieces_.clear();
  pieces_.push_back(Window{n.lo, n.hi, -1});
  for (auto w = first; w != last && !pieces_.empty(); ++w) {
    if (superseded(*w, n)) continue;
    kept_.clear();
    for (const Window& p : pieces_) {
      if (p.hi < w->lo - reach || p.lo > w->hi + reach) {  // disjoint
        kept_.push_back(p);
        continue;
      }
      if (p.lo < w->lo - reach) kept_.push_back(Window{p.lo, w->lo - n.gap, -1});
      if (p.hi > w->hi + reach) kept_.push_back(Window{w->hi + n.gap, p.hi, -1});
    }
    std::swap(pieces_, kept_);
  }
}

// One superseded node and one piece (the usual decrease-key): that node,
// to be reused; else -1.
[[gnu::always_inline]] inline std::int32_t Sipp::single_superseded(WindowIt first, WindowIt last,
                                                                   const Near& n) const {
  int count = 0;
  std::int32_t node = -1;
  for (auto w = first; w != last; ++w) {
    if (superseded(*w, n)) {
      ++count;
      node = w->node;
    }
  }
  return count == 1 && pieces_.size() == 1 ? node : -1;
}

// A node per piece, into OPEN; or the reused node updated in place.
void Sipp::open_pieces(const SearchNode& s, double h, std::int32_t parent, std::int32_t reused) {
  for (Window& piece : pieces_) {
    // A node at rest only ever loses the end of its window: what was
    // reached before in the same safe interval runs to the interval's end.
    assert(!s.can_wait || piece.lo == s.lo);
    piece.node = reused >= 0 ? reused : static_cast<std::int32_t>(nodes_.size());
    write_node(reused >= 0 ? nodes_[static_cast<std::size_t>(reused)] : nodes_.emplace_back(), s,
               piece.lo, piece.hi, parent);
    if (reused >= 0) {
      open_.update(reused, piece.lo + weight_ * h, piece.lo, s.state);
    } else {
      open_.push(piece.node, piece.lo + weight_ * h, piece.lo, s.state);
    }
  }
}

// merged_ = the windows of [first, last) that stay, merged in order with
// the pieces. A superseded node leaves OPEN (or, reused, was overwritten).
[[gnu::always_inline]] inline void Sipp::merge_windows(WindowIt first, WindowIt last, const Near& n,
                                                       std::int32_t reused) {
  merged_.clear();
  auto p = pieces_.begin();
  for (auto w = first; w != last; ++w) {
    if (superseded(*w, n)) {
      if (reused < 0) open_.remove(w->node);
      continue;
    }
    for (; p != pieces_.end() && p->lo < w->lo; ++p) merged_.push_back(*p);
    merged_.push_back(*w);
  }
  merged_.insert(merged_.end(), p, pieces_.end());
}

// Replaces windows [from, to) of the slot's list by merged_. A state reached
// again and again (an agent held up for long) collects thousands of windows,
// and new ones come near the end (A* reaches later times later), so the list
// is edited in place: only its tail moves, never the whole of it.
void Sipp::splice(Slot& slot, std::span<const Window> list, std::size_t from, std::size_t to) {
  const std::size_t size = list.size() - (to - from) + merged_.size();
  if (!slot.listed() && size <= kInline) {
    Window out[kInline];
    Window* end = std::copy(list.begin(), list.begin() + static_cast<std::ptrdiff_t>(from), out);
    end = std::copy(merged_.begin(), merged_.end(), end);
    std::copy(list.begin() + static_cast<std::ptrdiff_t>(to), list.end(), end);
    std::copy(out, out + size, slot.inline_windows);
    slot.set_inline_count(size);
    return;
  }
  if (!slot.listed()) list_windows(slot);
  const std::size_t replaced = to - from;
  if (merged_.size() > replaced) {
    open_room(slot, to, merged_.size() - replaced);
  } else if (merged_.size() < replaced) {
    close_room(slot, from + merged_.size(), replaced - merged_.size());
  }
  std::copy(merged_.begin(), merged_.end(), slot.list.data + from);
}

SearchResult Sipp::search(SearchDomain& domain, const SearchSettings& settings) {
  reset(domain.state_count());
  resolution_s_ = settings.arrival_resolution_s;
  weight_ = settings.weight;
  const std::optional<Clock::time_point>& deadline = settings.deadline;
  SearchResult result;
  SearchNode start;
  if (!domain.start(start)) return result;
  push(domain, start, -1);
  while (!open_.empty()) {
    // Its record is rarely in cache: fetch it while the heap is restored.
    // OPEN knows its state, so the successors' data is fetched meanwhile
    // too, not only once the record has come.
    const OpenList::Top next = open_.top();
    __builtin_prefetch(&nodes_[static_cast<std::size_t>(next.node)]);
    const std::size_t likely = domain.likely_states(next.tag, likely_);
    for (std::size_t k = 0; k < likely; ++k) prefetch_slot(likely_[k]);
    const std::int32_t index = open_.pop();
    const SearchNode node =
        nodes_[static_cast<std::size_t>(index)];  // push() may reallocate nodes_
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
    domain.successors(node, *this, successors_);
    // By now their slots are in: fetch the window lists they point to,
    // while the first successors are pushed.
    for (const SearchNode& s : successors_) prefetch_windows(s.state);
    for (const SearchNode& s : successors_) push(domain, s, index);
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
