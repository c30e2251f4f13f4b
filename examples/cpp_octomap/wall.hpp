// The scan both programs of this example insert: the wall of examples/c_octree (a 2 m x 2 m
// wall at x = 2 m, 21 x 21 points 0.1 m apart, seen from the origin), computed the same way in
// float so all three maps see bit-identical points.
#pragma once
#include <functional>

inline void forEachWallPoint(const std::function<void(float, float, float)>& visit) {
    for (int i = 0; i < 21; i++)
        for (int j = 0; j < 21; j++) visit(2.0f, 0.1f * i - 1.0f, 0.1f * j - 1.0f);
}
