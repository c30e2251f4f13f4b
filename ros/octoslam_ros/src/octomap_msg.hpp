// octomap_msgs/Octomap from octoslam's map files: OctoMap's file formats (docs/octomap-compat.md
// §10) are a text header ending with the line `data`, then the tree's stream — the binary
// stream (writeBinaryData) for a .bt file, the full stream (writeData) for a .ot file. The
// message carries the stream without the header, the tree's class id and its resolution, as
// octomap_msgs' conversions do, so OctoMap's readBinaryData / readData (or octomap_msgs'
// msgToMap) read it back.
//
// Entry points: toOctomapMsg.
#pragma once

#include <octomap_msgs/Octomap.h>

#include <string>

namespace octoslam_ros {

/// Fills `msg` (binary, id, resolution, data; not the header) from a whole .bt (`binary`) or
/// .ot file in `file_bytes`. `resolution` (m) is the tree's own: the file header holds it
/// rounded to six significant digits. False, with `why` set, when the bytes have no OctoMap
/// header.
bool toOctomapMsg(const std::string& file_bytes, bool binary, double resolution,
                  octomap_msgs::Octomap* msg, std::string* why);

}  // namespace octoslam_ros
