// Aisle detection, Section 3.5 of the paper, on the occupancy raster:
//  1. free space with small blobs (people, specks) filled in;
//  2. its distance transform, whose ridge is the medial axis of the free space;
//  3. straight ridge segments (probabilistic Hough) whose half width fits an aisle;
//  4. for each, a sweep along its line measuring the free width across it: an aisle is the
//     stretch where both sides end at an occupied wall and the width lies in [w_min, w_max],
//     at least l_min long (open areas fail: one side runs on past w_max);
//  5. duplicates of one corridor merged, and the context landmarks within w_min / 2 of each
//     aisle's area attached (Eq. 20).
#include "search/aisles.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace contextslam::search {
namespace {

// An aisle in pixel coordinates (x = column, y = row) before it is turned into metres.
struct Corridor {
  cv::Point2d a, b;  // ends of the centre line
  double width_cells = 0.0;
  double Length() const { return cv::norm(b - a); }
  cv::Point2d Direction() const { return (b - a) / std::max(Length(), 1e-9); }
};

// The free cells, with non-free blobs smaller than 'max_speck_cells' counted as free.
cv::Mat1b FreeMask(const GridRaster& raster, int max_speck_cells) {
  cv::Mat1b free = raster.state == kFree;
  cv::Mat1b blocked = ~free;
  cv::Mat1i labels, stats;
  cv::Mat centroids;
  const int count = cv::connectedComponentsWithStats(blocked, labels, stats, centroids, 8, CV_32S);
  for (int row = 0; row < raster.rows(); ++row) {
    for (int col = 0; col < raster.cols(); ++col) {
      const int label = labels(row, col);
      if (label > 0 && label < count && stats(label, cv::CC_STAT_AREA) <= max_speck_cells) free(row, col) = 255;
    }
  }
  return free;
}

// Cells where the distance to the nearest non-free cell is locally maximal and fits an aisle's
// half width.
cv::Mat1b AisleRidge(const cv::Mat1b& free, double min_half_cells, double max_half_cells) {
  cv::Mat1f distance;
  cv::distanceTransform(free, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  cv::Mat1f neighbourhood_max;
  cv::dilate(distance, neighbourhood_max, cv::Mat());
  cv::Mat1b ridge =
      (distance >= neighbourhood_max - 0.5f) & (distance >= min_half_cells) & (distance <= max_half_cells) & free;
  return ridge;
}

class CorridorSweeper {
 public:
  CorridorSweeper(const GridRaster& raster, const cv::Mat1b& free, const AisleOptions& options)
      : raster_(raster), free_(free) {
    const double res = raster.resolution_m;
    min_width_cells_ = options.w_min_m / res;
    max_width_cells_ = options.w_max_m / res;
    min_length_cells_ = options.l_min_m / res;
    max_gap_cells_ = static_cast<int>(std::ceil(options.max_wall_gap_m / res));
    cv::dilate(raster.state == kOccupied, occupied_near_, cv::Mat());  // walls with one-cell gaps
  }

  // The aisle along the line through 'point' with 'direction', if there is one there. The
  // line is then fitted to the corridor's middle and the sweep repeated along it, so that a
  // segment a degree or two off the corridor's axis still gives its full length.
  bool Sweep(cv::Point2d point, cv::Point2d direction, Corridor* corridor) const {
    for (int pass = 0; pass < 2; ++pass) {
      const cv::Point2d normal(-direction.y, direction.x);
      const Profile profile = Measure(point, normal);
      if (!profile.valid) return false;
      point += normal * profile.offset;  // onto the corridor's centre line
      const int forward = Extent(point, direction, normal, +1);
      const int backward = Extent(point, direction, normal, -1);
      if (forward + backward + 1 < min_length_cells_) return false;
      std::vector<cv::Point2f> middles;
      std::vector<double> widths, offsets;
      for (int s = -backward; s <= forward; ++s) {
        const Profile p = Measure(point + direction * s, normal);
        if (!p.valid) continue;
        middles.push_back(point + direction * s + normal * p.offset);
        widths.push_back(p.width), offsets.push_back(p.offset);
      }
      if (pass == 0) {
        cv::Vec4f line;  // (dx, dy, x0, y0)
        cv::fitLine(middles, line, cv::DIST_HUBER, 0, 0.01, 0.01);
        const cv::Point2d fitted(line[0], line[1]);
        direction = fitted.dot(direction) >= 0 ? fitted : -fitted;
        point = cv::Point2d(line[2], line[3]);
        continue;
      }
      const double offset = Median(offsets);
      corridor->a = point - direction * backward + normal * offset;
      corridor->b = point + direction * forward + normal * offset;
      corridor->width_cells = Median(widths);
    }
    return true;
  }

 private:
  struct Profile {
    bool valid = false;
    double width = 0.0;   // free cells across
    double offset = 0.0;  // from the sample to the middle of the free width, along the normal
  };

  bool IsFree(const cv::Point2d& p) const {
    const int col = static_cast<int>(std::lround(p.x)), row = static_cast<int>(std::lround(p.y));
    return raster_.Contains(row, col) && free_(row, col) != 0;
  }
  bool IsWall(const cv::Point2d& p) const {
    const int col = static_cast<int>(std::lround(p.x)), row = static_cast<int>(std::lround(p.y));
    return raster_.Contains(row, col) && occupied_near_(row, col) != 0;
  }

  // Walks from 'center' along 'step' to the first non-free cell: how far (cells, to the
  // boundary), and whether a wall is there (not open space, not unknown).
  bool WallDistance(const cv::Point2d& center, const cv::Point2d& step, double* distance) const {
    const int limit = static_cast<int>(max_width_cells_) + 2;
    for (int t = 1; t <= limit; ++t) {
      const cv::Point2d p = center + step * t;
      if (IsFree(p)) continue;
      *distance = t - 0.5;
      return IsWall(p) || IsWall(p + step);
    }
    return false;
  }

  Profile Measure(const cv::Point2d& center, const cv::Point2d& normal) const {
    Profile profile;
    double left = 0.0, right = 0.0;
    if (!IsFree(center) || !WallDistance(center, normal, &left) || !WallDistance(center, -normal, &right)) {
      return profile;
    }
    profile.width = left + right;
    profile.offset = (left - right) / 2.0;
    // Off centre by more than a quarter width: the line crosses the corridor at an angle.
    profile.valid = profile.width >= min_width_cells_ - 1.0 && profile.width <= max_width_cells_ + 1.0 &&
                    std::abs(profile.offset) <= std::max(2.0, profile.width / 4.0);
    return profile;
  }

  // How many cells the corridor runs from 'center' in 'sign' * 'direction' before its centre
  // line leaves free space or has lacked walls for longer than the allowed gap.
  int Extent(const cv::Point2d& center, const cv::Point2d& direction, const cv::Point2d& normal, int sign) const {
    int last_valid = 0, gap = 0;
    for (int s = 1;; ++s) {
      const cv::Point2d p = center + direction * (sign * s);
      if (!IsFree(p)) break;
      if (Measure(p, normal).valid) {
        last_valid = s, gap = 0;
      } else if (++gap > max_gap_cells_) {
        break;
      }
    }
    return last_valid;
  }

  static double Median(std::vector<double> values) {
    if (values.empty()) return 0.0;
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    return values[values.size() / 2];
  }

  const GridRaster& raster_;
  const cv::Mat1b& free_;
  cv::Mat1b occupied_near_;
  double min_width_cells_ = 0.0, max_width_cells_ = 0.0, min_length_cells_ = 0.0;
  int max_gap_cells_ = 0;
};

// Whether 'c' lies along 'kept': nearly parallel, its middle within half a width of kept's
// centre line, and overlapping it along the line.
bool SameCorridor(const Corridor& kept, const Corridor& c) {
  const cv::Point2d d = kept.Direction();
  if (std::abs(d.dot(c.Direction())) < std::cos(15.0 * CV_PI / 180.0)) return false;
  const cv::Point2d middle = (c.a + c.b) / 2.0 - kept.a;
  const double across = std::abs(middle.x * d.y - middle.y * d.x);
  if (across > std::max(kept.width_cells, c.width_cells) / 2.0) return false;
  const double t0 = (c.a - kept.a).dot(d), t1 = (c.b - kept.a).dot(d);
  const double overlap = std::min(std::max(t0, t1), kept.Length()) - std::max(std::min(t0, t1), 0.0);
  return overlap > 0.0;
}

Eigen::Vector2d ToMetres(const GridRaster& raster, const cv::Point2d& p) {
  return {(raster.origin.x + p.x + 0.5) * raster.resolution_m, (raster.origin.y + p.y + 0.5) * raster.resolution_m};
}

Aisle ToAisle(const GridRaster& raster, const Corridor& corridor) {
  Aisle aisle;
  aisle.entrance_a_m = ToMetres(raster, corridor.a);
  aisle.entrance_b_m = ToMetres(raster, corridor.b);
  aisle.width_m = corridor.width_cells * raster.resolution_m;
  aisle.length_m = (aisle.entrance_b_m - aisle.entrance_a_m).norm();
  const Eigen::Vector2d along = (aisle.entrance_b_m - aisle.entrance_a_m).normalized();
  const Eigen::Vector2d half_across = Eigen::Vector2d(-along.y(), along.x()) * aisle.width_m / 2.0;
  aisle.polygon_m = {aisle.entrance_a_m - half_across, aisle.entrance_b_m - half_across,
                     aisle.entrance_b_m + half_across, aisle.entrance_a_m + half_across};
  return aisle;
}

// Eq. 20: the landmarks whose mean lies within 'max_distance_m' of the aisle's polygon.
void AttachLandmarks(const std::vector<mapping::ContextLandmark>& landmarks, double max_distance_m, Aisle* aisle) {
  std::vector<cv::Point2f> polygon;
  for (const Eigen::Vector2d& corner : aisle->polygon_m) polygon.emplace_back(corner.x(), corner.y());
  for (std::size_t i = 0; i < landmarks.size(); ++i) {
    const cv::Point2f mean(static_cast<float>(landmarks[i].mean_m.x()), static_cast<float>(landmarks[i].mean_m.y()));
    const double signed_distance = cv::pointPolygonTest(polygon, mean, true);  // > 0 inside
    if (signed_distance >= -max_distance_m) {
      aisle->landmarks.push_back(i);
      aisle->texts.push_back(landmarks[i].text);
    }
  }
}

}  // namespace

std::vector<Aisle> DetectAisles(const GridRaster& raster, const std::vector<mapping::ContextLandmark>& landmarks,
                                const AisleOptions& options) {
  if (raster.rows() < 3 || raster.cols() < 3) return {};
  const double res = raster.resolution_m;
  const int max_speck_cells = static_cast<int>(options.max_speck_area_m2 / (res * res));
  const cv::Mat1b free = FreeMask(raster, max_speck_cells);
  const cv::Mat1b ridge = AisleRidge(free, options.w_min_m / 2.0 / res - 1.0, options.w_max_m / 2.0 / res + 1.0);

  std::vector<cv::Vec4i> segments;
  const double min_length_cells = options.l_min_m / res;
  cv::HoughLinesP(ridge, segments, 1.0, CV_PI / 180.0, static_cast<int>(min_length_cells / 4.0), min_length_cells / 3.0,
                  options.max_wall_gap_m / res);

  const CorridorSweeper sweeper(raster, free, options);
  std::vector<Corridor> candidates;
  for (const cv::Vec4i& s : segments) {
    const cv::Point2d p(s[0], s[1]), q(s[2], s[3]);
    if (cv::norm(q - p) < 1.0) continue;
    Corridor corridor;
    if (sweeper.Sweep((p + q) / 2.0, (q - p) / cv::norm(q - p), &corridor)) candidates.push_back(corridor);
  }
  // Longest first, so that each corridor is kept in its most complete sweep.
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Corridor& x, const Corridor& y) { return x.Length() > y.Length(); });
  std::vector<Corridor> corridors;
  for (const Corridor& c : candidates) {
    const bool duplicate =
        std::any_of(corridors.begin(), corridors.end(), [&](const Corridor& kept) { return SameCorridor(kept, c); });
    if (!duplicate) corridors.push_back(c);
  }
  // A fixed order (by the centre line's middle, row-major) so that equal maps give equal ids.
  std::sort(corridors.begin(), corridors.end(), [](const Corridor& x, const Corridor& y) {
    const cv::Point2d mx = (x.a + x.b) / 2.0, my = (y.a + y.b) / 2.0;
    return std::make_pair(std::round(mx.y), std::round(mx.x)) < std::make_pair(std::round(my.y), std::round(my.x));
  });

  std::vector<Aisle> aisles;
  for (const Corridor& corridor : corridors) {
    Aisle aisle = ToAisle(raster, corridor);
    aisle.id = static_cast<int>(aisles.size());
    AttachLandmarks(landmarks, options.w_min_m / 2.0, &aisle);
    aisles.push_back(std::move(aisle));
  }
  return aisles;
}

}  // namespace contextslam::search
