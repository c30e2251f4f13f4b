/*
 * Shared by the SLAM C API tests (slam_api.c, slam_threads.c, slam_localize.c, sync_api.c, …):
 * the check macros (check.h), the synthetic box room, whose ranges are computed analytically from
 * the true pose, and a pipeline that has mapped it.
 * Functions are `static inline` so that a test using only some of them builds warning-free.
 */
#ifndef OCTOSLAM_TEST_SLAM_ROOM_H
#define OCTOSLAM_TEST_SLAM_ROOM_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "octoslam.h"

#define PI 3.14159265358979323846
#define BEAMS 720
/* Scans a test drives through the room; the valgrind builds pass a smaller count (tests/CMakeLists.txt):
 * the same code paths at a twentieth of valgrind's cost per scan. */
#ifndef SCANS
#define SCANS 60
#endif

/* The room: x in [X_LO, X_HI], y in [Y_LO, Y_HI] (m), walls from the floor up; asymmetric so
 * that no two poses see the same ranges. */
#define X_LO (-2.0)
#define X_HI 5.0
#define Y_LO (-3.0)
#define Y_HI 2.5

/* The true pose at scan k: 2 cm forward, 0.5 cm left and 0.004 rad per scan. */
static inline octoslam_planar_pose truth(int k) {
    octoslam_planar_pose p;
    p.x = 0.02 * k;
    p.y = 0.005 * k;
    p.yaw = 0.004 * k;
    return p;
}

/* Range from `p` along the beam at `angle` (rad, laser frame = base frame) to the nearest wall. */
static inline float wall_range(octoslam_planar_pose p, double angle) {
    double a = p.yaw + angle, dx = cos(a), dy = sin(a);
    double tx = dx > 0.0 ? (X_HI - p.x) / dx : (X_LO - p.x) / dx;
    double ty = dy > 0.0 ? (Y_HI - p.y) / dy : (Y_LO - p.y) / dy;
    if (fabs(dx) < 1e-12)
        tx = 1e9;
    if (fabs(dy) < 1e-12)
        ty = 1e9;
    return (float)(tx < ty ? tx : ty);
}

static inline void room_scan(octoslam_planar_pose p, float *ranges) {
    int i;
    for (i = 0; i < BEAMS; i++)
        ranges[i] = wall_range(p, -PI + i * (2.0 * PI / BEAMS));
}

/* An input for `ranges` at `stamp`: level, the base 1.2 m above the floor (downward range). */
static inline octoslam_slam_input make_input(double stamp, const float *ranges, size_t count) {
    octoslam_slam_input in;
    memset(&in, 0, sizeof in);
    in.scan.stamp = stamp;
    in.scan.angle_min = -PI;
    in.scan.angle_increment = 2.0 * PI / BEAMS;
    in.scan.range_min = 0.1;
    in.scan.range_max = 20.0;
    in.scan.ranges = ranges;
    in.scan.count = count;
    in.attitude.stamp = stamp;
    in.altitude.stamp = stamp;
    in.altitude.value = 1.2;
    in.altitude.kind = OCTOSLAM_ALTITUDE_DOWNWARD_RANGE;
    in.prior = NULL;
    return in;
}

static inline octoslam_slam_config default_config(void) {
    octoslam_slam_config c;
    memset(&c, 0, sizeof c);
    CHECK_OK(octoslam_slam_config_default(sizeof c, &c));
    CHECK(c.struct_size == sizeof c && c.mode == OCTOSLAM_MAP_MODE_3D);
    CHECK(c.mapping == OCTOSLAM_MAPPING_AUTO && c.map_resolution == 0.05);
    CHECK(c.map_multi_res_levels == 3 && !c.widen_unknown_space);
    return c;
}

/* A pipeline that has mapped the room (constant mapping) along the first `scans` true poses
 * (stamps 0, 0.05, ...). */
static inline octoslam_slam *room_driven(int scans) {
    octoslam_slam_config c = default_config();
    octoslam_slam *s = NULL;
    octoslam_estimate e;
    float ranges[BEAMS];
    int k;
    c.mapping = OCTOSLAM_MAPPING_CONSTANT;
    CHECK_OK(octoslam_slam_new(&c, &s));
    for (k = 0; s != NULL && k < scans; k++) {
        octoslam_slam_input in;
        room_scan(truth(k), ranges);
        in = make_input(0.05 * k, ranges, BEAMS);
        CHECK_OK(octoslam_slam_process(s, &in, &e));
    }
    return s;
}

/* Serialises the pipeline's map; the caller frees it. Exercises the size query and a short buffer. */
static inline unsigned char *map_bytes(const octoslam_slam *s, octoslam_format format, size_t *len) {
    size_t need = 0, small;
    unsigned char *buf;
    CHECK_OK(octoslam_slam_map_write_buffer(s, format, NULL, &need));
    CHECK(need > 16);
    buf = (unsigned char *)malloc(need);
    memset(buf, 0xAB, need);
    small = need / 2;
    CHECK_STATUS(octoslam_slam_map_write_buffer(s, format, buf, &small), OCTOSLAM_STATUS_BUFFER_TOO_SMALL);
    CHECK(small == need && buf[0] == 0xAB);
    *len = need;
    CHECK_OK(octoslam_slam_map_write_buffer(s, format, buf, len));
    CHECK(*len == need);
    return buf;
}

#endif
