#include "frontend/fault_guard.h"

#include <csignal>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>

namespace contextslam::frontend {
namespace {

// A read through a pointer the compiler cannot see is null.
int ReadThrough(volatile int* const* pointer) { return **pointer; }

TEST(FaultGuardTest, ASegmentationFaultInsideTheGuardIsReturned) {
  int* null = nullptr;
  volatile int* const* where = reinterpret_cast<volatile int* const*>(&null);
  int value = 0;
  EXPECT_EQ(RunGuardedAgainstFaults([&] { value = ReadThrough(where); }), SIGSEGV);
  // And again: the guard stays installed.
  EXPECT_EQ(RunGuardedAgainstFaults([&] { value = ReadThrough(where); }), SIGSEGV);
  EXPECT_EQ(value, 0);
}

TEST(FaultGuardTest, WorkThatRunsThroughOrThrowsIsUntouched) {
  int value = 0;
  EXPECT_EQ(RunGuardedAgainstFaults([&] { value = 7; }), 0);
  EXPECT_EQ(value, 7);
  EXPECT_THROW(RunGuardedAgainstFaults([] { throw std::runtime_error("bad"); }), std::runtime_error);
}

TEST(FaultGuardTest, EachThreadGuardsItsOwnWork) {
  int* null = nullptr;
  volatile int* const* where = reinterpret_cast<volatile int* const*>(&null);
  int faulted = -1, clean = -1;
  std::thread a([&] { faulted = RunGuardedAgainstFaults([&] { ReadThrough(where); }); });
  std::thread b([&] { clean = RunGuardedAgainstFaults([] {}); });
  a.join();
  b.join();
  EXPECT_EQ(faulted, SIGSEGV);
  EXPECT_EQ(clean, 0);
}

}  // namespace
}  // namespace contextslam::frontend
