#include "core/thread_pool.h"

#include <mutex>

#include <tbb/parallel_for.h>

namespace radlab {

void start_thread_pool() {
  static std::once_flag started;
  // Two items of no work: enough for the scheduler to start and ask for a worker.
  std::call_once(started, [] { tbb::parallel_for(0, 2, [](int) {}); });
}

}  // namespace radlab
