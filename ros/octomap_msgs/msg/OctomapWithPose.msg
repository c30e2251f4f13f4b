# An octree map placed in a frame.
Header header

# Where the octree's origin lies in header.frame_id
geometry_msgs/Pose origin

# The octree itself
octomap_msgs/Octomap octomap
