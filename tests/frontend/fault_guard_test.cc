#include "frontend/fault_guard.h"

#include <csignal>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>

namespace contextslam::frontend {
namespace {

// A segmentation fault as the running thread gets it from a bad read, without the undefined
// behaviour of one (which UndefinedBehaviorSanitizer would stop first).
int Fault() {
  raise(SIGSEGV);
  return 1;
}

TEST(FaultGuardTest, ASegmentationFaultInsideTheGuardIsReturned) {
  int value = 0;
  EXPECT_EQ(RunGuardedAgainstFaults([&] { value = Fault(); }), SIGSEGV);
  // And again: the guard stays installed.
  EXPECT_EQ(RunGuardedAgainstFaults([&] { value = Fault(); }), SIGSEGV);
  EXPECT_EQ(value, 0);
}

TEST(FaultGuardTest, WorkThatRunsThroughOrThrowsIsUntouched) {
  int value = 0;
  EXPECT_EQ(RunGuardedAgainstFaults([&] { value = 7; }), 0);
  EXPECT_EQ(value, 7);
  EXPECT_THROW(RunGuardedAgainstFaults([] { throw std::runtime_error("bad"); }), std::runtime_error);
}

TEST(FaultGuardTest, EachThreadGuardsItsOwnWork) {
  int faulted = -1, clean = -1;
  std::thread a([&] { faulted = RunGuardedAgainstFaults([] { Fault(); }); });
  std::thread b([&] { clean = RunGuardedAgainstFaults([] {}); });
  a.join();
  b.join();
  EXPECT_EQ(faulted, SIGSEGV);
  EXPECT_EQ(clean, 0);
}

}  // namespace
}  // namespace contextslam::frontend
