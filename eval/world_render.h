#pragma once

#include <string>

#include "eval/world.h"
#include "eval/world_population.h"

namespace contextslam::eval {

// A picture of a world for a person to check: walls black on white, each route as a coloured
// polyline numbered at its start, the robot's start (arrow) and home (H), text landmarks (blue
// dots with their text), signs (magenta bars with their texts), products (green squares with
// their tag ids) and people's paths (orange circles and walker lines). 'population' holds the
// seed's random landmarks and people (eval/world_population.h). Returns the PNG file's bytes.
std::string RenderWorldPng(const World& world, const Population& population);

}  // namespace contextslam::eval
