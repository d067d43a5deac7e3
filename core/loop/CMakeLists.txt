# Short local loop closures: depth-free pairwise rotations between views
# (ORB matches, rotation-only and five-point essential models in RANSAC).
egotask_add_library(ego_loop
  SRCS
    pairwise_rotation.cc
  PUBLIC_DEPS
    ego_base
    ego_geometry
    ego_camera
    opencv_core
    opencv_features2d
    opencv_calib3d
)

egotask_add_test(pairwise_rotation_test SRCS pairwise_rotation_test.cc DEPS ego_loop TIMEOUT 60)

# Time and accuracy per pair at 640x480 (scripts/bench/pairwise_rotation.sh).
egotask_add_executable(pairwise_rotation_bench SRCS pairwise_rotation_bench.cc DEPS ego_loop CLI11::CLI11)
