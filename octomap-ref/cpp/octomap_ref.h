/*
 * octomap_ref.h — a C shim over Debian's liboctomap 1.9.7 (OcTree, octomath, ScanGraph).
 *
 * Used only by octoslam's differential tests and benchmarks (Cargo feature `octomap-reference`):
 * every function runs the real C++ OctoMap call it is named after, so our Rust octree can be
 * compared with it bit for bit. Nothing here reimplements OctoMap logic.
 *
 * Conventions (the same in every function):
 * - Every function returns an `octoslam_ref_status` (OK = 0) unless documented otherwise.
 *   OCTOSLAM_REF_STATUS_FALSE means "OctoMap returned false / NULL" (not an error).
 * - No C++ exception leaves this API: each body runs inside a try/catch; an exception gives
 *   OCTOSLAM_REF_STATUS_EXCEPTION and its message is kept for octoslam_ref_last_error().
 *   OctoMap's own `assert`s are active (as in the Debian build) and abort the process.
 * - Out-pointers are written only on OK (and, for `_FALSE`, only where documented).
 * - Results of variable length are handed to a caller-supplied `octoslam_ref_sink`, called
 *   with a pointer to `count` elements of the documented type, valid only during the call.
 *   The caller owns whatever it copies; the shim frees its own buffers before returning.
 * - Points are `float[3]` (x, y, z in metres), keys `uint16_t[3]`, quaternions `float[4]`
 *   in the order w, x, y, z.
 */
#ifndef OCTOSLAM_OCTOMAP_REF_H
#define OCTOSLAM_OCTOMAP_REF_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** Status of every call (OK = 0). */
typedef enum octoslam_ref_status {
  OCTOSLAM_REF_STATUS_OK = 0,
  OCTOSLAM_REF_STATUS_FALSE = 1,      /**< OctoMap returned false / NULL */
  OCTOSLAM_REF_STATUS_NULL_ARG = 2,   /**< a required pointer was NULL */
  OCTOSLAM_REF_STATUS_EXCEPTION = 3,  /**< a C++ exception was caught */
  OCTOSLAM_REF_STATUS_INVALID = 4     /**< bad argument or unreadable input */
} octoslam_ref_status;

/** Opaque handle owning one `octomap::OcTree` (plus a reusable KeyRay). */
typedef struct octoslam_ref_tree octoslam_ref_tree;

/** Receives `count` elements at `data` (type documented per call); `ctx` is passed through. */
typedef void (*octoslam_ref_sink)(void* ctx, const void* data, size_t count);

/** A pose: translation (m) and unit quaternion (w, x, y, z), as octomath::Pose6D. */
typedef struct octoslam_ref_pose {
  float t[3];
  float q[4];
} octoslam_ref_pose;

/** A point cloud: `len` points stored as x0 y0 z0 x1 ... (borrowed). */
typedef struct octoslam_ref_cloud {
  const float* xyz;
  size_t len;
} octoslam_ref_cloud;

/** Scan-insertion options (maxrange in m; OctoMap's meaning of <= 0 differs per call). */
typedef struct octoslam_ref_insert_opts {
  double max_range;
  int lazy;
  int discretize;
} octoslam_ref_insert_opts;

/** One node as seen by an OctoMap iterator (getKey, getDepth, getSize, getX/Y/Z). 48 bytes. */
typedef struct octoslam_ref_node {
  uint16_t key[3];
  uint8_t depth;
  float value;
  double size;
  double coord[3];
} octoslam_ref_node;

/** One entry of the change-detection map (KeyBoolMap). 8 bytes. */
typedef struct octoslam_ref_changed_key {
  uint16_t key[3];
  uint8_t occupied;
} octoslam_ref_changed_key;

/** Which iterator `octoslam_ref_tree_nodes` runs. */
typedef enum octoslam_ref_iter_kind {
  OCTOSLAM_REF_ITER_TREE = 0,
  OCTOSLAM_REF_ITER_LEAF = 1,
  OCTOSLAM_REF_ITER_LEAF_BBX = 2
} octoslam_ref_iter_kind;

/** Iterator query; `min_key`/`max_key` are used by OCTOSLAM_REF_ITER_LEAF_BBX only. */
typedef struct octoslam_ref_iter_query {
  int kind;
  uint8_t max_depth;
  uint16_t min_key[3];
  uint16_t max_key[3];
} octoslam_ref_iter_query;

/** Occupancy parameter selector (setters take a probability). */
typedef enum octoslam_ref_param {
  OCTOSLAM_REF_PARAM_PROB_HIT = 0,
  OCTOSLAM_REF_PARAM_PROB_MISS = 1,
  OCTOSLAM_REF_PARAM_CLAMP_MIN = 2,
  OCTOSLAM_REF_PARAM_CLAMP_MAX = 3,
  OCTOSLAM_REF_PARAM_OCC_THRES = 4
} octoslam_ref_param;

/** Whole-tree operation selector. */
typedef enum octoslam_ref_op {
  OCTOSLAM_REF_OP_UPDATE_INNER = 0,  /**< updateInnerOccupancy() */
  OCTOSLAM_REF_OP_PRUNE = 1,         /**< prune() */
  OCTOSLAM_REF_OP_EXPAND = 2,        /**< expand() */
  OCTOSLAM_REF_OP_TO_ML = 3,         /**< toMaxLikelihood() */
  OCTOSLAM_REF_OP_CLEAR = 4          /**< clear() */
} octoslam_ref_op;

/** Count selector for octoslam_ref_tree_count. */
typedef enum octoslam_ref_count {
  OCTOSLAM_REF_COUNT_SIZE = 0,            /**< size() */
  OCTOSLAM_REF_COUNT_CALC_NUM_NODES = 1,  /**< calcNumNodes() */
  OCTOSLAM_REF_COUNT_NUM_LEAF_NODES = 2,  /**< getNumLeafNodes() */
  OCTOSLAM_REF_COUNT_MEMORY_USAGE = 3,    /**< memoryUsage() */
  OCTOSLAM_REF_COUNT_MEMORY_FULL_GRID = 4 /**< memoryFullGrid() */
} octoslam_ref_count;

/** Metric selector for octoslam_ref_tree_metric (getMetricMin/Max/Size, non-const). */
typedef enum octoslam_ref_metric {
  OCTOSLAM_REF_METRIC_MIN = 0,
  OCTOSLAM_REF_METRIC_MAX = 1,
  OCTOSLAM_REF_METRIC_SIZE = 2
} octoslam_ref_metric;

/** Serialisation selector for octoslam_ref_tree_write. */
typedef enum octoslam_ref_format {
  OCTOSLAM_REF_FORMAT_BINARY = 0,        /**< writeBinary (ML + prune of the live tree first) */
  OCTOSLAM_REF_FORMAT_BINARY_CONST = 1,  /**< writeBinaryConst */
  OCTOSLAM_REF_FORMAT_OT = 2             /**< AbstractOcTree::write */
} octoslam_ref_format;

/** A graph node for octoslam_ref_graph_write / the node sink of octoslam_ref_graph_read. */
typedef struct octoslam_ref_scan_node {
  uint32_t id;
  octoslam_ref_pose pose;
  octoslam_ref_cloud points;
} octoslam_ref_scan_node;

/** A graph edge (ids of its two nodes, constraint pose, weight). */
typedef struct octoslam_ref_scan_edge {
  uint32_t first;
  uint32_t second;
  octoslam_ref_pose pose;
  double weight;
} octoslam_ref_scan_edge;

/** A borrowed ScanGraph description for octoslam_ref_graph_write. */
typedef struct octoslam_ref_graph {
  const octoslam_ref_scan_node* nodes;
  size_t num_nodes;
  const octoslam_ref_scan_edge* edges;
  size_t num_edges;
} octoslam_ref_graph;

/** Where octoslam_ref_graph_read sends nodes, edges and an error message. */
typedef struct octoslam_ref_graph_sinks {
  octoslam_ref_sink node;
  void* node_ctx;
  octoslam_ref_sink edge;
  void* edge_ctx;
  octoslam_ref_sink err;
  void* err_ctx;
} octoslam_ref_graph_sinks;

/** castRay options: ignoreUnknownCells and maxRange (m; <= 0 means unlimited). */
typedef struct octoslam_ref_cast_opts {
  int ignore_unknown;
  double max_range;
} octoslam_ref_cast_opts;

/* ---- diagnostics --------------------------------------------------------------------------- */

/** Hands the calling thread's last exception message (char, no NUL) to `sink`. */
octoslam_ref_status octoslam_ref_last_error(octoslam_ref_sink sink, void* ctx);

/* ---- lifecycle and parameters (octomap_ref.cpp) --------------------------------------------- */

/** New empty OcTree(resolution); NULL on failure. Free it with octoslam_ref_tree_free. */
octoslam_ref_tree* octoslam_ref_tree_new(double resolution);
/** Frees a tree from _new / _read_*; NULL is ignored. */
void octoslam_ref_tree_free(octoslam_ref_tree* tree);
octoslam_ref_status octoslam_ref_tree_resolution(const octoslam_ref_tree* tree, double* out);
octoslam_ref_status octoslam_ref_tree_set_param(octoslam_ref_tree* tree, int which, double prob);

/* ---- updates and queries (octomap_ref.cpp) --------------------------------------------------- */

/** updateNode(key, delta, lazy); OK writes the returned node's log-odds, FALSE if NULL. */
octoslam_ref_status octoslam_ref_tree_update_node_key(octoslam_ref_tree* tree, const uint16_t key[3],
                                                      float delta, int lazy, float* out_value);
/** updateNode(point, occupied, lazy); FALSE if NULL (out of bounds). */
octoslam_ref_status octoslam_ref_tree_update_node_point(octoslam_ref_tree* tree, const float p[3],
                                                        int occupied, int lazy, float* out_value);
/** setNodeValue(key, value, lazy); FALSE if NULL. */
octoslam_ref_status octoslam_ref_tree_set_node_value_key(octoslam_ref_tree* tree, const uint16_t key[3],
                                                         float value, int lazy, float* out_value);
/** Runs one whole-tree operation (octoslam_ref_op). */
octoslam_ref_status octoslam_ref_tree_apply(octoslam_ref_tree* tree, int op);
/** deleteNode(key, depth): OK if deleted, FALSE if not. */
octoslam_ref_status octoslam_ref_tree_delete_node_key(octoslam_ref_tree* tree, const uint16_t key[3],
                                                      uint8_t depth);
/** search(key, depth): OK writes the node's log-odds, FALSE if no node. */
octoslam_ref_status octoslam_ref_tree_search_key(const octoslam_ref_tree* tree, const uint16_t key[3],
                                                 uint8_t depth, float* out_value);
/** search(point, depth): OK writes the node's log-odds, FALSE if no node / out of bounds. */
octoslam_ref_status octoslam_ref_tree_search_point(const octoslam_ref_tree* tree, const float p[3],
                                                   uint8_t depth, float* out_value);
/** One count (octoslam_ref_count). */
octoslam_ref_status octoslam_ref_tree_count(octoslam_ref_tree* tree, int which, uint64_t* out);
/** getMetricMin/Max/Size (octoslam_ref_metric) into out[3]. */
octoslam_ref_status octoslam_ref_tree_metric(octoslam_ref_tree* tree, int which, double out[3]);
/** volume(). */
octoslam_ref_status octoslam_ref_tree_volume(octoslam_ref_tree* tree, double* out);
/** a == b (OcTreeBaseImpl::operator==): OK writes 1 or 0. */
octoslam_ref_status octoslam_ref_tree_eq(const octoslam_ref_tree* a, const octoslam_ref_tree* b, int* out);

/* ---- rays, insertion, BBX, change detection (octomap_ref_ray.cpp) ---------------------------- */

/** computeRayKeys(origin, end): OK hands the keys (uint16_t[3] each) to sink; FALSE if OctoMap
 *  returned false (sink not called). */
octoslam_ref_status octoslam_ref_tree_compute_ray_keys(octoslam_ref_tree* tree, const float origin[3],
                                                       const float end[3], octoslam_ref_sink sink,
                                                       void* ctx);
/** castRay(origin, direction, end, ignore_unknown, max_range). `end` starts as a copy of origin,
 *  then holds whatever OctoMap left in it; OK writes it to out_end and the return value to *out_hit. */
octoslam_ref_status octoslam_ref_tree_cast_ray(const octoslam_ref_tree* tree, const float origin[3],
                                               const float direction[3], const octoslam_ref_cast_opts* opts,
                                               float out_end[3], int* out_hit);
/** insertPointCloud(cloud, origin, max_range, lazy, discretize). */
octoslam_ref_status octoslam_ref_tree_insert_point_cloud(octoslam_ref_tree* tree, const octoslam_ref_cloud* cloud,
                                                         const float origin[3],
                                                         const octoslam_ref_insert_opts* opts);
/** insertPointCloud(cloud, sensor_origin, frame_origin, max_range, lazy, discretize). */
octoslam_ref_status octoslam_ref_tree_insert_point_cloud_pose(octoslam_ref_tree* tree,
                                                              const octoslam_ref_cloud* cloud,
                                                              const float sensor_origin[3],
                                                              const octoslam_ref_pose* frame_origin,
                                                              const octoslam_ref_insert_opts* opts);
/** insertPointCloudRays(cloud, origin, max_range, lazy); `discretize` is ignored. */
octoslam_ref_status octoslam_ref_tree_insert_point_cloud_rays(octoslam_ref_tree* tree,
                                                              const octoslam_ref_cloud* cloud,
                                                              const float origin[3],
                                                              const octoslam_ref_insert_opts* opts);
/** insertRay(origin, end, max_range, lazy): OK if it returned true, FALSE otherwise. */
octoslam_ref_status octoslam_ref_tree_insert_ray(octoslam_ref_tree* tree, const float origin[3],
                                                 const float end[3], const octoslam_ref_insert_opts* opts);
/** useBBXLimit(enable). */
octoslam_ref_status octoslam_ref_tree_use_bbx_limit(octoslam_ref_tree* tree, int enable);
/** setBBXMax(p) if is_max, else setBBXMin(p). */
octoslam_ref_status octoslam_ref_tree_set_bbx(octoslam_ref_tree* tree, int is_max, const float p[3]);
/** enableChangeDetection(enable). */
octoslam_ref_status octoslam_ref_tree_enable_change_detection(octoslam_ref_tree* tree, int enable);
/** resetChangeDetection(). */
octoslam_ref_status octoslam_ref_tree_reset_change_detection(octoslam_ref_tree* tree);
/** Hands the change map (octoslam_ref_changed_key each, hash order) to sink in one call. */
octoslam_ref_status octoslam_ref_tree_changed_keys(const octoslam_ref_tree* tree, octoslam_ref_sink sink,
                                                   void* ctx);

/* ---- files and iterators (octomap_ref_io.cpp) ------------------------------------------------ */

/** Serialises the tree (octoslam_ref_format) and hands the bytes (uint8_t) to sink once. */
octoslam_ref_status octoslam_ref_tree_write(octoslam_ref_tree* tree, int format, octoslam_ref_sink sink,
                                            void* ctx);
/** New OcTree(resolution_hint) + readBinary(stream over data). OK writes *out (caller frees);
 *  otherwise INVALID and a message (char) goes to err_sink. */
octoslam_ref_status octoslam_ref_tree_read_binary(const uint8_t* data, size_t len, double resolution_hint,
                                                  octoslam_ref_tree** out, octoslam_ref_sink err_sink,
                                                  void* err_ctx);
/** AbstractOcTree::read(stream over data); INVALID (message to err_sink) if it fails or the tree
 *  read is not an OcTree. */
octoslam_ref_status octoslam_ref_tree_read_ot(const uint8_t* data, size_t len, octoslam_ref_tree** out,
                                              octoslam_ref_sink err_sink, void* err_ctx);
/** Runs one iterator and hands all its nodes (octoslam_ref_node each) to sink in one call. */
octoslam_ref_status octoslam_ref_tree_nodes(const octoslam_ref_tree* tree, const octoslam_ref_iter_query* query,
                                            octoslam_ref_sink sink, void* ctx);

/* ---- octomath (octomap_ref_math.cpp) --------------------------------------------------------- */

/** Quaternion(roll, pitch, yaw) (rad) into out (w, x, y, z). */
octoslam_ref_status octoslam_ref_quat_from_rpy(const double rpy[3], float out[4]);
/** a * b (Hamilton product). */
octoslam_ref_status octoslam_ref_quat_mul(const float a[4], const float b[4], float out[4]);
/** q.rotate(v). */
octoslam_ref_status octoslam_ref_quat_rotate(const float q[4], const float v[3], float out[3]);
/** pose.transform(v). */
octoslam_ref_status octoslam_ref_pose_transform(const octoslam_ref_pose* pose, const float v[3], float out[3]);
/** pose.inv(). */
octoslam_ref_status octoslam_ref_pose_inv(const octoslam_ref_pose* pose, octoslam_ref_pose* out);
/** a * b. */
octoslam_ref_status octoslam_ref_pose_mul(const octoslam_ref_pose* a, const octoslam_ref_pose* b,
                                          octoslam_ref_pose* out);
/** Vector3(v).rotate_IP(roll, pitch, yaw) (rad). */
octoslam_ref_status octoslam_ref_rotate_ip(const float v[3], const double rpy[3], float out[3]);

/* ---- ScanGraph and Pointcloud (octomap_ref_graph.cpp) ---------------------------------------- */

/** ScanGraph::readBinary over data: each node (octoslam_ref_scan_node, points valid during the
 *  call) goes to node_sink, one per call; then all edges (octoslam_ref_scan_edge) to edge_sink in
 *  one call. INVALID (message to err_sink) if the stream failed or an edge names a missing node. */
octoslam_ref_status octoslam_ref_graph_read(const uint8_t* data, size_t len,
                                            const octoslam_ref_graph_sinks* sinks);
/** Builds a ScanGraph (node ids as given; edges by node id) and hands ScanGraph::writeBinary's
 *  bytes (uint8_t) to sink. INVALID if an edge names a missing node. */
octoslam_ref_status octoslam_ref_graph_write(const octoslam_ref_graph* graph, octoslam_ref_sink sink,
                                             void* ctx);
/** Pointcloud::read over text; hands the points (float[3] each) to sink in one call. */
octoslam_ref_status octoslam_ref_pointcloud_read_ascii(const char* text, size_t len, octoslam_ref_sink sink,
                                                       void* ctx);

/* Redirects the process's stderr (fd 2) to /dev/null; 0 on success. */
int octoslam_ref_silence_stderr(void);

#ifdef __cplusplus
}
#endif

#endif /* OCTOSLAM_OCTOMAP_REF_H */
