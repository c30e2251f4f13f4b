# An octree map in one of OctoMap's serialisations.
Header header

# true: the binary stream (free/occupied per leaf, as in a .bt file after its header);
# false: the full stream (log-odds per node, as in a .ot file after its header)
bool binary

# The octree's class name, e.g. "OcTree"
string id

# Edge of the finest voxels (m)
float64 resolution

# The serialised tree
int8[] data
