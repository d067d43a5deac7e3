# Visual odometry: the direct SE(3) tracker, the semi-dense depth map and keyframes.
egotask_add_library(ego_vo
  SRCS
    tracker.cc
    depth_mapper.cc
    rotation_aligner.cc
    ground_plane.cc
    manhattan.cc
  PUBLIC_DEPS
    ego_base
    ego_geometry
    ego_camera
    ego_image
)

egotask_add_test(tracker_test SRCS tracker_test.cc DEPS ego_vo)
egotask_add_test(depth_mapper_test SRCS depth_mapper_test.cc DEPS ego_vo)
egotask_add_test(rotation_aligner_test SRCS rotation_aligner_test.cc DEPS ego_vo)
egotask_add_test(ground_plane_test SRCS ground_plane_test.cc DEPS ego_vo)
egotask_add_test(manhattan_test SRCS manhattan_test.cc DEPS ego_vo)

# Time per SetKeyframe and Track call on a full semi-dense map at 640x480
# (a benchmark, not a test: build/bin/tracker_bench).
egotask_add_executable(tracker_bench SRCS tracker_bench.cc DEPS ego_vo)
