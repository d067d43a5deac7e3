# libFuzzer targets of the file parsers and the video demux path
# (EGOTASK_FUZZ=ON, clang only; scripts/fuzz.sh builds and runs them).
# Each is linked with -fsanitize=fuzzer on top of the address, undefined and
# coverage instrumentation that EGOTASK_FUZZ gives every target.
foreach(name calibration trajectory labels model video)
  add_executable(${name}_fuzzer ${name}_fuzzer.cc)
  target_include_directories(${name}_fuzzer PRIVATE ${PROJECT_SOURCE_DIR}
                                                    ${PROJECT_BINARY_DIR}/generated)
  egotask_set_options(${name}_fuzzer)
  target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(calibration_fuzzer PRIVATE ego_datasets ego_camera)
target_link_libraries(trajectory_fuzzer PRIVATE ego_datasets)
target_link_libraries(labels_fuzzer PRIVATE ego_datasets ego_task_common)
target_link_libraries(model_fuzzer PRIVATE ego_task_common)
target_link_libraries(video_fuzzer PRIVATE ego_datasets)
