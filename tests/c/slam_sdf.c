/*
 * C API test of the signed-distance map (include/octoslam.h, `[map] kind = "sdf"`): a pipeline
 * made from TOML registers against it while driving through the synthetic box room
 * (slam_room.h); the map to a buffer and a file and back, its zero crossing as an octree handle
 * and a .bt file that reads back; an occupancy pipeline and hostile arguments are refused with
 * the documented status and leave the map unchanged.
 *
 * Builds as C99 and as C++14 with -Wall -Wextra -Wpedantic -Werror; ctest builds it
 * (tests/CMakeLists.txt) and runs it as `slam_sdf SCRATCH_DIR`.
 * Prints one line per failed check and exits 1 if any failed.
 */
#define _POSIX_C_SOURCE 200809L

#include "slam_room.h"

/* The signed-distance map's bytes; the caller frees them. Exercises the size query and a short
 * buffer. */
static unsigned char *sdf_bytes(const octoslam_slam *s, size_t *len) {
    size_t need = 0, small;
    unsigned char *buf;
    CHECK_OK(octoslam_slam_sdf_write_buffer(s, NULL, &need));
    CHECK(need > 100);
    buf = (unsigned char *)malloc(need);
    memset(buf, 0xAB, need);
    small = need - 1;
    CHECK_STATUS(octoslam_slam_sdf_write_buffer(s, buf, &small), OCTOSLAM_STATUS_BUFFER_TOO_SMALL);
    CHECK(small == need && buf[0] == 0xAB);
    *len = need;
    CHECK_OK(octoslam_slam_sdf_write_buffer(s, buf, len));
    return buf;
}

static octoslam_slam *drive(const char *toml) {
    octoslam_slam *s = NULL;
    octoslam_estimate e;
    octoslam_slam_input in;
    float ranges[BEAMS];
    int k;
    CHECK_OK(octoslam_slam_new_from_toml(toml, &s));
    if (s == NULL)
        return NULL;
    for (k = 0; k < SCANS; k++) {
        room_scan(truth(k), ranges);
        in = make_input(0.05 * k, ranges, BEAMS);
        CHECK_OK(octoslam_slam_process(s, &in, &e));
    }
    return s;
}

static void test_sdf(const char *dir) {
    octoslam_slam *s = drive("[map]\nkind = \"sdf\"\n");
    octoslam_map_kind kind = 0;
    octoslam_planar_pose p;
    octoslam_octree *tree = NULL, *read = NULL;
    octoslam_node_counts counts;
    unsigned char *live, *again;
    size_t len = 0, len2 = 0;
    char path[4096], bt[4096];
    if (s == NULL)
        return;
    CHECK_OK(octoslam_slam_map_kind(s, &kind));
    CHECK(kind == OCTOSLAM_MAP_KIND_SDF);
    CHECK_OK(octoslam_slam_pose(s, &p));
    CHECK(fabs(p.x - truth(SCANS - 1).x) < 0.05 && fabs(p.y - truth(SCANS - 1).y) < 0.05);
    live = sdf_bytes(s, &len);
    snprintf(path, sizeof path, "%s/room.sdf", dir);
    CHECK_OK(octoslam_slam_sdf_write_path(s, path));
    CHECK_OK(octoslam_slam_reset(s));
    CHECK_OK(octoslam_slam_sdf_read_path(s, path));
    again = sdf_bytes(s, &len2);
    CHECK(len2 == len && memcmp(live, again, len) == 0);
    free(again);
    CHECK_STATUS(octoslam_slam_sdf_read_buffer(s, live, len / 2), OCTOSLAM_STATUS_FORMAT);
    CHECK_OK(octoslam_slam_sdf_read_buffer(s, live, len));
    CHECK_OK(octoslam_slam_sdf_surface_copy(s, &tree));
    CHECK_OK(octoslam_octree_counts(tree, &counts));
    CHECK(counts.occupied_leafs > 100);
    snprintf(bt, sizeof bt, "%s/surface.bt", dir);
    CHECK_OK(octoslam_slam_sdf_surface_write_bt(s, bt));
    CHECK_OK(octoslam_octree_read_path(bt, OCTOSLAM_FORMAT_BT, &read));
    CHECK(read != NULL);
    octoslam_octree_free(read);
    octoslam_octree_free(tree);
    CHECK_STATUS(octoslam_slam_sdf_write_path(s, ""), OCTOSLAM_STATUS_INVALID_ARGUMENT);
    CHECK_STATUS(octoslam_slam_sdf_write_path(s, NULL), OCTOSLAM_STATUS_NULL_ARGUMENT);
    CHECK_STATUS(octoslam_slam_sdf_read_buffer(NULL, live, len), OCTOSLAM_STATUS_NULL_ARGUMENT);
    CHECK_STATUS(octoslam_slam_sdf_read_buffer(s, NULL, 4), OCTOSLAM_STATUS_NULL_ARGUMENT);
    again = sdf_bytes(s, &len2);
    CHECK(len2 == len && memcmp(live, again, len) == 0);
    free(again);
    free(live);
    octoslam_slam_free(s);
}

static void test_occupancy_refuses(void) {
    octoslam_slam *s = drive("");
    octoslam_map_kind kind = 0;
    octoslam_octree *tree = NULL;
    size_t len = 0;
    unsigned char junk[8] = {0};
    if (s == NULL)
        return;
    CHECK_OK(octoslam_slam_map_kind(s, &kind));
    CHECK(kind == OCTOSLAM_MAP_KIND_OCCUPANCY);
    CHECK_STATUS(octoslam_slam_sdf_write_buffer(s, NULL, &len), OCTOSLAM_STATUS_INVALID_ARGUMENT);
    CHECK_STATUS(octoslam_slam_sdf_read_buffer(s, junk, sizeof junk), OCTOSLAM_STATUS_INVALID_ARGUMENT);
    CHECK_STATUS(octoslam_slam_sdf_surface_copy(s, &tree), OCTOSLAM_STATUS_INVALID_ARGUMENT);
    CHECK(tree == NULL);
    CHECK_STATUS(octoslam_slam_map_kind(s, NULL), OCTOSLAM_STATUS_NULL_ARGUMENT);
    octoslam_slam_free(s);
}

int main(int argc, char **argv) {
    const char *dir = argc > 1 ? argv[1] : ".";
    test_sdf(dir);
    test_occupancy_refuses();
    if (failures != 0) {
        fprintf(stderr, "slam_sdf: %d check(s) failed\n", failures);
        return 1;
    }
    printf("slam_sdf: all checks passed (octoslam %s)\n", octoslam_version());
    return 0;
}
