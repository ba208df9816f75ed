#include "apps/bench_vision_command.h"

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include "eval/vision_benchmark.h"
#include "frontend/perception/word_dictionary.h"

namespace contextslam::apps {
namespace {

int Fail(const std::string& reason) {
  std::cerr << "contextslam bench-vision: " << reason << "\n";
  return 1;
}

void Row(const std::string& name, const std::string& value, const std::string& target = "") {
  std::cout << "  " << std::left << std::setw(34) << name << std::setw(14) << value << target << "\n";
}

std::string Fixed(double value, int digits) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << value;
  return out.str();
}

bool WriteExamples(const std::string& folder, const eval::SignImageOptions& signs, std::uint64_t sign_seed,
                   const eval::TagImageOptions& tags, std::uint64_t tag_seed) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  bool ok = true;
  for (int i = 0; i < 4; ++i) {
    ok &= cv::imwrite(folder + "/sign-" + std::to_string(sign_seed + i) + ".png",
                      eval::RenderSignImage(sign_seed + i, signs).image);
    ok &= cv::imwrite(folder + "/tag-" + std::to_string(tag_seed + i) + ".png",
                      eval::RenderTagImage(tag_seed + i, tags).image);
  }
  return ok;
}

}  // namespace

CLI::App* AddBenchVisionCommand(CLI::App& app, BenchVisionCommandOptions* o) {
  CLI::App* bench = app.add_subcommand(
      "bench-vision", "OCR and AprilTag detection on generated images with ground truth: accuracy and time");
  bench->add_option("--ocr-images", o->ocr_images, "Sign images (0 skips OCR)")->capture_default_str();
  bench->add_option("--ocr-seed", o->ocr_seed, "First sign image seed")->capture_default_str();
  bench->add_option("--tag-images", o->tag_images, "Tag images (0 skips tags)")->capture_default_str();
  bench->add_option("--tag-seed", o->tag_seed, "First tag image seed")->capture_default_str();
  bench->add_option("--dictionary", o->dictionary, "Words to keep (default: the shipped store words)");
  bench->add_flag("--failures", o->failures, "List every missed entry, false detection and missed tag");
  bench->add_option("--write-examples", o->write_examples, "Write the first four sign and tag images to this folder");
  return bench;
}

int RunBenchVisionCommand(const BenchVisionCommandOptions& options) {
  const std::string dictionary_path =
      options.dictionary.empty() ? std::string(CONTEXTSLAM_DEFAULT_DICTIONARY) : options.dictionary;
  const auto dictionary = frontend::perception::ReadWordDictionary(dictionary_path);
  if (!dictionary) return Fail(dictionary.error().ToString());
  eval::OcrBenchmarkOptions ocr;
  ocr.first_seed = options.ocr_seed;
  ocr.images = options.ocr_images;
  ocr.signs.entries = dictionary.value().entries();
  eval::TagBenchmarkOptions tags;
  tags.first_seed = options.tag_seed;
  tags.images = options.tag_images;
  if (!options.write_examples.empty() &&
      !WriteExamples(options.write_examples, ocr.signs, ocr.first_seed, tags.tags, tags.first_seed)) {
    return Fail(options.write_examples + ": cannot write the example images");
  }

  std::cout << "contextslam bench-vision (generated images, 640 x 480)\n";
  if (options.ocr_images > 0) {
    const auto result = eval::RunOcrBenchmark(ocr, dictionary.value());
    if (!result) return Fail(result.error().ToString());
    const auto& r = result.value();
    std::cout << "OCR + dictionary (" << dictionary.value().entries().size() << " entries), seeds " << ocr.first_seed
              << ".." << ocr.first_seed + ocr.images - 1 << "\n";
    Row("images", std::to_string(r.images));
    Row("entries drawn", std::to_string(r.truths));
    Row("detections", std::to_string(r.detections));
    Row("right detections", std::to_string(r.true_positives));
    Row("recall", Fixed(r.recall(), 4), "target >= 0.95");
    Row("precision", Fixed(r.precision(), 4), "target >= 0.98");
    Row("median time per image (ms)", Fixed(r.median_seconds * 1000, 1));
    if (options.failures) {
      for (const auto& failure : r.failures) std::cout << "    " << failure << "\n";
    }
  }
  if (options.tag_images > 0) {
    const auto r = eval::RunTagBenchmark(tags);
    std::cout << "AprilTag tag36h11, tilt <= " << Fixed(tags.tags.max_tilt_rad * 180 / M_PI, 0) << " deg, side "
              << tags.tags.min_side_px << ".." << tags.tags.max_side_px << " px, seeds " << tags.first_seed << ".."
              << tags.first_seed + tags.images - 1 << "\n";
    Row("images", std::to_string(r.images));
    Row("found", std::to_string(r.found), "target: all");
    Row("wrong ids", std::to_string(r.wrong_ids));
    Row("median corner error (px)", Fixed(r.median_corner_error_px, 3), "target < 1");
    Row("max corner error (px)", Fixed(r.max_corner_error_px, 3));
    Row("median translation error (m)", Fixed(r.median_translation_error_m, 4));
    Row("median translation error (%)", Fixed(r.median_translation_error_fraction * 100, 2));
    Row("median rotation error (deg)", Fixed(r.median_rotation_error_deg, 2));
    Row("median time per image (ms)", Fixed(r.median_seconds * 1000, 1));
    if (options.failures) {
      for (const auto& failure : r.failures) std::cout << "    " << failure << "\n";
    }
  }
  return 0;
}

}  // namespace contextslam::apps
