#pragma once

#include <random>
#include <vector>

#include "eval/world.h"

namespace contextslam::eval {

// The concrete things of a world for one seed: every text landmark (the listed ones, one per
// sign text at the sign, and random_landmarks on walls) and every person (the listed ones and
// random_people circle movers).
struct Population {
  std::vector<TextLandmark> landmarks;
  std::vector<PersonPath> people;
};

// How far (metres) a random person's path keeps from walls: half the leg separation plus a leg.
constexpr double kPersonClearanceM = 0.25;

// Places the random elements of 'world' with 'rng'. Random landmarks are unique texts of
// random_landmarks.length characters (eval/context_camera.h kTextAlphabet, distinct from all
// other texts) at the centres of free cells next to a wall, at a height uniform in [1, 2] m.
// Random people are circle movers of radius and speed uniform in (0, max] whose whole circle
// keeps kPersonClearanceM from walls; both use only the free space reachable from the robot's
// start. A person that fits nowhere after many tries is left out.
Population PopulateWorld(const World& world, std::mt19937_64& rng);

}  // namespace contextslam::eval
