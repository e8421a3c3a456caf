// WorkerPool: a small reusable pool of threads for frame jobs (rail_jobs.hpp). Its threads start
// once, when the pool is made, and wait between runs: an engine's frame starts no thread. A run
// splits [0, count) into ranges of `grain` items that the workers and the calling thread take in
// turn, so the work done per item does not depend on the number of threads (results written per
// item are the same bit for bit for any thread count).
#pragma once

#include <cstddef>
#include <memory>

namespace pathrail {

class WorkerPool {
 public:
  /// `threads` in all, the calling thread included (0: as many as the hardware has); threads - 1
  /// workers start here and wait for runs.
  explicit WorkerPool(unsigned threads = 0);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// Threads a run uses, the calling thread included.
  unsigned thread_count() const noexcept;

  /// Calls task(context, begin, end) for consecutive ranges of at most `grain` (>= 1) items that
  /// cover [0, count), on the workers and the calling thread, and returns when every range is done.
  /// Runs from several threads at once take turns; a task must not start a run on its own pool
  /// (it would wait for itself). No allocation.
  void run(std::size_t count, std::size_t grain, void (*task)(const void* context, std::size_t begin, std::size_t end),
           const void* context);

  /// The same for any callable f(begin, end), which must outlive the call.
  template <typename F>
  void for_ranges(std::size_t count, std::size_t grain, const F& f) {
    run(count, grain, [](const void* c, std::size_t b, std::size_t e) { (*static_cast<const F*>(c))(b, e); }, &f);
  }

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace pathrail
