// Latest<T>: hands the newest value from one writer thread to one reader without locks.
//
// A triple buffer: the writer fills its own slot and swaps it with the shared middle slot in
// one atomic exchange; the reader, when the middle slot holds something new, swaps it with its
// own. Neither side ever waits for the other or sees a half-written value, and values the
// reader was too slow to take are overwritten (it always gets the newest).
#pragma once

#include <array>
#include <atomic>
#include <cstdint>

namespace tactus::hw {

template <class T>
class Latest {
 public:
  // Writer thread: publish a value.
  void publish(const T& v) {
    slots_[back_] = v;
    back_ = middle_.exchange(back_ | kFresh, std::memory_order_acq_rel) & kIndex;
  }
  // Reader thread: true and `out` = the newest value if one was published since the last take.
  bool take(T& out) {
    if (!(middle_.load(std::memory_order_acquire) & kFresh)) return false;
    front_ = middle_.exchange(front_, std::memory_order_acq_rel) & kIndex;
    out = slots_[front_];
    return true;
  }

 private:
  static constexpr uint32_t kFresh = 4, kIndex = 3;
  std::array<T, 3> slots_{};
  uint32_t back_ = 0, front_ = 1;
  std::atomic<uint32_t> middle_{2};
};

}  // namespace tactus::hw
