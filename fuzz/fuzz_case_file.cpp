// libFuzzer target: the case-file parser (adaptors/config/case_config.hpp): the bytes become a
// case.toml in a private temporary directory and go through load_case() (TOML parse, validation of
// every section, the geometry).
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "config/case_config.hpp"
#include "fuzz_error.hpp"

namespace {
// The process's own directory, removed at exit.
struct CaseDir {
  std::filesystem::path path = std::filesystem::temp_directory_path() / ("rebay_fuzz_case_" + std::to_string(getpid()));
  CaseDir() { std::filesystem::create_directories(path); }
  ~CaseDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};
const std::filesystem::path& case_dir() {
  static const CaseDir dir;
  return dir.path;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path file = case_dir() / "case.toml";
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  rebay::fuzz::run_expecting_clean_errors("fuzz_case_file", [&] { (void)rebay::load_case(case_dir()); });
  return 0;
}
