// An array of zero-initialised trivial values, indexed directly, whose
// memory the OS supplies page by page when a value is first written (an
// anonymous mapping, reserved but not committed): a search can keep a
// value for every state of a large space, found by index alone, while its
// memory follows the states it touches. Pages only read stay the shared
// zero page. The whole size is reserved as address space, which an
// address-space limit (ulimit -v) counts: past it, reset() throws
// std::bad_alloc.
#pragma once

#include <sys/mman.h>

#include <cstddef>
#include <new>
#include <type_traits>

namespace mapfkc::planner {

template <class T>
class ZeroedArray {
  // All zero bytes must be what "not written" means for T; nothing is
  // constructed or destroyed.
  static_assert(std::is_trivially_destructible_v<T>);

 public:
  ZeroedArray() = default;
  ZeroedArray(const ZeroedArray&) = delete;
  ZeroedArray& operator=(const ZeroedArray&) = delete;
  ~ZeroedArray() { unmap(); }

  std::size_t size() const { return size_; }
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }

  /// Every value zero again and at least `size` of them: the old pages go
  /// back to the OS.
  void reset(std::size_t size) {
    unmap();
    if (size == 0) return;
    // NORESERVE: address space only; what is written is what counts.
    void* p = mmap(nullptr, size * sizeof(T), PROT_READ | PROT_WRITE,
                   MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    data_ = static_cast<T*>(p);
    size_ = size;
  }

 private:
  void unmap() {
    if (data_ != nullptr) munmap(data_, size_ * sizeof(T));
    data_ = nullptr;
    size_ = 0;
  }

  T* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace mapfkc::planner
