# The engine's parts: core/egomotion_estimator.h orchestrates them.
egotask_add_library(ego_engine
  SRCS
    floor_corrector.cc
    floor_scale.cc
    frame_tracking.cc
    keyframe_corrector.cc
    keyframe_graph.cc
    keyframe_rotation_check.cc
    loop_measurer.cc
    manhattan_edges.cc
    mapping_worker.cc
    options_validate.cc
    relocalizer.cc
    two_view_initializer.cc
  PUBLIC_DEPS
    ego_base
    ego_vo
    ego_loop
    ego_camera
    ego_geometry
    ego_image
    opencv_video
    opencv_calib3d
)

egotask_add_test(floor_scale_test SRCS floor_scale_test.cc DEPS ego_engine)
egotask_add_test(keyframe_rotation_check_test SRCS keyframe_rotation_check_test.cc DEPS ego_engine)
egotask_add_test(keyframe_graph_test SRCS keyframe_graph_test.cc DEPS ego_engine)
egotask_add_test(two_view_initializer_test SRCS two_view_initializer_test.cc DEPS ego_engine)
egotask_add_test(frame_tracking_test SRCS frame_tracking_test.cc DEPS ego_engine)
egotask_add_test(mapping_worker_test SRCS mapping_worker_test.cc DEPS ego_engine)
