// run_tasks and SharedMemory: forked workers leave known results in shared
// memory; failing and throwing children are reported.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <stdexcept>
#include <string>

#include "core/error.hpp"
#include "spectral/process_pool.hpp"

using namespace foldkit;

namespace {
// Task k writes k^2 + 0.5 into slot k and the pid of its process into pids[k].
struct Slots {
  SharedMemory mem;
  explicit Slots(int n, bool shared) : mem(n * (sizeof(double) + sizeof(long)), shared, "test") {}
  double* values() const { return reinterpret_cast<double*>(mem.data()); }
  long* pids(int n) const { return reinterpret_cast<long*>(mem.data() + n * sizeof(double)); }
};
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(SharedMemory, ZeroFilledAndAligned) {
  for (bool shared : {false, true}) {
    SharedMemory m(1000, shared, "test");
    EXPECT_EQ(m.size(), 1000u);
    EXPECT_EQ(m.shared(), shared);
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(m.data()) % 64, 0u);
    for (std::size_t i = 0; i < 1000; ++i) ASSERT_EQ(m.data()[i], 0);
  }
}

TEST(ProcessPool, ForksOnlyForSeveralWorkersAndTasks) {
  EXPECT_FALSE(pool_forks(1, 10));
  EXPECT_FALSE(pool_forks(4, 1));
  EXPECT_TRUE(pool_forks(2, 2));
}

TEST(ProcessPool, ChildrenWriteKnownResults) {
  const int n = 9;
  Slots s(n, true);
  double* v = s.values();
  long* pid = s.pids(n);
  int last_progress = -1;
  const auto r = run_tasks(
      n, 3,
      [&](int k) {
        v[k] = k * k + 0.5;
        pid[k] = static_cast<long>(::getpid());
      },
      [&](int done) { last_progress = done; }, "test");
  ASSERT_EQ(r.size(), static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    EXPECT_TRUE(r[k].done);
    EXPECT_FALSE(r[k].threw);
    EXPECT_EQ(v[k], k * k + 0.5);
    EXPECT_NE(pid[k], static_cast<long>(::getpid()));  // ran in a child
  }
  EXPECT_LE(last_progress, n);
}

TEST(ProcessPool, InProcessRunsInOrderWithProgress) {
  const int n = 4;
  Slots s(n, false);
  std::vector<int> order, progress;
  const auto r = run_tasks(
      n, 1,
      [&](int k) {
        order.push_back(k);
        s.values()[k] = 2.0 * k;
      },
      [&](int done) { progress.push_back(done); }, "test");
  EXPECT_EQ(order, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(progress, (std::vector<int>{1, 2, 3, 4}));
  for (int k = 0; k < n; ++k) {
    EXPECT_TRUE(r[k].done);
    EXPECT_EQ(s.values()[k], 2.0 * k);
  }
  // Exceptions propagate in-process.
  EXPECT_THROW(run_tasks(
                   2, 1, [](int) { throw std::runtime_error("x"); }, nullptr, "test"),
               std::runtime_error);
}

TEST(ProcessPool, ThrowingTaskInAChildIsMarked) {
  const int n = 5;
  Slots s(n, true);
  const auto r = run_tasks(
      n, 2,
      [&](int k) {
        if (k == 2) throw std::runtime_error("task 2 fails");
        s.values()[k] = 1.0 + k;
      },
      nullptr, "test");
  for (int k = 0; k < n; ++k) {
    EXPECT_TRUE(r[k].done);
    EXPECT_EQ(r[k].threw, k == 2);
    if (k != 2) {
      EXPECT_EQ(s.values()[k], 1.0 + k);
    }
  }
}

TEST(ProcessPool, FailingChildIsReported) {
  EXPECT_EQ(error_of([] {
              run_tasks(
                  4, 2,
                  [](int k) {
                    if (k == 1) ::_exit(3);
                  },
                  nullptr, "test pool");
            }),
            "test pool: a worker process died (out of memory?)");
  EXPECT_EQ(error_of([] {
              run_tasks(
                  3, 2,
                  [](int k) {
                    if (k == 0) ::kill(::getpid(), SIGKILL);
                  },
                  nullptr, "test pool");
            }),
            "test pool: a worker process died (out of memory?)");
}
