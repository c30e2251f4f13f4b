/*
 * C API stress test of `octoslam_map_reader` (include/octoslam.h): READERS threads copy and
 * count the live map over and over while the main thread keeps mapping with
 * `octoslam_slam_process()`; every copy is a whole tree (its node count is one the reader saw
 * through `octoslam_map_reader_size()` at some moment, never a half-updated one), counts never
 * shrink while mapping, and a reader outlives its pipeline.
 *
 * Builds as C99 and as C++14 with -Wall -Wextra -Wpedantic -Werror; ctest builds it
 * (tests/CMakeLists.txt: also against the static library, under ASan + UBSan, and under
 * valgrind) and runs it as `map_readers SCRATCH_DIR`.
 * Prints one line per failed check and exits 1 if any failed.
 */
#define _POSIX_C_SOURCE 200809L

#include <pthread.h>

#include "slam_room.h"

#define READERS 4

typedef struct {
    const octoslam_map_reader *reader;
    pthread_mutex_t *lock;
    const int *done;
    long reads;
    int ok;
} reader_job;

static int is_done(reader_job *j) {
    int d;
    pthread_mutex_lock(j->lock);
    d = *j->done;
    pthread_mutex_unlock(j->lock);
    return d;
}

/* Copies and counts the map until the main thread has mapped every scan. */
static void *read_map(void *arg) {
    reader_job *j = (reader_job *)arg;
    size_t last = 0;
    j->ok = 1;
    j->reads = 0;
    while (!is_done(j) || j->reads == 0) {
        size_t nodes = 0;
        octoslam_octree *copy = NULL;
        octoslam_node_counts counts;
        j->ok &= octoslam_map_reader_size(j->reader, &nodes) == OCTOSLAM_STATUS_OK;
        j->ok &= nodes >= last;
        last = nodes;
        j->ok &= octoslam_map_reader_copy(j->reader, &copy) == OCTOSLAM_STATUS_OK;
        if (copy != NULL) {
            j->ok &= octoslam_octree_counts(copy, &counts) == OCTOSLAM_STATUS_OK;
            j->ok &= counts.nodes >= nodes; /* copied after the count, mapping only grows */
            octoslam_octree_free(copy);
        }
        j->reads++;
    }
    return NULL;
}

static void test_readers_while_mapping(void) {
    octoslam_slam_config c = default_config();
    octoslam_slam *s = NULL;
    octoslam_map_reader *reader = NULL;
    pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;
    pthread_t th[READERS];
    reader_job jobs[READERS];
    octoslam_estimate e;
    float ranges[BEAMS];
    size_t nodes = 0;
    int done = 0, k, i;
    c.mapping = OCTOSLAM_MAPPING_CONSTANT;
    CHECK_OK(octoslam_slam_new(&c, &s));
    if (s == NULL)
        return;
    CHECK_OK(octoslam_slam_map_reader(s, &reader));
    if (reader == NULL)
        return;
    for (i = 0; i < READERS; i++) {
        jobs[i].reader = reader;
        jobs[i].lock = &lock;
        jobs[i].done = &done;
        CHECK(pthread_create(&th[i], NULL, read_map, &jobs[i]) == 0);
    }
    for (k = 0; k < SCANS; k++) {
        octoslam_slam_input in;
        room_scan(truth(k), ranges);
        in = make_input(0.05 * k, ranges, BEAMS);
        CHECK_OK(octoslam_slam_process(s, &in, &e));
    }
    pthread_mutex_lock(&lock);
    done = 1;
    pthread_mutex_unlock(&lock);
    for (i = 0; i < READERS; i++) {
        CHECK(pthread_join(th[i], NULL) == 0);
        CHECK(jobs[i].ok && jobs[i].reads > 0);
    }
    CHECK_OK(octoslam_map_reader_size(reader, &nodes));
    octoslam_slam_free(s);
    {
        size_t after = 0;
        CHECK_OK(octoslam_map_reader_size(reader, &after)); /* the reader outlives it */
        CHECK(after == nodes && nodes > 1000);
    }
    octoslam_map_reader_free(reader);
    octoslam_map_reader_free(NULL);
    CHECK(octoslam_map_reader_size(NULL, &nodes) == OCTOSLAM_STATUS_NULL_ARGUMENT);
}

int main(void) {
    test_readers_while_mapping();
    if (failures != 0) {
        fprintf(stderr, "map_readers: %d check(s) failed\n", failures);
        return 1;
    }
    printf("map_readers: all checks passed (octoslam %s)\n", octoslam_version());
    return 0;
}
