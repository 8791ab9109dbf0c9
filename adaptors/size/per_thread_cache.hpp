// PerThreadCache<T>: one T per (thread, owner) for const objects whose helpers are not thread-safe
// (a muParser parser, an OpenVDB value accessor).
//
//   const std::uint64_t id_ = new_cache_owner_id();               // once per owning object
//   T& t = PerThreadCache<T>::get(id_, [&] { return std::make_unique<T>(...); });
//
// Each thread keeps a few slots per T, keyed by a process-unique owner id (never an address, so a
// new owner allocated where a dead one was cannot see the dead one's T). A slot whose owner died is
// reused when its thread needs a slot; it is destroyed at thread exit at the latest. T's destructor
// must therefore not use its owner (true for muParser and for unregistered OpenVDB accessors).
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>

namespace rebay {

inline std::uint64_t new_cache_owner_id() {
  static std::atomic<std::uint64_t> next{1};
  return next.fetch_add(1, std::memory_order_relaxed);
}

template <class T>
class PerThreadCache {
 public:
  static constexpr int kSlots = 4;

  template <class Make>
  static T& get(std::uint64_t owner, Make&& make) {
    Slots& s = slots();
    for (int i = 0; i < kSlots; ++i)
      if (s.owner[i] == owner) return *s.value[i];
    const int i = s.next;
    s.next = (s.next + 1) % kSlots;
    s.value[i] = make();
    s.owner[i] = owner;
    return *s.value[i];
  }

 private:
  struct Slots {
    std::uint64_t owner[kSlots] = {};
    std::unique_ptr<T> value[kSlots];
    int next = 0;
  };
  static Slots& slots() {
    thread_local Slots s;
    return s;
  }
};

}  // namespace rebay
