# egotask segment: stationary vs transit from the egomotion (paper, 5.1).
egotask_add_library(ego_segment SRCS segment.cc PUBLIC_DEPS ego_task_common ego_types)

egotask_add_test(segment_test SRCS segment_test.cc DEPS ego_segment ego_stairs ego_eval)
egotask_add_test(segment_cli_test SRCS segment_cli_test.cc
  DEPS ego_task_common ego_datasets nlohmann_json::nlohmann_json TIMEOUT 600)
