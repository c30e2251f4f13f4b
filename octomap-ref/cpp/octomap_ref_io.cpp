// octomap_ref_io.cpp — .bt / .ot serialisation and the three node iterators of the liboctomap
// reference shim (see octomap_ref.h for the conventions every function follows).
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <octomap/AbstractOcTree.h>

#include "octomap_ref_internal.hpp"

using octomap::OcTree;
using octoslam_ref::guarded;
using octoslam_ref::non_null;

namespace {

/// Zero bytes appended after the caller's data: enough for every pending recursive node read of
/// a truncated payload (each finds "no children" in the zeros), capped for huge inputs.
size_t padding_for(size_t len) {
  const size_t cap = size_t(16) << 20;
  return (len > cap / 8 ? cap : 8 * len) + 64;
}

/// A binary-mode input stream over a copy of the caller's bytes plus zero padding.
///
/// OctoMap's recursive readers (`readBinaryNode`, `readNodesRecurs`) do not check the stream:
/// past the end they would branch on uninitialised chars. With the padding they read zeros
/// instead, terminate deterministically, and `overran` reports the truncation.
std::istringstream input_stream(const uint8_t* data, size_t len) {
  std::string bytes(reinterpret_cast<const char*>(data), len);
  bytes.append(padding_for(len), '\0');
  return std::istringstream(std::move(bytes), std::ios_base::in | std::ios_base::binary);
}

/// True when the reader consumed padding (or failed there): the input was truncated.
bool overran(std::istream& s, size_t len) {
  s.clear();
  const std::streamoff pos = s.tellg();
  return pos < 0 || static_cast<uint64_t>(pos) > len;
}

/// Reports `msg` to the error sink and returns INVALID.
octoslam_ref_status fail(octoslam_ref_sink err_sink, void* err_ctx, const std::string& msg) {
  octoslam_ref::emit_string(err_sink, err_ctx, msg);
  return OCTOSLAM_REF_STATUS_INVALID;
}

/// Appends every node from `it` to `end` (iterator accessors, log-odds value).
template <typename It>
void collect(It it, const It& end, std::vector<octoslam_ref_node>& out) {
  for (; it != end; ++it) {
    octoslam_ref_node rec{};
    const octomap::OcTreeKey& key = it.getKey();
    for (int i = 0; i < 3; ++i) rec.key[i] = key[i];
    rec.depth = static_cast<uint8_t>(it.getDepth());
    rec.value = it->getLogOdds();
    rec.size = it.getSize();
    rec.coord[0] = it.getX();
    rec.coord[1] = it.getY();
    rec.coord[2] = it.getZ();
    out.push_back(rec);
  }
}

}  // namespace

extern "C" {

octoslam_ref_status octoslam_ref_tree_write(octoslam_ref_tree* tree, int format, octoslam_ref_sink sink,
                                            void* ctx) {
  return guarded([&] {
    if (sink == nullptr || !non_null({tree})) return OCTOSLAM_REF_STATUS_NULL_ARG;
    std::ostringstream s(std::ios_base::out | std::ios_base::binary);
    bool ok = false;
    switch (format) {
      case OCTOSLAM_REF_FORMAT_BINARY: ok = tree->tree->writeBinary(s); break;
      case OCTOSLAM_REF_FORMAT_BINARY_CONST: ok = tree->tree->writeBinaryConst(s); break;
      case OCTOSLAM_REF_FORMAT_OT: ok = tree->tree->write(s); break;
      default: return OCTOSLAM_REF_STATUS_INVALID;
    }
    if (!ok) return OCTOSLAM_REF_STATUS_FALSE;
    octoslam_ref::emit_string(sink, ctx, s.str());
    return OCTOSLAM_REF_STATUS_OK;
  });
}

octoslam_ref_status octoslam_ref_tree_read_binary(const uint8_t* data, size_t len, double resolution_hint,
                                                  octoslam_ref_tree** out, octoslam_ref_sink err_sink,
                                                  void* err_ctx) {
  return guarded([&] {
    if (!non_null({out}) || (len > 0 && data == nullptr)) return OCTOSLAM_REF_STATUS_NULL_ARG;
    std::istringstream s = input_stream(data, len);
    std::unique_ptr<OcTree> t(new OcTree(resolution_hint));
    const bool ok = t->readBinary(s);
    if (overran(s, len)) return fail(err_sink, err_ctx, "truncated .bt data (read past the end)");
    if (!ok) return fail(err_sink, err_ctx, "OcTree::readBinary returned false");
    *out = new octoslam_ref_tree(std::move(t));
    return OCTOSLAM_REF_STATUS_OK;
  });
}

octoslam_ref_status octoslam_ref_tree_read_ot(const uint8_t* data, size_t len, octoslam_ref_tree** out,
                                              octoslam_ref_sink err_sink, void* err_ctx) {
  return guarded([&] {
    if (!non_null({out}) || (len > 0 && data == nullptr)) return OCTOSLAM_REF_STATUS_NULL_ARG;
    std::istringstream s = input_stream(data, len);
    std::unique_ptr<octomap::AbstractOcTree> read(octomap::AbstractOcTree::read(s));
    if (overran(s, len)) return fail(err_sink, err_ctx, "truncated .ot data (read past the end)");
    if (!read) return fail(err_sink, err_ctx, "AbstractOcTree::read returned NULL");
    OcTree* as_octree = dynamic_cast<OcTree*>(read.get());
    if (as_octree == nullptr) {
      return fail(err_sink, err_ctx, "tree type " + read->getTreeType() + " is not OcTree");
    }
    read.release();
    *out = new octoslam_ref_tree(std::unique_ptr<OcTree>(as_octree));
    return OCTOSLAM_REF_STATUS_OK;
  });
}

octoslam_ref_status octoslam_ref_tree_nodes(const octoslam_ref_tree* tree, const octoslam_ref_iter_query* query,
                                            octoslam_ref_sink sink, void* ctx) {
  return guarded([&] {
    if (sink == nullptr || !non_null({tree, query})) return OCTOSLAM_REF_STATUS_NULL_ARG;
    const OcTree& t = *tree->tree;
    const unsigned char depth = query->max_depth;
    std::vector<octoslam_ref_node> out;
    switch (query->kind) {
      case OCTOSLAM_REF_ITER_TREE: collect(t.begin_tree(depth), t.end_tree(), out); break;
      case OCTOSLAM_REF_ITER_LEAF: collect(t.begin_leafs(depth), t.end_leafs(), out); break;
      case OCTOSLAM_REF_ITER_LEAF_BBX: {
        const octomap::OcTreeKey lo = octoslam_ref::to_key(query->min_key);
        const octomap::OcTreeKey hi = octoslam_ref::to_key(query->max_key);
        collect(t.begin_leafs_bbx(lo, hi, depth), t.end_leafs_bbx(), out);
        break;
      }
      default: return OCTOSLAM_REF_STATUS_INVALID;
    }
    octoslam_ref::emit_vector(sink, ctx, out);
    return OCTOSLAM_REF_STATUS_OK;
  });
}

}  // extern "C"
