#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace contextslam::testing {

// What a run of the contextslam program gave: its exit code and everything it printed.
struct RunResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

// Runs the contextslam program built with the tests (CONTEXTSLAM_BINARY) with 'arguments', as a
// user would from a shell.
inline RunResult RunContextslam(const std::string& arguments) {
  RunResult result;
  const std::string command = std::string(CONTEXTSLAM_BINARY) + " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) result.output.append(buffer, n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

}  // namespace contextslam::testing
