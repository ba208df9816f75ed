#include "apps/map_config.h"

#include <map>
#include <optional>

#include <yaml-cpp/yaml.h>

namespace contextslam::apps {
namespace {

// Calls visit(section, key, field) for every configuration field: the single list from which
// loading, printing and the report are all made.
template <typename Config, typename Visitor>
void VisitFields(Config& c, Visitor&& visit) {
  visit("log", "max_range_m", c.log.laser.max_range_m);
  visit("log", "min_range_m", c.log.laser.min_range_m);
  visit("log", "reorder_window_s", c.log.reorder_window_s);
  visit("log", "file_order", c.log.file_order);
  visit("log", "strict", c.log.strict);
  visit("log", "skip_bad_lines", c.log.skip_bad_lines);
  visit("grid", "resolution_m", c.grid.resolution_m);
  visit("grid", "log_odds_hit", c.grid.log_odds_hit);
  visit("grid", "log_odds_miss", c.grid.log_odds_miss);
  visit("grid", "log_odds_min", c.grid.log_odds_min);
  visit("grid", "log_odds_max", c.grid.log_odds_max);
  visit("insertion", "max_usable_range_m", c.insertion.max_usable_range_m);
  visit("insertion", "no_return_clear_range_m", c.insertion.no_return_clear_range_m);
  visit("insertion", "min_static_weight", c.insertion.min_static_weight);
  visit("map_image", "occupied_threshold", c.map_image.occupied_threshold);
  visit("map_image", "free_threshold", c.map_image.free_threshold);
  visit("map_image", "margin_cells", c.map_image.margin_cells);
}

}  // namespace

std::string ValidateMapConfig(const MapConfig& c) {
  if (!(c.grid.resolution_m > 0.0)) return "grid.resolution_m must be positive";
  if (!(c.log.laser.max_range_m > c.log.laser.min_range_m)) return "log.max_range_m must exceed log.min_range_m";
  if (!(c.log.reorder_window_s >= 0.0)) return "log.reorder_window_s must not be negative";
  if (!(c.grid.log_odds_hit > 0.0)) return "grid.log_odds_hit must be positive";
  if (!(c.grid.log_odds_miss < 0.0)) return "grid.log_odds_miss must be negative";
  if (!(c.grid.log_odds_min < 0.0 && c.grid.log_odds_max > 0.0)) return "grid.log_odds_min must be negative and grid.log_odds_max positive";
  if (!(c.insertion.max_usable_range_m > 0.0)) return "insertion.max_usable_range_m must be positive";
  if (!(c.insertion.no_return_clear_range_m >= 0.0)) return "insertion.no_return_clear_range_m must not be negative";
  if (!(c.map_image.free_threshold < c.map_image.occupied_threshold)) return "map_image.free_threshold must be below map_image.occupied_threshold";
  if (c.map_image.margin_cells < 0) return "map_image.margin_cells must not be negative";
  return "";
}

frontend::Result<MapConfig> LoadMapConfig(const std::string& path, const MapConfig& defaults) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    return frontend::InputError{path, 0, "cannot open configuration file"};
  } catch (const YAML::Exception& e) {
    return frontend::InputError{path, static_cast<std::size_t>(e.mark.line + 1), "not valid YAML: " + e.msg};
  }
  MapConfig config = defaults;
  if (root.IsNull()) return config;
  if (!root.IsMap()) return frontend::InputError{path, 1, "configuration must be a map of sections"};

  std::map<std::string, std::map<std::string, bool>> known;  // section -> key -> seen
  VisitFields(config, [&](const char* section, const char* key, auto&) { known[section][key] = false; });
  for (const auto& section : root) {
    const std::string name = section.first.as<std::string>();
    if (!known.count(name)) {
      return frontend::InputError{path, static_cast<std::size_t>(section.first.Mark().line + 1),
                                  "unknown configuration section '" + name + "'"};
    }
    if (!section.second.IsMap()) {
      return frontend::InputError{path, static_cast<std::size_t>(section.first.Mark().line + 1),
                                  "section '" + name + "' must be a map of keys"};
    }
    for (const auto& entry : section.second) {
      const std::string key = entry.first.as<std::string>();
      if (!known[name].count(key)) {
        return frontend::InputError{path, static_cast<std::size_t>(entry.first.Mark().line + 1),
                                    "unknown configuration key '" + name + "." + key + "'"};
      }
    }
  }
  std::optional<frontend::InputError> error;
  VisitFields(config, [&](const char* section, const char* key, auto& field) {
    if (error) return;
    // Const lookups: yaml-cpp's non-const operator[] inserts missing keys.
    const YAML::Node& const_root = root;
    const YAML::Node section_node = const_root[section];
    if (!section_node) return;
    const YAML::Node node = section_node[key];
    if (!node) return;
    try {
      field = node.template as<std::decay_t<decltype(field)>>();
    } catch (const YAML::Exception&) {
      error = frontend::InputError{path, static_cast<std::size_t>(node.Mark().line + 1),
                                   "configuration key '" + std::string(section) + "." + key +
                                       "' has a value of the wrong type: '" +
                                       node.as<std::string>("?") + "'"};
    }
  });
  if (error) return *error;
  if (const std::string invalid = ValidateMapConfig(config); !invalid.empty()) {
    return frontend::InputError{path, 0, invalid};
  }
  return config;
}

std::string MapConfigToYaml(const MapConfig& config) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  std::string open_section;
  VisitFields(config, [&](const char* section, const char* key, const auto& field) {
    if (open_section != section) {
      if (!open_section.empty()) out << YAML::EndMap;
      out << YAML::Key << section << YAML::Value << YAML::BeginMap;
      open_section = section;
    }
    out << YAML::Key << key << YAML::Value << field;
  });
  out << YAML::EndMap << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

nlohmann::json MapConfigToJson(const MapConfig& config) {
  nlohmann::json json = nlohmann::json::object();
  VisitFields(config, [&](const char* section, const char* key, const auto& field) {
    json[section][key] = field;
  });
  return json;
}

}  // namespace contextslam::apps
