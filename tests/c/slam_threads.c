/*
 * C API test of the SLAM pipeline's thread-safety claims (include/octoslam.h): a map copy
 * (`octoslam_slam_map_copy()`) is read on one thread while another keeps calling
 * `octoslam_slam_process()` and then frees the pipeline, and `const` calls on one pipeline
 * run concurrently on two threads.
 *
 * Builds as C99 and as C++14 with -Wall -Wextra -Wpedantic -Werror; ctest builds it
 * (tests/CMakeLists.txt: also against the static library, under ASan + UBSan, and under
 * valgrind) and runs it as `slam_threads SCRATCH_DIR`.
 * Prints one line per failed check and exits 1 if any failed.
 */
#define _POSIX_C_SOURCE 200809L

#include <pthread.h>

#include "slam_room.h"

typedef struct {
    const octoslam_octree *tree;
    size_t expected_nodes;
    int ok;
} copy_reader;

/* Reads a map copy while the main thread processes scans (different handles are independent):
 * the copy answers every round the same. */
static void *read_copy(void *arg) {
    enum { DIRS = 30 };
    copy_reader *r = (copy_reader *)arg;
    octoslam_ray ray;
    octoslam_ray_hit hit, first[DIRS];
    octoslam_node_counts counts;
    int i;
    ray.origin.x = 0.5f;
    ray.origin.y = 0.1f;
    ray.origin.z = 1.2f;
    ray.max_range = -1.0;
    ray.ignore_unknown = true;
    r->ok = 1;
    for (i = 0; i < 10 * DIRS; i++) {
        ray.direction.x = (float)cos((i % DIRS) * (2.0 * PI / DIRS));
        ray.direction.y = (float)sin((i % DIRS) * (2.0 * PI / DIRS));
        ray.direction.z = 0.0f;
        r->ok &= octoslam_octree_cast_ray(r->tree, &ray, &hit) == OCTOSLAM_STATUS_OK;
        if (i < DIRS)
            first[i] = hit;
        else
            r->ok &= hit.hit == first[i % DIRS].hit && hit.end.x == first[i % DIRS].end.x &&
                     hit.end.y == first[i % DIRS].end.y;
        r->ok &= octoslam_octree_counts(r->tree, &counts) == OCTOSLAM_STATUS_OK &&
                 counts.nodes == r->expected_nodes;
    }
    return NULL;
}

typedef struct {
    const octoslam_slam *slam;
    const unsigned char *expected;
    size_t expected_len;
    int ok;
} const_caller;

/* `const` calls on one pipeline, concurrently with another thread making them too. */
static void *call_const(void *arg) {
    const_caller *c = (const_caller *)arg;
    unsigned char *buf = (unsigned char *)malloc(c->expected_len);
    octoslam_planar_pose p;
    octoslam_octree *copy = NULL;
    int i;
    c->ok = 1;
    for (i = 0; i < 10; i++) {
        size_t len = c->expected_len;
        c->ok &= octoslam_slam_map_write_buffer(c->slam, OCTOSLAM_FORMAT_BT, buf, &len) == OCTOSLAM_STATUS_OK;
        c->ok &= len == c->expected_len && memcmp(buf, c->expected, len) == 0;
        c->ok &= octoslam_slam_pose(c->slam, &p) == OCTOSLAM_STATUS_OK;
        c->ok &= octoslam_slam_map_copy(c->slam, &copy) == OCTOSLAM_STATUS_OK;
        octoslam_octree_free(copy);
    }
    free(buf);
    return NULL;
}

static void test_threads(void) {
    octoslam_slam *s = room_driven(SCANS);
    double last = 0.05 * (SCANS - 1);
    pthread_t th[2];
    copy_reader r;
    const_caller c[2];
    octoslam_octree *copy = NULL;
    octoslam_node_counts counts;
    octoslam_estimate e;
    float ranges[BEAMS];
    unsigned char *bt;
    size_t bt_len = 0;
    int k, i;
    CHECK_OK(octoslam_slam_map_copy(s, &copy));
    if (copy == NULL)
        return;
    CHECK_OK(octoslam_octree_counts(copy, &counts));
    r.tree = copy;
    r.expected_nodes = counts.nodes;
    r.ok = 0;
    CHECK(pthread_create(&th[0], NULL, read_copy, &r) == 0);
    for (k = 0; k < 8; k++) { /* the vehicle keeps driving while the copy is read */
        octoslam_planar_pose p = truth(SCANS - 1 + k);
        octoslam_slam_input in;
        room_scan(p, ranges);
        in = make_input(last + 0.05 * (k + 1), ranges, BEAMS);
        CHECK_OK(octoslam_slam_process(s, &in, &e));
    }
    CHECK(pthread_join(th[0], NULL) == 0);
    CHECK(r.ok);
    octoslam_slam_free(s); /* the copy outlives the pipeline */
    CHECK_OK(octoslam_octree_counts(copy, &counts));
    CHECK(counts.nodes == r.expected_nodes);
    octoslam_octree_free(copy);

    s = room_driven(3);
    if (s == NULL)
        return;
    bt = map_bytes(s, OCTOSLAM_FORMAT_BT, &bt_len);
    for (i = 0; i < 2; i++) {
        c[i].slam = s;
        c[i].expected = bt;
        c[i].expected_len = bt_len;
        c[i].ok = 0;
        CHECK(pthread_create(&th[i], NULL, call_const, &c[i]) == 0);
    }
    for (i = 0; i < 2; i++) {
        CHECK(pthread_join(th[i], NULL) == 0);
        CHECK(c[i].ok);
    }
    free(bt);
    octoslam_slam_free(s);
}

int main(void) {
    test_threads();
    if (failures != 0) {
        fprintf(stderr, "slam_threads: %d check(s) failed\n", failures);
        return 1;
    }
    printf("slam_threads: all checks passed (octoslam %s)\n", octoslam_version());
    return 0;
}
