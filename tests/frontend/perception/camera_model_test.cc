#include "frontend/perception/camera_model.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/testing/temp_dir.h"

namespace contextslam::frontend::perception {
namespace {

using ::testing::HasSubstr;

CameraModel Camera() {
  CameraModel camera;
  camera.intrinsics = {500.0, 500.0, 319.5, 239.5, 640, 480};
  camera.mounting.position_m = {0.2, 0.0, 1.0};
  return camera;
}

TEST(CameraModelTest, BackProjectsTheOpticalAxisForwardOfTheMount) {
  const Eigen::Vector3d p = Camera().BackProject(319.5, 239.5, 2.0);
  EXPECT_NEAR(p.x(), 2.2, 1e-12);
  EXPECT_NEAR(p.y(), 0.0, 1e-12);
  EXPECT_NEAR(p.z(), 1.0, 1e-12);
}

TEST(CameraModelTest, RightInTheImageIsRightOfTheRobotAndDownIsDown) {
  // 250 px right of and 100 px below the principal point at 2 m: 1 m right, 0.4 m down.
  const Eigen::Vector3d p = Camera().BackProject(319.5 + 250, 239.5 + 100, 2.0);
  EXPECT_NEAR(p.x(), 2.2, 1e-12);
  EXPECT_NEAR(p.y(), -1.0, 1e-12);
  EXPECT_NEAR(p.z(), 0.6, 1e-12);
}

TEST(CameraModelTest, AMountTurnedLeftLooksAlongTheRobotsY) {
  CameraModel camera = Camera();
  camera.mounting.yaw_rad = M_PI / 2;
  const Eigen::Vector3d p = camera.BackProject(319.5, 239.5, 2.0);
  EXPECT_NEAR(p.x(), 0.2, 1e-12);
  EXPECT_NEAR(p.y(), 2.0, 1e-12);
  EXPECT_NEAR(p.z(), 1.0, 1e-12);
  // Pitched down by 30°: the axis meets the floor-ward direction.
  camera.mounting.yaw_rad = 0;
  camera.mounting.pitch_rad = M_PI / 6;
  const Eigen::Vector3d q = camera.BackProject(319.5, 239.5, 2.0);
  EXPECT_NEAR(q.x(), 0.2 + 2.0 * std::cos(M_PI / 6), 1e-12);
  EXPECT_NEAR(q.z(), 1.0 - 2.0 * std::sin(M_PI / 6), 1e-12);
}

TEST(CameraModelTest, ReadsFlatKeysWithAMount) {
  testing::TempDir dir;
  const auto read = ReadCameraModel(dir.Write("k.yaml",
                                              "fx: 525\nfy: 526\ncx: 319.5\ncy: 239.5\nwidth: 640\nheight: 480\n"
                                              "mounting: {x: 0.1, z: 1.2, yaw: 0.5}\n"));
  ASSERT_TRUE(read.ok()) << read.error().ToString();
  EXPECT_EQ(read.value().intrinsics.fx, 525);
  EXPECT_EQ(read.value().intrinsics.fy, 526);
  EXPECT_EQ(read.value().intrinsics.width, 640);
  EXPECT_EQ(read.value().mounting.position_m.z(), 1.2);
  EXPECT_EQ(read.value().mounting.yaw_rad, 0.5);
}

TEST(CameraModelTest, ReadsTheRosCameraInfoLayout) {
  testing::TempDir dir;
  const auto read =
      ReadCameraModel(dir.Write("k.yaml",
                                "image_width: 640\nimage_height: 480\ncamera_name: rgb\n"
                                "camera_matrix: {rows: 3, cols: 3, data: [525, 0, 320, 0, 524, 240, 0, 0, 1]}\n"));
  ASSERT_TRUE(read.ok()) << read.error().ToString();
  EXPECT_EQ(read.value().intrinsics.fx, 525);
  EXPECT_EQ(read.value().intrinsics.fy, 524);
  EXPECT_EQ(read.value().intrinsics.cx, 320);
  EXPECT_EQ(read.value().intrinsics.cy, 240);
  EXPECT_EQ(read.value().intrinsics.height, 480);
}

TEST(CameraModelTest, MissingOrBadFilesAndKeysAreClearErrors) {
  testing::TempDir dir;
  const auto missing = ReadCameraModel(dir.File("none.yaml"));
  ASSERT_FALSE(missing.ok());
  EXPECT_THAT(missing.error().ToString(), HasSubstr("none.yaml: no such file"));
  const auto no_fy = ReadCameraModel(dir.Write("a.yaml", "fx: 500\ncx: 1\ncy: 1\nwidth: 2\nheight: 2\n"));
  ASSERT_FALSE(no_fy.ok());
  EXPECT_THAT(no_fy.error().ToString(), HasSubstr("a.yaml: missing key 'fy'"));
  const auto text = ReadCameraModel(dir.Write("b.yaml", "fx: wide\nfy: 500\ncx: 1\ncy: 1\nwidth: 2\nheight: 2\n"));
  ASSERT_FALSE(text.ok());
  EXPECT_THAT(text.error().ToString(), HasSubstr("key 'fx' is not a number"));
  const auto corrupt = ReadCameraModel(dir.Write("c.yaml", "fx: [1, 2\n  : : {\n"));
  ASSERT_FALSE(corrupt.ok());
  EXPECT_THAT(corrupt.error().ToString(), HasSubstr("not valid YAML"));
  const auto mount = ReadCameraModel(
      dir.Write("d.yaml", "fx: 5\nfy: 5\ncx: 1\ncy: 1\nwidth: 2\nheight: 2\nmounting: {x: 1, heading: 2}\n"));
  ASSERT_FALSE(mount.ok());
  EXPECT_THAT(mount.error().ToString(), HasSubstr("unknown key 'mounting.heading'"));
  const auto negative = ReadCameraModel(dir.Write("e.yaml", "fx: -5\nfy: 5\ncx: 1\ncy: 1\nwidth: 2\nheight: 2\n"));
  ASSERT_FALSE(negative.ok());
  EXPECT_THAT(negative.error().ToString(), HasSubstr("must be positive"));
}

}  // namespace
}  // namespace contextslam::frontend::perception
