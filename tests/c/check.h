/*
 * Check macros of the C API tests (octree_api.c, slam_api.c, slam_threads.c, sync_api.c): a
 * failed check prints one line (with the status string and octoslam_last_error_message() for
 * calls) and counts in `failures`; each test's main() exits 1 if any failed.
 */
#ifndef OCTOSLAM_TEST_CHECK_H
#define OCTOSLAM_TEST_CHECK_H

#include <stdio.h>

#include "octoslam.h"

static int failures = 0;

#define CHECK(cond)                                                                   \
    do {                                                                              \
        if (!(cond)) {                                                                \
            fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond);  \
            failures++;                                                               \
        }                                                                             \
    } while (0)

#define CHECK_STATUS(call, expected)                                                  \
    do {                                                                              \
        octoslam_status got_ = (call);                                                \
        if (got_ != (expected)) {                                                     \
            fprintf(stderr, "%s:%d: %s -> %d (%s), expected %s; detail: %s\n",        \
                    __FILE__, __LINE__, #call, (int)got_, octoslam_status_str(got_),  \
                    #expected, octoslam_last_error_message());                        \
            failures++;                                                               \
        }                                                                             \
    } while (0)

#define CHECK_OK(call) CHECK_STATUS(call, OCTOSLAM_STATUS_OK)

#endif
