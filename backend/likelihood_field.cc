#include "backend/likelihood_field.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace contextslam::backend {

std::vector<float> CellDistancesToObstacles(const mapping::OccupancyGrid& grid, const mapping::CellBox& box,
                                            double occupied_log_odds) {
  const int width = box.Width(), height = box.Height();
  // distanceTransform measures the distance to the nearest zero pixel: obstacles are 0.
  cv::Mat free(height, width, CV_8UC1, cv::Scalar(255));
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      if (grid.LogOdds({box.min.x + x, box.min.y + y}) > occupied_log_odds) free.at<std::uint8_t>(y, x) = 0;
    }
  }
  cv::Mat distance_cells;
  cv::distanceTransform(free, distance_cells, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  const float* data = distance_cells.ptr<float>(0);  // a new cv::Mat is continuous
  return std::vector<float>(data, data + static_cast<std::size_t>(width) * height);
}

LikelihoodField::LikelihoodField(const mapping::OccupancyGrid& grid, double occupied_log_odds, double sigma_m)
    : inverse_resolution_(1.0 / grid.resolution()) {
  const mapping::CellBox box = grid.KnownBounds();
  if (box.empty) return;
  *this = LikelihoodField(grid, box, CellDistancesToObstacles(grid, box, occupied_log_odds), sigma_m);
}

LikelihoodField::LikelihoodField(const mapping::OccupancyGrid& grid, const mapping::CellBox& box,
                                 const std::vector<float>& distance_cells, double sigma_m)
    : inverse_resolution_(1.0 / grid.resolution()) {
  if (box.empty) return;
  min_x_ = box.min.x;
  min_y_ = box.min.y;
  width_ = box.Width();
  height_ = box.Height();
  const double cells_to_m = grid.resolution();
  const double inverse_two_sigma2 = 1.0 / (2.0 * sigma_m * sigma_m);
  values_.resize(static_cast<std::size_t>(width_) * height_);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      float& value = values_[static_cast<std::size_t>(y) * width_ + x];
      if (!grid.IsKnown({min_x_ + x, min_y_ + y})) {
        value = -1.0f;
        continue;
      }
      const double d = distance_cells[static_cast<std::size_t>(y) * width_ + x] * cells_to_m;
      value = static_cast<float>(std::exp(-d * d * inverse_two_sigma2));
    }
  }
}

LikelihoodField LikelihoodField::MaxPooled(int cells) const {
  if (cells <= 1 || values_.empty()) return *this;
  std::vector<int> offsets(static_cast<std::size_t>(cells));
  for (int i = 0; i < cells; ++i) offsets[static_cast<std::size_t>(i)] = i;
  return PooledOver(offsets);
}

LikelihoodField LikelihoodField::MaxPooledDoubled(int cells) const {
  if (values_.empty()) return *this;
  return PooledOver({0, std::max(1, cells)});
}

LikelihoodField LikelihoodField::PooledOver(const std::vector<int>& offsets) const {
  LikelihoodField pooled = *this;
  // The pooled field reaches the largest offset further down in x and y: a block starting there
  // still holds cells of this field.
  const int grow = offsets.back();
  pooled.min_x_ = min_x_ - grow;
  pooled.min_y_ = min_y_ - grow;
  pooled.width_ = width_ + grow;
  pooled.height_ = height_ + grow;
  // Separable: the block's maximum is the column-wise maximum of the row-wise maxima. Unknown
  // cells (and those beyond the field) are -1 and known ones not negative, so a plain maximum
  // keeps a block with any known cell known.
  std::vector<float> rows(static_cast<std::size_t>(pooled.width_) * height_);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < pooled.width_; ++x) {
      float m = -1.0f;
      for (int i : offsets) m = std::max(m, ValueOfCell(x - grow + i, y));
      rows[static_cast<std::size_t>(y) * pooled.width_ + x] = m;
    }
  }
  pooled.values_.assign(static_cast<std::size_t>(pooled.width_) * pooled.height_, -1.0f);
  for (int y = 0; y < pooled.height_; ++y) {
    for (int x = 0; x < pooled.width_; ++x) {
      float m = -1.0f;
      for (int i : offsets) {
        const int row = y - grow + i;
        if (row >= 0 && row < height_) m = std::max(m, rows[static_cast<std::size_t>(row) * pooled.width_ + x]);
      }
      pooled.values_[static_cast<std::size_t>(y) * pooled.width_ + x] = m;
    }
  }
  return pooled;
}

}  // namespace contextslam::backend
