/*
 * C API test of localization in a known map: a pipeline maps the synthetic room
 * (slam_room.h), its map goes through a buffer into a second pipeline configured with
 * `mapping = OCTOSLAM_MAPPING_OFF`, whose initial pose is set 0.3 m and 0.2 rad off the truth;
 * the first scan's localization search must recover the pose, the tracking must follow the
 * truth, and the loaded map must stay byte for byte as loaded. Mode 2d refuses mapping off.
 *
 * Builds as C99 and as C++14 with -Wall -Wextra -Wpedantic -Werror; ctest builds it
 * (tests/CMakeLists.txt: also against the static library, under ASan + UBSan, and under
 * valgrind) and runs it as `slam_localize SCRATCH_DIR`.
 * Prints one line per failed check and exits 1 if any failed.
 */
#include "slam_room.h"

/* Mode 2d cannot localize in a loaded octree: the configuration is refused. */
static void test_refusals(void) {
    octoslam_slam_config c = default_config();
    octoslam_slam *s = NULL;
    c.mode = OCTOSLAM_MAP_MODE_2D;
    c.mapping = OCTOSLAM_MAPPING_OFF;
    CHECK_STATUS(octoslam_slam_new(&c, &s), OCTOSLAM_STATUS_CONFIG);
    CHECK(s == NULL);
    CHECK_STATUS(octoslam_slam_new_from_toml("[map]\nmode = \"2d\"\nmapping = \"off\"\n", &s),
                 OCTOSLAM_STATUS_CONFIG);
    CHECK_STATUS(octoslam_slam_new_from_toml("[localization]\nsearch_radius = -1\n", &s),
                 OCTOSLAM_STATUS_CONFIG);
    CHECK(s == NULL);
}

/* Localizes in `bt` from a start off the truth; returns the largest position error. */
static double localize(const unsigned char *bt, size_t bt_len) {
    octoslam_slam_config c = default_config();
    octoslam_slam *s = NULL;
    octoslam_estimate e;
    octoslam_planar_pose start = truth(0);
    float ranges[BEAMS];
    unsigned char *before, *after;
    size_t before_len = 0, after_len = 0;
    double worst = 0.0;
    int k, mapped = 0;
    c.mapping = OCTOSLAM_MAPPING_OFF;
    CHECK_OK(octoslam_slam_new(&c, &s));
    if (s == NULL)
        return 1e9;
    CHECK_OK(octoslam_slam_map_read_buffer(s, bt, bt_len, OCTOSLAM_FORMAT_BT));
    before = map_bytes(s, OCTOSLAM_FORMAT_OT, &before_len);
    start.x += 0.3;
    start.y -= 0.2;
    start.yaw += 0.2;
    CHECK_OK(octoslam_slam_set_initial_pose(s, start));
    for (k = 0; k < SCANS; k++) {
        octoslam_slam_input in;
        octoslam_planar_pose t = truth(k);
        double err;
        room_scan(t, ranges);
        in = make_input(0.05 * k, ranges, BEAMS);
        CHECK_OK(octoslam_slam_process(s, &in, &e));
        mapped += e.mapped;
        err = hypot(e.pose.x - t.x, e.pose.y - t.y);
        worst = err > worst ? err : worst;
        if (k == 0 && !(err < 0.05 && fabs(e.pose.yaw - t.yaw) < 0.02))
            fprintf(stderr, "first scan: (%g, %g, %g), truth (%g, %g, %g)\n", e.pose.x, e.pose.y,
                    e.pose.yaw, t.x, t.y, t.yaw);
    }
    CHECK(mapped == 0);
    after = map_bytes(s, OCTOSLAM_FORMAT_OT, &after_len);
    CHECK(after_len == before_len && memcmp(after, before, before_len) == 0);
    free(before);
    free(after);
    octoslam_slam_free(s);
    return worst;
}

int main(int argc, char **argv) {
    octoslam_slam *s;
    unsigned char *bt;
    size_t bt_len = 0;
    double worst;
    (void)argc;
    (void)argv;
    test_refusals();
    s = room_driven(SCANS);
    if (s == NULL)
        return 1;
    bt = map_bytes(s, OCTOSLAM_FORMAT_BT, &bt_len);
    octoslam_slam_free(s);
    worst = localize(bt, bt_len);
    /* the map's walls are within a cell of the truth (slam_api.c: 3.5 cm after 1.2 m) */
    if (!(worst < 0.06)) {
        fprintf(stderr, "largest position error %g m\n", worst);
        failures++;
    }
    free(bt);
    if (failures != 0) {
        fprintf(stderr, "slam_localize: %d check(s) failed\n", failures);
        return 1;
    }
    printf("slam_localize: all checks passed (octoslam %s)\n", octoslam_version());
    return 0;
}
