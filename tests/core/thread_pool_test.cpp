// src/core/thread_pool.hpp: parallel_for visits each index exactly once, reports worker
// ids in range, and rethrows an exception from any index.
#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/thread_pool.hpp"

namespace softlight {
namespace {

class ThreadPoolTest : public ::testing::TestWithParam<int> {};

TEST_P(ThreadPoolTest, SizeIsTheThreadCount) {
  ThreadPool pool(GetParam());
  EXPECT_EQ(pool.size(), GetParam());
}

TEST_P(ThreadPoolTest, VisitsEveryIndexExactlyOnce) {
  ThreadPool pool(GetParam());
  for (int count : {0, 1, 2, 7, 64, 1000, 100000}) {
    SCOPED_TRACE(::testing::Message() << "count " << count);
    auto visits = std::make_unique<std::atomic<int>[]>(count > 0 ? count : 1);
    for (int i = 0; i < count; ++i) visits[i] = 0;
    std::atomic<int> bad_worker{0};
    pool.parallel_for(count, [&](int i, int worker) {
      visits[i].fetch_add(1, std::memory_order_relaxed);
      if (worker < 0 || worker >= pool.size()) bad_worker.fetch_add(1);
    });
    int wrong = 0;
    for (int i = 0; i < count; ++i) wrong += visits[i].load() != 1;
    EXPECT_EQ(wrong, 0) << "indices not visited exactly once";
    EXPECT_EQ(bad_worker.load(), 0) << "worker id outside [0, size())";
  }
}

TEST_P(ThreadPoolTest, ManyConsecutiveLoopsOnOnePool) {
  // Each loop must see only its own job: a worker that missed or repeated a
  // generation would double-count or drop indices.
  ThreadPool pool(GetParam());
  for (int round = 0; round < 300; ++round) {
    const int count = 1 + round % 37;
    std::vector<int> out(count, 0);
    pool.parallel_for(count, [&](int i, int) { out[i] += round + 1; });
    for (int i = 0; i < count; ++i) ASSERT_EQ(out[i], round + 1) << "round " << round;
  }
}

TEST_P(ThreadPoolTest, RethrowsAnExceptionFromOneIndex) {
  ThreadPool pool(GetParam());
  try {
    pool.parallel_for(1000, [](int i, int) {
      if (i == 37) throw std::runtime_error("index 37");
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "index 37");
  }
  // The pool still works afterwards, and the old error is not rethrown.
  std::atomic<int> sum{0};
  EXPECT_NO_THROW(pool.parallel_for(100, [&](int i, int) { sum += i; }));
  EXPECT_EQ(sum.load(), 99 * 100 / 2);
}

TEST_P(ThreadPoolTest, RethrowsWhenEveryIndexThrows) {
  ThreadPool pool(GetParam());
  EXPECT_THROW(pool.parallel_for(500, [](int, int) { throw std::logic_error("all"); }),
               std::logic_error);
}

TEST_P(ThreadPoolTest, SingleIndexExceptionIsRethrown) {
  ThreadPool pool(GetParam());
  EXPECT_THROW(pool.parallel_for(1, [](int, int) { throw std::runtime_error("only"); }),
               std::runtime_error);
}

TEST_P(ThreadPoolTest, ForRowsCoversEveryRowOnceInBands) {
  ThreadPool pool(GetParam());
  for (int height : {0, 1, 7, 8, 9, 64, 1081}) {
    for (ThreadPool* p : {&pool, static_cast<ThreadPool*>(nullptr)}) {
      SCOPED_TRACE(::testing::Message() << "height " << height << (p ? " pool" : " no pool"));
      std::vector<std::atomic<int>> visits(static_cast<std::size_t>(height) + 1);
      std::atomic<int> bad_band{0};
      for_rows(height, p, [&](int y0, int y1) {
        // Bands start on multiples of kRowsPerBand and are full except the last.
        if (y0 % kRowsPerBand != 0 || !(y1 > y0) || (y1 - y0 != kRowsPerBand && y1 != height)) ++bad_band;
        for (int y = y0; y < y1; ++y) ++visits[static_cast<std::size_t>(y)];
      });
      EXPECT_EQ(bad_band.load(), 0);
      for (int y = 0; y < height; ++y) ASSERT_EQ(visits[static_cast<std::size_t>(y)].load(), 1) << y;
      EXPECT_EQ(visits[static_cast<std::size_t>(height)].load(), 0);  // nothing past the end
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Threads, ThreadPoolTest, ::testing::Values(1, 2, 8),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return std::to_string(info.param) + "Threads";
                         });

TEST(ThreadPool, ZeroMeansOnePerHardwareThread) {
  ThreadPool pool(0);
  EXPECT_GE(pool.size(), 1);
  std::atomic<int> n{0};
  pool.parallel_for(50, [&](int, int) { ++n; });
  EXPECT_EQ(n.load(), 50);
}

}  // namespace
}  // namespace softlight
