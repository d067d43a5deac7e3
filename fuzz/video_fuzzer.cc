// Fuzzes the video demux and decode path: probe (header and packet count)
// and a FrameSource reading every frame, as `egotask egomotion` does.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "datasets/frame_source.h"
#include "datasets/video_reader.h"
#include "fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  ego::fuzz::Quiet();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = ego::fuzz::WriteInput(data, size, ".mp4");
  (void)ego::ProbeVideo(path, true);
  ego::FrameSourceOptions options;
  options.max_width = 64;
  options.color = size % 2 == 1;
  ego::StatusOr<std::unique_ptr<ego::FrameSource>> source = ego::OpenVideoFile(path, options);
  if (!source.ok()) return 0;
  ego::Frame frame;
  for (int i = 0; i < 256; ++i) {
    ego::StatusOr<bool> more = (*source)->Next(&frame);
    if (!more.ok() || !*more) break;
    if (frame.gray.empty() || frame.gray.cols > 64) __builtin_trap();
  }
  return 0;
}
