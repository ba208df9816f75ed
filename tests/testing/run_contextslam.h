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

// Runs a shell command line, its stderr with its stdout.
inline RunResult RunCommand(const std::string& command_line) {
  RunResult result;
  const std::string command = command_line + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) result.output.append(buffer, n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

// Runs the contextslam program built with the tests (CONTEXTSLAM_BINARY) with 'arguments', as a
// user would from a shell.
inline RunResult RunContextslam(const std::string& arguments) {
  return RunCommand(std::string(CONTEXTSLAM_BINARY) + " " + arguments);
}

}  // namespace contextslam::testing
