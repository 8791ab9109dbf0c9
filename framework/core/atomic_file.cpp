#include "core/atomic_file.hpp"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <system_error>

#include "core/error.hpp"

namespace rebay {

namespace {

// A name unique within this process (counter) and, with high probability, across processes writing
// into the same directory at once (a random salt drawn once per process).
std::string unique_suffix() {
  static const unsigned long long salt = [] {
    std::random_device device;
    return (static_cast<unsigned long long>(device()) << 32) ^ device();
  }();
  static std::atomic<unsigned long long> counter{0};
  const unsigned long long n = counter.fetch_add(1);
  constexpr char kDigits[] = "0123456789abcdefghijklmnopqrstuvwxyz";
  std::string out;
  for (unsigned long long v = salt ^ (n * 0x9e3779b97f4a7c15ull), k = 0; k < 8; ++k, v /= 36)
    out += kDigits[v % 36];
  return out + std::to_string(n);
}

std::filesystem::path temporary_for(const std::filesystem::path& destination) {
  REBAY_CHECK(!destination.empty() && destination.has_filename(),
              "cannot write to '" << destination.string() << "': not a file name");
  const std::filesystem::path dir = destination.parent_path();
  if (!dir.empty()) {
    std::error_code ec;
    REBAY_CHECK(std::filesystem::is_directory(dir, ec),
                "cannot write '" << destination.string() << "': the directory '" << dir.string()
                                 << "' does not exist");
  }
  // (appended piecewise: g++ 12 warns falsely (-Wrestrict) on a chain of string operator+)
  std::string name = ".";
  name += destination.stem().string();
  name += ".tmp";
  name += unique_suffix();
  name += destination.extension().string();
  return dir / name;
}

void remove_quietly(const std::filesystem::path& p) {
  std::error_code ec;
  std::filesystem::remove(p, ec);
}

}  // namespace

AtomicFile::AtomicFile(std::filesystem::path destination)
    : destination_(std::move(destination)), temp_(temporary_for(destination_)) {}

AtomicFile::~AtomicFile() {
  if (!committed_) remove_quietly(temp_);
}

void AtomicFile::commit() {
  REBAY_CHECK(!committed_, "'" << destination_.string() << "' was already committed");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(temp_, ec)) {
    REBAY_FAIL("writing '" << destination_.string() << "' failed: the writer produced no file");
  }
  std::filesystem::rename(temp_, destination_, ec);
  if (ec) {
    remove_quietly(temp_);
    REBAY_FAIL("cannot rename the temporary file onto '" << destination_.string()
                                                         << "': " << ec.message());
  }
  committed_ = true;
}

void atomic_write(const std::filesystem::path& path,
                  const std::function<void(const std::filesystem::path& tmp)>& write) {
  AtomicFile file(path);
  write(file.temp_path());  // on a throw, ~AtomicFile removes the temporary
  file.commit();
}

void atomic_write_stream(const std::filesystem::path& path,
                         const std::function<void(std::ostream& out)>& write) {
  atomic_write(path, [&](const std::filesystem::path& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    REBAY_CHECK(out.is_open(), "cannot open '" << tmp.string() << "' for writing (to become '"
                                               << path.string() << "'): " << std::strerror(errno));
    write(out);
    out.flush();
    out.close();
    REBAY_CHECK(!out.fail(), "writing '" << path.string()
                                         << "' failed (disk full or I/O error); nothing was written");
  });
}

}  // namespace rebay
