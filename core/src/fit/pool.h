// A small pool that runs the independent flights of one cost evaluation on all cores.
// Created once per fit; the calling thread works too. Single-threaded builds (wasm without
// pthreads) run everything on the caller.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace bamboo {

class FlightPool {
 public:
  /// `threads` workers in all, the caller included; 0 = one per core.
  explicit FlightPool(int threads);
  ~FlightPool();
  FlightPool(const FlightPool&) = delete;
  FlightPool& operator=(const FlightPool&) = delete;

  /// Calls job(i) for every i in [0, count), spread over the threads; returns when all are
  /// done and rethrows the first exception a job threw.
  void run(std::size_t count, const std::function<void(std::size_t)>& job);

 private:
  void work();       // worker loop
  void take_jobs();  // claims indices until none are left

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(std::size_t)>* job_ = nullptr;
  std::size_t count_ = 0;
  std::size_t next_ = 0;      // next index to claim
  std::size_t finished_ = 0;  // indices completed
  unsigned generation_ = 0;   // bumped for each run
  bool stop_ = false;
  std::exception_ptr error_;
};

}  // namespace bamboo
