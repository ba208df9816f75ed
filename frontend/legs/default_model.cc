#include "frontend/legs/default_model.h"

#include <filesystem>
#include <map>
#include <mutex>

namespace contextslam::frontend::legs {

std::string DefaultLegModelPath() {
  std::error_code error;
  const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    const std::filesystem::path installed = program.parent_path().parent_path() / "share/contextslam/legs.yml";
    if (std::filesystem::is_regular_file(installed, error)) return installed.string();
  }
  return CONTEXTSLAM_SOURCE_LEG_MODEL;
}

Result<std::shared_ptr<const LegClassifier>> LoadLegModel(const std::string& path) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const LegClassifier>> loaded;
  const std::string file = path.empty() ? DefaultLegModelPath() : path;
  const std::lock_guard<std::mutex> lock(mutex);
  if (const auto it = loaded.find(file); it != loaded.end()) return it->second;
  auto classifier = LegClassifier::Load(file);
  if (!classifier) return classifier.error();
  auto shared = std::make_shared<const LegClassifier>(std::move(classifier).value());
  loaded.emplace(file, shared);
  return shared;
}

}  // namespace contextslam::frontend::legs
