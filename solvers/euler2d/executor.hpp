// Executor: the loops over edges and vertices, serial or on TBB threads.
//
// Determinism rule of solvers/euler2d: a parallel loop body writes only the slots of its own index
// range, and every sum is formed per output slot in a fixed order (edge fluxes are stored per edge
// and gathered per vertex in CSR order). No floating-point atomics, no reductions whose order depends
// on the scheduling, so any thread count gives bit-identical results.
#pragma once

#include <functional>
#include <memory>

#include "core/types.hpp"

namespace rebay::euler2d {

class Executor {
 public:
  explicit Executor(int threads);  // 0: all cores, 1: serial
  ~Executor();
  Executor(const Executor&) = delete;
  Executor& operator=(const Executor&) = delete;

  int threads() const { return threads_; }
  // Runs body(begin, end) over disjoint chunks covering [0, n), possibly concurrently.
  void for_chunks(Index n, const std::function<void(Index, Index)>& body) const;
  // Runs body(k) for k in [0, n), each k one task, possibly concurrently (for a few large tasks).
  void for_tasks(Index n, const std::function<void(Index)>& body) const;

 private:
  struct Arena;
  int threads_ = 1;
  std::unique_ptr<Arena> arena_;
};

}  // namespace rebay::euler2d
