// An array of zero-initialised trivial values, indexed directly, whose
// memory the OS supplies page by page when a value is first written (an
// anonymous mapping, reserved but not committed): a search can keep a
// value for every state of a large space, found by index alone, while its
// memory follows the states it touches. Pages only read stay the shared
// zero page.
//
// The mapping reserves the whole size as address space, which an
// address-space limit (ulimit -v) counts although no memory backs it.
// Where the limit refuses it, the values live in pages of kPageSize made
// on first write instead: slower to find (a page to look up), but within
// the limit as long as what is written is.
#pragma once

#include <sys/mman.h>

#include <cstddef>
#include <memory>
#include <type_traits>
#include <vector>

namespace mapfkc::planner {

template <class T>
class ZeroedArray {
  // All zero bytes must be what "not written" means for T; nothing is
  // destroyed.
  static_assert(std::is_trivially_destructible_v<T>);

 public:
  enum class Backing { mapping, pages };
  static constexpr std::size_t kPageSize = 4096;  // values, in the fallback

  ZeroedArray() = default;
  ZeroedArray(const ZeroedArray&) = delete;
  ZeroedArray& operator=(const ZeroedArray&) = delete;
  ~ZeroedArray() { release(); }

  std::size_t size() const { return size_; }
  Backing backing() const {
    return mapped_ != nullptr || size_ == 0 ? Backing::mapping : Backing::pages;
  }

  /// The value at i, to read or write (in the fallback, its page is made).
  T& operator[](std::size_t i) { return mapped_ != nullptr ? mapped_[i] : paged(i); }
  /// The value at i, or nullptr where its page was never made (in the
  /// fallback only): for looking without making pages.
  const T* find(std::size_t i) const {
    if (mapped_ != nullptr) return mapped_ + i;
    const std::unique_ptr<T[]>& page = pages_[i / kPageSize];
    return page ? &page[i % kPageSize] : nullptr;
  }

  /// Every value zero again and at least `size` of them: the old memory
  /// goes back to the OS. `prefer` pages only to test the fallback.
  void reset(std::size_t size, Backing prefer = Backing::mapping) {
    release();
    if (size == 0) return;
    if (prefer == Backing::mapping) {
      // NORESERVE: address space only; what is written is what counts.
      void* p = mmap(nullptr, size * sizeof(T), PROT_READ | PROT_WRITE,
                     MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
      if (p != MAP_FAILED) mapped_ = static_cast<T*>(p);
    }
    if (mapped_ == nullptr)
      pages_ = std::vector<std::unique_ptr<T[]>>((size + kPageSize - 1) / kPageSize);
    size_ = size;
  }

 private:
  T& paged(std::size_t i) {
    std::unique_ptr<T[]>& page = pages_[i / kPageSize];
    if (!page) page = std::make_unique<T[]>(kPageSize);  // value-initialised: zero
    return page[i % kPageSize];
  }

  void release() {
    if (mapped_ != nullptr) munmap(mapped_, size_ * sizeof(T));
    mapped_ = nullptr;
    std::vector<std::unique_ptr<T[]>>().swap(pages_);
    size_ = 0;
  }

  T* mapped_ = nullptr;
  std::vector<std::unique_ptr<T[]>> pages_;  // the fallback
  std::size_t size_ = 0;
};

}  // namespace mapfkc::planner
