#include "frontend/perception/frame_folder.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>

namespace contextslam::frontend::perception {
namespace {

constexpr std::string_view kDepthSuffix = ".depth.png";
constexpr std::string_view kColourSuffix = ".png";

bool EndsWith(const std::string& text, std::string_view suffix) {
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::optional<double> ParseTimestamp(const std::string& text) {
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

}  // namespace

Result<std::vector<CameraFrame>> ListCameraFrames(const std::string& folder) {
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) return InputError{folder, 0, "not a folder"};
  std::map<std::string, CameraFrame> frames;  // by the timestamp as written
  std::map<std::string, std::string> depths;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    if (!entry.is_regular_file()) continue;
    const std::string name = entry.path().filename().string();
    const bool depth = EndsWith(name, kDepthSuffix);
    if (!depth && !EndsWith(name, kColourSuffix)) continue;
    const std::string stem = name.substr(0, name.size() - (depth ? kDepthSuffix : kColourSuffix).size());
    const auto timestamp = ParseTimestamp(stem);
    if (!timestamp) {
      return InputError{entry.path().string(), 0, "a frame's name must be <timestamp>.png or <timestamp>.depth.png"};
    }
    if (depth) {
      depths[stem] = entry.path().string();
    } else {
      frames[stem] = {*timestamp, entry.path().string(), std::nullopt};
    }
  }
  if (ec) return InputError{folder, 0, "cannot list: " + ec.message()};
  for (const auto& [stem, path] : depths) {
    auto frame = frames.find(stem);
    if (frame == frames.end()) return InputError{path, 0, "depth image without a colour image " + stem + ".png"};
    frame->second.depth_path = path;
  }
  if (frames.empty()) return InputError{folder, 0, "no frames (<timestamp>.png)"};
  std::vector<CameraFrame> out;
  for (auto& [stem, frame] : frames) out.push_back(std::move(frame));
  std::stable_sort(out.begin(), out.end(),
                   [](const CameraFrame& a, const CameraFrame& b) { return a.timestamp_s < b.timestamp_s; });
  return out;
}

}  // namespace contextslam::frontend::perception
