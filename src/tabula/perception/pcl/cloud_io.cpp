// Reading PCD and PLY files with PCL (the only PCL in the reading path). Part of the PCL module
// (pcl_module.hpp).
#include <pcl/PCLPointCloud2.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <optional>

#include "tabula/perception/pcl/implementations.hpp"

namespace tabula::perception {
namespace {

namespace fs = std::filesystem;

/// More points than this is not a depth image (a 4K sensor has 8.3 M); a header claiming more
/// is a malformed file, refused before PCL allocates for it.
constexpr std::uint64_t kMaxPoints = 50'000'000;
/// PCDReader::readHeader's data_type for DATA binary (0 ascii, 2 binary_compressed).
constexpr int kBinary = 1;
constexpr int kBinaryCompressed = 2;

[[noreturn]] void fail(const fs::path& path, const std::string& problem) {
  throw CloudError(path.string() + ": " + problem);
}

/// The OS's reason when the file cannot be opened for reading, before PCL (whose messages do
/// not say why) sees it.
void check_readable(const fs::path& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec) fail(path, "cannot read: " + ec.message());
  if (fs::is_directory(status)) fail(path, "cannot read: Is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, std::string("cannot read: ") + std::strerror(errno));
}

struct FieldView {
  std::uint32_t offset = 0;
  std::uint8_t datatype = 0;
};

std::size_t datatype_size(std::uint8_t datatype) {
  switch (datatype) {
    case pcl::PCLPointField::INT8:
    case pcl::PCLPointField::UINT8: return 1;
    case pcl::PCLPointField::INT16:
    case pcl::PCLPointField::UINT16: return 2;
    case pcl::PCLPointField::INT32:
    case pcl::PCLPointField::UINT32:
    case pcl::PCLPointField::FLOAT32: return 4;
    case pcl::PCLPointField::FLOAT64: return 8;
    default: return 0;
  }
}

std::optional<FieldView> find_field(const pcl::PCLPointCloud2& cloud, const std::string& name) {
  for (const pcl::PCLPointField& f : cloud.fields) {
    if (f.name == name) return FieldView{f.offset, f.datatype};
  }
  return std::nullopt;
}

double read_number(const std::uint8_t* p, std::uint8_t datatype) {
  switch (datatype) {
    case pcl::PCLPointField::FLOAT32: { float v; std::memcpy(&v, p, 4); return v; }
    case pcl::PCLPointField::FLOAT64: { double v; std::memcpy(&v, p, 8); return v; }
    case pcl::PCLPointField::INT8: { std::int8_t v; std::memcpy(&v, p, 1); return v; }
    case pcl::PCLPointField::UINT8: return *p;
    case pcl::PCLPointField::INT16: { std::int16_t v; std::memcpy(&v, p, 2); return v; }
    case pcl::PCLPointField::UINT16: { std::uint16_t v; std::memcpy(&v, p, 2); return v; }
    case pcl::PCLPointField::INT32: { std::int32_t v; std::memcpy(&v, p, 4); return v; }
    case pcl::PCLPointField::UINT32: { std::uint32_t v; std::memcpy(&v, p, 4); return v; }
    default: return std::numeric_limits<double>::quiet_NaN();
  }
}

/// Our cloud from PCL's blob, every offset checked against the data actually read.
PointCloud convert(const pcl::PCLPointCloud2& blob, const fs::path& path) {
  const std::uint64_t n = std::uint64_t{blob.width} * blob.height;
  if (n == 0) fail(path, "no points");
  if (n > kMaxPoints) fail(path, std::to_string(n) + " points is more than a depth image has");
  std::optional<FieldView> x = find_field(blob, "x"), y = find_field(blob, "y"),
                           z = find_field(blob, "z");
  if (!x || !y || !z) fail(path, "no x, y and z fields");
  std::optional<FieldView> rgb = find_field(blob, "rgba");
  if (!rgb) rgb = find_field(blob, "rgb");
  const std::optional<FieldView> label = find_field(blob, "label");
  auto fits = [&](const std::optional<FieldView>& f) {
    const std::size_t s = f ? datatype_size(f->datatype) : 0;
    return s > 0 && std::uint64_t{f->offset} + s <= blob.point_step;
  };
  const bool has_rgb = fits(rgb) && datatype_size(rgb->datatype) == 4;
  const bool has_label = fits(label);
  if (!fits(x) || !fits(y) || !fits(z) ||
      std::uint64_t{blob.point_step} * blob.width > blob.row_step ||
      std::uint64_t{blob.row_step} * blob.height > blob.data.size()) {
    fail(path, "malformed: the fields do not fit the data");
  }

  PointCloud cloud;
  cloud.width = static_cast<int>(blob.width);
  cloud.height = static_cast<int>(blob.height);
  cloud.points.resize(n);
  if (has_rgb) cloud.rgb.resize(n);
  if (has_label) cloud.label.resize(n);
  constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
  for (std::uint64_t i = 0; i < n; ++i) {
    const std::uint8_t* p =
        blob.data.data() + (i / blob.width) * blob.row_step + (i % blob.width) * blob.point_step;
    Eigen::Vector3f v(static_cast<float>(read_number(p + x->offset, x->datatype)),
                      static_cast<float>(read_number(p + y->offset, y->datatype)),
                      static_cast<float>(read_number(p + z->offset, z->datatype)));
    if (!v.allFinite()) v.setConstant(kNaN);  // one NaN coordinate invalidates the point
    cloud.points[i] = v;
    if (has_rgb) {
      std::uint32_t c;
      std::memcpy(&c, p + rgb->offset, 4);
      cloud.rgb[i] = c & 0xFFFFFFu;
    }
    if (has_label) {
      const double l = read_number(p + label->offset, label->datatype);
      cloud.label[i] = std::isfinite(l) && l >= 0 && l <= 4294967295.0 ? static_cast<std::uint32_t>(l) : 0;
    }
  }
  return cloud;
}

}  // namespace

}  // namespace tabula::perception

namespace tabula::perception::pcl_module {

PointCloud read_cloud(const fs::path& path) {
  check_readable(path);
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);  // our own one-line errors instead
  const std::string ext = pcl_module::lower_extension(path);
  pcl::PCLPointCloud2 blob;
  Eigen::Vector4f origin = Eigen::Vector4f::Zero();
  Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  int version = 0;
  int result = -1;
  try {
    if (ext == ".ply") {
      pcl::PLYReader reader;
      result = reader.read(path.string(), blob, origin, orientation, version);
    } else if (ext == ".pcd") {
      pcl::PCDReader reader;
      // Refuse absurd sizes from the header before PCL allocates the data.
      pcl::PCLPointCloud2 header;
      int data_type = 0;
      unsigned int data_idx = 0;
      if (reader.readHeader(path.string(), header, origin, orientation, version, data_type,
                            data_idx) < 0) {
        fail(path, "not a readable PCD file (bad header)");
      }
      // PCL's reader trusts its header (a file of garbage has no fields and no points, and
      // reading it crashes): check what it would rely on first.
      if (header.fields.empty()) fail(path, "not a readable PCD file (no FIELDS)");
      const std::uint64_t points = std::uint64_t{header.width} * header.height;
      if (points == 0) fail(path, "no points");
      if (points > kMaxPoints) fail(path, "the header claims more points than a depth image has");
      if (!find_field(header, "x") || !find_field(header, "y") || !find_field(header, "z")) {
        fail(path, "no x, y and z fields");
      }
      std::error_code ec;
      const std::uint64_t size = fs::file_size(path, ec);
      const std::uint64_t bytes = points * header.point_step;
      if (data_type == kBinary && (ec || size < data_idx + bytes)) {
        fail(path, "truncated: the header announces " + std::to_string(points) +
                       " points, the file holds fewer");
      }
      if (data_type == kBinaryCompressed) {
        // PCL decompresses into a buffer of the file's stated size, then copies what the header
        // implies (found by fuzzing: COUNT 2 for one field overflows it): both must agree.
        std::uint32_t sizes[2] = {0, 0};  // compressed, uncompressed
        std::ifstream in(path, std::ios::binary);
        in.seekg(static_cast<std::streamoff>(data_idx));
        in.read(reinterpret_cast<char*>(sizes), sizeof sizes);
        if (ec || !in || size < data_idx + sizeof sizes + sizes[0]) {
          fail(path, "truncated: the compressed data is shorter than its stated size");
        }
        if (sizes[1] != bytes) {
          fail(path, "malformed: the compressed data holds " + std::to_string(sizes[1]) +
                         " bytes, the header announces " + std::to_string(bytes));
        }
      }
      result = reader.read(path.string(), blob, origin, orientation, version);
    } else {
      fail(path, "unknown cloud format (expected .pcd or .ply)");
    }
  } catch (const CloudError&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    fail(path, std::string("malformed: ") + e.what());
  }
  if (result < 0) fail(path, ext == ".ply" ? "not a readable PLY file" : "not a readable PCD file");
  PointCloud cloud = convert(blob, path);
  if (std::none_of(cloud.points.begin(), cloud.points.end(), is_valid)) {
    fail(path, "no valid point (all " + std::to_string(cloud.size()) + " are NaN or infinite)");
  }
  if (origin.head<3>().allFinite() && orientation.coeffs().allFinite() &&
      orientation.norm() > 0.5) {
    cloud.X_WC = geometry::Pose::Identity();
    cloud.X_WC.linear() = orientation.normalized().toRotationMatrix().cast<double>();
    cloud.X_WC.translation() = origin.head<3>().cast<double>();
  }
  return cloud;
}

}  // namespace tabula::perception::pcl_module
