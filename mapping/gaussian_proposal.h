#pragma once

#include <functional>
#include <random>
#include <string>

#include <Eigen/Core>

#include "frontend/pose2.h"

namespace contextslam::mapping {

// The Gaussian approximation of the optimal proposal (Eq. 7 and Algorithm 1, after Grisetti et
// al. 2007): poses x_s,j on a regular grid within δ of the scan-matched pose x*, each weighted
// by Pr(z|m,x)·Pr(o|K,x)·Pr(x|x_t−1,y); their weighted mean and covariance give N(μ, Σ), and the
// sum of the weights is the normaliser n_μ that multiplies the particle's weight.
struct GaussianProposalOptions {
  double linear_range_m = 0.01;  // δ in x and y
  double linear_step_m = 0.01;
  double angular_range_rad = 0.005;  // δ in heading
  double angular_step_rad = 0.005;

  // Empty when valid, else "<field> <reason>" (the field's path within this struct).
  std::string Validate() const;
};

struct GaussianProposal {
  frontend::Pose2 mean;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // over (x, y, θ)
  double log_normalizer = 0.0;                           // log n_μ, in log space: no underflow
};

// 'log_target(x)' returns log[Pr(z|m,x)·Pr(o|K,x)·Pr(x|x_t−1,y)] of a candidate pose x.
GaussianProposal ComputeGaussianProposal(const frontend::Pose2& matched, const GaussianProposalOptions& options,
                                         const std::function<double(const frontend::Pose2&)>& log_target);

// A draw from N(μ, Σ).
frontend::Pose2 SampleGaussianProposal(const GaussianProposal& proposal, std::mt19937_64& rng);

// log Σ exp(values), computed without overflow or underflow.
double LogSumExp(const std::vector<double>& values);

}  // namespace contextslam::mapping
