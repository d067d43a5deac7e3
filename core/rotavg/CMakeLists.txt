# Robust rotation averaging (Chatterjee-Govindu L1 + IRLS on Eigen's sparse
# Cholesky). The baselines (chordal L2, Ceres) and the synthetic view graphs
# are a separate target so that the engine does not link Ceres.
egotask_add_library(ego_rotavg
  SRCS
    rotation_averaging.cc
  PUBLIC_DEPS
    ego_base
    ego_geometry
)

egotask_add_library(ego_rotavg_baselines
  SRCS
    rotation_averaging_baselines.cc
  PUBLIC_DEPS
    ego_rotavg
    Ceres::ceres
)

egotask_add_test(rotation_averaging_test SRCS rotation_averaging_test.cc
  DEPS ego_rotavg ego_rotavg_baselines TIMEOUT 60)

# Ours against chordal L2 and Ceres on synthetic view graphs (scripts/bench/rotavg.sh).
egotask_add_executable(rotavg_bench SRCS rotavg_bench.cc DEPS ego_rotavg_baselines CLI11::CLI11)
