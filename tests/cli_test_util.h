#pragma once

// Helpers of the end-to-end tests: run the built egotask ($EGOTASK_BIN) and
// find the shared data ($EGOTASK_SHARED_DATA).

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>

#include "tests/test_input.h"

namespace ego::testing {

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// Runs `egotask <arguments>` (a shell fragment), capturing stdout and stderr.
// With `timeout_s` > 0 the run is killed after that long (coreutils timeout:
// exit code 124, or 137 when it had to be killed with SIGKILL); a crash shows
// as 128 + the signal (the shell's convention).
inline CommandResult RunEgotask(const std::string& arguments, int timeout_s = 0) {
  static std::atomic<int> counter{0};
  const char* binary = std::getenv("EGOTASK_BIN");
  EXPECT_NE(binary, nullptr) << "EGOTASK_BIN is not set";
  CommandResult result;
  if (binary == nullptr) return result;
  const std::filesystem::path err_path =
      std::filesystem::temp_directory_path() /
      ("egotask_test_stderr_" + std::to_string(getpid()) + "_" + std::to_string(counter++));
  const std::string limit =
      timeout_s > 0 ? "timeout -k 5 " + std::to_string(timeout_s) + " " : std::string();
  const std::string command =
      limit + "'" + std::string(binary) + "' " + arguments + " 2>'" + err_path.string() + "'";
  std::FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  char buffer[4096];
  size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0) result.out.append(buffer, n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream err(err_path);
  result.err.assign(std::istreambuf_iterator<char>(err), std::istreambuf_iterator<char>());
  std::filesystem::remove(err_path);
  return result;
}

// Runs `egotask synth <arguments> -o <output>` to make a test's input video.
// With a test cache (tests/test_input.h) the first run of these arguments
// renders into the cache and every later one, in this process or another,
// copies that folder to `output` instead (and reports exit code 0 with
// nothing on stdout and stderr). Tests of `synth` itself call RunEgotask.
inline CommandResult RunSynth(const std::string& arguments, const std::filesystem::path& output,
                              int timeout_s = 0) {
  auto render = [&](const std::filesystem::path& folder) {
    return RunEgotask("synth " + arguments + " -o '" + folder.string() + "'", timeout_s);
  };
  if (TestCacheFolder().empty()) return render(output);
  CommandResult rendered;
  const TestInput input("synth " + arguments, [&](const std::filesystem::path& folder) {
    rendered = render(folder / "out");
    return rendered.exit_code == 0 ? std::string()
                                   : "synth exited with " + std::to_string(rendered.exit_code);
  });
  if (!input.ok()) {
    if (rendered.exit_code == 0) rendered = {1, "", input.error()};
    return rendered;
  }
  std::error_code ec;
  std::filesystem::create_directories(output, ec);
  std::filesystem::copy(input.folder() / "out", output, std::filesystem::copy_options::recursive,
                        ec);
  if (ec)
    return {1, "", "cannot copy the cached input to " + output.string() + ": " + ec.message()};
  return {0, "", ""};
}

// A path under the shared data folder; empty when it is not there.
inline std::filesystem::path SharedData(const std::string& relative) {
  const char* root = std::getenv("EGOTASK_SHARED_DATA");
  if (root == nullptr) return {};
  const std::filesystem::path path = std::filesystem::path(root) / relative;
  return std::filesystem::exists(path) ? path : std::filesystem::path();
}

// A fresh folder for one test, removed at the end of it.
class TemporaryFolder {
 public:
  TemporaryFolder() {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("egotask_test_" + std::to_string(getpid()) + "_" + std::to_string(counter++));
    std::filesystem::create_directories(path_);
  }
  ~TemporaryFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

}  // namespace ego::testing
