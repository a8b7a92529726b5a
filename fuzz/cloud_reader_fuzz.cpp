// libFuzzer target for point cloud reading (see fuzz/README.md).
//
// The input is a cloud file's bytes; the first byte chooses the format (even: .pcd, odd: .ply),
// the rest is written to a scratch file (PCL reads paths, not memory) and read with read_cloud.
// read_cloud must either throw CloudError (the program's exit 31, one line naming the file) or
// return a cloud with a valid point; a returned cloud must survive the round trip through
// pcd_text and read_cloud with the same size and organization. Any other exception, a crash, a
// sanitizer report or a round-trip difference is a bug.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

#include "tabula/perception/point_cloud.hpp"

namespace {

std::string scratch(const char* extension) {
  return "/tmp/tabula_fuzz_cloud_" + std::to_string(::getpid()) + extension;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string path = scratch(data[0] % 2 == 0 ? ".pcd" : ".ply");
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  tabula::perception::PointCloud cloud;
  try {
    cloud = tabula::perception::read_cloud(path);
  } catch (const tabula::perception::CloudError&) {
    return 0;
  }
  if (tabula::perception::count_valid(cloud) == 0) __builtin_trap();  // must have been an error
  const std::string again_path = scratch(".again.pcd");
  {
    std::ofstream out(again_path, std::ios::binary | std::ios::trunc);
    out << tabula::perception::pcd_text(cloud);
  }
  const tabula::perception::PointCloud again = tabula::perception::read_cloud(again_path);
  if (again.size() != cloud.size() || again.width != cloud.width || again.height != cloud.height) {
    std::fprintf(stderr, "round trip changed the cloud's size\n");
    __builtin_trap();
  }
  return 0;
}
