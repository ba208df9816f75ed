#pragma once

#include <string>

#include "eval/world.h"
#include "frontend/input_error.h"

namespace contextslam::eval {

// Reads a world file, version 1 (DESIGN.md, "World file"), and the PGM bitmap it names
// (relative to the file's folder; a pixel below 128 is a wall). Every key is checked: an unknown
// key, a missing required one, a value of the wrong type or out of range, a missing or unreadable
// bitmap, a robot start or route point outside the bitmap or inside a wall, and a route segment
// through a wall are errors naming the file, the line and the key.
frontend::Result<World> LoadWorld(const std::string& path);

// The same on YAML text already in memory: 'name' stands for the file in errors and 'base_dir'
// is the folder the bitmap path is relative to.
frontend::Result<World> ParseWorld(const std::string& yaml_text, const std::string& name, const std::string& base_dir);

}  // namespace contextslam::eval
