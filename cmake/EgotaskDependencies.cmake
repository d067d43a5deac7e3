# Every third-party dependency comes from a Debian package (see scripts/setup.sh).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d features2d video)
find_package(Ceres 2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 2 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavformat libavcodec libswscale libavutil)
if(EGOTASK_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()

# libsvm (Debian libsvm-dev) ships neither a CMake config nor a pkg-config file.
find_path(LIBSVM_INCLUDE_DIR libsvm/svm.h)
find_library(LIBSVM_LIBRARY NAMES svm)
if(NOT LIBSVM_INCLUDE_DIR OR NOT LIBSVM_LIBRARY)
  message(FATAL_ERROR "libsvm not found (Debian: apt-get install libsvm-dev)")
endif()
add_library(Libsvm::libsvm UNKNOWN IMPORTED)
set_target_properties(Libsvm::libsvm PROPERTIES
  IMPORTED_LOCATION "${LIBSVM_LIBRARY}"
  INTERFACE_INCLUDE_DIRECTORIES "${LIBSVM_INCLUDE_DIR}")
