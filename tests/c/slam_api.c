/*
 * C API test of the SLAM pipeline (include/octoslam.h): a vehicle driving through a synthetic
 * box room (slam_room.h computes the ranges analytically), scans in, poses out; the map to a
 * buffer and back, into an octree handle and files; hostile input (NULL pointers, empty and
 * short scans, NaN ranges, stamps going backwards, bad configurations). The thread-safety
 * claims are tested in slam_threads.c.
 *
 * Builds as C99 and as C++14 with -Wall -Wextra -Wpedantic -Werror; ctest builds it
 * (tests/CMakeLists.txt: also against the static library, under ASan + UBSan, and under
 * valgrind) and runs it as `slam_api SCRATCH_DIR`.
 * Prints one line per failed check and exits 1 if any failed.
 */
#define _POSIX_C_SOURCE 200809L

#include "slam_room.h"

static void test_config(void) {
    static int marker;
    octoslam_slam *untouched = (octoslam_slam *)(void *)&marker, *s = NULL;
    octoslam_slam_config c = default_config(), bad;
    octoslam_planar_pose p;
    CHECK_STATUS(octoslam_slam_config_default(sizeof c - 1, &c), OCTOSLAM_STATUS_INVALID_ARGUMENT);
    CHECK_STATUS(octoslam_slam_config_default(sizeof c, NULL), OCTOSLAM_STATUS_NULL_ARGUMENT);
    bad = c;
    bad.map_resolution = 0.0;
    CHECK_STATUS(octoslam_slam_new(&bad, &untouched), OCTOSLAM_STATUS_CONFIG);
    CHECK(strstr(octoslam_last_error_message(), "map_resolution") != NULL);
    bad = c;
    bad.mode = 0;
    CHECK_STATUS(octoslam_slam_new(&bad, &untouched), OCTOSLAM_STATUS_CONFIG);
    bad = c;
    bad.laser_min_dist = 50.0;
    CHECK_STATUS(octoslam_slam_new(&bad, &untouched), OCTOSLAM_STATUS_CONFIG);
    bad = c;
    bad.map_multi_res_levels = 0;
    CHECK_STATUS(octoslam_slam_new(&bad, &untouched), OCTOSLAM_STATUS_CONFIG);
    bad = c;
    bad.initial_pose.x = (double)NAN;
    CHECK_STATUS(octoslam_slam_new(&bad, &untouched), OCTOSLAM_STATUS_CONFIG);
    bad = c;
    bad.struct_size = 8;
    CHECK_STATUS(octoslam_slam_new(&bad, &untouched), OCTOSLAM_STATUS_INVALID_ARGUMENT);
    CHECK_STATUS(octoslam_slam_new(NULL, &untouched), OCTOSLAM_STATUS_NULL_ARGUMENT);
    CHECK_STATUS(octoslam_slam_new(&c, NULL), OCTOSLAM_STATUS_NULL_ARGUMENT);
    CHECK_STATUS(octoslam_slam_new_from_toml("[map]\nmode = \"4d\"\n", &untouched), OCTOSLAM_STATUS_CONFIG);
    CHECK_STATUS(octoslam_slam_new_from_toml("[map\n", &untouched), OCTOSLAM_STATUS_CONFIG);
    CHECK_STATUS(octoslam_slam_new_from_toml("[grid]\nmap_resolution = 0.1\n", &untouched), OCTOSLAM_STATUS_CONFIG);
    CHECK_STATUS(octoslam_slam_new_from_toml(NULL, &untouched), OCTOSLAM_STATUS_NULL_ARGUMENT);
    CHECK(untouched == (octoslam_slam *)(void *)&marker);
    CHECK_OK(octoslam_slam_new_from_toml("[map]\nmode = \"2d\"\n[initial_pose]\ny = 0.5\n", &s));
    CHECK_OK(octoslam_slam_pose(s, &p));
    CHECK(p.x == 0.0 && p.y == 0.5 && p.yaw == 0.0);
    octoslam_slam_free(s);
    octoslam_slam_free(NULL);
}

static int finite_positive_covariance(const octoslam_estimate *e) {
    int i, ok = 1;
    for (i = 0; i < 9; i++)
        ok &= isfinite(e->covariance[i]) != 0;
    for (i = 0; i < 3; i++)
        ok &= e->covariance[4 * i] > 0.0;
    /* symmetric, and the 2x2 minors of a positive definite matrix are positive */
    ok &= fabs(e->covariance[1] - e->covariance[3]) <= 1e-9 * (e->covariance[0] + e->covariance[4]);
    ok &= e->covariance[0] * e->covariance[4] > e->covariance[1] * e->covariance[3];
    return ok;
}

/* Both forms of map_from_base agree, and carry z from the downward range. */
static int pose_forms_agree(const octoslam_estimate *e) {
    const double *m = e->map_from_base_matrix, *q = e->map_from_base_quat_xyzw;
    double norm = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
    double r00 = 1.0 - 2.0 * (q[1] * q[1] + q[2] * q[2]), r10 = 2.0 * (q[0] * q[1] + q[2] * q[3]);
    return fabs(norm - 1.0) < 1e-9 && m[3] == e->map_from_base_xyz[0] && m[7] == e->map_from_base_xyz[1] &&
           m[11] == e->map_from_base_xyz[2] && fabs(m[11] - 1.2) < 1e-9 && m[15] == 1.0 &&
           fabs(m[0] - r00) < 1e-9 && fabs(m[4] - r10) < 1e-9 && m[3] == e->pose.x &&
           fabs(atan2(m[4], m[0]) - e->pose.yaw) < 1e-9;
}

/* Drives SCANS scans through the room; every third scan carries an odometry prior. */
static octoslam_slam *test_run(void) {
    octoslam_slam_config c = default_config();
    octoslam_slam *s = NULL;
    octoslam_estimate e;
    octoslam_motion_prior odo;
    octoslam_planar_pose p, t = truth(SCANS - 1);
    float ranges[BEAMS];
    int k, bad_cov = 0, bad_forms = 0, unmapped = 0;
    c.mapping = OCTOSLAM_MAPPING_CONSTANT;
    c.laser_max_dist = 15.0;
    CHECK_OK(octoslam_slam_new(&c, &s));
    if (s == NULL)
        return NULL;
    memset(&odo, 0, sizeof odo);
    odo.kind = OCTOSLAM_MOTION_PRIOR_ODOMETRY_INCREMENT;
    odo.dx = 0.02;
    odo.dyaw = 0.004;
    for (k = 0; k < SCANS; k++) {
        octoslam_slam_input in;
        room_scan(truth(k), ranges);
        in = make_input(0.05 * k, ranges, BEAMS);
        in.prior = k % 3 == 2 ? &odo : NULL;
        CHECK_OK(octoslam_slam_process(s, &in, &e));
        bad_cov += k > 0 && !finite_positive_covariance(&e);
        bad_forms += !pose_forms_agree(&e);
        unmapped += !e.mapped;
    }
    CHECK(bad_cov == 0 && bad_forms == 0 && unmapped == 0);
    CHECK(e.stamp == 0.05 * (SCANS - 1) && e.points_matched > 600 && e.points_used > 300);
    CHECK(e.beams_skipped == 0 && isfinite(e.final_residual) && e.final_residual >= 0.0);
    CHECK(e.filter_seconds >= 0.0 && e.matching_seconds > 0.0 && e.mapping_seconds > 0.0);
    CHECK(e.hessian_eigenvalues[0] > 0.0 && e.hessian_eigenvalues[0] <= e.hessian_eigenvalues[2]);
    CHECK_OK(octoslam_slam_pose(s, &p));
    CHECK(p.x == e.pose.x && p.y == e.pose.y && p.yaw == e.pose.yaw);
    /* 1.2 m driven on 5 cm cells: within about one cell (observed: 3.5 cm, 0.0001 rad) */
    if (!(hypot(p.x - t.x, p.y - t.y) < 0.06 && fabs(p.yaw - t.yaw) < 0.01)) {
        fprintf(stderr, "pose (%g, %g, %g), truth (%g, %g, %g)\n", p.x, p.y, p.yaw, t.x, t.y, t.yaw);
        failures++;
    }
    return s;
}

/* The wall x = X_HI is occupied (its cells start at X_HI or end there, depending on rounding),
 * the room inside is free. */
static void check_walls(const octoslam_octree *tree) {
    octoslam_occupancy before_wall, after_wall, inside;
    octoslam_point3f p;
    p.y = 0.3f;
    p.z = 1.2f;
    p.x = (float)(X_HI - 0.02);
    CHECK_OK(octoslam_octree_occupancy(tree, p, &before_wall));
    p.x = (float)(X_HI + 0.02);
    CHECK_OK(octoslam_octree_occupancy(tree, p, &after_wall));
    CHECK(before_wall.occupied || after_wall.occupied);
    p.x = 2.0f;
    CHECK_OK(octoslam_octree_occupancy(tree, p, &inside));
    CHECK(inside.known && !inside.occupied);
}

static void test_map(octoslam_slam *s, const char *dir) {
    size_t bt_len = 0, ot_len = 0, copy_len = 0;
    unsigned char *bt = map_bytes(s, OCTOSLAM_FORMAT_BT, &bt_len), *ot = map_bytes(s, OCTOSLAM_FORMAT_OT, &ot_len);
    unsigned char *again;
    octoslam_octree *tree = NULL, *copy = NULL;
    char path[4096];
    CHECK_OK(octoslam_octree_read_buffer(bt, bt_len, OCTOSLAM_FORMAT_BT, &tree));
    if (tree != NULL)
        check_walls(tree);
    CHECK_OK(octoslam_slam_map_copy(s, &copy));
    if (copy != NULL) {
        check_walls(copy);
        again = (unsigned char *)malloc(ot_len);
        copy_len = ot_len;
        CHECK_OK(octoslam_octree_write_buffer(copy, OCTOSLAM_FORMAT_OT, again, &copy_len));
        CHECK(copy_len == ot_len && memcmp(again, ot, ot_len) == 0);
        free(again);
    }
    /* back into the pipeline: from a buffer, and from files (also under a neutral name) */
    CHECK_OK(octoslam_slam_map_read_buffer(s, ot, ot_len, OCTOSLAM_FORMAT_OT));
    again = map_bytes(s, OCTOSLAM_FORMAT_OT, &copy_len);
    CHECK(copy_len == ot_len && memcmp(again, ot, ot_len) == 0);
    free(again);
    CHECK_STATUS(octoslam_slam_map_read_buffer(s, bt, bt_len / 3, OCTOSLAM_FORMAT_BT), OCTOSLAM_STATUS_FORMAT);
    CHECK_STATUS(octoslam_slam_map_read_buffer(s, bt, bt_len, 9), OCTOSLAM_STATUS_INVALID_ARGUMENT);
    CHECK_STATUS(octoslam_slam_map_read_buffer(s, NULL, 5, OCTOSLAM_FORMAT_BT), OCTOSLAM_STATUS_NULL_ARGUMENT);
    CHECK_STATUS(octoslam_slam_map_write_buffer(s, OCTOSLAM_FORMAT_BT, bt, NULL), OCTOSLAM_STATUS_NULL_ARGUMENT);
    CHECK_STATUS(octoslam_slam_map_write_buffer(NULL, OCTOSLAM_FORMAT_BT, NULL, &copy_len), OCTOSLAM_STATUS_NULL_ARGUMENT);
    snprintf(path, sizeof path, "%s/slam_map.bt", dir);
    CHECK_OK(octoslam_slam_map_write_path(s, path, OCTOSLAM_FORMAT_BT));
    CHECK_OK(octoslam_slam_map_read_path(s, path, OCTOSLAM_FORMAT_BT));
    snprintf(path, sizeof path, "%s/slam_map.data", dir);
    CHECK_OK(octoslam_slam_map_write_path(s, path, OCTOSLAM_FORMAT_OT));
    CHECK_OK(octoslam_slam_map_read_path(s, path, OCTOSLAM_FORMAT_OT));
    CHECK_STATUS(octoslam_slam_map_read_path(s, path, OCTOSLAM_FORMAT_BT), OCTOSLAM_STATUS_FORMAT);
    snprintf(path, sizeof path, "%s/no/such/dir/m.bt", dir);
    CHECK_STATUS(octoslam_slam_map_write_path(s, path, OCTOSLAM_FORMAT_BT), OCTOSLAM_STATUS_IO);
    CHECK_STATUS(octoslam_slam_map_read_path(s, path, OCTOSLAM_FORMAT_BT), OCTOSLAM_STATUS_IO);
    CHECK_STATUS(octoslam_slam_map_read_path(s, "", OCTOSLAM_FORMAT_BT), OCTOSLAM_STATUS_INVALID_ARGUMENT);
    CHECK_STATUS(octoslam_slam_map_copy(NULL, &copy), OCTOSLAM_STATUS_NULL_ARGUMENT);
    CHECK_STATUS(octoslam_slam_map_copy(s, NULL), OCTOSLAM_STATUS_NULL_ARGUMENT);
    octoslam_octree_free(tree);
    octoslam_octree_free(copy);
    free(bt);
    free(ot);
}

static int same_pose(octoslam_planar_pose a, octoslam_planar_pose b) {
    return a.x == b.x && a.y == b.y && a.yaw == b.yaw;
}

/* Every rejected call leaves the pose and `*out` alone. `s` has seen stamps up to `last`. */
static void test_hostile(octoslam_slam *s, double last) {
    float ranges[BEAMS];
    octoslam_slam_input in;
    octoslam_estimate e, marker;
    octoslam_motion_prior prior;
    octoslam_planar_pose before, after, nan_pose;
    octoslam_status st;
    int i;
    room_scan(truth(SCANS - 1), ranges);
    memset(&marker, 0x5A, sizeof marker); /* bytes only: never read as a struct */
    memset(&e, 0x5A, sizeof e);
    CHECK_OK(octoslam_slam_pose(s, &before));
    in = make_input(last - 0.01, ranges, BEAMS); /* backwards in time */
    CHECK_STATUS(octoslam_slam_process(s, &in, &e), OCTOSLAM_STATUS_REJECTED);
    CHECK(strstr(octoslam_last_error_message(), "back") != NULL);
    in = make_input((double)NAN, ranges, BEAMS);
    CHECK_STATUS(octoslam_slam_process(s, &in, &e), OCTOSLAM_STATUS_REJECTED);
    in = make_input(last, ranges, 0); /* empty */
    CHECK_STATUS(octoslam_slam_process(s, &in, &e), OCTOSLAM_STATUS_REJECTED);
    in.scan.ranges = NULL;
    CHECK_STATUS(octoslam_slam_process(s, &in, &e), OCTOSLAM_STATUS_REJECTED);
    in.scan.count = 10;
    CHECK_STATUS(octoslam_slam_process(s, &in, &e), OCTOSLAM_STATUS_NULL_ARGUMENT);
    for (i = 0; i < BEAMS; i++)
        ranges[i] = (float)NAN;
    in = make_input(last, ranges, BEAMS); /* nothing usable */
    CHECK_STATUS(octoslam_slam_process(s, &in, &e), OCTOSLAM_STATUS_REJECTED);
    room_scan(truth(SCANS - 1), ranges);
    in = make_input(last, ranges, BEAMS);
    in.attitude.roll = (double)INFINITY;
    CHECK_STATUS(octoslam_slam_process(s, &in, &e), OCTOSLAM_STATUS_REJECTED);
    in = make_input(last, ranges, BEAMS);
    in.altitude.value = -1.0;
    CHECK_STATUS(octoslam_slam_process(s, &in, &e), OCTOSLAM_STATUS_REJECTED);
    in.altitude.kind = 77;
    CHECK_STATUS(octoslam_slam_process(s, &in, &e), OCTOSLAM_STATUS_INVALID_ARGUMENT);
    in = make_input(last, ranges, BEAMS);
    in.scan.angle_increment = (double)NAN;
    CHECK_STATUS(octoslam_slam_process(s, &in, &e), OCTOSLAM_STATUS_REJECTED);
    in = make_input(last, ranges, BEAMS);
    memset(&prior, 0, sizeof prior);
    prior.kind = OCTOSLAM_MOTION_PRIOR_YAW_RATE;
    prior.yaw_rate = (double)NAN;
    in.prior = &prior;
    CHECK_STATUS(octoslam_slam_process(s, &in, &e), OCTOSLAM_STATUS_REJECTED);
    prior.kind = 0;
    CHECK_STATUS(octoslam_slam_process(s, &in, &e), OCTOSLAM_STATUS_INVALID_ARGUMENT);
    in.prior = NULL;
    CHECK_STATUS(octoslam_slam_process(NULL, &in, &e), OCTOSLAM_STATUS_NULL_ARGUMENT);
    CHECK_STATUS(octoslam_slam_process(s, NULL, &e), OCTOSLAM_STATUS_NULL_ARGUMENT);
    CHECK_STATUS(octoslam_slam_process(s, &in, NULL), OCTOSLAM_STATUS_NULL_ARGUMENT);
    nan_pose = before;
    nan_pose.yaw = (double)NAN;
    CHECK_STATUS(octoslam_slam_set_initial_pose(s, nan_pose), OCTOSLAM_STATUS_INVALID_ARGUMENT);
    CHECK_STATUS(octoslam_slam_set_initial_pose(NULL, before), OCTOSLAM_STATUS_NULL_ARGUMENT);
    CHECK_STATUS(octoslam_slam_pose(s, NULL), OCTOSLAM_STATUS_NULL_ARGUMENT);
    CHECK_STATUS(octoslam_slam_pose(NULL, &after), OCTOSLAM_STATUS_NULL_ARGUMENT);
    CHECK_STATUS(octoslam_slam_reset(NULL), OCTOSLAM_STATUS_NULL_ARGUMENT);
    CHECK(memcmp(&e, &marker, sizeof e) == 0);
    CHECK_OK(octoslam_slam_pose(s, &after));
    CHECK(same_pose(before, after));

    /* A few NaN and out-of-range beams are skipped and counted; a short scan (its first 40
     * beams, the caller's count) is matched or rejected, never read past. */
    for (i = 0; i < 25; i++)
        ranges[i * 7] = i % 2 ? (float)NAN : 100.0f;
    in = make_input(last, ranges, BEAMS);
    CHECK_OK(octoslam_slam_process(s, &in, &e));
    CHECK(e.beams_skipped == 25);
    CHECK_OK(octoslam_slam_pose(s, &before));
    in = make_input(last + 0.01, ranges + BEAMS - 40, 40);
    st = octoslam_slam_process(s, &in, &e);
    CHECK(st == OCTOSLAM_STATUS_OK || st == OCTOSLAM_STATUS_REJECTED);
    CHECK_OK(octoslam_slam_pose(s, &after));
    CHECK(st == OCTOSLAM_STATUS_OK || same_pose(before, after));
}

int main(int argc, char **argv) {
    const char *dir = argc > 1 ? argv[1] : ".";
    octoslam_slam *s;
    octoslam_planar_pose p;
    octoslam_estimate e;
    octoslam_slam_input in;
    float ranges[BEAMS];
    test_config();
    s = test_run();
    if (s == NULL)
        return 1;
    test_map(s, dir);
    test_hostile(s, 0.05 * (SCANS - 1));
    CHECK_OK(octoslam_slam_reset(s));
    room_scan(truth(0), ranges);
    in = make_input(0.0, ranges, BEAMS); /* after a reset any stamp is fine */
    CHECK_OK(octoslam_slam_process(s, &in, &e));
    CHECK_OK(octoslam_slam_pose(s, &p));
    CHECK(fabs(p.x) < 1e-6 && fabs(p.y) < 1e-6 && e.mapped);
    octoslam_slam_free(s);
    if (failures != 0) {
        fprintf(stderr, "slam_api: %d check(s) failed\n", failures);
        return 1;
    }
    printf("slam_api: all checks passed (octoslam %s)\n", octoslam_version());
    return 0;
}
