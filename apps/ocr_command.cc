#include "apps/ocr_command.h"

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "frontend/carmen_log_reader.h"
#include "frontend/file_io.h"
#include "frontend/perception/camera_model.h"
#include "frontend/perception/context_identifier.h"
#include "frontend/perception/context_log_merge.h"
#include "frontend/perception/frame_folder.h"
#include "frontend/perception/image_io.h"
#include "frontend/perception/text_reader.h"
#include "frontend/perception/word_dictionary.h"

namespace contextslam::apps {
namespace {

namespace perception = frontend::perception;

int Fail(const std::string& reason) {
  std::cerr << "contextslam ocr: " << reason << "\n";
  return 1;
}

nlohmann::json ToJson(const perception::ContextDetection& d) {
  nlohmann::json out{{"text", d.text},
                     {"raw", d.raw},
                     {"confidence", d.confidence},
                     {"box", {d.box.x, d.box.y, d.box.width, d.box.height}}};
  if (d.position_m) out["position_m"] = {d.position_m->x(), d.position_m->y(), d.position_m->z()};
  return out;
}

void Print(const perception::ContextDetection& d) {
  std::cout << d.text << "  (read \"" << d.raw << "\", confidence " << std::fixed << std::setprecision(2)
            << d.confidence << ")  box [" << d.box.x << ", " << d.box.y << ", " << d.box.width << ", " << d.box.height
            << "]";
  if (d.position_m) {
    std::cout << std::setprecision(3) << "  at [" << d.position_m->x() << ", " << d.position_m->y() << ", "
              << d.position_m->z() << "] m";
  }
  std::cout << std::defaultfloat << "\n";
}

// The reader, dictionary and identifier one run uses.
struct Identification {
  std::unique_ptr<perception::TextReader> reader;
  std::unique_ptr<perception::WordDictionary> dictionary;  // the identifier holds its address
  std::unique_ptr<perception::ContextIdentifier> identifier;
};

frontend::Result<Identification> MakeIdentification(const OcrCommandOptions& options) {
  Identification out;
  if (!options.all_words) {
    auto dictionary = perception::ReadWordDictionary(
        options.dictionary.empty() ? std::string(CONTEXTSLAM_DEFAULT_DICTIONARY) : options.dictionary);
    if (!dictionary) return dictionary.error();
    out.dictionary = std::make_unique<perception::WordDictionary>(std::move(dictionary).value());
  }
  auto reader = perception::TextReader::Create({});
  if (!reader) return reader.error();
  out.reader = std::move(reader).value();
  out.identifier = std::make_unique<perception::ContextIdentifier>(out.reader.get(), out.dictionary.get());
  return out;
}

int RunOnImage(const OcrCommandOptions& options) {
  if (!options.depth.empty() && options.intrinsics.empty()) return Fail("--depth needs --intrinsics");
  auto identification = MakeIdentification(options);
  if (!identification) return Fail(identification.error().ToString());
  const auto colour = perception::ReadColourImage(options.image);
  if (!colour) return Fail(colour.error().ToString());
  std::optional<cv::Mat> depth;
  std::optional<perception::CameraModel> camera;
  if (!options.intrinsics.empty()) {
    auto read = perception::ReadCameraModel(options.intrinsics);
    if (!read) return Fail(read.error().ToString());
    camera = read.value();
  }
  if (!options.depth.empty()) {
    auto read = perception::ReadDepthImage(options.depth);
    if (!read) return Fail(read.error().ToString());
    if (read.value().size() != colour.value().size()) {
      return Fail(options.depth + ": the depth image's size differs from the colour image's (not registered)");
    }
    depth = read.value();
  }
  const auto detections = identification.value().identifier->Identify(colour.value(), depth ? &*depth : nullptr,
                                                                      camera ? &*camera : nullptr);
  for (const auto& detection : detections) {
    if (options.json) {
      std::cout << ToJson(detection).dump() << "\n";
    } else {
      Print(detection);
    }
  }
  return 0;
}

int RunOnFrames(const OcrCommandOptions& options) {
  if (options.log.empty() || options.output.empty()) return Fail("--frames needs --log LOG and -o OUT.log");
  const auto frames = perception::ListCameraFrames(options.frames_dir);
  if (!frames) return Fail(frames.error().ToString());
  const std::string intrinsics_path = options.intrinsics.empty()
                                          ? (std::filesystem::path(options.frames_dir) / "intrinsics.yaml").string()
                                          : options.intrinsics;
  const auto camera = perception::ReadCameraModel(intrinsics_path);
  if (!camera) return Fail(camera.error().ToString());
  // The log is checked for bad lines (in its own order, which the copy keeps), then copied line
  // for line with the CONTEXT lines added.
  const auto log_text = frontend::ReadWholeFile(options.log);
  if (!log_text) return Fail(log_text.error().ToString());
  frontend::CarmenReadOptions read_options;
  read_options.file_order = true;
  if (const auto log = frontend::ParseCarmenLog(log_text.value(), options.log, read_options); !log) {
    return Fail(log.error().ToString());
  }
  auto identification = MakeIdentification(options);
  if (!identification) return Fail(identification.error().ToString());

  std::vector<frontend::CarmenContext> contexts;
  std::size_t with_depth = 0, detected = 0, placed = 0;
  for (const auto& frame : frames.value()) {
    const auto colour = perception::ReadColourImage(frame.colour_path);
    if (!colour) return Fail(colour.error().ToString());
    std::optional<cv::Mat> depth;
    if (frame.depth_path) {
      auto read = perception::ReadDepthImage(*frame.depth_path);
      if (!read) return Fail(read.error().ToString());
      if (read.value().size() != colour.value().size()) {
        return Fail(*frame.depth_path + ": the depth image's size differs from the colour image's (not registered)");
      }
      depth = read.value();
      ++with_depth;
    }
    const auto detections =
        identification.value().identifier->Identify(colour.value(), depth ? &*depth : nullptr, &camera.value());
    frontend::CarmenContext context;
    context.stamp = {frame.timestamp_s, "", frame.timestamp_s};
    context.observations = perception::ToObservations(detections, frame.timestamp_s);
    detected += detections.size();
    placed += context.observations.size();
    contexts.push_back(std::move(context));
  }
  frontend::AtomicFileWriter writer(options.output);
  std::string pending;  // written a megabyte at a time
  perception::MergeContextLines(log_text.value(), std::move(contexts), [&](std::string_view piece) {
    pending += piece;
    if (pending.size() >= (1u << 20)) {
      writer.Write(pending);
      pending.clear();
    }
  });
  writer.Write(pending);
  const auto written = writer.Commit();
  if (!written) return Fail(written.error().ToString());
  std::cout << "contextslam ocr: " << frames.value().size() << " frames (" << with_depth << " with depth), " << detected
            << " detections, " << placed << " placed in the robot frame -> " << options.output << "\n";
  return 0;
}

}  // namespace

CLI::App* AddOcrCommand(CLI::App& app, OcrCommandOptions* o) {
  CLI::App* ocr = app.add_subcommand(
      "ocr", "Read sign text in camera images into context (dictionary words, robot-frame positions with depth)");
  ocr->add_option("IMAGE", o->image, "Colour image");
  ocr->add_option("--frames", o->frames_dir,
                  "Folder of frames <timestamp>.png, optional <timestamp>.depth.png (16-bit mm), intrinsics.yaml");
  ocr->add_option("--depth", o->depth, "Registered depth image of IMAGE (16-bit PNG, millimetres)");
  ocr->add_option("--intrinsics", o->intrinsics, "Camera YAML (fx, fy, cx, cy, width, height, optional mounting)");
  ocr->add_option("--dictionary", o->dictionary, "Words to keep, one per line (default: the shipped store words)");
  ocr->add_flag("--all-words", o->all_words, "Keep every word read, without the dictionary filter");
  ocr->add_flag("--json", o->json, "One JSON object per detection: text, raw, confidence, box, position_m");
  ocr->add_option("--log", o->log, "With --frames: the CARMEN log to merge CONTEXT lines into");
  ocr->add_option("-o,--output", o->output, "With --frames: the merged CARMEN log to write (.gz to compress)");
  return ocr;
}

int RunOcrCommand(const OcrCommandOptions& options) {
  if (options.image.empty() == options.frames_dir.empty()) return Fail("give either IMAGE or --frames DIR");
  return options.frames_dir.empty() ? RunOnImage(options) : RunOnFrames(options);
}

}  // namespace contextslam::apps
