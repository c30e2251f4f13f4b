// toOctomapMsg: see octomap_msg.hpp.
#include "octomap_msg.hpp"

#include <sstream>

namespace octoslam_ros {
namespace {

// The header's `id` value (the tree's class), or "" when the header has none.
std::string headerId(const std::string& header) {
  std::istringstream lines(header);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.compare(0, 3, "id ") == 0) return line.substr(3);
  }
  return "";
}

}  // namespace

bool toOctomapMsg(const std::string& file_bytes, bool binary, double resolution,
                  octomap_msgs::Octomap* msg, std::string* why) {
  const std::string magic = binary ? "# Octomap OcTree binary file" : "# Octomap OcTree file";
  if (file_bytes.compare(0, magic.size(), magic) != 0) {
    *why = "not an OctoMap " + std::string(binary ? ".bt" : ".ot") + " stream";
    return false;
  }
  // The header's lines are "# …" comments and "key value"; the first "\ndata\n" ends it.
  const std::string end = "\ndata\n";
  const std::size_t at = file_bytes.find(end);
  if (at == std::string::npos) {
    *why = "OctoMap header without a data line";
    return false;
  }
  const std::string header = file_bytes.substr(0, at + 1);
  msg->binary = binary;
  msg->id = headerId(header);
  if (msg->id.empty()) {
    *why = "OctoMap header without an id";
    return false;
  }
  msg->resolution = resolution;
  const std::size_t start = at + end.size();
  msg->data.assign(file_bytes.begin() + static_cast<std::ptrdiff_t>(start), file_bytes.end());
  return true;
}

}  // namespace octoslam_ros
