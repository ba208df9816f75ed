#pragma once

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace contextslam::testing {

// A fresh folder under the system's temporary directory, removed with everything in it when
// the object goes out of scope.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "contextslam-test-XXXXXX").string();
    path_ = mkdtemp(pattern.data());
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::string File(const std::string& name) const { return (path_ / name).string(); }

  // Writes 'content' to 'name' inside the folder and returns its path.
  std::string Write(const std::string& name, const std::string& content) const {
    std::ofstream(File(name), std::ios::binary) << content;
    return File(name);
  }

 private:
  std::filesystem::path path_;
};

// The shared datasets folder (../shared/data beside the checkout), or "" when it is absent.
inline std::string SharedDataDir() {
#ifdef CONTEXTSLAM_SHARED_DATA_DIR
  if (std::filesystem::is_directory(CONTEXTSLAM_SHARED_DATA_DIR)) return CONTEXTSLAM_SHARED_DATA_DIR;
#endif
  return "";
}

}  // namespace contextslam::testing
