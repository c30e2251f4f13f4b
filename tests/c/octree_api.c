/*
 * C API test of the octree (include/octoslam.h): create, insert, query, cast a ray, write
 * .bt/.ot to a buffer and a file, read them back, and every error path a C caller can hit
 * (NULL arguments, short buffers, bad values) together with the status strings.
 *
 * Builds as C99 and as C++14 with -Wall -Wextra -Wpedantic -Werror; ctest builds it
 * (tests/CMakeLists.txt: also against the static library, under ASan + UBSan, and under
 * valgrind) and runs it as `octree_api SCRATCH_DIR`.
 * Prints one line per failed check and exits 1 if any failed.
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "octoslam.h"

static octoslam_point3f pt(float x, float y, float z) {
    octoslam_point3f p;
    p.x = x;
    p.y = y;
    p.z = z;
    return p;
}

static void test_version_and_status(void) {
    int code;
    CHECK(octoslam_version_number() == OCTOSLAM_VERSION_NUMBER);
    CHECK(OCTOSLAM_VERSION_NUMBER ==
          OCTOSLAM_VERSION_MAJOR * 1000000 + OCTOSLAM_VERSION_MINOR * 1000 + OCTOSLAM_VERSION_PATCH);
    CHECK(octoslam_version() != NULL && strchr(octoslam_version(), '.') != NULL);
    CHECK(strcmp(octoslam_status_str(OCTOSLAM_STATUS_OK), "success") == 0);
    CHECK(strcmp(octoslam_status_str(OCTOSLAM_STATUS_BUFFER_TOO_SMALL),
                 octoslam_status_str(OCTOSLAM_STATUS_NULL_ARGUMENT)) != 0);
    for (code = -2; code < 110; code++) {
        const char *s = octoslam_status_str(code);
        CHECK(s != NULL && s[0] != '\0');
    }
    CHECK(strcmp(octoslam_status_str(42), "unknown status code") == 0);
    CHECK(octoslam_last_error_message() != NULL);
}

static void test_create_errors(void) {
    static int marker;
    octoslam_octree *untouched = (octoslam_octree *)(void *)&marker;
    CHECK_STATUS(octoslam_octree_new(0.0, &untouched), OCTOSLAM_STATUS_INVALID_ARGUMENT);
    CHECK_STATUS(octoslam_octree_new(-0.1, &untouched), OCTOSLAM_STATUS_INVALID_ARGUMENT);
    CHECK_STATUS(octoslam_octree_new((double)NAN, &untouched), OCTOSLAM_STATUS_INVALID_ARGUMENT);
    CHECK(untouched == (octoslam_octree *)(void *)&marker);
    CHECK(strlen(octoslam_last_error_message()) > 0);
    CHECK_STATUS(octoslam_octree_new(0.1, NULL), OCTOSLAM_STATUS_NULL_ARGUMENT);
    octoslam_octree_free(NULL);
}

/* A 1 m x 1 m wall at x = 2 seen from the origin, plus one NaN point. */
static void insert_wall(octoslam_octree *tree) {
    enum { N = 21 * 21 + 1 };
    float *xyz = (float *)malloc(3 * N * sizeof(float));
    octoslam_point_cloud cloud;
    octoslam_insert_options options;
    octoslam_insert_stats stats;
    int i, j, n = 0;
    for (i = 0; i < 21; i++) {
        for (j = 0; j < 21; j++, n++) {
            xyz[3 * n + 0] = 2.0f;
            xyz[3 * n + 1] = -0.5f + 0.05f * (float)i;
            xyz[3 * n + 2] = -0.5f + 0.05f * (float)j;
        }
    }
    xyz[3 * n + 0] = (float)NAN;
    xyz[3 * n + 1] = xyz[3 * n + 2] = 0.0f;
    cloud.xyz = xyz;
    cloud.count = N;
    cloud.sensor_origin = pt(0.0f, 0.0f, 0.0f);
    options.max_range = -1.0;
    options.discretize = false;
    CHECK_OK(octoslam_octree_insert_point_cloud(tree, &cloud, &options, &stats));
    CHECK(stats.occupied_cells > 0 && stats.free_cells > stats.occupied_cells);
    CHECK(stats.skipped_non_finite == 1);
    CHECK_OK(octoslam_octree_insert_point_cloud(tree, &cloud, NULL, NULL));
    cloud.xyz = NULL;
    CHECK_STATUS(octoslam_octree_insert_point_cloud(tree, &cloud, NULL, NULL), OCTOSLAM_STATUS_NULL_ARGUMENT);
    cloud.count = 0;
    CHECK_OK(octoslam_octree_insert_point_cloud(tree, &cloud, NULL, NULL));
    options.max_range = (double)NAN;
    CHECK_STATUS(octoslam_octree_insert_point_cloud(tree, &cloud, &options, NULL), OCTOSLAM_STATUS_NON_FINITE);
    CHECK_STATUS(octoslam_octree_insert_point_cloud(tree, NULL, NULL, NULL), OCTOSLAM_STATUS_NULL_ARGUMENT);
    CHECK_STATUS(octoslam_octree_insert_point_cloud(NULL, &cloud, NULL, NULL), OCTOSLAM_STATUS_NULL_ARGUMENT);
    free(xyz);
}

static void test_queries(const octoslam_octree *tree) {
    octoslam_occupancy occ;
    octoslam_ray ray;
    octoslam_ray_hit hit;
    CHECK_OK(octoslam_octree_occupancy(tree, pt(2.0f, 0.0f, 0.0f), &occ));
    CHECK(occ.known && occ.occupied && occ.probability > 0.5 && occ.log_odds > 0.0f && occ.depth == 16);
    CHECK_OK(octoslam_octree_occupancy(tree, pt(1.0f, 0.0f, 0.0f), &occ));
    CHECK(occ.known && !occ.occupied && occ.probability < 0.5);
    CHECK_OK(octoslam_octree_occupancy(tree, pt(-5.0f, 7.0f, 3.0f), &occ));
    CHECK(!occ.known && !occ.occupied && occ.probability == 0.5);
    occ.log_odds = 123.0f;
    CHECK_STATUS(octoslam_octree_occupancy(tree, pt((float)NAN, 0.0f, 0.0f), &occ), OCTOSLAM_STATUS_NON_FINITE);
    CHECK_STATUS(octoslam_octree_occupancy(tree, pt(1e7f, 0.0f, 0.0f), &occ), OCTOSLAM_STATUS_OUT_OF_BOUNDS);
    CHECK(occ.log_odds == 123.0f);
    CHECK_STATUS(octoslam_octree_occupancy(tree, pt(0.0f, 0.0f, 0.0f), NULL), OCTOSLAM_STATUS_NULL_ARGUMENT);
    CHECK_STATUS(octoslam_octree_occupancy(NULL, pt(0.0f, 0.0f, 0.0f), &occ), OCTOSLAM_STATUS_NULL_ARGUMENT);

    ray.origin = pt(0.05f, 0.05f, 0.05f);
    ray.direction = pt(1.0f, 0.0f, 0.0f);
    ray.max_range = -1.0;
    ray.ignore_unknown = false;
    CHECK_OK(octoslam_octree_cast_ray(tree, &ray, &hit));
    CHECK(hit.hit && hit.stop == OCTOSLAM_RAY_STOP_OCCUPIED && fabsf(hit.end.x - 2.05f) < 1e-4f);
    ray.max_range = 1.0;
    CHECK_OK(octoslam_octree_cast_ray(tree, &ray, &hit));
    CHECK(!hit.hit && hit.stop == OCTOSLAM_RAY_STOP_MAX_RANGE);
    ray.direction = pt(-1.0f, 0.0f, 0.0f);
    ray.max_range = -1.0;
    CHECK_OK(octoslam_octree_cast_ray(tree, &ray, &hit));
    CHECK(!hit.hit && hit.stop == OCTOSLAM_RAY_STOP_UNKNOWN);
    ray.direction = pt(0.0f, 0.0f, 0.0f);
    CHECK_STATUS(octoslam_octree_cast_ray(tree, &ray, &hit), OCTOSLAM_STATUS_INVALID_ARGUMENT);
    CHECK_STATUS(octoslam_octree_cast_ray(tree, NULL, &hit), OCTOSLAM_STATUS_NULL_ARGUMENT);
    CHECK_STATUS(octoslam_octree_cast_ray(tree, &ray, NULL), OCTOSLAM_STATUS_NULL_ARGUMENT);
}

static void test_counts_and_memory(octoslam_octree *tree) {
    octoslam_node_counts counts;
    octoslam_memory_figures mem;
    double res = 0.0;
    float log_odds = 0.0f;
    CHECK_OK(octoslam_octree_resolution(tree, &res));
    CHECK(res == 0.1);
    CHECK_OK(octoslam_octree_counts(tree, &counts));
    CHECK(counts.nodes > counts.leafs && counts.leafs == counts.occupied_leafs + counts.free_leafs);
    CHECK(counts.occupied_leafs > 0);
    CHECK_OK(octoslam_octree_memory(tree, &mem));
    CHECK(mem.octomap_memory_usage > 16 * counts.nodes && mem.heap_bytes > 0 && mem.full_grid_bytes > 0);
    CHECK_OK(octoslam_octree_update_node(tree, pt(5.0f, 5.0f, 5.0f), true, &log_odds));
    CHECK(fabsf(log_odds - 0.8473f) < 1e-3f);
    CHECK_OK(octoslam_octree_update_node(tree, pt(5.0f, 5.0f, 5.0f), false, NULL));
    CHECK_STATUS(octoslam_octree_update_node(tree, pt(0.0f, (float)INFINITY, 0.0f), true, NULL),
                 OCTOSLAM_STATUS_NON_FINITE);
    CHECK_STATUS(octoslam_octree_resolution(NULL, &res), OCTOSLAM_STATUS_NULL_ARGUMENT);
    CHECK_STATUS(octoslam_octree_counts(tree, NULL), OCTOSLAM_STATUS_NULL_ARGUMENT);
    CHECK_STATUS(octoslam_octree_memory(NULL, &mem), OCTOSLAM_STATUS_NULL_ARGUMENT);
}

/* Serialises `tree`; the caller frees the result. Exercises the size query and a short buffer. */
static unsigned char *to_buffer(const octoslam_octree *tree, octoslam_format format, size_t *len) {
    unsigned char *buf;
    size_t need = 0, small;
    CHECK_OK(octoslam_octree_write_buffer(tree, format, NULL, &need));
    CHECK(need > 0);
    buf = (unsigned char *)malloc(need);
    small = need - 1;
    memset(buf, 0xAB, need);
    CHECK_STATUS(octoslam_octree_write_buffer(tree, format, buf, &small), OCTOSLAM_STATUS_BUFFER_TOO_SMALL);
    CHECK(small == need && buf[0] == 0xAB);
    *len = need;
    CHECK_OK(octoslam_octree_write_buffer(tree, format, buf, len));
    CHECK(*len == need);
    return buf;
}

static void test_round_trip(const octoslam_octree *tree, octoslam_format format) {
    size_t len = 0, len2 = 0;
    unsigned char *bytes = to_buffer(tree, format, &len), *bytes2;
    octoslam_octree *back = NULL;
    CHECK_OK(octoslam_octree_read_buffer(bytes, len, format, &back));
    if (back == NULL) {
        free(bytes);
        return;
    }
    bytes2 = to_buffer(back, format, &len2);
    CHECK(len == len2 && memcmp(bytes, bytes2, len) == 0);
    CHECK_STATUS(octoslam_octree_read_buffer(bytes, len / 2, format, &back), OCTOSLAM_STATUS_FORMAT);
    CHECK_STATUS(octoslam_octree_read_buffer(NULL, 10, format, &back), OCTOSLAM_STATUS_NULL_ARGUMENT);
    CHECK_STATUS(octoslam_octree_read_buffer(bytes, len, 7, &back), OCTOSLAM_STATUS_INVALID_ARGUMENT);
    CHECK_STATUS(octoslam_octree_write_buffer(tree, format, bytes, NULL), OCTOSLAM_STATUS_NULL_ARGUMENT);
    octoslam_octree_free(back);
    free(bytes);
    free(bytes2);
}

static void test_files(const octoslam_octree *tree, const char *dir) {
    char path[4096];
    octoslam_octree *back = NULL;
    octoslam_node_counts a, b;
    snprintf(path, sizeof path, "%s/octree_api.bt", dir);
    CHECK_OK(octoslam_octree_write_path(tree, path, OCTOSLAM_FORMAT_BT));
    CHECK_OK(octoslam_octree_read_path(path, OCTOSLAM_FORMAT_BT, &back));
    CHECK_STATUS(octoslam_octree_read_path(path, OCTOSLAM_FORMAT_OT, &back), OCTOSLAM_STATUS_FORMAT);
    if (back != NULL) {
        CHECK_OK(octoslam_octree_counts(back, &b));
        CHECK_OK(octoslam_octree_counts(tree, &a));
        CHECK(b.nodes > 0 && b.nodes <= a.nodes);
        octoslam_octree_free(back);
    }
    snprintf(path, sizeof path, "%s/no/such/dir/x.ot", dir);
    CHECK_STATUS(octoslam_octree_write_path(tree, path, OCTOSLAM_FORMAT_OT), OCTOSLAM_STATUS_IO);
    CHECK_STATUS(octoslam_octree_read_path(path, OCTOSLAM_FORMAT_OT, &back), OCTOSLAM_STATUS_IO);
    CHECK(strstr(octoslam_last_error_message(), "x.ot") != NULL);
    CHECK_STATUS(octoslam_octree_read_path(NULL, OCTOSLAM_FORMAT_OT, &back), OCTOSLAM_STATUS_NULL_ARGUMENT);
    CHECK_STATUS(octoslam_octree_read_path("", OCTOSLAM_FORMAT_OT, &back), OCTOSLAM_STATUS_INVALID_ARGUMENT);
    CHECK_STATUS(octoslam_octree_write_path(tree, path, 0), OCTOSLAM_STATUS_INVALID_ARGUMENT);
}

typedef struct {
    size_t count;
    double min_size;
} voxel_tally;

static void tally(void *user, float x, float y, float z, double size) {
    voxel_tally *t = (voxel_tally *)user;
    (void)y;
    (void)z;
    t->count++;
    if (size < t->min_size)
        t->min_size = size;
    CHECK(x > 1.9f && x < 5.1f);
}

static void test_voxels(const octoslam_octree *tree) {
    size_t count = 0, small = 1, i;
    octoslam_voxel *voxels;
    voxel_tally t;
    t.count = 0;
    t.min_size = 1e9;
    CHECK_OK(octoslam_octree_occupied_voxels(tree, NULL, &count));
    CHECK(count > 1);
    voxels = (octoslam_voxel *)malloc(count * sizeof(octoslam_voxel));
    CHECK_STATUS(octoslam_octree_occupied_voxels(tree, voxels, &small), OCTOSLAM_STATUS_BUFFER_TOO_SMALL);
    CHECK(small == count);
    CHECK_OK(octoslam_octree_occupied_voxels(tree, voxels, &count));
    for (i = 0; i < count; i++)
        CHECK(voxels[i].size >= 0.1 - 1e-9 && (fabsf(voxels[i].x - 2.05f) < 0.06f || fabsf(voxels[i].x - 5.05f) < 0.06f));
    CHECK_OK(octoslam_octree_for_each_occupied(tree, tally, &t));
    CHECK(t.count == count && fabs(t.min_size - 0.1) < 1e-9);
    CHECK_STATUS(octoslam_octree_for_each_occupied(tree, NULL, &t), OCTOSLAM_STATUS_NULL_ARGUMENT);
    CHECK_STATUS(octoslam_octree_occupied_voxels(tree, voxels, NULL), OCTOSLAM_STATUS_NULL_ARGUMENT);
    free(voxels);
}

/* Concurrent const calls on one tree are allowed by the docs. */
static void *reader(void *arg) {
    const octoslam_octree *tree = (const octoslam_octree *)arg;
    octoslam_ray ray;
    octoslam_ray_hit hit;
    int i, ok = 1;
    ray.origin = pt(0.05f, 0.0f, 0.0f);
    ray.max_range = -1.0;
    ray.ignore_unknown = false;
    for (i = 0; i < 200; i++) {
        ray.direction = pt(1.0f, 0.002f * (float)(i % 100), -0.001f * (float)(i % 50));
        ok &= octoslam_octree_cast_ray(tree, &ray, &hit) == OCTOSLAM_STATUS_OK && hit.hit;
    }
    return ok ? arg : NULL;
}

static void test_threads(const octoslam_octree *tree) {
    pthread_t th[2];
    void *ret[2];
    int i;
    for (i = 0; i < 2; i++)
        CHECK(pthread_create(&th[i], NULL, reader, (void *)tree) == 0);
    for (i = 0; i < 2; i++) {
        CHECK(pthread_join(th[i], &ret[i]) == 0);
        CHECK(ret[i] == (void *)tree);
    }
}

int main(int argc, char **argv) {
    const char *dir = argc > 1 ? argv[1] : ".";
    octoslam_octree *tree = NULL;
    test_version_and_status();
    test_create_errors();
    CHECK_OK(octoslam_octree_new(0.1, &tree));
    if (tree == NULL)
        return 1;
    insert_wall(tree);
    test_queries(tree);
    test_threads(tree);
    test_counts_and_memory(tree);
    test_round_trip(tree, OCTOSLAM_FORMAT_BT);
    test_round_trip(tree, OCTOSLAM_FORMAT_OT);
    test_files(tree, dir);
    test_voxels(tree);
    octoslam_octree_free(tree);
    if (failures != 0) {
        fprintf(stderr, "octree_api: %d check(s) failed\n", failures);
        return 1;
    }
    printf("octree_api: all checks passed (octoslam %s)\n", octoslam_version());
    return 0;
}
