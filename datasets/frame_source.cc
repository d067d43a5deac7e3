#include "datasets/frame_source.h"

#include <cmath>
#include <filesystem>

#include "datasets/image_sequence.h"
#include "datasets/video_reader.h"

namespace ego {

Status FrameSourceOptions::Validate() const {
  if (!std::isfinite(start_s) || start_s < 0.0) {
    return InvalidArgumentError("--start must be a non-negative number of seconds");
  }
  if (std::isnan(end_s) || end_s <= start_s) {
    return InvalidArgumentError("--end must be after --start");
  }
  if (stride < 1) {
    return InvalidArgumentError("--stride must be at least 1");
  }
  if (max_width < 0 || (max_width > 0 && max_width < 16)) {
    return InvalidArgumentError("--max-width must be 0 (native) or at least 16 pixels");
  }
  if (!std::isfinite(fps) || fps <= 0.0) {
    return InvalidArgumentError("--fps must be a positive frame rate");
  }
  return Status::Ok();
}

StatusOr<std::unique_ptr<FrameSource>> OpenFrameSource(const std::string& path,
                                                       const FrameSourceOptions& options) {
  EGO_RETURN_IF_ERROR(options.Validate());
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) return NotFoundError(path + ": no such file or folder");
  if (std::filesystem::is_directory(status)) {
    if (IsTumSequence(path)) return OpenTumSequence(path, options);
    if (IsEurocSequence(path)) return OpenEurocSequence(path, options);
    return OpenImageFolder(path, options);
  }
  return OpenVideoFile(path, options);
}

}  // namespace ego
