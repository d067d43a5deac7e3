#pragma once

// Inputs that tests make for themselves (rendered videos, rendered frames),
// made once per checkout when $EGOTASK_TEST_CACHE names a folder. .ci/run
// gives one fresh such folder to the plain build's suite and to the
// sanitizer builds' suites of the same tree, so the instrumented runs read
// the inputs the plain run rendered instead of rendering them again some
// fifteen times slower (the renderer's own tests, and `egotask synth` in
// tests/synth_test, still run instrumented). Unset, every input is made
// afresh, as a developer's run of one test expects. The cache is only valid
// for one source tree: nothing checks that the renderer has not changed.

#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <system_error>

namespace ego::testing {

// $EGOTASK_TEST_CACHE, created if missing; empty when it is not set.
inline std::filesystem::path TestCacheFolder() {
  const char* root = std::getenv("EGOTASK_TEST_CACHE");
  if (root == nullptr || *root == '\0') return {};
  std::error_code ec;
  std::filesystem::create_directories(root, ec);
  return root;
}

// A folder holding the input described by `recipe` (every parameter that
// changes it, in words), made by `make` unless the cache already has it.
// Processes making the same input at once each make it; the first to finish
// publishes it (an atomic rename), the others use that one.
class TestInput {
 public:
  // Fills the folder; returns an empty string, or why it could not.
  using Maker = std::function<std::string(const std::filesystem::path& folder)>;

  TestInput(const std::string& recipe, const Maker& make) {
    static std::atomic<int> counter{0};
    const std::string unique = std::to_string(getpid()) + "_" + std::to_string(counter++);
    const std::filesystem::path cache = TestCacheFolder();
    std::error_code ec;
    if (!cache.empty()) {
      const std::filesystem::path entry = cache / Key(recipe);
      if (Holds(entry, recipe)) {
        folder_ = entry;
        from_cache_ = true;
        return;
      }
      const std::filesystem::path staging = cache / (".staging_" + Key(recipe) + "_" + unique);
      std::filesystem::create_directories(staging, ec);
      error_ = make(staging);
      if (!error_.empty()) {
        std::filesystem::remove_all(staging, ec);
        return;
      }
      std::ofstream(staging / kRecipeFile) << recipe;
      std::filesystem::rename(staging, entry, ec);
      if (ec) std::filesystem::remove_all(staging, ec);  // Another process was first.
      if (Holds(entry, recipe)) {
        folder_ = entry;
        return;
      }
      error_ = "test cache entry " + entry.string() + " holds another input";
      return;
    }
    folder_ = std::filesystem::temp_directory_path() / ("egotask_test_input_" + unique);
    owned_ = true;
    std::filesystem::create_directories(folder_, ec);
    error_ = make(folder_);
  }
  ~TestInput() {
    std::error_code ec;
    if (owned_) std::filesystem::remove_all(folder_, ec);
  }
  TestInput(const TestInput&) = delete;
  TestInput& operator=(const TestInput&) = delete;

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  const std::filesystem::path& folder() const { return folder_; }
  bool from_cache() const { return from_cache_; }

 private:
  static constexpr const char* kRecipeFile = ".recipe";

  // FNV-1a of the recipe, in hex: the same in every build.
  static std::string Key(const std::string& recipe) {
    uint64_t hash = 14695981039346656037ULL;
    for (const char c : recipe) {
      hash ^= static_cast<unsigned char>(c);
      hash *= 1099511628211ULL;
    }
    char text[17];
    std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(hash));
    return text;
  }
  static bool Holds(const std::filesystem::path& entry, const std::string& recipe) {
    std::ifstream in(entry / kRecipeFile);
    if (!in) return false;
    const std::string stored((std::istreambuf_iterator<char>(in)),
                             std::istreambuf_iterator<char>());
    return stored == recipe;
  }

  std::filesystem::path folder_;
  std::string error_;
  bool owned_ = false;
  bool from_cache_ = false;
};

}  // namespace ego::testing
