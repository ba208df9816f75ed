#pragma once

#include <cmath>
#include <vector>

#include <ceres/cost_function.h>
#include <gtest/gtest.h>
#include <Eigen/Core>

namespace contextslam::backend::testing {

inline double DegToRad(double deg) { return deg * M_PI / 180.0; }

// The residuals of 'cost' at 'parameters' (one pointer per block).
inline Eigen::VectorXd Residuals(const ceres::CostFunction& cost, const std::vector<const double*>& parameters) {
  Eigen::VectorXd r(cost.num_residuals());
  EXPECT_TRUE(cost.Evaluate(parameters.data(), r.data(), nullptr));
  return r;
}

// Expects the residuals and every Jacobian entry of 'actual' (autodiff) to agree with
// 'expected' (numeric differences) within 'tolerance' at 'parameters'.
inline void ExpectSameJacobians(const ceres::CostFunction& actual, const ceres::CostFunction& expected,
                                const std::vector<const double*>& parameters, double tolerance) {
  ASSERT_EQ(actual.num_residuals(), expected.num_residuals());
  ASSERT_EQ(actual.parameter_block_sizes(), expected.parameter_block_sizes());
  const int m = actual.num_residuals();
  const std::vector<int32_t>& sizes = actual.parameter_block_sizes();
  std::vector<std::vector<double>> jac_a, jac_e;
  std::vector<double*> ptr_a, ptr_e;
  for (int32_t size : sizes) {
    jac_a.emplace_back(m * size);
    jac_e.emplace_back(m * size);
  }
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    ptr_a.push_back(jac_a[k].data());
    ptr_e.push_back(jac_e[k].data());
  }
  Eigen::VectorXd r_a(m), r_e(m);
  ASSERT_TRUE(actual.Evaluate(parameters.data(), r_a.data(), ptr_a.data()));
  ASSERT_TRUE(expected.Evaluate(parameters.data(), r_e.data(), ptr_e.data()));
  for (int i = 0; i < m; ++i) EXPECT_NEAR(r_a(i), r_e(i), 1e-12) << "residual " << i;
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    for (int i = 0; i < m * sizes[k]; ++i) {
      EXPECT_NEAR(jac_a[k][i], jac_e[k][i], tolerance)
          << "block " << k << ", row " << i / sizes[k] << ", column " << i % sizes[k];
    }
  }
}

}  // namespace contextslam::backend::testing
