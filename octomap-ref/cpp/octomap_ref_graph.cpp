// octomap_ref_graph.cpp — ScanGraph binary I/O and Pointcloud ASCII reading of the liboctomap
// reference shim (see octomap_ref.h for the conventions every function follows).
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <octomap/ScanGraph.h>

#include "octomap_ref_internal.hpp"

using octomap::Pointcloud;
using octomap::ScanGraph;
using octoslam_ref::guarded;
using octoslam_ref::non_null;

namespace {

/// Sizes of the .graph records (docs/octomap-compat.md §11.1): pose = 28 + 36 bytes, point = 28,
/// edge = 80.
constexpr uint64_t kPoseBytes = 64, kPointBytes = 28, kEdgeBytes = 80;

/// Walks the record lengths of a .graph buffer. A short point list would trip the
/// `assert(pc_size == size())` in Pointcloud::readBinary (asserts are on in Debian's build and
/// would abort the process), so every truncation is rejected before OctoMap sees the bytes.
bool graph_layout_ok(const uint8_t* data, size_t len) {
  uint64_t pos = 0;
  auto read_u32 = [&](uint64_t& v) {
    if (len - pos < 4) return false;
    uint32_t x = 0;
    std::memcpy(&x, data + pos, 4);
    pos += 4;
    v = x;
    return true;
  };
  uint64_t nodes = 0, count = 0;
  if (!read_u32(nodes)) return false;
  for (uint64_t i = 0; i < nodes; ++i) {
    if (!read_u32(count)) return false;
    const uint64_t need = count * kPointBytes + kPoseBytes + 4;
    if (len - pos < need) return false;
    pos += need;
  }
  if (!read_u32(count)) return false;
  return len - pos >= count * kEdgeBytes;
}

/// Runs ScanGraph::readBinary (which wants a std::ifstream) over an in-memory buffer: the
/// ifstream is opened on /dev/null so is_open() holds, then reads through our stringbuf.
bool read_graph(const uint8_t* data, size_t len, ScanGraph& graph) {
  std::stringbuf buf(std::string(reinterpret_cast<const char*>(data), len),
                     std::ios_base::in | std::ios_base::binary);
  std::ifstream in("/dev/null", std::ios_base::in | std::ios_base::binary);
  if (!in.is_open()) return false;
  static_cast<std::ios&>(in).rdbuf(&buf);
  graph.readBinary(in);
  const bool ok = !in.fail();
  static_cast<std::ios&>(in).rdbuf(nullptr);
  return ok;
}

/// Hands every node to the node sink (one per call, points valid during the call).
void emit_nodes(ScanGraph& graph, const octoslam_ref_graph_sinks& sinks) {
  for (auto it = graph.begin(); it != graph.end(); ++it) {
    const octomap::ScanNode& node = **it;
    std::vector<float> xyz;
    xyz.reserve(3 * node.scan->size());
    for (const octomap::point3d& p : *node.scan) xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
    octoslam_ref_scan_node rec{};
    rec.id = node.id;
    rec.pose = octoslam_ref::from_pose(node.pose);
    rec.points.xyz = xyz.data();
    rec.points.len = node.scan->size();
    sinks.node(sinks.node_ctx, &rec, 1);
  }
}

/// Collects the edges; false if one names a node that readBinary could not find.
bool collect_edges(ScanGraph& graph, std::vector<octoslam_ref_scan_edge>& out) {
  for (auto it = graph.edges_begin(); it != graph.edges_end(); ++it) {
    const octomap::ScanEdge& edge = **it;
    if (edge.first == nullptr || edge.second == nullptr) return false;
    octoslam_ref_scan_edge rec{};
    rec.first = edge.first->id;
    rec.second = edge.second->id;
    rec.pose = octoslam_ref::from_pose(edge.constraint);
    rec.weight = edge.weight;
    out.push_back(rec);
  }
  return true;
}

/// Builds a ScanGraph from the C description (ids kept); false if an edge names a missing node.
bool build_graph(const octoslam_ref_graph& in, ScanGraph& graph) {
  for (size_t i = 0; i < in.num_nodes; ++i) {
    const octoslam_ref_scan_node& n = in.nodes[i];
    std::unique_ptr<Pointcloud> pc(new Pointcloud(octoslam_ref::to_cloud(n.points)));
    octomap::ScanNode* node = graph.addNode(pc.get(), octoslam_ref::to_pose(n.pose));
    pc.release();  // owned by the node now
    node->id = n.id;
  }
  for (size_t i = 0; i < in.num_edges; ++i) {
    const octoslam_ref_scan_edge& e = in.edges[i];
    octomap::ScanNode* first = graph.getNodeByID(e.first);
    octomap::ScanNode* second = graph.getNodeByID(e.second);
    if (first == nullptr || second == nullptr) return false;
    graph.addEdge(first, second, octoslam_ref::to_pose(e.pose))->weight = e.weight;
  }
  return true;
}

}  // namespace

extern "C" {

octoslam_ref_status octoslam_ref_graph_read(const uint8_t* data, size_t len,
                                            const octoslam_ref_graph_sinks* sinks) {
  return guarded([&] {
    if (!non_null({sinks}) || sinks->node == nullptr || sinks->edge == nullptr) return OCTOSLAM_REF_STATUS_NULL_ARG;
    if (len > 0 && data == nullptr) return OCTOSLAM_REF_STATUS_NULL_ARG;
    auto fail = [&](const char* msg) {
      octoslam_ref::emit_string(sinks->err, sinks->err_ctx, msg);
      return OCTOSLAM_REF_STATUS_INVALID;
    };
    if (!graph_layout_ok(data, len)) return fail("truncated .graph data");
    ScanGraph graph;
    if (!read_graph(data, len, graph)) return fail("ScanGraph::readBinary left the stream failed");
    std::vector<octoslam_ref_scan_edge> edges;
    if (!collect_edges(graph, edges)) return fail("an edge names a node id that is not in the graph");
    emit_nodes(graph, *sinks);
    octoslam_ref::emit_vector(sinks->edge, sinks->edge_ctx, edges);
    return OCTOSLAM_REF_STATUS_OK;
  });
}

octoslam_ref_status octoslam_ref_graph_write(const octoslam_ref_graph* graph, octoslam_ref_sink sink,
                                             void* ctx) {
  return guarded([&] {
    if (sink == nullptr || !non_null({graph})) return OCTOSLAM_REF_STATUS_NULL_ARG;
    if ((graph->num_nodes > 0 && graph->nodes == nullptr) || (graph->num_edges > 0 && graph->edges == nullptr)) {
      return OCTOSLAM_REF_STATUS_NULL_ARG;
    }
    ScanGraph g;
    if (!build_graph(*graph, g)) return OCTOSLAM_REF_STATUS_INVALID;
    std::ostringstream s(std::ios_base::out | std::ios_base::binary);
    g.writeBinary(s);
    octoslam_ref::emit_string(sink, ctx, s.str());
    return OCTOSLAM_REF_STATUS_OK;
  });
}

octoslam_ref_status octoslam_ref_pointcloud_read_ascii(const char* text, size_t len, octoslam_ref_sink sink,
                                                       void* ctx) {
  return guarded([&] {
    if (sink == nullptr || (len > 0 && text == nullptr)) return OCTOSLAM_REF_STATUS_NULL_ARG;
    std::istringstream s(std::string(text, len));
    Pointcloud pc;
    pc.read(s);
    std::vector<float> xyz;
    xyz.reserve(3 * pc.size());
    for (const octomap::point3d& p : pc) xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
    sink(ctx, xyz.data(), pc.size());
    return OCTOSLAM_REF_STATUS_OK;
  });
}

}  // extern "C"
