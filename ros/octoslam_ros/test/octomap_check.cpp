// octomap_check: the octomap_msgs interface of a running octoslam node, read with liboctomap
// (a helper of scripts/test-ros, compiled by it).
//
//   octomap_check NODE_NS OUT_DIR
//
// Waits for an octomap_msgs/Octomap on /octomap_binary stamped after its own start (the map
// once the bag has been played), reads its payload with OcTree::readBinaryData, calls the
// services /octomap_binary and /octomap_full (GetOctomap), then NODE_NS/save_map for
// OUT_DIR/topic.bt and OUT_DIR/topic.ot, reads those with liboctomap and checks: the same node
// count everywhere (binary streams), the message payloads byte-equal to the files after their
// headers, binary / id / resolution / frame set. Prints the figures; exit 1 on a mismatch.
#include <octomap/octomap.h>
#include <octomap_msgs/GetOctomap.h>
#include <octomap_msgs/Octomap.h>
#include <octoslam_ros/SaveMap.h>
#include <ros/ros.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace {

int failures = 0;

void expect(bool ok, const std::string& what) {
  std::printf("octomap_check: %s: %s\n", ok ? "ok" : "FAILED", what.c_str());
  if (!ok) ++failures;
}

std::string payload(const octomap_msgs::Octomap& m) {
  return std::string(m.data.begin(), m.data.end());
}

// The node count of a message's tree, read with liboctomap.
std::size_t nodesOf(const octomap_msgs::Octomap& m) {
  octomap::OcTree tree(m.resolution);
  std::istringstream in(payload(m));
  if (m.binary) tree.readBinaryData(in);
  else tree.readData(in);
  return tree.size();
}

std::string fileAfterHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream all;
  all << in.rdbuf();
  const std::string s = all.str();
  const std::size_t at = s.find("\ndata\n");
  return at == std::string::npos ? "" : s.substr(at + 6);
}

bool saveMap(const std::string& service, const std::string& path) {
  octoslam_ros::SaveMap srv;
  srv.request.path = path;
  return ros::service::call(service, srv) && srv.response.success;
}

octomap_msgs::OctomapConstPtr waitForMap(const ros::Time& after) {
  octomap_msgs::OctomapConstPtr got;
  ros::NodeHandle nh;
  ros::Subscriber sub = nh.subscribe<octomap_msgs::Octomap>(
      "/octomap_binary", 1, [&](const octomap_msgs::OctomapConstPtr& m) {
        if (m->header.stamp >= after) got = m;
      });
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(30.0);
  while (!got && ros::ok() && ros::WallTime::now() < deadline) {
    ros::spinOnce();
    ros::WallDuration(0.05).sleep();
  }
  return got;
}

void checkServices(const octomap_msgs::Octomap& topic, const std::string& ns,
                   const std::string& dir) {
  octomap_msgs::GetOctomap bin, full;
  expect(ros::service::call("/octomap_binary", bin), "service /octomap_binary answers");
  expect(ros::service::call("/octomap_full", full), "service /octomap_full answers");
  expect(payload(bin.response.map) == payload(topic), "service payload == topic payload");
  expect(!full.response.map.binary && full.response.map.id == "OcTree", "full: binary=false, id");
  expect(saveMap(ns + "/save_map", dir + "/topic.bt"), "save_map topic.bt");
  expect(saveMap(ns + "/save_map", dir + "/topic.ot"), "save_map topic.ot");
  octomap::OcTree saved(0.1);
  expect(saved.readBinary(dir + "/topic.bt"), "liboctomap reads topic.bt");
  const std::size_t n_topic = nodesOf(topic), n_saved = saved.size();
  const std::size_t n_full = nodesOf(full.response.map);
  std::printf("octomap_check: nodes: topic %zu, save_map .bt %zu, full stream %zu\n", n_topic,
              n_saved, n_full);
  expect(n_topic > 1 && n_topic == n_saved, "topic node count == save_map .bt node count");
  expect(payload(topic) == fileAfterHeader(dir + "/topic.bt"), "binary payload == .bt payload");
  expect(payload(full.response.map) == fileAfterHeader(dir + "/topic.ot"),
         "full payload == .ot payload");
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "octomap_check", ros::init_options::AnonymousName);
  if (argc != 3) {
    std::fprintf(stderr, "usage: octomap_check NODE_NS OUT_DIR\n");
    return 2;
  }
  ros::NodeHandle nh;
  const ros::Time start = ros::Time::now();
  const octomap_msgs::OctomapConstPtr topic = waitForMap(start);
  expect(static_cast<bool>(topic), "a message on /octomap_binary");
  if (!topic) return 1;
  std::printf("octomap_check: /octomap_binary: id %s, resolution %g m, %zu bytes, frame %s\n",
              topic->id.c_str(), topic->resolution, topic->data.size(),
              topic->header.frame_id.c_str());
  expect(topic->binary && topic->id == "OcTree" && topic->resolution > 0 &&
             !topic->header.frame_id.empty(),
         "binary=true, id OcTree, resolution, frame");
  checkServices(*topic, argv[1], argv[2]);
  return failures == 0 ? 0 : 1;
}
