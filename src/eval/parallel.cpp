#include "eval/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <thread>
#include <vector>

namespace turf {
namespace eval {

int available_cores() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

void run_parallel(int count, int jobs, const std::function<void(int)>& run, const std::function<void(int)>& done) {
  std::atomic<int> next{0};
  std::mutex reporting;
  int finished = 0;
  const auto worker = [&] {
    for (int i; (i = next++) < count;) {
      run(i);
      const std::lock_guard<std::mutex> lock(reporting);
      ++finished;
      if (done) done(finished);
    }
  };
  const int threads = std::min(jobs, count);
  if (threads <= 1) return worker();
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
}

}  // namespace eval
}  // namespace turf
