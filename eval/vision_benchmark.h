#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "eval/sign_images.h"
#include "eval/tag_images.h"
#include "frontend/input_error.h"
#include "frontend/perception/tag_detector.h"
#include "frontend/perception/text_reader.h"
#include "frontend/perception/word_dictionary.h"

namespace contextslam::eval {

// OCR over generated sign images (the targets: word recall >= 0.95, precision >= 0.98
// after the dictionary filter).
struct OcrBenchmarkOptions {
  std::uint64_t first_seed = 1000000;  // seeds first_seed .. first_seed + images - 1
  int images = 200;
  SignImageOptions signs;  // entries default to the dictionary's
  frontend::perception::TextReaderOptions reader;
};

struct OcrBenchmarkResult {
  int images = 0;
  int truths = 0;               // entries drawn
  int detections = 0;           // detections after the dictionary filter
  int true_positives = 0;       // detections of a drawn entry's text over its box
  double median_seconds = 0.0;  // per image, reading and filtering
  double recall() const { return truths > 0 ? static_cast<double>(true_positives) / truths : 0.0; }
  double precision() const { return detections > 0 ? static_cast<double>(true_positives) / detections : 0.0; }
  // One line per missed entry and per false detection: seed, text, box (for inspecting failures).
  std::vector<std::string> failures;
};

// Renders options.images signs, identifies context in each with 'dictionary', and scores it: a
// detection is right when its text is a drawn entry's and its box centre lies in that entry's
// box; each entry counts once.
frontend::Result<OcrBenchmarkResult> RunOcrBenchmark(const OcrBenchmarkOptions& options,
                                                     const frontend::perception::WordDictionary& dictionary);

// AprilTag detection over generated tag images (targets: every tag found up to 40° tilt at
// >= 30 px side, median corner error < 1 px).
struct TagBenchmarkOptions {
  std::uint64_t first_seed = 2000000;
  int images = 200;
  TagImageOptions tags;
  frontend::perception::TagDetectorOptions detector;
};

struct TagBenchmarkResult {
  int images = 0;
  int found = 0;                                                   // images whose tag was detected with the right id
  int wrong_ids = 0;                                               // detections of an id that is not in the image
  double median_corner_error_px = 0.0, max_corner_error_px = 0.0;  // over the corners of found tags
  double median_translation_error_m = 0.0;
  double median_translation_error_fraction = 0.0;  // of the distance
  double median_rotation_error_deg = 0.0;
  double median_seconds = 0.0;
  std::vector<std::string> failures;
};

TagBenchmarkResult RunTagBenchmark(const TagBenchmarkOptions& options);

}  // namespace contextslam::eval
