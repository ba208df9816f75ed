#include "eval/world_loader.h"

#include <cmath>
#include <filesystem>
#include <set>

#include <yaml-cpp/yaml.h>

#include "eval/yaml_reader.h"
#include "frontend/file_io.h"
#include "frontend/pgm_reader.h"

namespace contextslam::eval {
namespace {

// Plausibility limits of a world: beyond them a number is a typo that would make the simulator
// allocate without bound, run for hours or write a log `map` cannot read.
constexpr int kMaxBeams = 100000;           // as many as a CARMEN laser line may hold
constexpr int kMaxRandomObjects = 10000;    // random landmarks, random people
constexpr int kMaxTextLength = 64;          // characters of a random landmark's text
constexpr double kMaxOdometryAlpha = 10.0;  // noise ten times the motion
constexpr double kMaxRangeM = 10000.0;      // sensor ranges
constexpr double kMaxSigmaM = 100.0;        // noise of a range, metres

// 'value' of the key 'name' of 'reader', failed on when beyond 'max_value'.
double AtMost(const MapReader& reader, const std::string& key, double value, double max_value) {
  if (value > max_value) {
    Fail(reader.Has(key) ? reader.Node(key) : YAML::Node(),
         "'" + reader.Name(key) + "' must be at most " + std::to_string(max_value) + ", got " + std::to_string(value));
  }
  return value;
}

std::string PointText(const Eigen::Vector2d& p) { return "(" + Format(p.x()) + ", " + Format(p.y()) + ")"; }

WallBitmap ReadBitmap(const YAML::Node& node, const std::string& image, const std::string& base_dir,
                      double resolution_m, const Eigen::Vector2d& origin_m) {
  const std::filesystem::path path = std::filesystem::path(base_dir) / image;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    Fail(node, "image '" + path.string() + "' does not exist or is not a file");
  }
  const auto pixels = frontend::ReadPgm(path.string());
  if (!pixels)
    Fail(node, "image '" + path.string() + "' is not a readable bitmap (PGM expected): " + pixels.error().reason);
  WallBitmap walls;
  walls.width = pixels.value().width;
  walls.height = pixels.value().height;
  walls.resolution_m = resolution_m;
  walls.origin_m = origin_m;
  walls.occupied.assign(static_cast<std::size_t>(walls.width) * walls.height, 0);
  for (int iy = 0; iy < walls.height; ++iy) {
    const std::uint8_t* row = &pixels.value().pixels[static_cast<std::size_t>(walls.height - 1 - iy) * walls.width];
    for (int ix = 0; ix < walls.width; ++ix) {
      walls.occupied[static_cast<std::size_t>(iy) * walls.width + ix] = row[ix] < 128 ? 1 : 0;
    }
  }
  return walls;
}

// A free position: inside the bitmap and not in a wall.
void CheckFree(const WallBitmap& walls, const YAML::Node& node, const std::string& name, const Eigen::Vector2d& p) {
  if (!walls.IsInside(p)) Fail(node, "'" + name + "' " + PointText(p) + " is outside the bitmap");
  if (walls.IsWall(p)) Fail(node, "'" + name + "' " + PointText(p) + " is inside a wall");
}

void CheckInside(const WallBitmap& walls, const YAML::Node& node, const std::string& name, const Eigen::Vector2d& p) {
  if (!walls.IsInside(p)) Fail(node, "'" + name + "' " + PointText(p) + " is outside the bitmap");
}

// The straight segment a -> b crosses no wall cell (sampled every quarter cell).
void CheckSegmentFree(const WallBitmap& walls, const YAML::Node& node, const std::string& name,
                      const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const double length = (b - a).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(length / (0.25 * walls.resolution_m))));
  for (int i = 0; i <= steps; ++i) {
    const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / steps);
    if (walls.IsWall(p)) {
      Fail(node, "'" + name + "': the segment " + PointText(a) + " -> " + PointText(b) + " passes through a wall at " +
                     PointText(p));
    }
  }
}

void ReadRobot(const YAML::Node& node, const WallBitmap& walls, RobotSettings* robot) {
  const MapReader r(node, "robot", {"start", "home", "radius", "speed"});
  const auto start = MapReader::Numbers(r.Node("start"), "robot.start", 3);
  robot->start = frontend::Pose2(start[0], start[1], start[2]);
  CheckFree(walls, r.Node("start"), "robot.start", robot->start.Translation());
  robot->home_m = r.Has("home") ? MapReader::Point(r.Node("home"), "robot.home") : robot->start.Translation();
  CheckFree(walls, r.Has("home") ? r.Node("home") : r.Node("start"), "robot.home", robot->home_m);
  robot->radius_m = r.Positive("radius", robot->radius_m);
  robot->speed_mps = r.Positive("speed", robot->speed_mps);
}

void ReadRoutes(const YAML::Node& node, const WallBitmap& walls, World* world) {
  ListNode(node, "routes");
  for (std::size_t k = 0; k < node.size(); ++k) {
    const std::string name = Indexed("routes", k);
    const YAML::Node route = ListNode(node[k], name);
    if (route.size() == 0) Fail(route, "'" + name + "' has no waypoints");
    std::vector<Eigen::Vector2d> points;
    for (std::size_t i = 0; i < route.size(); ++i) {
      const std::string point_name = Indexed(name, i);
      points.push_back(MapReader::Point(route[i], point_name));
      CheckFree(walls, route[i], point_name, points.back());
      if (i > 0) CheckSegmentFree(walls, route[i], point_name, points[i - 1], points[i]);
    }
    world->routes.push_back(std::move(points));
  }
}

void ReadLandmarks(const YAML::Node& node, const WallBitmap& walls, World* world) {
  ListNode(node, "landmarks");
  for (std::size_t i = 0; i < node.size(); ++i) {
    const MapReader r(node[i], Indexed("landmarks", i), {"text", "x", "y", "z"});
    TextLandmark l;
    l.text = r.Text("text");
    l.position_m = {r.Number("x"), r.Number("y"), r.Number("z", 1.5)};
    CheckInside(walls, node[i], r.Name("x, y"), l.position_m.head<2>());
    world->landmarks.push_back(l);
  }
}

void ReadSigns(const YAML::Node& node, const WallBitmap& walls, World* world) {
  ListNode(node, "signs");
  for (std::size_t i = 0; i < node.size(); ++i) {
    const MapReader r(node[i], Indexed("signs", i), {"x", "y", "z", "yaw", "texts"});
    Sign s;
    s.position_m = {r.Number("x"), r.Number("y"), r.Number("z", 2.7)};
    s.yaw_rad = r.Number("yaw", 0.0);
    CheckInside(walls, node[i], r.Name("x, y"), s.position_m.head<2>());
    const YAML::Node texts = ListNode(r.Node("texts"), r.Name("texts"));
    if (texts.size() == 0) Fail(texts, "'" + r.Name("texts") + "' must list at least one text");
    for (std::size_t t = 0; t < texts.size(); ++t) {
      if (!texts[t].IsScalar() || texts[t].as<std::string>().empty()) {
        Fail(texts[t], "'" + Indexed(r.Name("texts"), t) + "' must be a non-empty text");
      }
      s.texts.push_back(texts[t].as<std::string>());
    }
    world->signs.push_back(s);
  }
}

void ReadProducts(const YAML::Node& node, const WallBitmap& walls, World* world) {
  ListNode(node, "products");
  std::set<int> tags;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const MapReader r(node[i], Indexed("products", i), {"name", "category", "tag", "x", "y"});
    Product p;
    p.name = r.Text("name");
    p.category = r.Text("category");
    r.Node("tag");
    p.tag = r.Integer("tag", 0, 0);
    if (!tags.insert(p.tag).second)
      Fail(r.Node("tag"), "'" + r.Name("tag") + "' " + std::to_string(p.tag) + " is used twice");
    p.position_m = {r.Number("x"), r.Number("y")};
    CheckInside(walls, node[i], r.Name("x, y"), p.position_m);
    world->products.push_back(p);
  }
}

void ReadPeople(const YAML::Node& node, const WallBitmap& walls, World* world) {
  ListNode(node, "people");
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string name = Indexed("people", i);
    if (!node[i].IsMap() || !node[i]["type"]) Fail(node[i], "'" + name + "' needs a 'type' (circle or walker)");
    const std::string type = node[i]["type"].as<std::string>();
    PersonPath p;
    if (type == "circle") {
      const MapReader r(node[i], name, {"type", "center", "radius", "speed", "phase"});
      p.type = PersonPath::Type::kCircle;
      p.center_m = MapReader::Point(r.Node("center"), r.Name("center"));
      CheckInside(walls, r.Node("center"), r.Name("center"), p.center_m);
      r.Node("radius");
      p.radius_m = r.Positive("radius", 0.0);
      r.Node("speed");
      p.speed_mps = r.Positive("speed", 0.0);
      p.phase_rad = r.Number("phase", 0.0);
    } else if (type == "walker") {
      const MapReader r(node[i], name, {"type", "waypoints", "speed"});
      p.type = PersonPath::Type::kWalker;
      const YAML::Node points = ListNode(r.Node("waypoints"), r.Name("waypoints"));
      if (points.size() < 2) Fail(points, "'" + r.Name("waypoints") + "' needs at least two points");
      for (std::size_t k = 0; k < points.size(); ++k) {
        p.waypoints_m.push_back(MapReader::Point(points[k], Indexed(r.Name("waypoints"), k)));
        CheckInside(walls, points[k], Indexed(r.Name("waypoints"), k), p.waypoints_m.back());
      }
      r.Node("speed");
      p.speed_mps = r.Positive("speed", 0.0);
    } else {
      Fail(node[i]["type"], "'" + name + ".type' must be 'circle' or 'walker', got '" + type + "'");
    }
    world->people.push_back(p);
  }
}

void ReadSensors(const YAML::Node& node, SensorSettings* s) {
  const MapReader r(node, "sensors", {"lidar", "odometry", "context", "product_camera"});
  if (r.Has("lidar")) {
    const MapReader l(r.Node("lidar"), "sensors.lidar", {"fov", "beams", "max_range", "sigma", "rate"});
    s->lidar.fov_rad = l.Positive("fov", s->lidar.fov_rad);
    if (s->lidar.fov_rad > 2.0 * M_PI + 1e-9) Fail(l.Node("fov"), "'sensors.lidar.fov' must be at most 2 pi");
    s->lidar.beams = l.Integer("beams", s->lidar.beams, 1, kMaxBeams);
    s->lidar.max_range_m = AtMost(l, "max_range", l.Positive("max_range", s->lidar.max_range_m), kMaxRangeM);
    s->lidar.sigma_m = AtMost(l, "sigma", l.NonNegative("sigma", s->lidar.sigma_m), kMaxSigmaM);
    s->lidar.rate_hz = l.Positive("rate", s->lidar.rate_hz);
  }
  if (r.Has("odometry")) {
    const MapReader o(r.Node("odometry"), "sensors.odometry", {"alpha"});
    if (o.Has("alpha")) {
      const auto alpha = MapReader::Numbers(o.Node("alpha"), "sensors.odometry.alpha", 4);
      for (int i = 0; i < 4; ++i) {
        if (!(alpha[i] >= 0.0 && alpha[i] <= kMaxOdometryAlpha)) {
          Fail(o.Node("alpha"), "'sensors.odometry.alpha' values must be in 0.." + std::to_string(kMaxOdometryAlpha));
        }
        s->odometry.alpha[i] = alpha[i];
      }
    }
  }
  if (r.Has("context")) {
    const MapReader c(r.Node("context"), "sensors.context",
                      {"max_range", "max_bearing", "sigma_r", "sigma_theta", "rate", "false_rate", "misread_rate"});
    s->context.max_range_m = AtMost(c, "max_range", c.Positive("max_range", s->context.max_range_m), kMaxRangeM);
    s->context.max_bearing_rad = c.Positive("max_bearing", s->context.max_bearing_rad);
    s->context.sigma_r_m = AtMost(c, "sigma_r", c.NonNegative("sigma_r", s->context.sigma_r_m), kMaxSigmaM);
    s->context.sigma_theta_rad =
        AtMost(c, "sigma_theta", c.NonNegative("sigma_theta", s->context.sigma_theta_rad), M_PI);
    s->context.rate_hz = c.Positive("rate", s->context.rate_hz);
    s->context.false_rate = c.Probability("false_rate", s->context.false_rate);
    s->context.misread_rate = c.Probability("misread_rate", s->context.misread_rate);
  }
  if (r.Has("product_camera")) {
    const MapReader p(r.Node("product_camera"), "sensors.product_camera", {"max_range", "max_bearing"});
    s->product_camera.max_range_m = p.Positive("max_range", s->product_camera.max_range_m);
    s->product_camera.max_bearing_rad = p.Positive("max_bearing", s->product_camera.max_bearing_rad);
  }
}

World ReadWorld(const YAML::Node& root, const std::string& base_dir) {
  const MapReader r(root, "",
                    {"version", "image", "resolution", "origin", "robot", "routes", "landmarks", "random_landmarks",
                     "signs", "products", "people", "random_people", "sensors"});
  const YAML::Node version = r.Node("version");
  if (!version.IsScalar() || version.as<std::string>() != "1") {
    Fail(version, "'version' must be 1, got '" + (version.IsScalar() ? version.as<std::string>() : "?") + "'");
  }
  World world;
  world.image = r.Text("image");
  r.Node("resolution");
  const double resolution_m = r.Positive("resolution", 0.0);
  const Eigen::Vector2d origin = MapReader::Point(r.Node("origin"), "origin");
  world.walls = ReadBitmap(r.Node("image"), world.image, base_dir, resolution_m, origin);
  ReadRobot(r.Node("robot"), world.walls, &world.robot);
  if (r.Has("routes")) ReadRoutes(r.Node("routes"), world.walls, &world);
  if (r.Has("landmarks")) ReadLandmarks(r.Node("landmarks"), world.walls, &world);
  if (r.Has("random_landmarks")) {
    const MapReader l(r.Node("random_landmarks"), "random_landmarks", {"count", "length"});
    world.random_landmarks.count = l.Integer("count", 0, 0, kMaxRandomObjects);
    world.random_landmarks.length = l.Integer("length", world.random_landmarks.length, 1, kMaxTextLength);
  }
  if (r.Has("signs")) ReadSigns(r.Node("signs"), world.walls, &world);
  if (r.Has("products")) ReadProducts(r.Node("products"), world.walls, &world);
  if (r.Has("people")) ReadPeople(r.Node("people"), world.walls, &world);
  if (r.Has("random_people")) {
    const MapReader p(r.Node("random_people"), "random_people", {"count", "max_radius", "max_speed"});
    world.random_people.count = p.Integer("count", 0, 0, kMaxRandomObjects);
    world.random_people.max_radius_m = p.Positive("max_radius", world.random_people.max_radius_m);
    world.random_people.max_speed_mps = p.Positive("max_speed", world.random_people.max_speed_mps);
  }
  if (r.Has("sensors")) ReadSensors(r.Node("sensors"), &world.sensors);
  return world;
}

}  // namespace

frontend::Result<World> ParseWorld(const std::string& yaml_text, const std::string& name, const std::string& base_dir) {
  return ParseYaml<World>(yaml_text, name, "a world file", [&](const YAML::Node& root) {
    World world = ReadWorld(root, base_dir);
    world.file = name;
    world.name = std::filesystem::path(name).stem().string();
    return world;
  });
}

frontend::Result<World> LoadWorld(const std::string& path) {
  auto text = frontend::ReadWholeFile(path);
  if (!text) return text.error();
  const std::string base_dir = std::filesystem::path(path).parent_path().string();
  return ParseWorld(text.value(), path, base_dir.empty() ? "." : base_dir);
}

}  // namespace contextslam::eval
