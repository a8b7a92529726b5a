// Reading every PCD flavour (ascii, binary, binary_compressed; organized or not; with and
// without rgb/rgba/label; float and double) and PLY; the error cases; the PCD writer's round trip.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>

#include "tabula/perception/point_cloud.hpp"

namespace tabula::perception {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

class CloudIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("tabula_cloud_io_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return dir_ / name;
  }
  std::string error_of(const fs::path& path) {
    try {
      (void)read_cloud(path);
    } catch (const CloudError& e) {
      return e.what();
    }
    return "no error";
  }
  fs::path dir_;
};

const std::string kAsciiHeader =
    "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";

TEST_F(CloudIo, ReadsAsciiUnorganizedWithNaN) {
  const fs::path p = write("a.pcd", kAsciiHeader +
                                        "WIDTH 3\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\n"
                                        "DATA ascii\n0.1 0.2 0.9\nnan nan nan\n-0.5 0 1.25\n");
  const PointCloud c = read_cloud(p);
  EXPECT_EQ(c.width, 3);
  EXPECT_EQ(c.height, 1);
  EXPECT_FALSE(c.organized());
  ASSERT_EQ(c.size(), 3u);
  EXPECT_FLOAT_EQ(c.points[0].z(), 0.9f);
  EXPECT_FALSE(is_valid(c.points[1]));
  EXPECT_FLOAT_EQ(c.points[2].x(), -0.5f);
  EXPECT_EQ(count_valid(c), 2u);
  EXPECT_TRUE(c.rgb.empty());
  EXPECT_TRUE(c.label.empty());
  EXPECT_FALSE(c.has_pose());
}

TEST_F(CloudIo, ReadsDoubleCoordinatesAndLabels) {
  const fs::path p = write(
      "d.pcd",
      "VERSION 0.7\nFIELDS label x y z\nSIZE 4 8 8 8\nTYPE U F F F\nCOUNT 1 1 1 1\n"
      "WIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n7 1 2 3\n21 4 5 6\n");
  const PointCloud c = read_cloud(p);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.points[1], Eigen::Vector3f(4, 5, 6));
  ASSERT_EQ(c.label.size(), 2u);
  EXPECT_EQ(c.label[0], 7u);
  EXPECT_EQ(c.label[1], 21u);
}

TEST_F(CloudIo, BinaryRoundTripKeepsOrganizationColourLabelAndPose) {
  PointCloud c;
  c.width = 3;
  c.height = 2;
  for (int i = 0; i < 6; ++i) c.points.emplace_back(0.1f * i, -0.2f, 1.0f + 0.01f * i);
  c.points[4].setConstant(std::numeric_limits<float>::quiet_NaN());
  c.rgb = {0x112233, 0x445566, 0x778899, 0xAABBCC, 0xDDEEFF, 0x000001};
  c.label = {0, 1, 2, 2, 0, 3};
  c.X_WC = geometry::pose_from_xyz_rpy({0.1, -0.2, 1.3}, {-2.0, 0.1, 0.3});
  write_pcd(dir_ / "b.pcd", c);
  const PointCloud r = read_cloud(dir_ / "b.pcd");
  EXPECT_EQ(r.width, 3);
  EXPECT_EQ(r.height, 2);
  EXPECT_TRUE(r.organized());
  ASSERT_EQ(r.size(), 6u);
  EXPECT_EQ(r.points[5], c.points[5]);
  EXPECT_FALSE(is_valid(r.points[4]));
  EXPECT_EQ(r.rgb, c.rgb);
  EXPECT_EQ(r.label, c.label);
  EXPECT_TRUE(r.has_pose());
  EXPECT_TRUE(r.X_WC.isApprox(c.X_WC, 1e-6));
}

TEST_F(CloudIo, ReadsBinaryCompressedRgbaOrganized) {
  pcl::PointCloud<pcl::PointXYZRGBA> pc(4, 2);  // width 4, height 2
  for (std::size_t i = 0; i < pc.size(); ++i) {
    pc[i].x = 0.01f * static_cast<float>(i);
    pc[i].y = 0.0f;
    pc[i].z = 0.8f;
    pc[i].rgba = 0xFF000000u | static_cast<std::uint32_t>(i);
  }
  pc[3].x = pc[3].y = pc[3].z = std::numeric_limits<float>::quiet_NaN();
  pc.is_dense = false;
  ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed((dir_ / "c.pcd").string(), pc), 0);
  const PointCloud r = read_cloud(dir_ / "c.pcd");
  EXPECT_EQ(r.width, 4);
  EXPECT_EQ(r.height, 2);
  EXPECT_EQ(count_valid(r), 7u);
  ASSERT_EQ(r.rgb.size(), 8u);
  EXPECT_EQ(r.rgb[5], 5u);
  EXPECT_FLOAT_EQ(r.points[6].x(), 0.06f);
}

// Found by fuzzing: PCL copies what the header implies out of a buffer of the stated size.
TEST_F(CloudIo, CompressedDataOfTheWrongSizeIsAnError) {
  pcl::PointCloud<pcl::PointXYZRGBA> pc(4, 2);
  for (std::size_t i = 0; i < pc.size(); ++i) pc[i].z = 1.0f;
  ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed((dir_ / "c.pcd").string(), pc), 0);
  std::ifstream in(dir_ / "c.pcd", std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t count = text.find("COUNT 1 1 1 1");
  ASSERT_NE(count, std::string::npos);
  text.replace(count, 13, "COUNT 1 1 1 2");
  const fs::path p = write("bad.pcd", text);
  EXPECT_EQ(error_of(p),
            p.string() + ": malformed: the compressed data holds 128 bytes, the header announces 160");
}

TEST_F(CloudIo, ReadsPackedFloatRgb) {
  pcl::PointCloud<pcl::PointXYZRGB> pc;
  pcl::PointXYZRGB p;
  p.x = 1;
  p.y = 2;
  p.z = 3;
  p.r = 0x12;
  p.g = 0x34;
  p.b = 0x56;
  pc.push_back(p);
  ASSERT_EQ(pcl::io::savePCDFileBinary((dir_ / "rgb.pcd").string(), pc), 0);
  const PointCloud r = read_cloud(dir_ / "rgb.pcd");
  ASSERT_EQ(r.rgb.size(), 1u);
  EXPECT_EQ(r.rgb[0], 0x123456u);
}

TEST_F(CloudIo, ReadsPly) {
  const fs::path p = write("m.ply",
                           "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n"
                           "property float y\nproperty float z\nend_header\n0 0 1\n0.5 0.25 2\n");
  const PointCloud r = read_cloud(p);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r.points[1], Eigen::Vector3f(0.5f, 0.25f, 2.0f));
}

TEST_F(CloudIo, RecognisesCloudFilesByExtension) {
  EXPECT_TRUE(is_cloud_file("a/b.pcd"));
  EXPECT_TRUE(is_cloud_file("B.PLY"));
  EXPECT_FALSE(is_cloud_file("scene.json"));
  EXPECT_FALSE(is_cloud_file("pcd"));
}

TEST_F(CloudIo, MissingFileNamesTheFileAndTheReason) {
  EXPECT_EQ(error_of(dir_ / "none.pcd"),
            (dir_ / "none.pcd").string() + ": cannot read: No such file or directory");
}

TEST_F(CloudIo, DirectoryIsRefused) {
  fs::create_directories(dir_ / "d.pcd");
  EXPECT_EQ(error_of(dir_ / "d.pcd"), (dir_ / "d.pcd").string() + ": cannot read: Is a directory");
}

TEST_F(CloudIo, GarbageIsNotAPcd) {
  const fs::path p = write("g.pcd", "hello world\n");
  EXPECT_EQ(error_of(p), p.string() + ": not a readable PCD file (no FIELDS)");
}

TEST_F(CloudIo, EmptyCloudIsAnError) {
  const fs::path p = write("e.pcd", kAsciiHeader +
                                        "WIDTH 0\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 0\n"
                                        "DATA ascii\n");
  EXPECT_EQ(error_of(p), p.string() + ": no points");
}

TEST_F(CloudIo, AllNaNCloudIsAnError) {
  const fs::path p = write("n.pcd", kAsciiHeader +
                                        "WIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\n"
                                        "DATA ascii\nnan nan nan\nnan nan nan\n");
  EXPECT_EQ(error_of(p), p.string() + ": no valid point (all 2 are NaN or infinite)");
}

TEST_F(CloudIo, MissingCoordinatesIsAnError) {
  const fs::path p = write("xy.pcd",
                           "VERSION 0.7\nFIELDS x y\nSIZE 4 4\nTYPE F F\nCOUNT 1 1\nWIDTH 1\n"
                           "HEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1\nDATA ascii\n1 2\n");
  EXPECT_EQ(error_of(p), p.string() + ": no x, y and z fields");
}

TEST_F(CloudIo, TruncatedBinaryIsAnError) {
  PointCloud c;
  c.width = 100;
  c.points.assign(100, Eigen::Vector3f(0, 0, 1));
  std::string text = pcd_text(c);
  text.resize(text.size() - 600);
  const fs::path p = write("t.pcd", text);
  EXPECT_EQ(error_of(p),
            p.string() + ": truncated: the header announces 100 points, the file holds fewer");
}

TEST_F(CloudIo, UnknownExtensionIsAnError) {
  const fs::path p = write("c.xyz", "1 2 3\n");
  EXPECT_EQ(error_of(p), p.string() + ": unknown cloud format (expected .pcd or .ply)");
}

}  // namespace
}  // namespace tabula::perception
