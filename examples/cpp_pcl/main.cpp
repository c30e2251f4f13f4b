// octoslam with PCL (include/octoslam/pcl.hpp): inserts a pcl::PointCloud<pcl::PointXYZ> scan
// into an octoslam::OcTree and reads the occupied voxels back as a PCL cloud.
// Usage: cpp_pcl [OUT.bt]
#include <iostream>
#include <string>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <octoslam.hpp>
#include <octoslam/pcl.hpp>

int main(int argc, char** argv) {
    const std::string path = argc > 1 ? argv[1] : "pcl_wall.bt";
    pcl::PointCloud<pcl::PointXYZ> scan;  // the wall of examples/c_octree
    for (int i = 0; i < 21; i++)
        for (int j = 0; j < 21; j++) scan.push_back(pcl::PointXYZ(2.0f, 0.1f * i - 1.0f, 0.1f * j - 1.0f));
    try {
        octoslam::OcTree tree(0.1);
        octoslam::insertPointCloud(tree, scan, Eigen::Vector3f::Zero());
        const pcl::PointCloud<pcl::PointXYZ> occupied = octoslam::occupiedVoxels(tree);
        std::cout << scan.size() << " points -> " << occupied.size() << " occupied voxels, "
                  << tree.size() << " nodes\n";
        if (occupied.empty()) return 1;
        tree.write(path, octoslam::MapFormat::Bt);
    } catch (const octoslam::Error& e) {
        std::cerr << "octoslam error " << e.status() << ": " << e.what() << "\n";
        return 1;
    }
    return 0;
}
