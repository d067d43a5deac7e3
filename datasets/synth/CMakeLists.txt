# Synthetic egocentric video: procedural textured worlds, a walking wearer's
# head motion with activity and gaze labels, and a multi-threaded ray caster
# with head-camera imaging effects. Depends on core only.
egotask_add_library(ego_synth
  SRCS
    camera_model.cc
    motion.cc
    renderer.cc
    scenario.cc
    scene.cc
    texture.cc
    worlds.cc
  PUBLIC_DEPS
    ego_base
    ego_geometry
    Eigen3::Eigen
    ${OpenCV_LIBS}
    Threads::Threads
)

# Renders frames of a scenario and reports frames per second.
egotask_add_executable(synth_benchmark SRCS synth_benchmark.cc DEPS ego_synth)
# Writes small preview PNGs of every scenario (docs/images/synth_<scenario>.png).
egotask_add_executable(synth_preview SRCS synth_preview.cc DEPS ego_synth)

egotask_add_test(camera_model_test SRCS camera_model_test.cc DEPS ego_synth ego_camera TIMEOUT 60)
egotask_add_test(scene_test SRCS scene_test.cc DEPS ego_synth TIMEOUT 60)
egotask_add_test(renderer_test SRCS renderer_test.cc DEPS ego_synth TIMEOUT 120)
egotask_add_test(motion_test SRCS motion_test.cc DEPS ego_synth TIMEOUT 120)
