#pragma once

#include <utility>

namespace contextslam::frontend {

// Runs 'work' and turns a SIGSEGV or SIGBUS raised by it into a return value, for a library that
// reads a file without bounds checks: the rosbag library trusts the offsets in a bag's index and
// chunk headers, and a corrupt bag makes it read outside its buffers. Returns 0 when 'work' ran
// through (or threw: exceptions pass through), else the signal. The faulting code is abandoned
// where it stood: objects it was using must not be used or destroyed afterwards. A fault outside
// any guard crashes as usual. Thread-safe: each thread guards its own work.
int RunGuardedAgainstFaults(void (*work)(void*), void* context);

template <typename Work>
int RunGuardedAgainstFaults(Work&& work) {
  return RunGuardedAgainstFaults([](void* context) { (*static_cast<Work*>(context))(); }, static_cast<void*>(&work));
}

}  // namespace contextslam::frontend
