#include "spectral/process_pool.hpp"

#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <new>

#include "core/error.hpp"

namespace foldkit {

SharedMemory::SharedMemory(std::size_t bytes, bool shared, const std::string& what)
    : bytes_(bytes), shared_(shared) {
  const std::size_t size = std::max<std::size_t>(64, (bytes + 63) / 64 * 64);
  if (shared) {
    void* m = ::mmap(nullptr, size, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if (m == MAP_FAILED) throw Error(what + ": cannot map " + std::to_string(bytes) + " bytes");
    data_ = static_cast<char*>(m);  // zero-filled, page aligned
  } else {
    data_ = static_cast<char*>(std::aligned_alloc(64, size));
    if (!data_) throw std::bad_alloc();
    std::memset(data_, 0, size);
  }
}

SharedMemory::~SharedMemory() {
  if (shared_)
    ::munmap(data_, std::max<std::size_t>(64, (bytes_ + 63) / 64 * 64));
  else
    std::free(data_);
}

bool pool_forks(int workers, int tasks) {
  return workers > 1 && tasks > 1;
}

namespace {
// The pool's own shared state: the task dispenser and per-task flags.
struct TaskFlags {
  std::atomic<int> done{0}, threw{0};
};
}  // namespace

std::vector<TaskResult> run_tasks(int tasks, int workers, const std::function<void(int)>& task,
                                  const std::function<void(int)>& progress,
                                  const std::string& what) {
  std::vector<TaskResult> out(static_cast<std::size_t>(std::max(tasks, 0)));
  if (tasks <= 0) return out;
  if (!pool_forks(workers, tasks)) {
    for (int k = 0; k < tasks; ++k) {
      task(k);
      out[k].done = true;
      if (progress) progress(k + 1);
    }
    return out;
  }
  SharedMemory mem(64 + sizeof(TaskFlags) * static_cast<std::size_t>(tasks), true, what);
  auto* next = new (mem.data()) std::atomic<int>(0);
  auto* flags = reinterpret_cast<TaskFlags*>(mem.data() + 64);
  for (int k = 0; k < tasks; ++k) new (&flags[k]) TaskFlags();
  auto work = [&]() {
    for (;;) {
      const int k = next->fetch_add(1);
      if (k >= tasks) break;
      try {
        task(k);
      } catch (...) {
        flags[k].threw.store(1);
      }
      flags[k].done.store(1);
    }
  };
  std::vector<pid_t> pids;
  const int nw = std::min(workers, tasks);
  std::cout.flush();
  std::fflush(nullptr);
  for (int w = 0; w < nw; ++w) {
    const pid_t pid = ::fork();
    if (pid < 0) break;
    if (pid == 0) {
      work();
      ::_exit(0);
    }
    pids.push_back(pid);
  }
  if (pids.empty()) throw Error(what + ": cannot start worker processes");
  bool crashed = false;
  std::size_t alive = pids.size();
  while (alive > 0) {
    for (auto& pid : pids) {
      if (pid <= 0) continue;
      int wst = 0;
      const pid_t r = ::waitpid(pid, &wst, WNOHANG);
      if (r == pid) {
        if (!WIFEXITED(wst) || WEXITSTATUS(wst) != 0) crashed = true;
        pid = 0;
        --alive;
      }
    }
    if (alive == 0) break;
    int done = 0;
    for (int k = 0; k < tasks; ++k) done += flags[k].done.load();
    if (progress) progress(done);
    ::usleep(20000);
  }
  if (crashed) throw Error(what + ": a worker process died (out of memory?)");
  for (int k = 0; k < tasks; ++k) {
    out[k].done = flags[k].done.load() != 0;
    out[k].threw = flags[k].threw.load() != 0;
  }
  return out;
}

}  // namespace foldkit
