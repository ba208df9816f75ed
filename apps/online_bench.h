#pragma once

#include <string>

#include "apps/bench_command.h"

namespace contextslam::apps {

// `contextslam bench LOG --online`: feeds the log to a session frame by frame, as a robot
// would, and takes a Snapshot() every 1/snapshot_hz seconds of log time. Prints a table of
// the wall time of AddFrame and of Snapshot (median, 99th percentile, maximum) and what the
// online graph did; with online_trajectory set, writes there (TUM) the pose the session gave
// for each frame right after it (the pose a Snapshot at that frame returns), for
// `contextslam eval`. Returns the process exit code.
int RunOnlineBench(const BenchCommandOptions& options);

}  // namespace contextslam::apps
