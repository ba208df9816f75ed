#include "backend/g2o_io.h"

#include <charconv>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>
#include <vector>

#include <Eigen/Cholesky>

#include "frontend/file_io.h"

namespace contextslam::backend {
namespace {

using frontend::InputError;
using frontend::Result;

// The whitespace-separated fields of 'line' before any '#'.
std::vector<std::string> Fields(const std::string& line) {
  std::istringstream in(line.substr(0, line.find('#')));
  std::vector<std::string> fields;
  for (std::string field; in >> field;) fields.push_back(field);
  return fields;
}

// One line's fields, read left to right; the first failure is kept as 'error'.
class FieldReader {
 public:
  explicit FieldReader(const std::vector<std::string>& fields) : fields_(fields) {}

  int Int(const char* name) {
    int value = 0;
    const std::string* f = Next(name);
    if (f == nullptr) return value;
    const auto [end, ec] = std::from_chars(f->data(), f->data() + f->size(), value);
    if (ec != std::errc() || end != f->data() + f->size())
      Fail(std::string(name) + " '" + *f + "' is not an integer id");
    return value;
  }

  double Double(const char* name) {
    double value = 0.0;
    const std::string* f = Next(name);
    if (f == nullptr) return value;
    const auto [end, ec] = std::from_chars(f->data(), f->data() + f->size(), value);
    if (ec != std::errc() || end != f->data() + f->size()) {
      Fail(std::string(name) + " '" + *f + "' is not a number");
    } else if (!std::isfinite(value)) {
      Fail(std::string(name) + " is " + *f + ", not a finite number");
    }
    return value;
  }

  // Fails when fields are left over; returns whether the line was read without error.
  bool Finish() {
    if (error_.empty() && next_ < fields_.size()) {
      Fail("unexpected extra field '" + fields_[next_] + "' (" + fields_[0] + " has " + std::to_string(next_ - 1) +
           " values)");
    }
    return error_.empty();
  }
  const std::string& error() const { return error_; }

 private:
  const std::string* Next(const char* name) {
    if (!error_.empty()) return nullptr;
    if (next_ >= fields_.size()) {
      Fail(fields_[0] + " is missing " + name);
      return nullptr;
    }
    return &fields_[next_++];
  }
  void Fail(const std::string& reason) {
    if (error_.empty()) error_ = reason;
  }

  const std::vector<std::string>& fields_;
  std::size_t next_ = 1;  // fields_[0] is the tag
  std::string error_;
};

template <typename Matrix>
bool IsPositiveDefinite(const Matrix& m) {
  return Eigen::LLT<Matrix>(m).info() == Eigen::Success;
}

enum class Kind { kSe2, kXy };

// A vertex an edge or FIX refers to, remembered with its line for the check at the end.
struct Reference {
  int id;
  std::optional<Kind> kind;  // nothing for FIX: either kind
  std::size_t line;
  std::string what;
};

void AppendNumber(double value, std::string* out) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  out->push_back(' ');
  out->append(buffer, end);
}

}  // namespace

Result<PoseGraph> ParseG2o(const std::string& text, const std::string& file_name) {
  PoseGraph graph;
  std::map<int, Kind> kinds;
  std::vector<Reference> references;
  std::istringstream in(text);
  std::size_t line_number = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    const std::vector<std::string> fields = Fields(line);
    if (fields.empty()) continue;
    const std::string& tag = fields[0];
    FieldReader read(fields);
    auto fail = [&](const std::string& reason) { return InputError{file_name, line_number, reason}; };
    auto add_vertex = [&](int id, Kind kind) { return kinds.emplace(id, kind).second; };
    if (tag == "VERTEX_SE2") {
      Se2Vertex v;
      v.id = read.Int("id");
      v.x_m = read.Double("x");
      v.y_m = read.Double("y");
      v.yaw_rad = read.Double("theta");
      if (!read.Finish()) return fail(read.error());
      if (!add_vertex(v.id, Kind::kSe2)) return fail("duplicate vertex id " + std::to_string(v.id));
      graph.poses.push_back(v);
    } else if (tag == "VERTEX_XY") {
      XyVertex v;
      v.id = read.Int("id");
      v.x_m = read.Double("x");
      v.y_m = read.Double("y");
      if (!read.Finish()) return fail(read.error());
      if (!add_vertex(v.id, Kind::kXy)) return fail("duplicate vertex id " + std::to_string(v.id));
      graph.landmarks.push_back(v);
    } else if (tag == "EDGE_SE2") {
      Se2Edge e;
      e.from_id = read.Int("from id");
      e.to_id = read.Int("to id");
      e.dx_m = read.Double("dx");
      e.dy_m = read.Double("dy");
      e.dyaw_rad = read.Double("dtheta");
      const char* names[6] = {"i11", "i12", "i13", "i22", "i23", "i33"};
      const int rows[6] = {0, 0, 0, 1, 1, 2}, cols[6] = {0, 1, 2, 1, 2, 2};
      for (int k = 0; k < 6; ++k) {
        e.information(rows[k], cols[k]) = e.information(cols[k], rows[k]) = read.Double(names[k]);
      }
      if (!read.Finish()) return fail(read.error());
      if (!IsPositiveDefinite(e.information)) return fail("EDGE_SE2 information matrix is not positive definite");
      if (e.from_id == e.to_id) return fail("EDGE_SE2 joins vertex " + std::to_string(e.from_id) + " to itself");
      const std::string what = "EDGE_SE2 " + std::to_string(e.from_id) + " " + std::to_string(e.to_id);
      references.push_back({e.from_id, Kind::kSe2, line_number, what});
      references.push_back({e.to_id, Kind::kSe2, line_number, what});
      graph.pose_edges.push_back(e);
    } else if (tag == "EDGE_SE2_XY") {
      Se2XyEdge e;
      e.pose_id = read.Int("pose id");
      e.landmark_id = read.Int("landmark id");
      e.x_m = read.Double("dx");
      e.y_m = read.Double("dy");
      e.information(0, 0) = read.Double("i11");
      e.information(0, 1) = e.information(1, 0) = read.Double("i12");
      e.information(1, 1) = read.Double("i22");
      if (!read.Finish()) return fail(read.error());
      if (!IsPositiveDefinite(e.information)) return fail("EDGE_SE2_XY information matrix is not positive definite");
      const std::string what = "EDGE_SE2_XY " + std::to_string(e.pose_id) + " " + std::to_string(e.landmark_id);
      references.push_back({e.pose_id, Kind::kSe2, line_number, what});
      references.push_back({e.landmark_id, Kind::kXy, line_number, what});
      graph.landmark_edges.push_back(e);
    } else if (tag == "FIX") {
      const int id = read.Int("id");
      if (!read.Finish()) return fail(read.error());
      references.push_back({id, std::nullopt, line_number, "FIX"});
      graph.fixed_ids.insert(id);
    } else {
      return fail("unknown tag '" + tag + "' (known: VERTEX_SE2, VERTEX_XY, EDGE_SE2, EDGE_SE2_XY, FIX)");
    }
  }
  if (kinds.empty()) return InputError{file_name, 0, "holds no vertex (VERTEX_SE2 or VERTEX_XY)"};
  for (const Reference& r : references) {
    const auto it = kinds.find(r.id);
    if (it == kinds.end()) {
      return InputError{file_name, r.line, r.what + " names vertex " + std::to_string(r.id) + ", which is not defined"};
    }
    if (r.kind && it->second != *r.kind) {
      return InputError{file_name, r.line,
                        r.what + " needs vertex " + std::to_string(r.id) + " to be a " +
                            (*r.kind == Kind::kSe2 ? "VERTEX_SE2" : "VERTEX_XY")};
    }
  }
  return graph;
}

Result<PoseGraph> ReadG2o(const std::string& path) {
  Result<std::string> text = frontend::ReadWholeFile(path);
  if (!text) return text.error();
  return ParseG2o(text.value(), path);
}

std::string FormatG2o(const PoseGraph& graph) {
  std::string out;
  for (const Se2Vertex& v : graph.poses) {
    out += "VERTEX_SE2 " + std::to_string(v.id);
    for (double x : {v.x_m, v.y_m, v.yaw_rad}) AppendNumber(x, &out);
    out += '\n';
  }
  for (const XyVertex& v : graph.landmarks) {
    out += "VERTEX_XY " + std::to_string(v.id);
    for (double x : {v.x_m, v.y_m}) AppendNumber(x, &out);
    out += '\n';
  }
  for (const Se2Edge& e : graph.pose_edges) {
    out += "EDGE_SE2 " + std::to_string(e.from_id) + " " + std::to_string(e.to_id);
    const Eigen::Matrix3d& i = e.information;
    for (double x : {e.dx_m, e.dy_m, e.dyaw_rad, i(0, 0), i(0, 1), i(0, 2), i(1, 1), i(1, 2), i(2, 2)}) {
      AppendNumber(x, &out);
    }
    out += '\n';
  }
  for (const Se2XyEdge& e : graph.landmark_edges) {
    out += "EDGE_SE2_XY " + std::to_string(e.pose_id) + " " + std::to_string(e.landmark_id);
    const Eigen::Matrix2d& i = e.information;
    for (double x : {e.x_m, e.y_m, i(0, 0), i(0, 1), i(1, 1)}) AppendNumber(x, &out);
    out += '\n';
  }
  for (int id : graph.fixed_ids) out += "FIX " + std::to_string(id) + "\n";
  return out;
}

Result<bool> WriteG2o(const std::string& path, const PoseGraph& graph) {
  return frontend::WriteFileAtomically(path, FormatG2o(graph));
}

}  // namespace contextslam::backend
