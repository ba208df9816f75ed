// End-to-end: `contextslam bench` as a user runs it.
#include <cstdio>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "frontend/file_io.h"
#include "tests/testing/run_contextslam.h"
#include "tests/testing/temp_dir.h"

namespace contextslam::apps {
namespace {

using ::testing::HasSubstr;
using ::testing::MatchesRegex;
using ::testing::Not;

using testing::RunContextslam;
using testing::RunResult;

const std::string kSample = std::string(CONTEXTSLAM_SOURCE_DIR) + "/data/samples/intel-excerpt.clf.gz";

TEST(BenchCommandTest, PrintsTheTableForDeadReckoning) {
  const RunResult run = RunContextslam("bench " + kSample + " --method odometry --repeat 2");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("method odometry"));
  EXPECT_THAT(run.output, HasSubstr("2 runs (median)"));
  EXPECT_THAT(run.output, MatchesRegex("(.|\n)*scans processed +1000\n(.|\n)*"));
  EXPECT_THAT(run.output, MatchesRegex("(.|\n)*filter updates +-\n(.|\n)*"));
  EXPECT_THAT(run.output, MatchesRegex("(.|\n)*wall time \\(s\\) +[0-9]+\\.[0-9]+\n(.|\n)*"));
  EXPECT_THAT(run.output, MatchesRegex("(.|\n)*real-time factor \\(log / wall time\\) +[0-9]+\\.[0-9]+\n(.|\n)*"));
  EXPECT_THAT(run.output, MatchesRegex("(.|\n)*peak memory \\(MB\\) +[0-9]+\\.[0-9]\n(.|\n)*"));
}

TEST(BenchCommandTest, PassesTheParticleCountToTheFilter) {
  // The first 60 scans of the sample, mapped by the filter with 2 particles.
  testing::TempDir dir;
  const std::string sample = frontend::ReadWholeFile(kSample).value();
  std::string excerpt;
  int scans = 0;
  for (std::size_t start = 0; start < sample.size() && scans < 60;) {
    const std::size_t end = sample.find('\n', start);
    const std::string line = sample.substr(start, end - start + 1);
    if (line.rfind("FLASER", 0) == 0) ++scans;
    excerpt += line;
    start = end + 1;
  }
  const std::string log = dir.Write("short.clf", excerpt);
  const RunResult run = RunContextslam("bench " + log + " --method rbpf --particles 2 --seed 3");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("method rbpf, 2 particles, 1 thread(s), seed 3, 1 run\n"));
  EXPECT_THAT(run.output, MatchesRegex("(.|\n)*scans processed +60\n(.|\n)*"));
  EXPECT_THAT(run.output, MatchesRegex("(.|\n)*filter updates +[0-9]+\n(.|\n)*"));
  EXPECT_THAT(run.output, MatchesRegex("(.|\n)*time per update, median \\(ms\\) +[0-9]+\\.[0-9]+\n(.|\n)*"));
  EXPECT_THAT(run.output, HasSubstr("real-time factor"));
  EXPECT_THAT(run.output, Not(HasSubstr("backend")));
  // Where the mapping time went: the filter's updates, the matching between them, the final
  // refinement of the scans in between.
  for (const char* part : {"filter updates", "between-update tracking", "final refinement"}) {
    EXPECT_THAT(run.output,
                MatchesRegex(std::string("(.|\n)*    of which ") + part + " \\(s\\) +[0-9]+\\.[0-9]+\n(.|\n)*"))
        << part;
  }

  const RunResult fused = RunContextslam("bench " + log + " --method fused --particles 2");
  ASSERT_EQ(fused.exit_code, 0) << fused.output;
  EXPECT_THAT(fused.output, MatchesRegex("(.|\n)*of which backend \\(s\\) +[0-9]+\\.[0-9]+\n(.|\n)*"));
}

TEST(BenchCommandTest, MissingLogExitsNonZero) {
  EXPECT_NE(RunContextslam("bench /nonexistent/log.clf --method odometry").exit_code, 0);
}

}  // namespace
}  // namespace contextslam::apps
