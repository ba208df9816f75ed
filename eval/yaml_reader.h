#pragma once

// Reading of the project's own YAML files (worlds, studies): every key checked, every problem an
// error naming the line and the key. The readers throw YamlFileError inside the loaders only;
// ParseYaml turns it, and yaml-cpp's own exceptions, into an InputError, so no exception leaves
// the library.

#include <cstddef>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

#include "frontend/input_error.h"

namespace contextslam::eval {

struct YamlFileError {
  std::size_t line = 0;
  std::string reason;
};

std::size_t LineOf(const YAML::Node& node);  // 1-based, 0 when yaml-cpp knows none
[[noreturn]] void Fail(const YAML::Node& node, const std::string& reason);
std::string Format(double v);                                          // shortest readable form for messages
std::string Indexed(const std::string& name, std::size_t i);           // "signs[2]"
YAML::Node ListNode(const YAML::Node& node, const std::string& name);  // 'node' when it is a list

// Reads the keys of one YAML map, named 'where' in errors ("robot", "signs[2]"), and rejects
// any key outside 'allowed'.
class MapReader {
 public:
  MapReader(const YAML::Node& node, std::string where, const std::set<std::string>& allowed);

  bool Has(const std::string& key) const { return static_cast<bool>(node_[key]); }
  YAML::Node Node(const std::string& key) const;
  std::string Name(const std::string& key) const { return where_.empty() ? key : where_ + "." + key; }

  double Number(const std::string& key) const { return AsNumber(Node(key), Name(key)); }
  double Number(const std::string& key, double fallback) const { return Has(key) ? Number(key) : fallback; }
  double Positive(const std::string& key, double fallback) const;
  double NonNegative(const std::string& key, double fallback) const;
  double Probability(const std::string& key, double fallback) const;
  int Integer(const std::string& key, int fallback, int min_value, int max_value = 1000000000) const;
  bool Bool(const std::string& key, bool fallback) const;
  std::string Text(const std::string& key) const;

  static double AsNumber(const YAML::Node& n, const std::string& name);
  static bool AsBool(const YAML::Node& n, const std::string& name);
  static std::vector<double> Numbers(const YAML::Node& n, const std::string& name, std::size_t count);
  static Eigen::Vector2d Point(const YAML::Node& n, const std::string& name);

 private:
  YAML::Node node_;
  std::string where_;
};

// Parses 'text' ('name' stands for the file in errors) and calls read(root) on the root node,
// which must be a map; YamlFileError and malformed YAML become an InputError.
template <typename T, typename Read>
frontend::Result<T> ParseYaml(const std::string& text, const std::string& name, const std::string& what, Read read) {
  try {
    const YAML::Node root = YAML::Load(text);
    if (!root.IsMap()) return frontend::InputError{name, 0, what + " must be a YAML map of keys"};
    return read(root);
  } catch (const YamlFileError& e) {
    return frontend::InputError{name, e.line, e.reason};
  } catch (const YAML::Exception& e) {
    const std::size_t line = e.mark.line >= 0 ? static_cast<std::size_t>(e.mark.line) + 1 : 0;
    return frontend::InputError{name, line, "not valid YAML: " + e.msg};
  }
}

}  // namespace contextslam::eval
