#pragma once

#include <memory>
#include <string>

#include "frontend/input_error.h"
#include "frontend/legs/leg_classifier.h"

namespace contextslam::frontend::legs {

// Where the shipped leg model is: share/contextslam/legs.yml beside the program's folder when
// installed there, else data/models/legs.yml of the source tree the program was built from.
std::string DefaultLegModelPath();

// LegClassifier::Load of 'path' ("" for DefaultLegModelPath()), read once per process and path
// and then shared (every session of a study uses the same model).
Result<std::shared_ptr<const LegClassifier>> LoadLegModel(const std::string& path);

}  // namespace contextslam::frontend::legs
