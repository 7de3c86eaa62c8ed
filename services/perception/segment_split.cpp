#include "segment_split.hpp"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/segmentation/lccp_segmentation.h>
#include <pcl/segmentation/supervoxel_clustering.h>

#include <map>

namespace groundcell::perception {

std::vector<uint32_t> LccpLabels(const std::vector<Eigen::Vector3f>& points, const std::vector<cv::Vec3b>& bgr,
                                 const LccpParams& params) {
  using Point = pcl::PointXYZRGBA;
  pcl::PointCloud<Point>::Ptr cloud(new pcl::PointCloud<Point>);
  cloud->resize(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    Point& p = (*cloud)[i];
    p.x = points[i].x();
    p.y = points[i].y();
    p.z = points[i].z();
    p.b = bgr[i][0];
    p.g = bgr[i][1];
    p.r = bgr[i][2];
    p.a = 255;
  }
  std::vector<uint32_t> out(points.size(), 0);
  if (points.size() < 10) return out;
  pcl::SupervoxelClustering<Point> super(params.voxel_m, params.seed_m);
  super.setUseSingleCameraTransform(false);
  super.setInputCloud(cloud);
  super.setColorImportance(0.0f);
  super.setSpatialImportance(1.0f);
  super.setNormalImportance(4.0f);
  std::map<std::uint32_t, pcl::Supervoxel<Point>::Ptr> clusters;
  super.extract(clusters);
  if (clusters.empty()) return out;
  std::multimap<std::uint32_t, std::uint32_t> adjacency;
  super.getSupervoxelAdjacency(adjacency);
  pcl::LCCPSegmentation<Point> lccp;
  lccp.setConcavityToleranceThreshold(params.concavity_tolerance_deg);
  lccp.setSanityCheck(true);
  lccp.setSmoothnessCheck(true, params.voxel_m, params.seed_m, 0.1f);
  lccp.setKFactor(0);
  lccp.setMinSegmentSize(params.min_segment_supervoxels);
  lccp.setInputSupervoxels(clusters, adjacency);
  lccp.segment();
  pcl::PointCloud<pcl::PointXYZL>::Ptr labelled = super.getLabeledCloud();
  lccp.relabelCloud(*labelled);
  // the labelled cloud is the input in order
  for (size_t i = 0; i < out.size() && i < labelled->size(); ++i) out[i] = (*labelled)[i].label;
  return out;
}

}  // namespace groundcell::perception
