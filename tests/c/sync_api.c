/*
 * C API test of the stamp matching (include/octoslam.h, octoslam_sensor_sync): the online loop of
 * a ROS-like driver — IMU at 50 Hz, altitude at 20 Hz, scans at 10 Hz into the box room of
 * slam_room.h; each scan waits until the synchroniser says its readings are final, then its
 * attitude and altitude from the synchroniser go into octoslam_slam_process(). Also: the line fit
 * against noisy roll, the nearest-reading fallback, odometry increments, readings out of order
 * and with NaN, and hostile arguments (NULL, bad limits, a wrong struct_size).
 *
 * Builds as C99 and as C++14 with -Wall -Wextra -Wpedantic -Werror; tests/c_api.rs builds it
 * (under AddressSanitizer + UBSan where available) and runs it as `sync_api SCRATCH_DIR`.
 * Prints one line per failed check and exits 1 if any failed.
 */
#include "slam_room.h"

static octoslam_sync_config sync_defaults(void) {
    octoslam_sync_config c;
    memset(&c, 0, sizeof c);
    CHECK_OK(octoslam_sync_config_default(sizeof c, &c));
    CHECK(c.struct_size == sizeof c && c.nearest_tolerance_s == 0.1 && c.attitude_window_s == 0.1);
    CHECK(c.wait_s == 0.1 && c.jump_back_s == 1.0 && c.capacity == 2000);
    CHECK(c.use_imu && c.use_altitude && !c.use_odometry);
    return c;
}

static octoslam_imu_reading imu_reading(double stamp, double roll, double pitch) {
    octoslam_imu_reading r;
    r.stamp = stamp;
    r.roll = roll;
    r.pitch = pitch;
    r.yaw = (double)NAN; /* no magnetometer */
    r.yaw_rate = 0.04;   /* rad/s: 0.004 rad per scan */
    return r;
}

static octoslam_altitude range_reading(double stamp, double value) {
    octoslam_altitude a;
    a.stamp = stamp;
    a.value = value;
    a.kind = OCTOSLAM_ALTITUDE_DOWNWARD_RANGE;
    return a;
}

static void test_config(void) {
    static int marker;
    octoslam_sensor_sync *untouched = (octoslam_sensor_sync *)(void *)&marker, *s = NULL;
    octoslam_sync_config c = sync_defaults(), bad;
    bool settled = false;
    CHECK_STATUS(octoslam_sync_config_default(sizeof c - 1, &c), OCTOSLAM_STATUS_INVALID_ARGUMENT);
    CHECK_STATUS(octoslam_sync_config_default(sizeof c, NULL), OCTOSLAM_STATUS_NULL_ARGUMENT);
    bad = c;
    bad.attitude_window_s = (double)INFINITY;
    CHECK_STATUS(octoslam_sensor_sync_new(&bad, &untouched), OCTOSLAM_STATUS_CONFIG);
    CHECK(strstr(octoslam_last_error_message(), "attitude_window_s") != NULL);
    bad = c;
    bad.nearest_tolerance_s = -1.0;
    CHECK_STATUS(octoslam_sensor_sync_new(&bad, &untouched), OCTOSLAM_STATUS_CONFIG);
    bad = c;
    bad.struct_size = 8;
    CHECK_STATUS(octoslam_sensor_sync_new(&bad, &untouched), OCTOSLAM_STATUS_INVALID_ARGUMENT);
    CHECK_STATUS(octoslam_sensor_sync_new(NULL, &untouched), OCTOSLAM_STATUS_NULL_ARGUMENT);
    CHECK_STATUS(octoslam_sensor_sync_new(&c, NULL), OCTOSLAM_STATUS_NULL_ARGUMENT);
    CHECK(untouched == (octoslam_sensor_sync *)(void *)&marker);
    CHECK_STATUS(octoslam_sensor_sync_settled(NULL, 0.0, 0.0, &settled), OCTOSLAM_STATUS_NULL_ARGUMENT);
    CHECK_STATUS(octoslam_sensor_sync_clear(NULL), OCTOSLAM_STATUS_NULL_ARGUMENT);
    CHECK_OK(octoslam_sensor_sync_new(&c, &s));
    CHECK_STATUS(octoslam_sensor_sync_settled(s, 0.0, 0.0, NULL), OCTOSLAM_STATUS_NULL_ARGUMENT);
    octoslam_sensor_sync_free(s);
    octoslam_sensor_sync_free(NULL);
}

/* Pushes every reading stamped up to `until` (s) from the streams' clocks *next_imu, *next_alt. */
static void push_until(octoslam_sensor_sync *s, double until, int *next_imu, int *next_alt) {
    octoslam_push_result r = OCTOSLAM_PUSH_RESULT_NON_FINITE;
    while (0.02 * *next_imu <= until) {
        double t = 0.02 * *next_imu;
        double noise = *next_imu % 2 == 0 ? 0.01 : -0.01; /* ±0.57° of white-ish noise */
        CHECK_OK(octoslam_sensor_sync_push_imu(s, imu_reading(t, noise, 0.0), &r));
        CHECK(r == OCTOSLAM_PUSH_RESULT_STORED);
        ++*next_imu;
    }
    while (0.05 * *next_alt <= until) {
        CHECK_OK(octoslam_sensor_sync_push_altitude(s, range_reading(0.05 * *next_alt, 1.2), NULL));
        ++*next_alt;
    }
}

/* The driver loop: scan k is stamped 0.1 k; when it arrives, the readings up to 0.05 s after it
 * are in, and a little later those up to 0.13 s after it. */
static void test_online_run(void) {
    octoslam_sync_config c = sync_defaults();
    octoslam_slam_config sc = default_config();
    octoslam_sensor_sync *sync = NULL;
    octoslam_slam *slam = NULL;
    octoslam_estimate e;
    octoslam_planar_pose p, t = truth(SCANS / 2 - 1);
    float ranges[BEAMS];
    int k, next_imu = 0, next_alt = 0, waited = 0, bad_fit = 0;
    sc.mapping = OCTOSLAM_MAPPING_CONSTANT;
    CHECK_OK(octoslam_sensor_sync_new(&c, &sync));
    CHECK_OK(octoslam_slam_new(&sc, &slam));
    if (sync == NULL || slam == NULL)
        return;
    memset(&e, 0, sizeof e);
    for (k = 0; k < SCANS / 2; k++) {
        double stamp = 0.1 * k;
        bool settled = true;
        octoslam_slam_input in;
        push_until(sync, stamp + 0.05, &next_imu, &next_alt);
        /* The IMU has reached stamp + 0.05 < stamp + attitude_window_s: not final yet. */
        CHECK_OK(octoslam_sensor_sync_settled(sync, stamp, stamp, &settled));
        waited += !settled;
        push_until(sync, stamp + 0.13, &next_imu, &next_alt);
        CHECK_OK(octoslam_sensor_sync_settled(sync, stamp, stamp, &settled));
        CHECK(settled);
        room_scan(truth(k), ranges);
        in = make_input(stamp, ranges, BEAMS);
        {
            octoslam_imu_reading att;
            CHECK_OK(octoslam_sensor_sync_attitude(sync, stamp, &att));
            CHECK_OK(octoslam_sensor_sync_altitude(sync, stamp, &in.altitude));
            /* Eleven readings of ±0.01 rad: the fitted roll is far below one reading's noise. */
            bad_fit += k > 0 && !(fabs(att.roll) < 0.0025 && att.pitch == 0.0);
            in.attitude.stamp = stamp;
            in.attitude.roll = att.roll;
            in.attitude.pitch = att.pitch;
        }
        CHECK(in.altitude.kind == OCTOSLAM_ALTITUDE_DOWNWARD_RANGE && fabs(in.altitude.value - 1.2) < 1e-12);
        CHECK_OK(octoslam_slam_process(slam, &in, &e));
    }
    CHECK(waited == SCANS / 2 && bad_fit == 0);
    CHECK(fabs(e.map_from_base_xyz[2] - 1.2) < 1e-3);
    CHECK_OK(octoslam_slam_pose(slam, &p));
    if (!(hypot(p.x - t.x, p.y - t.y) < 0.06 && fabs(p.yaw - t.yaw) < 0.01)) {
        fprintf(stderr, "pose (%g, %g, %g), truth (%g, %g, %g)\n", p.x, p.y, p.yaw, t.x, t.y, t.yaw);
        failures++;
    }
    octoslam_slam_free(slam);
    octoslam_sensor_sync_free(sync);
}

/* Outside the readings' span: the nearest within 0.1 s, else REJECTED with *out untouched. */
static void test_fallbacks_and_bad_readings(void) {
    octoslam_sync_config c = sync_defaults();
    octoslam_sensor_sync *s = NULL;
    octoslam_imu_reading att, marker;
    octoslam_altitude alt, bad_kind = range_reading(1.0, 1.0);
    octoslam_push_result r = OCTOSLAM_PUSH_RESULT_STORED;
    CHECK_OK(octoslam_sensor_sync_new(&c, &s));
    if (s == NULL)
        return;
    CHECK_OK(octoslam_sensor_sync_attitude(s, 3.0, &att)); /* no IMU yet: level */
    CHECK(att.roll == 0.0 && att.pitch == 0.0 && isnan(att.yaw) && isnan(att.yaw_rate));
    CHECK_OK(octoslam_sensor_sync_altitude(s, 3.0, &alt)); /* no altitude sensor yet: z = 0 */
    CHECK(alt.value == 0.0 && alt.kind == OCTOSLAM_ALTITUDE_Z);
    CHECK_OK(octoslam_sensor_sync_push_imu(s, imu_reading(1.0, 0.1, -0.2), &r));
    CHECK_OK(octoslam_sensor_sync_push_imu(s, imu_reading(2.0, 0.3, 0.0), &r));
    CHECK_OK(octoslam_sensor_sync_push_imu(s, imu_reading(1.5, 0.0, 0.0), &r));
    CHECK(r == OCTOSLAM_PUSH_RESULT_OUT_OF_ORDER);
    CHECK_OK(octoslam_sensor_sync_push_imu(s, imu_reading(2.5, (double)NAN, 0.0), &r));
    CHECK(r == OCTOSLAM_PUSH_RESULT_NON_FINITE);
    CHECK_OK(octoslam_sensor_sync_attitude(s, 1.5, &att));
    CHECK(fabs(att.roll - 0.2) < 1e-12 && fabs(att.pitch + 0.1) < 1e-12 && att.stamp == 1.5);
    CHECK_OK(octoslam_sensor_sync_attitude(s, 2.05, &att));
    CHECK(att.roll == 0.3 && att.stamp == 2.0); /* the nearest reading, as measured */
    marker = att;
    marker.stamp = -7.0;
    att = marker;
    CHECK_STATUS(octoslam_sensor_sync_attitude(s, 2.2, &att), OCTOSLAM_STATUS_REJECTED);
    CHECK(strstr(octoslam_last_error_message(), "no IMU reading within 0.1 s") != NULL);
    CHECK(att.stamp == -7.0);
    bad_kind.kind = 7;
    CHECK_STATUS(octoslam_sensor_sync_push_altitude(s, bad_kind, &r), OCTOSLAM_STATUS_INVALID_ARGUMENT);
    CHECK_OK(octoslam_sensor_sync_push_altitude(s, range_reading(1.0, 1.0), &r));
    /* A clock 5 s back: the stream starts afresh. */
    CHECK_OK(octoslam_sensor_sync_push_imu(s, imu_reading(-4.0, 0.0, 0.0), &r));
    CHECK(r == OCTOSLAM_PUSH_RESULT_JUMPED_BACK);
    CHECK_STATUS(octoslam_sensor_sync_attitude(s, 1.5, &att), OCTOSLAM_STATUS_REJECTED);
    CHECK_OK(octoslam_sensor_sync_clear(s));
    CHECK_STATUS(octoslam_sensor_sync_altitude(s, 1.0, &alt), OCTOSLAM_STATUS_REJECTED);
    octoslam_sensor_sync_free(s);
}

static void test_odometry(void) {
    octoslam_sync_config c = sync_defaults();
    octoslam_sensor_sync *s = NULL;
    octoslam_stamped_pose a, b, mid;
    octoslam_motion_prior m;
    bool settled = true;
    c.use_imu = false;
    c.use_altitude = false;
    c.use_odometry = true;
    CHECK_OK(octoslam_sensor_sync_new(&c, &s));
    if (s == NULL)
        return;
    CHECK_OK(octoslam_sensor_sync_settled(s, 1.0, 1.0, &settled));
    CHECK(!settled);
    memset(&a, 0, sizeof a);
    a.quat_xyzw[3] = 1.0; /* identity at t = 0 */
    b = a;
    b.stamp = 1.0;
    b.xyz[0] = 0.4;
    b.quat_xyzw[2] = sin(0.1); /* yaw 0.2 rad */
    b.quat_xyzw[3] = cos(0.1);
    CHECK_OK(octoslam_sensor_sync_push_odometry(s, a, NULL));
    CHECK_OK(octoslam_sensor_sync_push_odometry(s, b, NULL));
    CHECK_OK(octoslam_sensor_sync_settled(s, 1.0, 1.0, &settled));
    CHECK(settled);
    CHECK_OK(octoslam_sensor_sync_odometry(s, 0.5, &mid));
    CHECK(fabs(mid.xyz[0] - 0.2) < 1e-12 && fabs(mid.quat_xyzw[2] - sin(0.05)) < 1e-12);
    CHECK_OK(octoslam_sensor_sync_odometry_increment(s, 0.0, 1.0, &m));
    CHECK(m.kind == OCTOSLAM_MOTION_PRIOR_ODOMETRY_INCREMENT);
    CHECK(fabs(m.dx - 0.4) < 1e-12 && fabs(m.dy) < 1e-12 && fabs(m.dyaw - 0.2) < 1e-12);
    CHECK_STATUS(octoslam_sensor_sync_odometry_increment(s, 0.5, 1.5, &m), OCTOSLAM_STATUS_REJECTED);
    a.quat_xyzw[3] = 0.0;
    a.stamp = 2.0;
    CHECK_STATUS(octoslam_sensor_sync_push_odometry(s, a, NULL), OCTOSLAM_STATUS_INVALID_ARGUMENT);
    octoslam_sensor_sync_free(s);
}

int main(int argc, char **argv) {
    (void)argc;
    (void)argv;
    test_config();
    test_online_run();
    test_fallbacks_and_bad_readings();
    test_odometry();
    if (failures != 0) {
        fprintf(stderr, "sync_api: %d check(s) failed\n", failures);
        return 1;
    }
    printf("sync_api: all checks passed\n");
    return 0;
}
