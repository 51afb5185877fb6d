// The OPEN list of the SIPP loop (Algorithm 1): node indices by f, with the
// keys of nodes changed in place (A*'s "update x in OPEN") and nodes
// removed, so that nothing stale lingers.
//
// A calendar of buckets, each 1/kBucketsPerS of f wide, in front of an
// indexed 4-ary min-heap. Only the least bucket is a heap; later ones are
// unsorted lists of fixed-size chunks from one pool, made into the heap
// when the pops reach them. A search's
// successors land seconds above the least f (waits, turns, a heuristic
// that cannot see other agents), so most entries are pushed in O(1) and
// the heap the pops sift is one bucket, not the whole frontier.
//
// pop() leaves the root empty and the next push fills it: A* with a
// consistent heuristic keeps f along a straight run, so that push is often
// the new least node, placed with one look at the root's children, not
// the pop's sift of the last entry to the bottom and the push's back up.
//
// The order is total ((f, larger g, smaller node), and a later bucket
// holds only larger f), so the pops are those of a plain heap.
// Defined here, not in a .cpp: the search calls it a few times for every
// node it expands, and inlined into the loop it is a tenth faster.
#pragma once

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <vector>

namespace mapfkc::planner {

class OpenList {
 public:
  void clear();
  bool empty() const { return size() == 0; }
  std::size_t size() const { return heap_.size() - (hole_ ? 1 : 0) + later_; }

  /// Least f first; among equal f the larger g (deeper); then the smaller
  /// node index, so that the order is total and searches reproducible.
  /// `tag` is the caller's, kept beside the node's key (see top()).
  void push(std::int32_t node, double f, double g, std::uint32_t tag = 0);
  /// Gives a node in the list a new key (and tag).
  void update(std::int32_t node, double f, double g, std::uint32_t tag = 0);
  void remove(std::int32_t node);
  std::int32_t pop();
  /// Whether the node is in the list (pushed, not popped or removed).
  bool contains(std::int32_t node) const {
    const auto i = static_cast<std::size_t>(node);
    return i < place_.size() && place_[i].index >= 0;
  }
  /// The node pop() returns next, and its tag: read from the heap's root,
  /// which is in cache, where the node's own record may not be.
  struct Top {
    std::int32_t node;
    std::uint32_t tag;
  };
  Top top() {
    reach_least();
    fill_hole();
    return {heap_.front().node, heap_.front().tag};
  }

 private:
  // The width of a bucket in f: a fraction of the shortest moves and turns
  // (0.25 s and up), so that a bucket holds few entries; the last bucket
  // takes every f beyond the calendar. Any width gives the same pops; much
  // finer buckets mean more, colder buffers (docs/performance-history.md).
  static constexpr double kBucketsPerS = 8.0;
  static constexpr std::size_t kLastBucket = std::size_t{1} << 16;
  // A later bucket's entries live in chunks of kChunk, the newest first:
  // memory follows the entries held at once, not what each bucket ever
  // held (a buffer per bucket kept between searches grew with the largest
  // search; freed instead, regrowing them cost time).
  static constexpr std::uint32_t kChunk = 16;
  static std::size_t bucket_of(double f) {
    return static_cast<std::size_t>(std::clamp(f * kBucketsPerS, 0.0, double(kLastBucket)));
  }

  // f and g as integers that order as the doubles do (g reversed: larger
  // first), so that a comparison is two integer compares, not four
  // floating-point ones with their unordered cases.
  struct Entry {
    std::uint64_t f, g;
    std::int32_t node;
    std::uint32_t tag;  // in what was padding
  };
  // The bits of a double, flipped so that unsigned order is numeric order
  // (negatives reversed below the positives); -0 is first made +0, as the
  // doubles compare them equal. Keys are never NaN (Sipp::push drops those).
  static std::uint64_t ordered(double x) {
    assert(!std::isnan(x));
    const auto bits = std::bit_cast<std::uint64_t>(x + 0.0);
    return bits >> 63 ? ~bits : bits | (std::uint64_t{1} << 63);
  }
  static Entry entry(std::int32_t node, double f, double g, std::uint32_t tag) {
    return Entry{ordered(f), ~ordered(g), node, tag};
  }
  // Without branches: which of two heap entries comes first is as good as
  // random to the branch predictor, and a mispredicted jump per compare
  // was a third of the search's mispredictions.
  static bool before(const Entry& a, const Entry& b) {
    const bool by_node = a.node < b.node;
    const bool by_g = (a.g < b.g) | ((a.g == b.g) & by_node);
    return (a.f < b.f) | ((a.f == b.f) & by_g);
  }
  // Where a node's entry is: in the heap (bucket kInHeap, `index` into
  // heap_) or a later bucket (`index` into chunks_); index -1: not in the
  // list.
  static constexpr std::int32_t kInHeap = -1;
  struct Place {
    std::int32_t bucket = kInHeap;
    std::int32_t index = -1;
  };

  void reach_least();  // the heap empty: the next bucket with entries becomes it
  void fill_hole();    // what pop() left undone, when no push came to do it
  void place(std::size_t i, const Entry& e);
  void sift_up(std::size_t i, Entry e);
  void sift_down(std::size_t i, Entry e);
  void heap_push(const Entry& e);
  void heap_remove(std::size_t i);
  void bucket_push(std::size_t bucket, const Entry& e);
  void bucket_remove(const Place& at);
  std::int32_t new_chunk();
  void free_chunk(std::int32_t chunk);

  std::vector<Entry> heap_;  // the entries of buckets up to least_
  struct Bucket {
    std::int32_t newest = -1;  // chunk; the older ones are full
    std::uint32_t fill = 0;    // entries in the newest
  };
  std::vector<Bucket> later_buckets_;  // [least_ + 1, ...)
  std::vector<Entry> chunks_;          // chunk c: [c * kChunk, (c + 1) * kChunk)
  std::vector<std::int32_t> older_;    // per chunk: its bucket's next older, or the next free
  std::int32_t free_ = -1;             // the first free chunk
  std::vector<Place> place_;           // per node
  std::size_t least_ = 0;              // the heap's bucket
  std::size_t later_ = 0;              // entries in later buckets
  std::size_t last_used_ = 0;          // the highest bucket used since clear()
  bool hole_ = false;                  // heap_[0] is empty (popped)
};

inline void OpenList::clear() {
  heap_.clear();
  for (std::size_t b = least_ + 1; b <= last_used_ && b < later_buckets_.size(); ++b)
    later_buckets_[b] = Bucket{};
  chunks_.clear();  // every chunk free again; the buffers stay
  older_.clear();
  free_ = -1;
  place_.clear();
  least_ = 0;
  later_ = 0;
  last_used_ = 0;
  hole_ = false;
}

inline void OpenList::fill_hole() {
  if (!hole_) return;
  hole_ = false;
  const Entry last = heap_.back();
  heap_.pop_back();
  sift_down(0, last);  // the hole held a place, so some entry is left
}

// Only when the heap is empty (pops advance through the buckets in order).
inline void OpenList::reach_least() {
  if (heap_.size() > (hole_ ? 1U : 0U) || later_ == 0) return;
  heap_.clear();
  hole_ = false;
  do {
    ++least_;
  } while (later_buckets_[least_].newest < 0);
  Bucket& bucket = later_buckets_[least_];
  std::uint32_t fill = bucket.fill;
  for (std::int32_t c = bucket.newest; c >= 0;) {
    const auto first = static_cast<std::size_t>(c) * kChunk;
    for (std::size_t k = first; k < first + fill; ++k) {
      place_[static_cast<std::size_t>(chunks_[k].node)] =
          Place{kInHeap, static_cast<std::int32_t>(heap_.size())};
      heap_.push_back(chunks_[k]);
    }
    const std::int32_t older = older_[static_cast<std::size_t>(c)];
    free_chunk(c);
    c = older;
    fill = kChunk;
  }
  bucket = Bucket{};
  later_ -= heap_.size();
  for (std::size_t i = heap_.size() / 4 + 1; i-- > 0;) {  // Floyd: from the last parent up
    if (i < heap_.size()) sift_down(i, heap_[i]);
  }
}

[[gnu::always_inline]] inline void OpenList::place(std::size_t i, const Entry& e) {
  heap_[i] = e;
  place_[static_cast<std::size_t>(e.node)] = Place{kInHeap, static_cast<std::int32_t>(i)};
}

// The sifts are inlined: an Entry passed on the stack is written in halves
// and read whole, which stalls the load (store forwarding fails).
[[gnu::always_inline]] inline void OpenList::sift_up(std::size_t i, Entry e) {
  while (i > 0) {
    const std::size_t parent = (i - 1) / 4;
    if (!before(e, heap_[parent])) break;
    place(i, heap_[parent]);
    i = parent;
  }
  place(i, e);
}

[[gnu::always_inline]] inline void OpenList::sift_down(std::size_t i, Entry e) {
  const std::size_t n = heap_.size();
  for (;;) {
    const std::size_t child = 4 * i + 1;
    if (child >= n) break;
    std::size_t best = child;
    if (child + 4 <= n) {  // all four children: a tournament of selects, no jumps
      const std::size_t left =
          child + static_cast<std::size_t>(before(heap_[child + 1], heap_[child]));
      const std::size_t right =
          child + 2 + static_cast<std::size_t>(before(heap_[child + 3], heap_[child + 2]));
      best = before(heap_[right], heap_[left]) ? right : left;
    } else {
      for (std::size_t c = child + 1; c < n; ++c) {
        if (before(heap_[c], heap_[best])) best = c;
      }
    }
    if (!before(heap_[best], e)) break;
    place(i, heap_[best]);
    i = best;
  }
  place(i, e);
}

// These two are inlined for the reason the sifts are.
[[gnu::always_inline]] inline void OpenList::heap_push(const Entry& e) {
  if (hole_) {
    hole_ = false;
    sift_down(0, e);
    return;
  }
  heap_.push_back(e);
  sift_up(heap_.size() - 1, e);
}

// The hole already filled, so that `i` is where the entry still is.
inline void OpenList::heap_remove(std::size_t i) {
  assert(!hole_);
  const Entry last = heap_.back();
  heap_.pop_back();
  if (i == heap_.size()) return;  // it was the last
  if (i > 0 && before(last, heap_[(i - 1) / 4])) {
    sift_up(i, last);
  } else {
    sift_down(i, last);
  }
}

inline std::int32_t OpenList::new_chunk() {
  if (free_ >= 0) {
    const std::int32_t c = free_;
    free_ = older_[static_cast<std::size_t>(c)];
    return c;
  }
  older_.push_back(-1);
  chunks_.resize(chunks_.size() + kChunk, Entry{0, 0, -1, 0});
  return static_cast<std::int32_t>(older_.size() - 1);
}

inline void OpenList::free_chunk(std::int32_t chunk) {
  older_[static_cast<std::size_t>(chunk)] = free_;
  free_ = chunk;
}

[[gnu::always_inline]] inline void OpenList::bucket_push(std::size_t bucket, const Entry& e) {
  if (later_buckets_.size() <= bucket) later_buckets_.resize(bucket + 1);
  Bucket& b = later_buckets_[bucket];
  if (b.newest < 0 || b.fill == kChunk) {
    const std::int32_t c = new_chunk();
    older_[static_cast<std::size_t>(c)] = b.newest;
    b = Bucket{c, 0};
  }
  const std::size_t at = static_cast<std::size_t>(b.newest) * kChunk + b.fill++;
  chunks_[at] = e;
  place_[static_cast<std::size_t>(e.node)] =
      Place{static_cast<std::int32_t>(bucket), static_cast<std::int32_t>(at)};
  ++later_;
  last_used_ = std::max(last_used_, bucket);
}

// The bucket's last entry (in its newest chunk) takes the removed one's place.
inline void OpenList::bucket_remove(const Place& at) {
  Bucket& b = later_buckets_[static_cast<std::size_t>(at.bucket)];
  const std::size_t last = static_cast<std::size_t>(b.newest) * kChunk + b.fill - 1;
  --later_;
  if (static_cast<std::size_t>(at.index) != last) {
    chunks_[static_cast<std::size_t>(at.index)] = chunks_[last];
    place_[static_cast<std::size_t>(chunks_[last].node)] = at;
  }
  if (--b.fill == 0) {
    const std::int32_t emptied = b.newest;
    b.newest = older_[static_cast<std::size_t>(emptied)];
    b.fill = b.newest < 0 ? 0 : kChunk;
    free_chunk(emptied);
  }
}

inline void OpenList::push(std::int32_t node, double f, double g, std::uint32_t tag) {
  if (place_.size() <= static_cast<std::size_t>(node))  // nodes come numbered 0, 1, 2, ...
    place_.resize(std::max(static_cast<std::size_t>(node) + 1, 2 * place_.size()));
  assert(place_[static_cast<std::size_t>(node)].index < 0);
  const std::size_t bucket = bucket_of(f);
  if (bucket > least_) {
    bucket_push(bucket, entry(node, f, g, tag));
  } else {
    heap_push(entry(node, f, g, tag));
  }
}

inline void OpenList::update(std::int32_t node, double f, double g, std::uint32_t tag) {
  const Place at = place_[static_cast<std::size_t>(node)];
  assert(at.index >= 0);
  const Entry e = entry(node, f, g, tag);
  const std::size_t bucket = bucket_of(f);
  if (at.bucket != kInHeap) {
    bucket_remove(at);
    if (bucket > least_) {
      bucket_push(bucket, e);
    } else {
      heap_push(e);
    }
    return;
  }
  fill_hole();
  const auto i = static_cast<std::size_t>(place_[static_cast<std::size_t>(node)].index);
  if (bucket > least_) {  // a larger key, beyond the heap's bucket
    heap_remove(i);
    bucket_push(bucket, e);
  } else if (i > 0 && before(e, heap_[(i - 1) / 4])) {
    sift_up(i, e);
  } else {
    sift_down(i, e);
  }
}

inline void OpenList::remove(std::int32_t node) {
  const Place at = place_[static_cast<std::size_t>(node)];
  assert(at.index >= 0);
  if (at.bucket != kInHeap) {
    bucket_remove(at);
  } else {
    fill_hole();  // may move the entry: its index is read after
    heap_remove(static_cast<std::size_t>(place_[static_cast<std::size_t>(node)].index));
  }
  place_[static_cast<std::size_t>(node)].index = -1;
}

inline std::int32_t OpenList::pop() {
  reach_least();
  fill_hole();
  assert(!heap_.empty());
  const std::int32_t top = heap_.front().node;
  place_[static_cast<std::size_t>(top)].index = -1;
  if (heap_.size() == 1) {
    heap_.pop_back();
  } else {
    hole_ = true;
  }
  return top;
}

}  // namespace mapfkc::planner
