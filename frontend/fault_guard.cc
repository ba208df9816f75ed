#include "frontend/fault_guard.h"

#include <csetjmp>
#include <csignal>
#include <mutex>

// gcc says AddressSanitizer is on by __SANITIZE_ADDRESS__, clang 14 by __has_feature.
#if defined(__SANITIZE_ADDRESS__)
#define CONTEXTSLAM_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CONTEXTSLAM_ADDRESS_SANITIZER 1
#endif
#endif
#if defined(CONTEXTSLAM_ADDRESS_SANITIZER)
#include <sanitizer/lsan_interface.h>
#endif

namespace contextslam::frontend {
namespace {

// The guard of the running thread, if any.
thread_local sigjmp_buf* armed = nullptr;

struct sigaction previous_segv, previous_bus;

void OnFault(int signal, siginfo_t* info, void* context) {
  if (armed != nullptr) {
    sigjmp_buf* target = armed;
    armed = nullptr;
    siglongjmp(*target, signal);
  }
  // Not ours: hand it to whoever handled it before (by default, a crash).
  const struct sigaction& previous = signal == SIGBUS ? previous_bus : previous_segv;
  if (previous.sa_flags & SA_SIGINFO) {
    previous.sa_sigaction(signal, info, context);
  } else if (previous.sa_handler != SIG_IGN && previous.sa_handler != SIG_DFL) {
    previous.sa_handler(signal);
  } else {
    sigaction(signal, &previous, nullptr);  // the fault recurs on return, now handled as before
  }
}

void InstallHandlers() {
  struct sigaction action = {};
  action.sa_sigaction = &OnFault;
  action.sa_flags = SA_SIGINFO | SA_NODEFER;
  sigemptyset(&action.sa_mask);
  sigaction(SIGSEGV, &action, &previous_segv);
  sigaction(SIGBUS, &action, &previous_bus);
}

// What the guarded work allocates is not leak-checked under LeakSanitizer: after a fault it is
// abandoned by design. A per-thread count, as LeakSanitizer keeps it.
void StopLeakChecks() {
#if defined(CONTEXTSLAM_ADDRESS_SANITIZER)
  __lsan_disable();
#endif
}
void ResumeLeakChecks() {
#if defined(CONTEXTSLAM_ADDRESS_SANITIZER)
  __lsan_enable();
#endif
}

}  // namespace

int RunGuardedAgainstFaults(void (*work)(void*), void* context) {
  static std::once_flag installed;
  std::call_once(installed, InstallHandlers);
  sigjmp_buf target;
  sigjmp_buf* const outer = armed;
  const int signal = sigsetjmp(target, 1);
  if (signal != 0) {
    armed = outer;
    ResumeLeakChecks();
    return signal;
  }
  StopLeakChecks();
  armed = &target;
  try {
    work(context);
  } catch (...) {
    armed = outer;
    ResumeLeakChecks();
    throw;
  }
  armed = outer;
  ResumeLeakChecks();
  return 0;
}

}  // namespace contextslam::frontend
