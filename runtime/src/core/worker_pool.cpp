#include "pathrail/core/worker_pool.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace pathrail {

struct WorkerPool::State {
  std::mutex mutex;                   // guards the run's description and the counters below
  std::condition_variable work;       // a new run (generation) or stop
  std::condition_variable done;       // the last worker left the run
  std::mutex run_turn;                // one run at a time
  std::vector<std::thread> workers;
  std::uint64_t generation = 0;
  bool stop = false;
  std::size_t busy = 0;  // workers still in the current run
  // The current run.
  void (*task)(const void*, std::size_t, std::size_t) = nullptr;
  const void* context = nullptr;
  std::size_t count = 0, grain = 1;
  std::atomic<std::size_t> next{0};

  // Takes ranges until none is left.
  void drain() noexcept {
    for (;;) {
      const std::size_t begin = next.fetch_add(grain, std::memory_order_relaxed);
      if (begin >= count) return;
      task(context, begin, std::min(count, begin + grain));
    }
  }

  void work_loop() {
    std::uint64_t seen = 0;
    std::unique_lock<std::mutex> lock(mutex);
    for (;;) {
      work.wait(lock, [&] { return stop || generation != seen; });
      if (stop) return;
      seen = generation;
      lock.unlock();
      drain();
      lock.lock();
      if (--busy == 0) done.notify_one();
    }
  }
};

WorkerPool::WorkerPool(unsigned threads) : state_(std::make_unique<State>()) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  state_->workers.reserve(threads - 1);
  for (unsigned k = 1; k < threads; ++k) state_->workers.emplace_back([s = state_.get()] { s->work_loop(); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(state_->mutex);
    state_->stop = true;
  }
  state_->work.notify_all();
  for (std::thread& t : state_->workers) t.join();
}

unsigned WorkerPool::thread_count() const noexcept { return static_cast<unsigned>(state_->workers.size()) + 1; }

void WorkerPool::run(std::size_t count, std::size_t grain,
                     void (*task)(const void* context, std::size_t begin, std::size_t end), const void* context) {
  State& s = *state_;
  grain = std::max<std::size_t>(1, grain);
  std::lock_guard<std::mutex> turn(s.run_turn);
  if (count == 0) return;
  if (s.workers.empty() || count <= grain) {
    for (std::size_t begin = 0; begin < count; begin += grain) task(context, begin, std::min(count, begin + grain));
    return;
  }
  {
    std::lock_guard<std::mutex> lock(s.mutex);
    s.task = task;
    s.context = context;
    s.count = count;
    s.grain = grain;
    s.next.store(0, std::memory_order_relaxed);
    s.busy = s.workers.size();
    ++s.generation;
  }
  s.work.notify_all();
  s.drain();
  std::unique_lock<std::mutex> lock(s.mutex);
  s.done.wait(lock, [&] { return s.busy == 0; });
}

}  // namespace pathrail
