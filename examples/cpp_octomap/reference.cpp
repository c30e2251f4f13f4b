// The reference map: the wall of wall.hpp inserted by liboctomap itself (OcTree(0.1),
// insertPointCloud from the origin, no max range, not discretized), written with writeBinary
// to DIR/reference.bt. scripts/test-cmake compares the octoslam maps against it.
// Usage: octomap_reference [DIR]
#include <iostream>
#include <string>

#include <octomap/OcTree.h>

#include "wall.hpp"

int main(int argc, char** argv) {
    const std::string dir = argc > 1 ? argv[1] : ".";
    octomap::Pointcloud cloud;
    forEachWallPoint([&](float x, float y, float z) { cloud.push_back(x, y, z); });
    octomap::OcTree tree(0.1);
    tree.insertPointCloud(cloud, octomap::point3d(0.0f, 0.0f, 0.0f));
    if (!tree.writeBinary(dir + "/reference.bt")) {
        std::cerr << "could not write " << dir << "/reference.bt\n";
        return 1;
    }
    std::cout << "reference: " << tree.size() << " nodes\n";
    return 0;
}
