// octoslam -> octomap::OcTree: builds a map with the C++ facade, writes it as .bt itself
// (DIR/facade.bt), converts it to a native octomap::OcTree and lets liboctomap write it
// (DIR/converted.bt), then converts back and checks the round trip is exact.
// Usage: cpp_octomap [DIR]
#include <iostream>
#include <memory>
#include <string>

#include <octomap/OcTree.h>
#include <octoslam.hpp>
#include <octoslam/octomap.hpp>

#include "wall.hpp"

int main(int argc, char** argv) {
    const std::string dir = argc > 1 ? argv[1] : ".";
    try {
        Eigen::Matrix3Xf points(3, 21 * 21);
        Eigen::Index n = 0;
        forEachWallPoint([&](float x, float y, float z) { points.col(n++) << x, y, z; });
        octoslam::OcTree tree(0.1);
        tree.insertPointCloud(points, Eigen::Vector3f::Zero());
        tree.write(dir + "/facade.bt", octoslam::MapFormat::Bt);

        std::unique_ptr<octomap::OcTree> native = octoslam::toOctomap(tree);
        std::cout << "octomap::OcTree: " << native->size() << " nodes, "
                  << native->getNumLeafNodes() << " leaves\n";
        octoslam::OcTree back = octoslam::fromOctomap(*native);
        if (back.toBytes(octoslam::MapFormat::Ot) != tree.toBytes(octoslam::MapFormat::Ot)) {
            std::cerr << "round trip through octomap::OcTree changed the map\n";
            return 1;
        }
        if (!native->writeBinary(dir + "/converted.bt")) {
            std::cerr << "liboctomap could not write " << dir << "/converted.bt\n";
            return 1;
        }
    } catch (const octoslam::Error& e) {
        std::cerr << "octoslam error " << e.status() << ": " << e.what() << "\n";
        return 1;
    }
    return 0;
}
