#include "mapping/gaussian_proposal.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Cholesky>

namespace contextslam::mapping {

double LogSumExp(const std::vector<double>& values) {
  if (values.empty()) return -std::numeric_limits<double>::infinity();
  const double top = *std::max_element(values.begin(), values.end());
  if (!std::isfinite(top)) return top;
  double sum = 0.0;
  for (const double v : values) sum += std::exp(v - top);
  return top + std::log(sum);
}

GaussianProposal ComputeGaussianProposal(const frontend::Pose2& matched, const GaussianProposalOptions& options,
                                         const std::function<double(const frontend::Pose2&)>& log_target) {
  // Offsets from x* (heading kept unwrapped relative to x*, so the mean does not jump at ±π).
  std::vector<Eigen::Vector3d> offsets;
  const double eps = 1e-9;
  for (double dx = -options.linear_range_m; dx <= options.linear_range_m + eps; dx += options.linear_step_m) {
    for (double dy = -options.linear_range_m; dy <= options.linear_range_m + eps; dy += options.linear_step_m) {
      for (double dt = -options.angular_range_rad; dt <= options.angular_range_rad + eps;
           dt += options.angular_step_rad) {
        offsets.emplace_back(dx, dy, dt);
      }
    }
  }
  std::vector<double> log_weights(offsets.size());
  for (std::size_t j = 0; j < offsets.size(); ++j) {
    log_weights[j] = log_target(frontend::Pose2(matched.x_m + offsets[j].x(), matched.y_m + offsets[j].y(),
                                                matched.theta_rad + offsets[j].z()));
  }
  GaussianProposal proposal;
  proposal.log_normalizer = LogSumExp(log_weights);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  std::vector<double> weights(offsets.size());
  for (std::size_t j = 0; j < offsets.size(); ++j) {
    weights[j] = std::exp(log_weights[j] - proposal.log_normalizer);  // normalised, sums to 1
    mean += weights[j] * offsets[j];
  }
  for (std::size_t j = 0; j < offsets.size(); ++j) {
    const Eigen::Vector3d d = offsets[j] - mean;
    proposal.covariance += weights[j] * d * d.transpose();
  }
  proposal.mean = frontend::Pose2(matched.x_m + mean.x(), matched.y_m + mean.y(), matched.theta_rad + mean.z());
  return proposal;
}

frontend::Pose2 SampleGaussianProposal(const GaussianProposal& proposal, std::mt19937_64& rng) {
  // A tiny jitter keeps the factorisation defined when one sample took all the weight.
  const Eigen::Matrix3d sigma = proposal.covariance + Eigen::Matrix3d::Identity() * 1e-12;
  const Eigen::Matrix3d l = sigma.llt().matrixL();
  std::normal_distribution<double> gaussian(0.0, 1.0);
  const Eigen::Vector3d z(gaussian(rng), gaussian(rng), gaussian(rng));
  const Eigen::Vector3d d = l * z;
  return {proposal.mean.x_m + d.x(), proposal.mean.y_m + d.y(), proposal.mean.theta_rad + d.z()};
}

std::string GaussianProposalOptions::Validate() const {
  if (!(linear_range_m >= 0.0)) return "linear_range_m must not be negative";
  if (!(linear_step_m > 0.0)) return "linear_step_m must be positive";
  if (!(angular_range_rad >= 0.0)) return "angular_range_rad must not be negative";
  if (!(angular_step_rad > 0.0)) return "angular_step_rad must be positive";
  return "";
}

}  // namespace contextslam::mapping
