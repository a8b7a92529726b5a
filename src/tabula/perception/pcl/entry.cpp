// The PCL module's one exported symbol: its table of functions (pcl_module.hpp).
#include "tabula/perception/pcl/implementations.hpp"

namespace {
constexpr tabula::perception::pcl_module::Functions kFunctions{
    tabula::perception::pcl_module::kAbiVersion,
    sizeof(tabula::perception::PointCloud),
    sizeof(tabula::perception::pcl_module::PlaneRequest),
    &tabula::perception::pcl_module::read_cloud,
    &tabula::perception::pcl_module::fit_plane,
    &tabula::perception::pcl_module::euclidean_clusters,
    &tabula::perception::pcl_module::lccp_segments,
};
}  // namespace

extern "C" __attribute__((visibility("default"))) const tabula::perception::pcl_module::Functions*
tabula_pcl_module() {
  return &kFunctions;
}
