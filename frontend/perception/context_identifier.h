#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "frontend/context_observation.h"
#include "frontend/perception/camera_model.h"
#include "frontend/perception/text_reader.h"
#include "frontend/perception/word_dictionary.h"

namespace contextslam::frontend::perception {

// A piece of context found in one image (Section 3.2): the dictionary entry it stands for, what
// the OCR engine read, and where it is.
struct ContextDetection {
  std::string text;         // the dictionary's spelling (the reading itself without a dictionary)
  std::string raw;          // as read
  double confidence = 0.0;  // 0..1, the engine's
  cv::Rect box;             // pixels of the colour image
  // The box centre back-projected with the median depth inside the box, in the robot frame;
  // empty without depth or when the box holds no valid depth.
  std::optional<Eigen::Vector3d> position_m;
};

struct ContextIdentifierOptions {
  // Readings the engine is less sure of are dropped. Clutter read as text mostly scores below
  // 0.5 and printed words above 0.9, but the language model gives rare spellings ("PIZZA") far
  // less, so a reading that is exactly an entry needs less than one the dictionary corrects
  // (tuned on generated signs, docs/perception.md).
  double min_confidence_exact = 0.1;
  double min_confidence_corrected = 0.5;
  // Boxes lower than this (pixels) are not text anyone could read from a sign.
  int min_box_height_px = 12;
  // Depth readings outside this range (metres) are not used.
  double min_depth_m = 0.1;
  double max_depth_m = 20.0;
  // Two detections of the same text are one when more than this fraction of the smaller box
  // lies in the larger: the polarities, a second look and a line and its words can read the
  // same sign. The tightest box stands for them all: a larger one has taken in a neighbour.
  double duplicate_overlap = 0.5;
};

// The median of the valid readings of the 16-bit millimetre 'depth_mm' inside 'box', in metres;
// empty when there is none in [min_depth_m, max_depth_m].
std::optional<double> MedianDepthInBox(const cv::Mat& depth_mm, const cv::Rect& box,
                                       const ContextIdentifierOptions& options);

// The detections in lines read by a TextReader: in each line, the longest runs of adjacent
// words that 'dictionary' matches (every word when it is null), then one detection for each
// group of overlapping detections of one text.
std::vector<ContextDetection> DetectionsInLines(std::vector<TextLineReading> lines, const WordDictionary* dictionary,
                                                const ContextIdentifierOptions& options);

// Finds context in camera images: reads lines with 'reader', keeps the longest runs of
// adjacent words in a line that the dictionary matches (a phrase such as "ICE CREAM", or one
// word), and places each with the depth image. Without a dictionary every word is kept.
class ContextIdentifier {
 public:
  ContextIdentifier(TextReader* reader, const WordDictionary* dictionary, ContextIdentifierOptions options = {});

  // The detections in 'colour'. With 'depth_mm' (registered to 'colour', CV_16UC1) and
  // 'camera', each gets its robot-frame position.
  std::vector<ContextDetection> Identify(const cv::Mat& colour, const cv::Mat* depth_mm = nullptr,
                                         const CameraModel* camera = nullptr) const;

 private:
  TextReader* reader_;
  const WordDictionary* dictionary_;
  ContextIdentifierOptions options_;
};

// The detections that have a position, as observations at 'timestamp_s'.
std::vector<ContextObservation> ToObservations(const std::vector<ContextDetection>& detections, double timestamp_s);

}  // namespace contextslam::frontend::perception
