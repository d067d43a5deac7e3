egotask_add_library(ego_base SRCS logging.cc status.cc)
egotask_add_test(status_test SRCS status_test.cc DEPS ego_base)
egotask_add_test(parallel_test SRCS parallel_test.cc DEPS ego_base)
egotask_add_test(stats_test SRCS stats_test.cc DEPS ego_base)
