// Work spread over threads: each takes the next index as it finishes one (the candidates of a
// diagnosis, the columns of a Jacobian, the cases of a suite), the calling thread among them.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace cvs {

// Runs work(i) for every i < count on up to `threads` threads; work must be safe to run
// concurrently for distinct i. Returns when every index is done.
template <class Work>
void parallel_for(std::size_t count, int threads, const Work& work) {
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    for (std::size_t i = next++; i < count; i = next++) work(i);
  };
  std::vector<std::thread> pool;
  const std::size_t helpers = std::min<std::size_t>(static_cast<std::size_t>(std::max(1, threads)), std::max<std::size_t>(count, 1)) - 1;
  for (std::size_t t = 0; t < helpers; ++t) pool.emplace_back(worker);
  worker();
  for (auto& thread : pool) thread.join();
}

} // namespace cvs
