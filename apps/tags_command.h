#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace contextslam::apps {

struct TagsCommandOptions {
  std::string image;
  double tag_size_m = 0.0;  // side of the black square; with intrinsics, gives poses
  std::string intrinsics;
  bool json = false;
};

// Adds the `tags` subcommand to 'app'; when it is chosen, RunTagsCommand(*options) runs it.
CLI::App* AddTagsCommand(CLI::App& app, TagsCommandOptions* options);

// Prints the tag36h11 AprilTags in an image: id, corners, decision margin, and the pose in the
// camera's optical frame when the tag size and intrinsics are given. Returns the exit code.
int RunTagsCommand(const TagsCommandOptions& options);

}  // namespace contextslam::apps
