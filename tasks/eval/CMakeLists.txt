# Metrics of task outputs against ground truth (egotask eval).
egotask_add_library(ego_eval
  SRCS
    trajectory_metrics.cc
    trajectory_plot.cc
    task_metrics.cc
  PUBLIC_DEPS
    ego_base
    ego_geometry
    ego_types
    ${OpenCV_LIBS}
)

egotask_add_test(trajectory_metrics_test SRCS trajectory_metrics_test.cc DEPS ego_eval)
egotask_add_test(task_metrics_test SRCS task_metrics_test.cc DEPS ego_eval)
