// Fuzzes ReadCalibrationFile: our JSON, OpenCV YAML/XML and Kalibr/EuRoC
// YAML (the first byte picks the extension, the rest is the file).

#include <cstddef>
#include <cstdint>
#include <string>

#include "datasets/calibration_io.h"
#include "fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  ego::fuzz::Quiet();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  static const char* kExtensions[] = {".json", ".yaml", ".xml", ".calib"};
  const std::string path = ego::fuzz::WriteInput(data + 1, size - 1, kExtensions[data[0] % 4]);
  ego::StatusOr<ego::CameraCalibration> calibration = ego::ReadCalibrationFile(path);
  if (calibration.ok()) {
    // What the reader accepts must pass the check and make a camera.
    if (!calibration->Validate().ok()) __builtin_trap();
    if (!ego::MakeCameraModel(*calibration).ok()) __builtin_trap();
  }
  return 0;
}
