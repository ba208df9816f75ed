#include "apps/legs_command.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "frontend/file_io.h"
#include "frontend/legs/default_model.h"
#include "frontend/legs/leg_detector.h"
#include "frontend/png_writer.h"
#include "pipeline/log_frames.h"

namespace contextslam::apps {
namespace {

namespace legs = frontend::legs;

int Fail(const std::string& reason) {
  std::cerr << "contextslam legs: " << reason << "\n";
  return 1;
}

// Rounded to millimetres (or thousandths), so the lines stay short.
double Round3(double value) { return std::round(value * 1000.0) / 1000.0; }

nlohmann::json DetectionLine(double timestamp_s, const legs::LegDetections& detections) {
  nlohmann::json people = nlohmann::json::array();
  for (const legs::PersonDetection& p : detections.people) {
    people.push_back({{"x", Round3(p.center_m.x())},
                      {"y", Round3(p.center_m.y())},
                      {"confidence", Round3(p.confidence)},
                      {"legs", p.legs.size()}});
  }
  return {{"timestamp", timestamp_s}, {"people", people}};
}

// One scan, 8 m around the laser (x up), 400 px square: other clusters grey, legs red (brighter
// the more confident), loose beams dark, people as green rings.
cv::Mat DrawScan(const frontend::LaserScan& scan, const legs::LegDetections& detections, double threshold,
                 double timestamp_s) {
  constexpr int kSize = 400;
  constexpr double kHalfM = 4.0;
  cv::Mat image(kSize, kSize, CV_8UC3, cv::Scalar(255, 255, 255));
  auto pixel = [&](const Eigen::Vector2d& p) {
    const double scale = kSize / (2.0 * kHalfM);
    return cv::Point(static_cast<int>(kSize / 2 - p.y() * scale), static_cast<int>(kSize / 2 - p.x() * scale));
  };
  cv::circle(image, pixel(Eigen::Vector2d::Zero()), 4, cv::Scalar(255, 0, 0), cv::FILLED);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (!scan.IsValid(i) || scan.IsNoReturn(i)) continue;
    cv::circle(image, pixel(legs::BeamPoint(scan, i)), 1, cv::Scalar(60, 60, 60), cv::FILLED);
  }
  for (const legs::LegCandidate& c : detections.candidates) {
    const bool leg = c.confidence >= threshold;
    const cv::Scalar colour = leg ? cv::Scalar(0, 0, 120 + 135 * c.confidence) : cv::Scalar(170, 170, 170);
    for (const Eigen::Vector2d& p : c.cluster.points_m) cv::circle(image, pixel(p), leg ? 3 : 2, colour, cv::FILLED);
  }
  for (const legs::PersonDetection& p : detections.people) {
    cv::circle(image, pixel(p.center_m), 12, cv::Scalar(0, 160, 0), 2);
  }
  char label[64];
  std::snprintf(label, sizeof label, "t = %.1f s, %zu people", timestamp_s, detections.people.size());
  cv::putText(image, label, cv::Point(8, 20), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::rectangle(image, cv::Rect(0, 0, kSize, kSize), cv::Scalar(0, 0, 0), 1);
  return image;
}

}  // namespace

CLI::App* AddLegsCommand(CLI::App& app, LegsCommandOptions* o) {
  CLI::App* cmd = app.add_subcommand("legs", "Detect people's legs in every scan of a log");
  cmd->add_option("LOG", o->log_path, "CARMEN log (plain or .gz) or ROS bag")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", o->output_dir, "Folder for detections.jsonl and scans.png")->required();
  cmd->add_option("--model", o->model_path, "Leg model (OpenCV YAML; default: the shipped one)");
  cmd->add_option("--threshold", o->threshold, "Leg confidence from which a cluster is a leg")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--pictures", o->pictures, "Scans drawn into scans.png")
      ->check(CLI::Range(1, 16))
      ->capture_default_str();
  return cmd;
}

int RunLegsCommand(const LegsCommandOptions& options) {
  auto model = legs::LoadLegModel(options.model_path);
  if (!model) return Fail(model.error().ToString());
  frontend::CarmenReadReport report;
  auto frames = pipeline::ReadLogFrames(options.log_path, frontend::CarmenReadOptions{}, &report);
  if (!frames) return Fail(frames.error().ToString());
  legs::LegDetectorOptions detector_options;
  detector_options.threshold = options.threshold;
  const legs::LegDetector detector(*model.value(), detector_options);

  // The pictures: evenly spread scans, each the one with the most people among its neighbours.
  const std::size_t total = frames.value().size();
  const std::size_t wanted = std::min<std::size_t>(static_cast<std::size_t>(options.pictures), total);
  std::vector<std::size_t> best(wanted, 0), best_people(wanted, 0);
  std::string lines;
  std::size_t people = 0, with_people = 0;
  for (std::size_t i = 0; i < total; ++i) {
    const frontend::SensorFrame& frame = frames.value()[i];
    const legs::LegDetections detections = detector.Detect(frame.scan);
    lines += DetectionLine(frame.timestamp_s, detections).dump() + "\n";
    people += detections.people.size();
    with_people += detections.people.empty() ? 0 : 1;
    const std::size_t bin = i * wanted / total;
    if (i == bin * total / wanted || detections.people.size() > best_people[bin]) {
      best[bin] = i;
      best_people[bin] = detections.people.size();
    }
  }
  std::vector<cv::Mat> tiles;
  for (const std::size_t i : best) {
    const frontend::SensorFrame& frame = frames.value()[i];
    tiles.push_back(DrawScan(frame.scan, detector.Detect(frame.scan), options.threshold, frame.timestamp_s));
  }
  const int columns = std::min<int>(4, static_cast<int>(tiles.size()));
  const int rows = (static_cast<int>(tiles.size()) + columns - 1) / columns;
  cv::Mat sheet(rows * tiles[0].rows, columns * tiles[0].cols, CV_8UC3, cv::Scalar(255, 255, 255));
  for (std::size_t k = 0; k < tiles.size(); ++k) {
    const int r = static_cast<int>(k) / columns, c = static_cast<int>(k) % columns;
    tiles[k].copyTo(sheet(cv::Rect(c * tiles[k].cols, r * tiles[k].rows, tiles[k].cols, tiles[k].rows)));
  }

  std::error_code error;
  std::filesystem::create_directories(options.output_dir, error);
  if (error) return Fail(options.output_dir + ": cannot create the folder: " + error.message());
  const std::filesystem::path dir(options.output_dir);
  auto written = frontend::WriteFileAtomically((dir / "detections.jsonl").string(), lines);
  if (!written) return Fail(written.error().ToString());
  written = frontend::WriteFileAtomically((dir / "scans.png").string(),
                                          frontend::EncodePng(sheet.data, sheet.cols, sheet.rows, 3, sheet.step, true));
  if (!written) return Fail(written.error().ToString());
  std::cout << "contextslam legs: " << total << " scans, " << people << " people in " << with_people << " scans -> "
            << (dir / "detections.jsonl").string() << ", " << (dir / "scans.png").string() << "\n";
  return 0;
}

}  // namespace contextslam::apps
