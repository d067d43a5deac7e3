# egotask stairs: static vs stair climbing from the egomotion (paper, 5.2).
egotask_add_library(ego_stairs SRCS stairs.cc PUBLIC_DEPS ego_task_common ego_types)

egotask_add_test(stairs_test SRCS stairs_test.cc DEPS ego_stairs ego_segment ego_eval)
