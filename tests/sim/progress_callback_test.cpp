// sim/engine/progress_callback.h: a run of several parts counts every step once towards one
// total, whatever order its threads report in.

#include "sim/engine/progress_callback.h"

#include <gtest/gtest.h>

#include <utility>
#include <vector>

namespace etasim {
namespace {

TEST(ProgressCounter, PartsAddUpToTheTotalAndLateReportsCountOnce) {
  std::vector<std::pair<size_t, size_t>> seen;
  ProgressCounter counter([&](size_t done, size_t total) { seen.push_back({done, total}); }, 5);
  const ProgressCallback a = counter.Part(), b = counter.Part();
  a(1, 3);
  a(3, 3);  // two steps at once
  a(2, 3);  // a thread that finished earlier reports late: nothing new
  b(1, 2);
  counter.Advance();
  ASSERT_EQ(seen.size(), 4u);
  EXPECT_EQ(seen[0], std::make_pair(size_t(1), size_t(5)));
  EXPECT_EQ(seen[1], std::make_pair(size_t(3), size_t(5)));
  EXPECT_EQ(seen[2], std::make_pair(size_t(4), size_t(5)));
  EXPECT_EQ(seen[3], std::make_pair(size_t(5), size_t(5)));
  counter.Advance();  // never beyond the total
  EXPECT_EQ(seen.back(), std::make_pair(size_t(5), size_t(5)));
}

TEST(ProgressCounter, NoListenerIsFine) {
  ProgressCounter counter({}, 2);
  counter.Part()(1, 1);
  counter.Advance();
  SUCCEED();
}

}  // namespace
}  // namespace etasim
