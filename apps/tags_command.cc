#include "apps/tags_command.h"

#include <iomanip>
#include <iostream>
#include <optional>

#include <nlohmann/json.hpp>

#include "frontend/perception/camera_model.h"
#include "frontend/perception/image_io.h"
#include "frontend/perception/tag_detector.h"

namespace contextslam::apps {
namespace {

namespace perception = frontend::perception;

int Fail(const std::string& reason) {
  std::cerr << "contextslam tags: " << reason << "\n";
  return 1;
}

nlohmann::json ToJson(const perception::TagDetection& d) {
  nlohmann::json corners = nlohmann::json::array();
  for (const auto& c : d.corners_px) corners.push_back({c.x(), c.y()});
  nlohmann::json out{
      {"id", d.id}, {"corners", corners}, {"decision_margin", d.decision_margin}, {"hamming", d.hamming}};
  if (d.pose) {
    nlohmann::json rotation = nlohmann::json::array();
    for (int r = 0; r < 3; ++r)
      rotation.push_back({d.pose->rotation(r, 0), d.pose->rotation(r, 1), d.pose->rotation(r, 2)});
    out["pose"] = {{"rotation", rotation},
                   {"translation_m", {d.pose->translation_m.x(), d.pose->translation_m.y(), d.pose->translation_m.z()}},
                   {"error", d.pose->object_space_error}};
  }
  return out;
}

void Print(const perception::TagDetection& d) {
  std::cout << "tag " << d.id << std::fixed << std::setprecision(1) << "  margin " << d.decision_margin << "  corners";
  for (const auto& c : d.corners_px) std::cout << " [" << c.x() << ", " << c.y() << "]";
  if (d.pose) {
    std::cout << std::setprecision(3) << "  at [" << d.pose->translation_m.x() << ", " << d.pose->translation_m.y()
              << ", " << d.pose->translation_m.z() << "] m (camera frame)";
  }
  std::cout << std::defaultfloat << "\n";
}

}  // namespace

CLI::App* AddTagsCommand(CLI::App& app, TagsCommandOptions* o) {
  CLI::App* tags = app.add_subcommand("tags", "Detect tag36h11 AprilTags (products) in an image, with poses");
  tags->add_option("IMAGE", o->image, "Image")->required();
  tags->add_option("--tag-size", o->tag_size_m, "Side of the tag's black square, metres (for poses)")
      ->check(CLI::PositiveNumber);
  tags->add_option("--intrinsics", o->intrinsics, "Camera YAML (fx, fy, cx, cy, width, height), for poses");
  tags->add_flag("--json", o->json, "One JSON object per tag: id, corners, decision_margin, hamming, pose");
  return tags;
}

int RunTagsCommand(const TagsCommandOptions& options) {
  if ((options.tag_size_m > 0) != !options.intrinsics.empty()) {
    return Fail("poses need both --tag-size and --intrinsics");
  }
  const auto image = perception::ReadColourImage(options.image);
  if (!image) return Fail(image.error().ToString());
  std::optional<perception::CameraModel> camera;
  if (!options.intrinsics.empty()) {
    auto read = perception::ReadCameraModel(options.intrinsics);
    if (!read) return Fail(read.error().ToString());
    camera = read.value();
  }
  const perception::TagDetector detector;
  for (const auto& detection :
       detector.Detect(image.value(), camera ? &camera->intrinsics : nullptr, options.tag_size_m)) {
    if (options.json) {
      std::cout << ToJson(detection).dump() << "\n";
    } else {
      Print(detection);
    }
  }
  return 0;
}

}  // namespace contextslam::apps
