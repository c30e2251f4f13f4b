#include <stdio.h>
#include "octoslam.h"

/* A 2 m x 2 m wall at x = 2 m seen from the origin, written as an OctoMap .bt file. */
int main(int argc, char **argv) {
    const char *path = argc > 1 ? argv[1] : "wall.bt";
    float xyz[3 * 21 * 21];
    size_t n = 0;
    for (int i = 0; i < 21; i++)
        for (int j = 0; j < 21; j++, n++) {
            xyz[3 * n] = 2.0f, xyz[3 * n + 1] = 0.1f * i - 1.0f, xyz[3 * n + 2] = 0.1f * j - 1.0f;
        }
    octoslam_point_cloud cloud = {xyz, n, {0.0f, 0.0f, 0.0f}};
    octoslam_octree *tree = NULL;
    octoslam_status s = octoslam_octree_new(0.1, &tree);
    if (s == OCTOSLAM_STATUS_OK) s = octoslam_octree_insert_point_cloud(tree, &cloud, NULL, NULL);
    if (s == OCTOSLAM_STATUS_OK) s = octoslam_octree_write_path(tree, path, OCTOSLAM_FORMAT_BT);
    if (s != OCTOSLAM_STATUS_OK) fprintf(stderr, "octoslam: %s\n", octoslam_last_error_message());
    octoslam_octree_free(tree);
    return s == OCTOSLAM_STATUS_OK ? 0 : 1;
}
