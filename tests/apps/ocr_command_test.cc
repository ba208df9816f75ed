// End-to-end: `contextslam ocr` on generated sign images, one at a time and as a folder of
// frames merged into a CARMEN log that `contextslam map` then reads.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "eval/sign_images.h"
#include "frontend/carmen_log_reader.h"
#include "frontend/file_io.h"
#include "tests/testing/run_contextslam.h"
#include "tests/testing/temp_dir.h"

namespace contextslam::apps {
namespace {

using ::testing::HasSubstr;
using testing::RunContextslam;

constexpr const char* kIntrinsics =
    "fx: 500\nfy: 500\ncx: 319.5\ncy: 239.5\nwidth: 640\nheight: 480\n"
    "mounting: {x: 0.2, y: 0.0, z: 1.0}\n";

eval::SignImage Sign(std::uint64_t seed, std::vector<std::string> entries) {
  eval::SignImageOptions options;
  options.entries = std::move(entries);
  options.min_lines = options.max_lines = static_cast<int>(options.entries.size());
  options.min_cap_height_px = 22, options.max_cap_height_px = 30;
  options.max_yaw_rad = 0.2;
  return eval::RenderSignImage(seed, options);
}

// A registered depth image: the sign's entries at 'depth_mm', the rest at 5 m.
cv::Mat Depth(const eval::SignImage& sign, std::uint16_t depth_mm) {
  cv::Mat depth(sign.image.size(), CV_16UC1, cv::Scalar(5000));
  for (const auto& t : sign.texts) depth(t.box).setTo(depth_mm);
  return depth;
}

std::vector<nlohmann::json> JsonLines(const std::string& output) {
  std::vector<nlohmann::json> lines;
  std::istringstream in(output);
  for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
  return lines;
}

TEST(OcrCommandTest, PrintsEachDictionaryWordAsJsonWithItsPosition) {
  testing::TempDir dir;
  const eval::SignImage sign = Sign(31, {"CEREAL", "ICE CREAM"});
  ASSERT_TRUE(cv::imwrite(dir.File("sign.png"), sign.image));
  ASSERT_TRUE(cv::imwrite(dir.File("sign.depth.png"), Depth(sign, 2000)));
  const auto run = RunContextslam("ocr " + dir.File("sign.png") + " --depth " + dir.File("sign.depth.png") +
                                  " --intrinsics " + dir.Write("k.yaml", kIntrinsics) + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto lines = JsonLines(run.output);
  ASSERT_EQ(lines.size(), 2u) << run.output;
  std::vector<std::string> texts;
  for (const auto& line : lines) {
    texts.push_back(line["text"]);
    EXPECT_TRUE(line["raw"].is_string());
    EXPECT_GT(line["confidence"].get<double>(), 0.5);
    ASSERT_EQ(line["box"].size(), 4u);
    ASSERT_EQ(line["position_m"].size(), 3u);
    EXPECT_NEAR(line["position_m"][0].get<double>(), 2.2, 1e-9);  // 2 m ahead of a mount 0.2 m forward
  }
  EXPECT_THAT(texts, ::testing::UnorderedElementsAre("CEREAL", "ICE CREAM"));
}

TEST(OcrCommandTest, MissingOrCorruptInputsFailWithTheFileAndReason) {
  testing::TempDir dir;
  auto run = RunContextslam("ocr " + dir.File("none.png"));
  EXPECT_NE(run.exit_code, 0);
  EXPECT_THAT(run.output, HasSubstr("none.png: no such file"));
  run = RunContextslam("ocr " + dir.Write("bad.png", "not an image"));
  EXPECT_NE(run.exit_code, 0);
  EXPECT_THAT(run.output, HasSubstr("bad.png: not a readable image"));
  ASSERT_TRUE(cv::imwrite(dir.File("ok.png"), Sign(32, {"TEA"}).image));
  run = RunContextslam("ocr " + dir.File("ok.png") + " --dictionary " + dir.File("none.txt"));
  EXPECT_NE(run.exit_code, 0);
  EXPECT_THAT(run.output, HasSubstr("none.txt: no such file"));
  ASSERT_TRUE(cv::imwrite(dir.File("ok.depth.png"), cv::Mat(480, 640, CV_16UC1, cv::Scalar(1000))));
  run = RunContextslam("ocr " + dir.File("ok.png") + " --depth " + dir.File("ok.depth.png") + " --intrinsics " +
                       dir.Write("k.yaml", "fx: 500\n"));
  EXPECT_NE(run.exit_code, 0);
  EXPECT_THAT(run.output, HasSubstr("k.yaml: missing key 'fy'"));
}

// A short simulated log without context, two camera frames with depth and one without: the
// merged log has a CONTEXT line at each frame's time, and the map built from it has the words.
// (The signs are ones the reader reads: this checks the merge, the benchmark the reading.)
TEST(OcrCommandTest, FramesMergeIntoALogThatMapReads) {
  testing::TempDir dir;
  const std::string world = std::string(CONTEXTSLAM_SOURCE_DIR) + "/eval/worlds/store-like.yaml";
  const std::string log = dir.File("plain.clf");
  ASSERT_EQ(RunContextslam("simulate " + world + " -o " + log + " --duration 12 --seed 1 --no-context").exit_code, 0);
  // Lines contextslam does not read must come through too: a comment and a sonar message.
  std::string original_text = frontend::ReadWholeFile(log).value();
  const std::size_t middle = original_text.find("\nODOM ", original_text.size() / 2) + 1;
  original_text.insert(middle, "# a note\nSONAR 2 1.5 2.5 6.0005 sim 6.0005\n");
  std::ofstream(log, std::ios::binary) << original_text;
  const std::string frames = dir.File("frames");
  std::filesystem::create_directories(frames);
  std::ofstream(frames + "/intrinsics.yaml") << kIntrinsics;
  const eval::SignImage first = Sign(33, {"COFFEE", "PASTA"}), second = Sign(36, {"SOUP"});
  ASSERT_TRUE(cv::imwrite(frames + "/4.5.png", first.image));
  ASSERT_TRUE(cv::imwrite(frames + "/4.5.depth.png", Depth(first, 1500)));
  ASSERT_TRUE(cv::imwrite(frames + "/8.25.png", second.image));
  ASSERT_TRUE(cv::imwrite(frames + "/8.25.depth.png", Depth(second, 2500)));
  ASSERT_TRUE(cv::imwrite(frames + "/10.png", second.image));  // no depth: seen, not placed
  const std::string merged = dir.File("merged.clf");
  const auto run = RunContextslam("ocr --frames " + frames + " --log " + log + " -o " + merged);
  ASSERT_EQ(run.exit_code, 0) << run.output;

  frontend::CarmenReadOptions options;
  options.file_order = true;
  const auto original = frontend::ReadCarmenLog(log, options);
  const auto read = frontend::ReadCarmenLog(merged, options);
  ASSERT_TRUE(read.ok()) << read.error().ToString();
  std::vector<const frontend::CarmenContext*> contexts;
  double previous = -1;
  for (const auto& message : read.value().messages) {
    EXPECT_GE(frontend::MessageTime(message), previous);  // the simulator's log is in time order
    previous = frontend::MessageTime(message);
    if (const auto* c = std::get_if<frontend::CarmenContext>(&message)) contexts.push_back(c);
  }
  EXPECT_EQ(read.value().messages.size(), original.value().messages.size() + 3);
  // Without its CONTEXT lines, the merged log is the original, byte for byte.
  std::string merged_text = frontend::ReadWholeFile(merged).value(), without_context;
  std::istringstream merged_lines(merged_text);
  for (std::string line; std::getline(merged_lines, line);) {
    if (line.rfind("CONTEXT ", 0) != 0) without_context += line + "\n";
  }
  EXPECT_EQ(without_context, original_text);
  ASSERT_EQ(contexts.size(), 3u);
  EXPECT_EQ(contexts[0]->stamp.timestamp_s, 4.5);
  EXPECT_EQ(contexts[1]->stamp.timestamp_s, 8.25);
  EXPECT_EQ(contexts[2]->stamp.timestamp_s, 10.0);
  std::vector<std::string> first_texts;
  for (const auto& o : contexts[0]->observations) {
    first_texts.push_back(o.text);
    EXPECT_NEAR(o.position_m.x(), 1.7, 1e-9);  // 1.5 m ahead of the mount
  }
  EXPECT_THAT(first_texts, ::testing::UnorderedElementsAre("COFFEE", "PASTA"));
  ASSERT_EQ(contexts[1]->observations.size(), 1u);
  EXPECT_EQ(contexts[1]->observations[0].text, "SOUP");
  EXPECT_NEAR(contexts[1]->observations[0].position_m.x(), 2.7, 1e-9);
  EXPECT_TRUE(contexts[2]->observations.empty());

  const std::string out = dir.File("map");
  const auto mapped = RunContextslam("map " + merged + " -o " + out + " --method contextslam");
  ASSERT_EQ(mapped.exit_code, 0) << mapped.output;
  const auto context = nlohmann::json::parse(frontend::ReadWholeFile(out + "/context.json").value());
  std::vector<std::string> landmarks;
  for (const auto& landmark : context["landmarks"]) landmarks.push_back(landmark["text"]);
  EXPECT_THAT(landmarks, ::testing::IsSupersetOf({"COFFEE", "PASTA", "SOUP"}));
}

}  // namespace
}  // namespace contextslam::apps
