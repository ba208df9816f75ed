#pragma once

#include <cstddef>
#include <cstdio>
#include <string>

namespace contextslam::apps {

// A one-line progress bar on stderr, drawn only when stderr is a terminal (so logs and pipes
// stay clean). Redraws at most once per percent.
class ProgressBar {
 public:
  explicit ProgressBar(std::string label);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void Update(std::size_t done, std::size_t total);

 private:
  std::string label_;
  bool enabled_;
  int last_percent_ = -1;
};

}  // namespace contextslam::apps
