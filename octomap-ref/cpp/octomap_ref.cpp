// octomap_ref.cpp — lifecycle, parameters, node updates, queries and statistics of the
// liboctomap reference shim (see octomap_ref.h for the conventions every function follows).
#include <fcntl.h>
#include <unistd.h>

#include <memory>
#include <string>

#include "octomap_ref_internal.hpp"

using octomap::OcTree;
using octomap::OcTreeNode;
using octoslam_ref::from_bool;
using octoslam_ref::guarded;
using octoslam_ref::non_null;
using octoslam_ref::to_key;
using octoslam_ref::to_point;

namespace {

thread_local std::string last_error;

/// OK with the node's log-odds written to `out`, or FALSE for a NULL node.
octoslam_ref_status node_value(const OcTreeNode* node, float* out) {
  if (node == nullptr) return OCTOSLAM_REF_STATUS_FALSE;
  *out = node->getLogOdds();
  return OCTOSLAM_REF_STATUS_OK;
}

}  // namespace

void octoslam_ref::set_last_error(const char* msg) noexcept {
  try {
    last_error = msg;
  } catch (...) {
    // Out of memory while storing the message: keep the previous one.
  }
}

extern "C" {

octoslam_ref_status octoslam_ref_last_error(octoslam_ref_sink sink, void* ctx) {
  return guarded([&] {
    if (sink == nullptr) return OCTOSLAM_REF_STATUS_NULL_ARG;
    octoslam_ref::emit_string(sink, ctx, last_error);
    return OCTOSLAM_REF_STATUS_OK;
  });
}

octoslam_ref_tree* octoslam_ref_tree_new(double resolution) {
  octoslam_ref_tree* out = nullptr;
  guarded([&] {
    out = new octoslam_ref_tree(std::unique_ptr<OcTree>(new OcTree(resolution)));
    return OCTOSLAM_REF_STATUS_OK;
  });
  return out;
}

void octoslam_ref_tree_free(octoslam_ref_tree* tree) {
  guarded([&] {
    delete tree;
    return OCTOSLAM_REF_STATUS_OK;
  });
}

octoslam_ref_status octoslam_ref_tree_resolution(const octoslam_ref_tree* tree, double* out) {
  return guarded([&] {
    if (!non_null({tree, out})) return OCTOSLAM_REF_STATUS_NULL_ARG;
    *out = tree->tree->getResolution();
    return OCTOSLAM_REF_STATUS_OK;
  });
}

octoslam_ref_status octoslam_ref_tree_set_param(octoslam_ref_tree* tree, int which, double prob) {
  return guarded([&] {
    if (!non_null({tree})) return OCTOSLAM_REF_STATUS_NULL_ARG;
    OcTree& t = *tree->tree;
    switch (which) {
      case OCTOSLAM_REF_PARAM_PROB_HIT: t.setProbHit(prob); break;
      case OCTOSLAM_REF_PARAM_PROB_MISS: t.setProbMiss(prob); break;
      case OCTOSLAM_REF_PARAM_CLAMP_MIN: t.setClampingThresMin(prob); break;
      case OCTOSLAM_REF_PARAM_CLAMP_MAX: t.setClampingThresMax(prob); break;
      case OCTOSLAM_REF_PARAM_OCC_THRES: t.setOccupancyThres(prob); break;
      default: return OCTOSLAM_REF_STATUS_INVALID;
    }
    return OCTOSLAM_REF_STATUS_OK;
  });
}

octoslam_ref_status octoslam_ref_tree_update_node_key(octoslam_ref_tree* tree, const uint16_t key[3],
                                                      float delta, int lazy, float* out_value) {
  return guarded([&] {
    if (!non_null({tree, key, out_value})) return OCTOSLAM_REF_STATUS_NULL_ARG;
    return node_value(tree->tree->updateNode(to_key(key), delta, lazy != 0), out_value);
  });
}

octoslam_ref_status octoslam_ref_tree_update_node_point(octoslam_ref_tree* tree, const float p[3],
                                                        int occupied, int lazy, float* out_value) {
  return guarded([&] {
    if (!non_null({tree, p, out_value})) return OCTOSLAM_REF_STATUS_NULL_ARG;
    return node_value(tree->tree->updateNode(to_point(p), occupied != 0, lazy != 0), out_value);
  });
}

octoslam_ref_status octoslam_ref_tree_set_node_value_key(octoslam_ref_tree* tree, const uint16_t key[3],
                                                         float value, int lazy, float* out_value) {
  return guarded([&] {
    if (!non_null({tree, key, out_value})) return OCTOSLAM_REF_STATUS_NULL_ARG;
    return node_value(tree->tree->setNodeValue(to_key(key), value, lazy != 0), out_value);
  });
}

octoslam_ref_status octoslam_ref_tree_apply(octoslam_ref_tree* tree, int op) {
  return guarded([&] {
    if (!non_null({tree})) return OCTOSLAM_REF_STATUS_NULL_ARG;
    OcTree& t = *tree->tree;
    switch (op) {
      case OCTOSLAM_REF_OP_UPDATE_INNER: t.updateInnerOccupancy(); break;
      case OCTOSLAM_REF_OP_PRUNE: t.prune(); break;
      case OCTOSLAM_REF_OP_EXPAND: t.expand(); break;
      case OCTOSLAM_REF_OP_TO_ML: t.toMaxLikelihood(); break;
      case OCTOSLAM_REF_OP_CLEAR: t.clear(); break;
      default: return OCTOSLAM_REF_STATUS_INVALID;
    }
    return OCTOSLAM_REF_STATUS_OK;
  });
}

octoslam_ref_status octoslam_ref_tree_delete_node_key(octoslam_ref_tree* tree, const uint16_t key[3],
                                                      uint8_t depth) {
  return guarded([&] {
    if (!non_null({tree, key})) return OCTOSLAM_REF_STATUS_NULL_ARG;
    return from_bool(tree->tree->deleteNode(to_key(key), depth));
  });
}

octoslam_ref_status octoslam_ref_tree_search_key(const octoslam_ref_tree* tree, const uint16_t key[3],
                                                 uint8_t depth, float* out_value) {
  return guarded([&] {
    if (!non_null({tree, key, out_value})) return OCTOSLAM_REF_STATUS_NULL_ARG;
    return node_value(tree->tree->search(to_key(key), depth), out_value);
  });
}

octoslam_ref_status octoslam_ref_tree_search_point(const octoslam_ref_tree* tree, const float p[3],
                                                   uint8_t depth, float* out_value) {
  return guarded([&] {
    if (!non_null({tree, p, out_value})) return OCTOSLAM_REF_STATUS_NULL_ARG;
    return node_value(tree->tree->search(to_point(p), depth), out_value);
  });
}

octoslam_ref_status octoslam_ref_tree_count(octoslam_ref_tree* tree, int which, uint64_t* out) {
  return guarded([&] {
    if (!non_null({tree, out})) return OCTOSLAM_REF_STATUS_NULL_ARG;
    const OcTree& t = *tree->tree;
    switch (which) {
      case OCTOSLAM_REF_COUNT_SIZE: *out = t.size(); break;
      case OCTOSLAM_REF_COUNT_CALC_NUM_NODES: *out = t.calcNumNodes(); break;
      case OCTOSLAM_REF_COUNT_NUM_LEAF_NODES: *out = t.getNumLeafNodes(); break;
      case OCTOSLAM_REF_COUNT_MEMORY_USAGE: *out = t.memoryUsage(); break;
      case OCTOSLAM_REF_COUNT_MEMORY_FULL_GRID: *out = t.memoryFullGrid(); break;
      default: return OCTOSLAM_REF_STATUS_INVALID;
    }
    return OCTOSLAM_REF_STATUS_OK;
  });
}

octoslam_ref_status octoslam_ref_tree_metric(octoslam_ref_tree* tree, int which, double out[3]) {
  return guarded([&] {
    if (!non_null({tree, out})) return OCTOSLAM_REF_STATUS_NULL_ARG;
    OcTree& t = *tree->tree;  // the non-const overloads, as OctoMap's tools call them
    double x = 0.0, y = 0.0, z = 0.0;
    switch (which) {
      case OCTOSLAM_REF_METRIC_MIN: t.getMetricMin(x, y, z); break;
      case OCTOSLAM_REF_METRIC_MAX: t.getMetricMax(x, y, z); break;
      case OCTOSLAM_REF_METRIC_SIZE: t.getMetricSize(x, y, z); break;
      default: return OCTOSLAM_REF_STATUS_INVALID;
    }
    out[0] = x;
    out[1] = y;
    out[2] = z;
    return OCTOSLAM_REF_STATUS_OK;
  });
}

octoslam_ref_status octoslam_ref_tree_volume(octoslam_ref_tree* tree, double* out) {
  return guarded([&] {
    if (!non_null({tree, out})) return OCTOSLAM_REF_STATUS_NULL_ARG;
    *out = tree->tree->volume();
    return OCTOSLAM_REF_STATUS_OK;
  });
}

octoslam_ref_status octoslam_ref_tree_eq(const octoslam_ref_tree* a, const octoslam_ref_tree* b, int* out) {
  return guarded([&] {
    if (!non_null({a, b, out})) return OCTOSLAM_REF_STATUS_NULL_ARG;
    *out = (*a->tree == *b->tree) ? 1 : 0;
    return OCTOSLAM_REF_STATUS_OK;
  });
}

/* Points file descriptor 2 at /dev/null: Debian's liboctomap prints a debug line to stderr for
   every .bt read/write and a warning per out-of-bounds ray, which floods test logs. */
int octoslam_ref_silence_stderr(void) {
  int fd = open("/dev/null", O_WRONLY);
  if (fd < 0) return 1;
  int rc = dup2(fd, 2) < 0 ? 1 : 0;
  close(fd);
  return rc;
}

}  // extern "C"
