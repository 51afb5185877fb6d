// The SIPP search loop (Section 3, Algorithm 1 "Function SIPP"): A* over
// (state, time window) nodes, ordered by f = earliest time + h, with
// duplicates detected by the time windows already reached per state rather
// than by exact times. Domain-agnostic; buffers are reused between agents.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "mapfkc/planner/open_list.hpp"
#include "mapfkc/planner/search_domain.hpp"
#include "mapfkc/planner/time_interval.hpp"
#include "mapfkc/planner/zeroed_array.hpp"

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

struct SearchSettings {
  std::optional<std::chrono::steady_clock::time_point> deadline;
  /// 0: exact. Above 0, an arrival at a moving state within that many
  /// seconds of one already reached is dropped: the paths found stay
  /// feasible, their arrivals may be later by about that much.
  double arrival_resolution_s = 0.0;
  /// f = g + weight * h. Above 1 (weighted A*, never reopening a closed
  /// node) the arrival found is at most weight times the earliest, for
  /// a consistent heuristic; 1 is A* (Algorithm 1).
  double weight = 1.0;
};

class Sipp {
 public:
  using Clock = std::chrono::steady_clock;

  /// Earliest arrival at a goal node; optimal for an admissible heuristic
  /// with arrival_resolution_s 0 and weight 1.
  SearchResult search(SearchDomain& domain, const SearchSettings& settings = {});

  /// For the domain, during search(): whether every node at rest of
  /// `state` it could return with lo in [earliest, latest], each running to
  /// the end of the safe interval that holds its lo, would be dropped
  /// unchanged, as reached already. False when in doubt.
  bool covers_rest(std::uint32_t state, double earliest, double latest) const;

 private:
  // Copied field by field, not as a block: a window is mostly copied just
  // after its fields were written one by one (cut_reached, open_pieces,
  // merge_windows), and a block copy's wider loads wait for those stores
  // to retire (store forwarding fails), a stall on every copy.
  struct Window {
    double lo, hi;
    std::int32_t node;  // the node that reached it
    Window(double l, double h, std::int32_t n) : lo(l), hi(h), node(n) {}
    Window() = default;
    Window(const Window& w) : lo(w.lo), hi(w.hi), node(w.node) {}
    Window& operator=(const Window& w) {
      lo = w.lo;
      hi = w.hi;
      node = w.node;
      return *this;
    }
  };
  // Per state, one cache line: up to two windows inline (the usual case),
  // else a list of them, whose place the slot keeps where the inline
  // windows were: reading it needs no second lookup (at a thousand agents
  // a lookup in a table of lists missed the cache more than any other
  // load). Valid where stamp == search_, so nothing is cleared between
  // searches. It also keeps the state's heuristic, asked when the state
  // got its first window: six in ten of the nodes opened are of a state
  // opened before in the same search, and the slot is in cache by then.
  static constexpr int kInline = 2;
  // A listed slot's windows: the first `size` of `capacity` places taken
  // from the window blocks. Kept in the slot, so that adding a window
  // reads nothing else (a vector header per list was a cache miss per
  // push into a listed state at a thousand agents).
  struct ListView {
    Window* data;
    std::uint32_t size;
    std::uint32_t capacity;
  };
  struct alignas(64) Slot {
    union {
      Window inline_windows[kInline];  // while not listed(): inline_count() in use
      ListView list;                   // while listed()
    };
    std::uint32_t stamp;
    std::int32_t where;  // 0: the windows are `list`; else -1 - where are inline
    double h;            // once the state has a window
    bool listed() const { return where >= 0; }
    bool reached() const { return where != -1; }
    std::size_t inline_count() const { return static_cast<std::size_t>(-1 - where); }
    void set_inline_count(std::size_t n) { where = -1 - static_cast<std::int32_t>(n); }
  };
  static_assert(sizeof(Slot) == 64);

  using WindowIt = std::span<const Window>::iterator;
  struct Near {  // the window pushed, and how close counts as reached
    double lo, hi, gap;
  };

  void reset(std::size_t state_count);
  void push(const SearchDomain& domain, const SearchNode& s, std::int32_t parent);
  void open_first(const SearchNode& s, double h, std::int32_t parent, Slot& slot);
  void open_apart(const SearchNode& s, double lo, double hi, std::int32_t parent, Slot& slot,
                  std::size_t at);
  void push_cut(const SearchNode& s, std::int32_t parent, Slot& slot, std::span<const Window> list,
                WindowIt first, WindowIt last, const Near& n);
  bool push_few(const SearchNode& s, std::int32_t parent, Slot& slot, std::span<const Window> list,
                WindowIt first, WindowIt last, const Near& n);
  void list_windows(Slot& slot);
  Window* take_windows(std::size_t count);
  Window* open_room(Slot& slot, std::size_t at, std::size_t count);
  void close_room(Slot& slot, std::size_t at, std::size_t count);
  Slot& slot_for_search(std::uint32_t state);
  std::span<const Window> windows_of(const Slot& slot) const;
  std::pair<WindowIt, WindowIt> near_range(std::span<const Window> list, const Near& n) const;
  bool superseded(const Window& w, const Near& n) const;
  bool covered_by(const Window& w, const Near& n) const;
  void cut_reached(WindowIt first, WindowIt last, const Near& n);
  std::int32_t single_superseded(WindowIt first, WindowIt last, const Near& n) const;
  void open_pieces(const SearchNode& s, double h, std::int32_t parent, std::int32_t reused);
  void merge_windows(WindowIt first, WindowIt last, const Near& n, std::int32_t reused);
  void splice(Slot& slot, std::span<const Window> list, std::size_t from, std::size_t to);
  std::vector<PathStep> path_to(std::int32_t goal) const;

  std::vector<SearchNode> nodes_;  // open while OPEN holds them; then closed or superseded
  OpenList open_;
  std::vector<SearchNode> successors_;
  std::array<std::uint32_t, 64> likely_{};  // the domain's hint of the next successors
  // A slot per state, found by its index alone (finding it in pages made
  // on first use cost more than the rest of a push); the OS backs the
  // slots with memory as the searches first write them.
  Slot& slot(std::uint32_t state) { return slots_[state]; }
  void prefetch_slot(std::uint32_t state) const {
    if (const Slot* s = slots_.find(state)) __builtin_prefetch(s);
  }
  void prefetch_windows(std::uint32_t state) const;  // a slot's list, if it has one
  ZeroedArray<Slot> slots_;                          // stamps 0: empty
  // The lists' places, taken in order from blocks kept between searches:
  // a new list goes where the last one ended, beside lines just written,
  // not into storage an earlier search last touched (a vector per list,
  // whose first store missed the cache), and the blocks hold what one
  // search needs, where each vector kept the largest capacity any search
  // gave it (docs/performance-history.md, tenth pass: half the peak RSS).
  // A list that grows takes new places, or extends in place when it is the
  // last taken.
  struct WindowBlock {
    std::unique_ptr<Window[]> windows;
    std::size_t size;
  };
  static constexpr std::size_t kBlockWindows = std::size_t{1} << 16;
  std::vector<WindowBlock> blocks_;
  std::size_t block_ = 0;   // the block being filled
  std::size_t filled_ = 0;  // its places taken
  std::uint32_t search_ = 0;
  double resolution_s_ = 0.0;
  double weight_ = 1.0;
  std::vector<Window> pieces_, kept_, merged_;  // scratch of push() and splice()
};

[[gnu::always_inline]] inline std::span<const Sipp::Window> Sipp::windows_of(
    const Slot& slot) const {
  return slot.listed() ? std::span<const Window>(slot.list.data, slot.list.size)
                       : std::span<const Window>(slot.inline_windows, slot.inline_count());
}

// Here, for the domain to inline: it asks for every stop it tries. Only the
// state's last window is looked at (A* reaches later times later: that is
// where a new node lands, when it is reached). At rest that window runs to
// the end of its safe interval; a node starting inside it is in the same
// interval and ends where it ends: push() drops it, taken whole, unless it
// starts no later and so supersedes the window. kCoverMargin allows for
// arrivals that pass `latest` by rounding: where a domain's intervals meet
// within kTimeEps they meet in a point, which may lie past the window it
// was cut from by up to kTimeEps per swept cell.
inline bool Sipp::covers_rest(std::uint32_t state, double earliest, double latest) const {
  constexpr double kCoverMargin = 1000 * kTimeEps;
  if (search_ == 0 || state >= slots_.size()) return false;  // no search yet
  const Slot* s = slots_.find(state);
  if (s == nullptr || s->stamp != search_ || !s->reached()) return false;
  const Window& last = windows_of(*s).back();
  return last.lo + kTimeEps < earliest && latest + kCoverMargin <= last.hi;
}

}  // namespace mapfkc::planner
