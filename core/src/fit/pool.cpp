// The flight pool of fit/pool.h: one mutex-guarded counter hands out flight indices, so a
// slow flight never holds up the others' thread (the two cores here differ in speed too).
#include "fit/pool.h"

namespace bamboo {

FlightPool::FlightPool(int threads) {
#if defined(__EMSCRIPTEN__) && !defined(__EMSCRIPTEN_PTHREADS__)
  threads = 1;
#else
  if (threads <= 0) threads = static_cast<int>(std::thread::hardware_concurrency());
#endif
  for (int i = 1; i < threads; ++i) workers_.emplace_back([this] { work(); });
}

FlightPool::~FlightPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& worker : workers_) worker.join();
}

void FlightPool::run(std::size_t count, const std::function<void(std::size_t)>& job) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = &job;
    count_ = count;
    next_ = 0;
    finished_ = 0;
    error_ = nullptr;
    ++generation_;
  }
  wake_.notify_all();
  take_jobs();
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [this] { return finished_ == count_; });
  job_ = nullptr;
  if (error_) std::rethrow_exception(error_);
}

void FlightPool::take_jobs() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (job_ && next_ < count_) {
    const std::size_t index = next_++;
    const auto* job = job_;
    lock.unlock();
    std::exception_ptr error;
    try {
      (*job)(index);
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    if (error && !error_) error_ = error;
    if (++finished_ == count_) done_.notify_all();
  }
}

void FlightPool::work() {
  unsigned seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
    }
    take_jobs();
  }
}

}  // namespace bamboo
