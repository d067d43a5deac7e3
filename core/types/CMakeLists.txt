# Plain types shared by the file readers (datasets/) and the tasks: a
# trajectory and its run summary, ground-truth labels, task results. No files
# here: reading and writing them is datasets/.
egotask_add_library(ego_types
  SRCS
    labels.cc
    trajectory.cc
  PUBLIC_DEPS
    ego_base
    ego_geometry
    Eigen3::Eigen
)

egotask_add_test(types_test SRCS types_test.cc DEPS ego_types)
