// A pool of forked worker processes for work that cannot run in threads
// (ARPACK is not reentrant): tasks 0..n-1 are taken in turn from a shared
// counter by `workers` child processes, which leave their results in memory
// shared with the parent (SharedMemory). With one worker or one task the
// tasks run in the calling process instead, one after another.
//
// Results must not depend on which process ran a task: a task writes only
// its own slice of the shared block, and the caller reads them in task
// order after the pool is done.
#pragma once
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace foldkit {

// A zero-filled block of `bytes` bytes, 64-byte aligned: an anonymous shared
// mapping (MAP_SHARED, inherited by forked children) when `shared`, else an
// ordinary heap block. Throws Error "<what>: cannot map N bytes" when the
// mapping fails.
class SharedMemory {
 public:
  SharedMemory(std::size_t bytes, bool shared, const std::string& what);
  ~SharedMemory();
  SharedMemory(const SharedMemory&) = delete;
  SharedMemory& operator=(const SharedMemory&) = delete;
  char* data() const { return data_; }
  std::size_t size() const { return bytes_; }
  bool shared() const { return shared_; }

 private:
  char* data_ = nullptr;
  std::size_t bytes_ = 0;
  bool shared_ = false;
};

// Whether run_tasks forks for these counts (workers > 1 and tasks > 1);
// when it does, the tasks' output must be in a shared SharedMemory.
bool pool_forks(int workers, int tasks);

struct TaskResult {
  bool done = false;   // the task returned (or threw, in a child)
  bool threw = false;  // it threw an exception in a child process
};

// Runs task(k) for k in [0, tasks). In-process (!pool_forks): in order,
// calling progress(k + 1) after task k; exceptions propagate. Forked: in
// min(workers, tasks) children (stdio flushed first), the parent calling
// progress(number of tasks done) every 20 ms while they run; an exception
// in a child marks its task `threw` and the child goes on with the next.
// Throws Error "<what>: a worker process died (out of memory?)" when a
// child is killed or exits with a nonzero status, and "<what>: cannot start
// worker processes" when no child can be forked. Returns one TaskResult
// per task, in task order.
std::vector<TaskResult> run_tasks(int tasks, int workers, const std::function<void(int)>& task,
                                  const std::function<void(int)>& progress,
                                  const std::string& what);

}  // namespace foldkit
