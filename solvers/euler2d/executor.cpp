#include "euler2d/executor.hpp"

#include <thread>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace rebay::euler2d {

struct Executor::Arena {
  explicit Arena(int threads) : arena(threads) {}
  tbb::task_arena arena;
};

Executor::Executor(int threads) {
  threads_ = threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (threads_ > 1) arena_ = std::make_unique<Arena>(threads_);
}

Executor::~Executor() = default;

void Executor::for_chunks(Index n, const std::function<void(Index, Index)>& body) const {
  constexpr Index kGrain = 512;
  if (!arena_ || n <= kGrain) {
    if (n > 0) body(0, n);
    return;
  }
  arena_->arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<Index>(0, n, kGrain),
                      [&](const tbb::blocked_range<Index>& r) { body(r.begin(), r.end()); });
  });
}

void Executor::for_tasks(Index n, const std::function<void(Index)>& body) const {
  if (!arena_ || n <= 1) {
    for (Index k = 0; k < n; ++k) body(k);
    return;
  }
  arena_->arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<Index>(0, n, 1), [&](const tbb::blocked_range<Index>& r) {
      for (Index k = r.begin(); k < r.end(); ++k) body(k);
    });
  });
}

}  // namespace rebay::euler2d
