//! The OctoMap 1.9.7-exact occupancy octree (see `octomap-1.9.7.md` in the spec).
