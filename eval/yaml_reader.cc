#include "eval/yaml_reader.h"

#include <cmath>
#include <sstream>

namespace contextslam::eval {

std::size_t LineOf(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? static_cast<std::size_t>(mark.line) + 1 : 0;
}

void Fail(const YAML::Node& node, const std::string& reason) { throw YamlFileError{LineOf(node), reason}; }

std::string Format(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string Indexed(const std::string& name, std::size_t i) { return name + "[" + std::to_string(i) + "]"; }

YAML::Node ListNode(const YAML::Node& node, const std::string& name) {
  if (!node.IsSequence()) Fail(node, "'" + name + "' must be a list");
  return node;
}

MapReader::MapReader(const YAML::Node& node, std::string where, const std::set<std::string>& allowed)
    : node_(node), where_(std::move(where)) {
  if (!node.IsMap()) Fail(node, "'" + where_ + "' must be a map of keys");
  std::set<std::string> seen;
  for (const auto& entry : node) {
    if (!entry.first.IsScalar())
      Fail(entry.first, "keys must be names" + (where_.empty() ? "" : " in '" + where_ + "'"));
    const std::string key = entry.first.as<std::string>();
    if (allowed.count(key) == 0) {
      Fail(entry.first, "unknown key '" + key + "'" + (where_.empty() ? "" : " in '" + where_ + "'"));
    }
    if (!seen.insert(key).second) Fail(entry.first, "key '" + Name(key) + "' is given twice");
  }
}

YAML::Node MapReader::Node(const std::string& key) const {
  const YAML::Node n = node_[key];
  if (!n) Fail(node_, "missing key '" + Name(key) + "'");
  return n;
}

double MapReader::Positive(const std::string& key, double fallback) const {
  const double v = Number(key, fallback);
  if (!(v > 0.0)) Fail(Has(key) ? Node(key) : node_, "'" + Name(key) + "' must be positive, got " + Format(v));
  return v;
}

double MapReader::NonNegative(const std::string& key, double fallback) const {
  const double v = Number(key, fallback);
  if (!(v >= 0.0)) Fail(Has(key) ? Node(key) : node_, "'" + Name(key) + "' must not be negative, got " + Format(v));
  return v;
}

double MapReader::Probability(const std::string& key, double fallback) const {
  const double v = NonNegative(key, fallback);
  if (v > 1.0) Fail(Node(key), "'" + Name(key) + "' is a probability and must be at most 1, got " + Format(v));
  return v;
}

int MapReader::Integer(const std::string& key, int fallback, int min_value, int max_value) const {
  if (!Has(key)) return fallback;
  const YAML::Node n = Node(key);
  const double v = AsNumber(n, Name(key));
  if (v != std::floor(v) || v < min_value || v > max_value) {
    Fail(n, "'" + Name(key) + "' must be an integer in " + std::to_string(min_value) + ".." +
                std::to_string(max_value) + ", got " + Format(v));
  }
  return static_cast<int>(v);
}

bool MapReader::Bool(const std::string& key, bool fallback) const {
  return Has(key) ? AsBool(Node(key), Name(key)) : fallback;
}

std::string MapReader::Text(const std::string& key) const {
  const YAML::Node n = Node(key);
  if (!n.IsScalar()) Fail(n, "'" + Name(key) + "' must be a text");
  const std::string text = n.as<std::string>();
  if (text.empty()) Fail(n, "'" + Name(key) + "' must not be empty");
  return text;
}

double MapReader::AsNumber(const YAML::Node& n, const std::string& name) {
  double v = 0.0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v)) Fail(n, "'" + name + "' must be a number");
  if (!std::isfinite(v)) Fail(n, "'" + name + "' must be finite");
  return v;
}

bool MapReader::AsBool(const YAML::Node& n, const std::string& name) {
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) Fail(n, "'" + name + "' must be true or false");
  return v;
}

std::vector<double> MapReader::Numbers(const YAML::Node& n, const std::string& name, std::size_t count) {
  if (!n.IsSequence() || n.size() != count) {
    Fail(n, "'" + name + "' must be a list of " + std::to_string(count) + " numbers");
  }
  std::vector<double> values;
  for (std::size_t i = 0; i < count; ++i) values.push_back(AsNumber(n[i], name));
  return values;
}

Eigen::Vector2d MapReader::Point(const YAML::Node& n, const std::string& name) {
  const auto v = Numbers(n, name, 2);
  return {v[0], v[1]};
}

}  // namespace contextslam::eval
