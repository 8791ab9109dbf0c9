#include "core/atomic_file.hpp"

#include <stdexcept>

#include "io_test_util.hpp"

namespace rebay {
namespace {

using test::error_of;
using test::read_text;

std::size_t count_files(const std::filesystem::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

TEST(AtomicFile, WritesUnderTheFinalNameOnlyOnSuccess) {
  const test::TempDir dir("atomic_ok");
  const auto path = dir / "out.txt";
  atomic_write_stream(path, [](std::ostream& out) { out << "hello\n"; });
  EXPECT_EQ(read_text(path), "hello\n");
  EXPECT_EQ(count_files(dir), 1u);  // no temporary left behind
  // Replacing an existing file.
  atomic_write_stream(path, [](std::ostream& out) { out << "again\n"; });
  EXPECT_EQ(read_text(path), "again\n");
  EXPECT_EQ(count_files(dir), 1u);
}

TEST(AtomicFile, WriterThrowingMidwayLeavesNoFileAndNoTemporary) {
  const test::TempDir dir("atomic_fail");
  const auto path = dir / "cycle_001.vtu";
  std::filesystem::path seen_tmp;
  EXPECT_THROW(atomic_write(path,
                            [&](const std::filesystem::path& tmp) {
                              seen_tmp = tmp;
                              std::ofstream out(tmp);
                              out << "<VTKFile half written";
                              out.close();
                              ASSERT_TRUE(std::filesystem::exists(tmp));
                              throw std::runtime_error("disk full");
                            }),
               std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(seen_tmp));
  EXPECT_EQ(count_files(dir), 0u);
  // The temporary is in the same directory, hidden, and keeps the extension.
  EXPECT_EQ(seen_tmp.parent_path(), dir);
  EXPECT_EQ(seen_tmp.filename().string().front(), '.');
  EXPECT_EQ(seen_tmp.extension(), ".vtu");
}

TEST(AtomicFile, FailureKeepsThePreviousFileIntact) {
  const test::TempDir dir("atomic_keep");
  const auto path = dir / "history.csv";
  atomic_write_stream(path, [](std::ostream& out) { out << "cycle,points\n0,100\n"; });
  EXPECT_THROW(atomic_write_stream(path,
                                   [](std::ostream& out) {
                                     out << "cycle,points\n0,1";
                                     throw Error("interrupted");
                                   }),
               Error);
  EXPECT_EQ(read_text(path), "cycle,points\n0,100\n");
  EXPECT_EQ(count_files(dir), 1u);
}

TEST(AtomicFile, ClassCommitAndUncommittedDestruction) {
  const test::TempDir dir("atomic_class");
  {
    AtomicFile file(dir / "a.txt");
    std::ofstream(file.temp_path()) << "a";
    EXPECT_FALSE(std::filesystem::exists(dir / "a.txt"));
    file.commit();
    EXPECT_TRUE(file.committed());
  }
  EXPECT_EQ(read_text(dir / "a.txt"), "a");
  {
    AtomicFile file(dir / "b.txt");
    std::ofstream(file.temp_path()) << "b";
  }  // not committed: removed
  EXPECT_FALSE(std::filesystem::exists(dir / "b.txt"));
  EXPECT_EQ(count_files(dir), 1u);
}

TEST(AtomicFile, ClearErrors) {
  const test::TempDir dir("atomic_errors");
  const std::string missing_dir = error_of([&] {
    atomic_write_stream(dir / "no_such_dir" / "x.txt", [](std::ostream& out) { out << "x"; });
  });
  EXPECT_TRUE(test::contains(missing_dir, "no_such_dir")) << missing_dir;
  EXPECT_TRUE(test::contains(missing_dir, "does not exist")) << missing_dir;
  // A writer that produces nothing is an error, not an empty file.
  const std::string nothing = error_of([&] { atomic_write(dir / "y.txt", [](const std::filesystem::path&) {}); });
  EXPECT_TRUE(test::contains(nothing, "y.txt")) << nothing;
  EXPECT_FALSE(std::filesystem::exists(dir / "y.txt"));
}

}  // namespace
}  // namespace rebay
