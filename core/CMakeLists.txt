add_subdirectory(base)
add_subdirectory(geometry)
add_subdirectory(types)
add_subdirectory(camera)
add_subdirectory(image)
add_subdirectory(vo)
add_subdirectory(loop)
add_subdirectory(rotavg)
add_subdirectory(engine)

# The engine facade (core/egomotion_estimator.h).
egotask_add_library(ego_egomotion
  SRCS
    egomotion_estimator.cc
    egomotion_options.cc
  PUBLIC_DEPS
    ego_engine
    ego_vo
    ego_loop
    ego_camera
    ego_geometry
    opencv_video
    opencv_calib3d
)
