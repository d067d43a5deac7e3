#pragma once

// Shared by the fuzz targets: the parsers under test read files, so each
// input is written to a temporary file of this process first.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/base/logging.h"

namespace ego::fuzz {

// Warnings of the readers (sorted rows, skipped packets) would flood the
// fuzzer's output.
inline void Quiet() { SetLogLevel(LogLevel::kSilent); }

// A file holding one input; one path a process and extension, rewritten for
// each input.
inline std::string WriteInput(const uint8_t* data, size_t size, const std::string& extension) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("egotask_fuzz_" + std::to_string(getpid()) + extension))
                               .string();
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) return path;
  if (size > 0) std::fwrite(data, 1, size, file);
  std::fclose(file);
  return path;
}

}  // namespace ego::fuzz
