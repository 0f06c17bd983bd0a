// ra::RunOnEveryCore, which runs the parts of a surface and the organs of a scene: every piece
// of work once, on one core in the order given, and a piece's exception rethrown only after
// every other piece has run.
#include "vtkRAParallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{
std::vector<std::size_t> Order(std::size_t n)
{
  std::vector<std::size_t> order(n);
  std::iota(order.rbegin(), order.rend(), std::size_t(0)); // n-1 first, as the largest
  return order;
}
}

TEST(RunOnEveryCore, RunsEveryPieceOnce)
{
  for (int threads : { 1, 2, 4 })
  {
    std::vector<std::atomic<int>> runs(37);
    ra::RunOnEveryCore(Order(runs.size()), threads, [&](std::size_t i) { ++runs[i]; });
    for (std::size_t i = 0; i < runs.size(); ++i)
    {
      EXPECT_EQ(runs[i].load(), 1) << "piece " << i << " on " << threads << " threads";
    }
  }
}

TEST(RunOnEveryCore, OneCoreTakesTheOrderGiven)
{
  std::vector<std::size_t> seen;
  const std::vector<std::size_t> order = Order(9);
  ra::RunOnEveryCore(order, 1, [&](std::size_t i) { seen.push_back(i); });
  EXPECT_EQ(seen, order);
}

TEST(RunOnEveryCore, AnExceptionWaitsForTheOthers)
{
  for (int threads : { 1, 2 })
  {
    std::vector<std::atomic<int>> runs(12);
    try
    {
      ra::RunOnEveryCore(Order(runs.size()),
        threads,
        [&](std::size_t i)
        {
          ++runs[i];
          if (i == 7 || i == 3)
          {
            throw std::runtime_error("piece " + std::to_string(i));
          }
        });
      ADD_FAILURE() << "no exception on " << threads << " threads";
    }
    catch (const std::runtime_error& e)
    {
      // One core meets piece 7 first (the order runs from 11 down); two may meet either first.
      const std::string what = e.what();
      EXPECT_TRUE(what == "piece 7" || (threads > 1 && what == "piece 3")) << what;
    }
    for (std::size_t i = 0; i < runs.size(); ++i)
    {
      EXPECT_EQ(runs[i].load(), 1) << "piece " << i << " on " << threads << " threads";
    }
  }
}
