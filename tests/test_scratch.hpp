// Scratch paths for tests: rebay_test_<name>_<pid><extension> under the system's temporary
// directory, unique to the test process (CTest runs the tests as parallel processes), and removed
// with everything below them when the process exits, whether the test passed or not.
// REBAY_KEEP_TEST_FILES=1 keeps them for a look.
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <string>
#include <system_error>
#include <vector>

namespace rebay::testing {

// The paths handed out in this process; its destructor (at exit) removes them.
class ScratchRegistry {
 public:
  static ScratchRegistry& instance() {
    static ScratchRegistry registry;
    return registry;
  }
  void add(const std::filesystem::path& path) {
    const std::lock_guard lock(mutex_);
    paths_.push_back(path);
  }
  ~ScratchRegistry() {
    if (std::getenv("REBAY_KEEP_TEST_FILES") != nullptr) return;
    for (const std::filesystem::path& path : paths_) {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
  }

 private:
  ScratchRegistry() = default;
  std::mutex mutex_;
  std::vector<std::filesystem::path> paths_;
};

// A path that nothing else uses (the file or directory is not created).
inline std::filesystem::path scratch_path(const std::string& name, const std::string& extension = "") {
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("rebay_test_" + name + "_" + std::to_string(::getpid()) + extension);
  ScratchRegistry::instance().add(path);
  return path;
}

// scratch_path(name) as a fresh, empty directory.
inline std::filesystem::path scratch_directory(const std::string& name) {
  const std::filesystem::path dir = scratch_path(name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace rebay::testing
