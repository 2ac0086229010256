// parallel_for: every item once, the outcome of a serial loop, the first failure rethrown.
#include "standoff/parallel.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

namespace standoff {
namespace {

TEST(ParallelFor, EveryItemOnceIntoItsOwnSlotForAnyThreadCount) {
  for (int threads : {0, 1, 2, 3, 8}) {
    std::vector<int> calls(1000, 0);
    std::vector<double> out(1000, 0.0);
    parallel_for(out.size(), threads, [&](std::size_t i) {
      ++calls[i];
      out[i] = 0.5 * static_cast<double>(i);
    });
    for (std::size_t i = 0; i < out.size(); ++i) {
      ASSERT_EQ(calls[i], 1) << "item " << i << ", threads " << threads;
      ASSERT_EQ(out[i], 0.5 * static_cast<double>(i));
    }
  }
}

TEST(ParallelFor, NoItemsAndMoreThreadsThanItems) {
  int calls = 0;
  parallel_for(0, 4, [&](std::size_t) { ++calls; });
  EXPECT_EQ(calls, 0);
  std::atomic<int> counted{0};
  parallel_for(2, 16, [&](std::size_t) { ++counted; });
  EXPECT_EQ(counted, 2);
}

TEST(ParallelFor, TheLowestFailingItemIsRethrownAfterTheOthersStop) {
  for (int threads : {1, 2, 4}) {
    try {
      parallel_for(100, threads, [](std::size_t i) {
        if (i == 7 || i == 90) throw std::runtime_error("item " + std::to_string(i));
      });
      FAIL() << "no exception, threads " << threads;
    } catch (const std::runtime_error& error) {
      // Items are handed out in order, so item 7 always runs (and fails); item 90 may also have
      // run on another thread meanwhile, but the lowest failing item is the one reported.
      EXPECT_STREQ(error.what(), "item 7") << "threads " << threads;
    }
  }
}

TEST(ParallelFor, ThreadCountZeroMeansTheHardwares) {
  EXPECT_GE(resolve_thread_count(0), 1);
  EXPECT_EQ(resolve_thread_count(3), 3);
}

}  // namespace
}  // namespace standoff
