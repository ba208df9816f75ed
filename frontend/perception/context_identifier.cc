#include "frontend/perception/context_identifier.h"

#include <algorithm>
#include <cctype>
#include <optional>
#include <string>

namespace contextslam::frontend::perception {
namespace {

// 'text' without the punctuation OCR tends to add at a word's ends ("CEREAL." or "|TEA").
std::string StripPunctuation(const std::string& text) {
  std::size_t first = 0, last = text.size();
  auto is_punct = [](char c) { return std::ispunct(static_cast<unsigned char>(c)) != 0; };
  while (first < last && is_punct(text[first])) ++first;
  while (last > first && is_punct(text[last - 1])) --last;
  return text.substr(first, last - first);
}

// The fraction of the smaller of 'a' and 'b' that lies in the other.
double Overlap(const cv::Rect& a, const cv::Rect& b) {
  const double smaller = std::min(a.area(), b.area());
  return smaller > 0 ? (a & b).area() / smaller : 0.0;
}

}  // namespace

std::optional<double> MedianDepthInBox(const cv::Mat& depth_mm, const cv::Rect& box,
                                       const ContextIdentifierOptions& options) {
  const cv::Rect inside = box & cv::Rect(0, 0, depth_mm.cols, depth_mm.rows);
  std::vector<double> depths;
  for (int row = inside.y; row < inside.y + inside.height; ++row) {
    const auto* values = depth_mm.ptr<std::uint16_t>(row);
    for (int column = inside.x; column < inside.x + inside.width; ++column) {
      const double depth_m = values[column] / 1000.0;
      if (depth_m >= options.min_depth_m && depth_m <= options.max_depth_m) depths.push_back(depth_m);
    }
  }
  if (depths.empty()) return std::nullopt;
  auto middle = depths.begin() + static_cast<std::ptrdiff_t>(depths.size() / 2);
  std::nth_element(depths.begin(), middle, depths.end());
  return *middle;
}

namespace {

// The words [first, first + length) of 'line'.
TextLineReading Run(const TextLineReading& line, std::size_t first, std::size_t length) {
  TextLineReading run;
  run.words.assign(line.words.begin() + static_cast<std::ptrdiff_t>(first),
                   line.words.begin() + static_cast<std::ptrdiff_t>(first + length));
  return run;
}

// The entry 'run' reads, when it passes the confidence and size checks; no dictionary: the
// run's own text.
std::optional<DictionaryMatch> Reads(const TextLineReading& run, const WordDictionary* dictionary,
                                     const ContextIdentifierOptions& options) {
  const double confidence = run.Confidence();
  if (confidence < options.min_confidence_exact || run.Box().height < options.min_box_height_px) return std::nullopt;
  const std::string cleaned = StripPunctuation(run.Text());
  if (cleaned.empty()) return std::nullopt;
  std::optional<DictionaryMatch> match =
      dictionary == nullptr ? DictionaryMatch{cleaned, 0} : dictionary->Find(cleaned);
  if (match && match->distance > 0 && confidence < options.min_confidence_corrected) return std::nullopt;
  return match;
}

// Whether a shorter run of the words [first, first + length) of 'line' reads 'entry' within
// 'distance' edits (and passes the same checks).
bool SubRunReads(const TextLineReading& line, std::size_t first, std::size_t length, const std::string& entry,
                 int distance, const WordDictionary& dictionary, const ContextIdentifierOptions& options) {
  for (std::size_t sub_length = 1; sub_length < length; ++sub_length) {
    for (std::size_t sub_first = first; sub_first + sub_length <= first + length; ++sub_first) {
      const auto match = Reads(Run(line, sub_first, sub_length), &dictionary, options);
      if (match && match->entry == entry && match->distance <= distance) return true;
    }
  }
  return false;
}

}  // namespace

std::vector<ContextDetection> DetectionsInLines(std::vector<TextLineReading> lines, const WordDictionary* dictionary,
                                                const ContextIdentifierOptions& options) {
  std::vector<ContextDetection> candidates;
  for (TextLineReading& line : lines) {
    // Marks read from shelf edges ("_", "|") are not part of any entry.
    line.words.erase(std::remove_if(line.words.begin(), line.words.end(),
                                    [](const WordReading& w) { return StripPunctuation(w.text).empty(); }),
                     line.words.end());
    const std::size_t n = line.words.size();
    std::vector<bool> used(n, false);
    // Longest runs first, so "ICE CREAM" wins over a lone "ICE"; one word when no dictionary.
    for (std::size_t length = dictionary == nullptr ? 1 : n; length >= 1; --length) {
      for (std::size_t first = 0; first + length <= n; ++first) {
        if (std::any_of(used.begin() + first, used.begin() + first + length, [](bool u) { return u; })) continue;
        const TextLineReading run = Run(line, first, length);
        const std::optional<DictionaryMatch> match = Reads(run, dictionary, options);
        if (!match) continue;
        // A run whose correction only drops a stray neighbour ("4 BREAD", "EXIT a") is the
        // shorter run that reads the entry as well: that one is taken at its own length.
        if (match->distance > 0 && length > 1 &&
            SubRunReads(line, first, length, match->entry, match->distance, *dictionary, options)) {
          continue;
        }
        candidates.push_back({match->entry, run.Text(), run.Confidence(), run.Box(), std::nullopt});
        std::fill(used.begin() + first, used.begin() + first + length, true);
      }
    }
  }
  // The tightest of overlapping detections of one text stands for them all, with the highest
  // confidence among them.
  std::stable_sort(candidates.begin(), candidates.end(), [](const ContextDetection& a, const ContextDetection& b) {
    return std::pair(a.box.area(), -a.confidence) < std::pair(b.box.area(), -b.confidence);
  });
  std::vector<ContextDetection> kept;
  for (ContextDetection& candidate : candidates) {
    const auto same = std::find_if(kept.begin(), kept.end(), [&](const ContextDetection& other) {
      return other.text == candidate.text && Overlap(other.box, candidate.box) > options.duplicate_overlap;
    });
    if (same == kept.end()) {
      kept.push_back(std::move(candidate));
    } else {
      same->confidence = std::max(same->confidence, candidate.confidence);
    }
  }
  return kept;
}

ContextIdentifier::ContextIdentifier(TextReader* reader, const WordDictionary* dictionary,
                                     ContextIdentifierOptions options)
    : reader_(reader), dictionary_(dictionary), options_(options) {}

std::vector<ContextDetection> ContextIdentifier::Identify(const cv::Mat& colour, const cv::Mat* depth_mm,
                                                          const CameraModel* camera) const {
  std::vector<ContextDetection> kept = DetectionsInLines(reader_->Read(colour), dictionary_, options_);
  if (depth_mm != nullptr && camera != nullptr && !depth_mm->empty()) {
    for (ContextDetection& detection : kept) {
      const auto depth_m = MedianDepthInBox(*depth_mm, detection.box, options_);
      if (!depth_m) continue;
      // Pixel centres are at integer coordinates, as in the intrinsics.
      const double u = detection.box.x + (detection.box.width - 1) / 2.0;
      const double v = detection.box.y + (detection.box.height - 1) / 2.0;
      detection.position_m = camera->BackProject(u, v, *depth_m);
    }
  }
  // Reading order, top to bottom then left to right, so output does not depend on confidence ties.
  std::sort(kept.begin(), kept.end(), [](const ContextDetection& a, const ContextDetection& b) {
    return std::pair(a.box.y, a.box.x) < std::pair(b.box.y, b.box.x);
  });
  return kept;
}

std::vector<ContextObservation> ToObservations(const std::vector<ContextDetection>& detections, double timestamp_s) {
  std::vector<ContextObservation> observations;
  for (const ContextDetection& detection : detections) {
    if (detection.position_m) observations.push_back({timestamp_s, detection.text, *detection.position_m});
  }
  return observations;
}

}  // namespace contextslam::frontend::perception
