# Short local loop closures: depth-free pairwise rotations between views
# (ORB matches, rotation-only and five-point essential models in RANSAC), and
# the keyframe view graph whose rotations are re-estimated by rotation
# averaging when a loop closes (LocalLoopCloser).
egotask_add_library(ego_loop
  SRCS
    pairwise_rotation.cc
    local_loop_closer.cc
    keyframe_path.cc
  PUBLIC_DEPS
    ego_base
    ego_geometry
    ego_camera
    ego_image
    ego_rotavg
    opencv_core
    opencv_features2d
    opencv_calib3d
)

egotask_add_test(pairwise_rotation_test SRCS pairwise_rotation_test.cc DEPS ego_loop TIMEOUT 60)
egotask_add_test(keyframe_path_test SRCS keyframe_path_test.cc DEPS ego_loop TIMEOUT 60)
egotask_add_test(local_loop_closer_test SRCS local_loop_closer_test.cc DEPS ego_loop TIMEOUT 60)

# Time and accuracy per pair at 640x480 (scripts/bench/pairwise_rotation.sh).
egotask_add_executable(pairwise_rotation_bench SRCS pairwise_rotation_bench.cc DEPS ego_loop CLI11::CLI11)
