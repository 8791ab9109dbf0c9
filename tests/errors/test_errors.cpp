// The bad-input catalogue (issue 8): one test per row of docs/errors.md. Each runs build/rebay on a
// bad input and asserts the exit code, that the message names the file and the key or line (and
// what is wrong), and that no output file was created or changed: the output directory holds a
// sentinel mesh.vtu before the run and exactly that, unchanged, after it; the case directory holds
// only what the test put there.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "../app/run_command.hpp"

namespace rebay {
namespace {

namespace fs = std::filesystem;

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Every regular file under `dir` with its bytes.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    files[fs::relative(e.path(), dir).string() + (e.is_directory() ? "/" : "")] =
        e.is_regular_file() ? read_bytes(e.path()) : "";
  return files;
}

// A case directory with `case.toml` (and extra files), and an output directory with a sentinel.
struct BadInput {
  fs::path dir, out;
  explicit BadInput(const std::string& name, const std::string& case_text = "") {
    dir = testing::fresh_directory("errors_" + name);
    out = dir / "out";
    fs::create_directories(out);
    std::ofstream(out / "mesh.vtu") << "sentinel: an earlier result that a failed run must not touch\n";
    if (!case_text.empty()) std::ofstream(dir / "case.toml") << case_text;
  }
  fs::path file(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name, std::ios::binary) << text;
    return dir / name;
  }
  // Runs `rebay ARGS` and checks the exit code, the message's fragments and that nothing changed.
  void expect(const std::string& args, int exit_code, const std::vector<std::string>& fragments) const {
    const auto before = snapshot(dir);
    const testing::CommandResult r = testing::run_rebay(args);
    EXPECT_EQ(r.exit_code, exit_code) << r.output;
    for (const std::string& f : fragments) EXPECT_NE(r.output.find(f), std::string::npos) << "'" << f << "' in:\n" << r.output;
    EXPECT_EQ(snapshot(dir), before) << "the failed run created or changed a file under " << dir << "\n" << r.output;
    const auto rebay_error = r.output.find("rebay: error:");
    EXPECT_TRUE(rebay_error != std::string::npos || exit_code != 1) << r.output;
    EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("Sanitizer"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("runtime error:"), std::string::npos) << r.output;
    // REBAY_ERRORS_DUMP=FILE appends "test <TAB> exit code <TAB> message" (docs/errors.md is copied from it).
    if (const char* dump = std::getenv("REBAY_ERRORS_DUMP")) {
      std::string message = r.output;
      const std::size_t at = message.find("rebay: error:");
      if (at != std::string::npos) message = message.substr(at);
      while (!message.empty() && message.back() == '\n') message.pop_back();
      std::replace(message.begin(), message.end(), '\n', ' ');
      std::ofstream(dump, std::ios::app) << ::testing::UnitTest::GetInstance()->current_test_info()->name() << "\t"
                                         << r.exit_code << "\t" << message << "\n";
    }
  }
  std::string case_file() const { return (dir / "case.toml").string(); }
  std::string mesh() const { return "mesh " + dir.string() + " -o " + out.string(); }
};

// A unit disc meshed uniformly, then `tail` (a [size] section and others).
const std::string kDisc = "[[geometry.boundary]]\nname = \"disc\"\ntype = \"circle\"\ncenter = [0.0, 0.0]\n"
                          "radius = 1.0\nmarker = \"wall\"\n";  // 6 lines
const std::string kUniform = "\n[size]\ntype = \"uniform\"\nh = 0.1\n";  // h on line 10 after kDisc

TEST(Errors, MalformedToml) {
  const BadInput in("malformed", kDisc + "\n[size\ntype = \"uniform\"\n");
  in.expect(in.mesh(), 1, {in.case_file() + ":8:6:", "expected ']'"});
}

TEST(Errors, UnknownKey) {
  const BadInput in("unknown_key", kDisc + kUniform + "[mesher]\nmethdo = 2\n");
  in.expect(in.mesh(), 1, {in.case_file() + ":12:", "mesher.methdo: unknown key; did you mean 'method'?"});
}

TEST(Errors, WrongType) {
  const BadInput in("wrong_type", kDisc + "\n[size]\ntype = \"uniform\"\nh = \"fine\"\n");
  in.expect(in.mesh(), 1, {in.case_file() + ":10:", "size.h: must be a number, got a string"});
}

TEST(Errors, OutOfRangeValue) {
  const BadInput in("out_of_range", kDisc + kUniform + "[mesher]\nmethod = 3\n");
  in.expect(in.mesh(), 1, {in.case_file() + ":12:", "mesher.method: must be 1 or 2, got 3"});
}

TEST(Errors, MissingFileNamedByTheCase) {
  const BadInput in("missing_file", "[[geometry.boundary]]\nname = \"foil\"\ntype = \"selig\"\nfile = \"no_such.dat\"\n" + kUniform);
  in.expect(in.mesh(), 1, {in.case_file() + ":4:", "geometry.boundary[1].file: the file 'no_such.dat' does not exist (tried " +
                                                        (in.dir / "no_such.dat").string() + ")"});
}

TEST(Errors, MissingCaseDirectory) {
  const BadInput in("missing_case");
  in.expect("mesh " + (in.dir / "nowhere").string() + " -o " + in.out.string(), 1,
            {(in.dir / "nowhere").string(), "no case file here"});
}

TEST(Errors, MissingPointsFile) {
  const BadInput in("missing_points");
  in.expect("triangulate " + (in.dir / "points.txt").string() + " -o " + (in.out / "mesh.vtu").string(), 105,
            {"POINTS: File does not exist: " + (in.dir / "points.txt").string()});
}

TEST(Errors, SelfIntersectingBoundary) {
  const BadInput in("self_intersecting", "[[geometry.boundary]]\nname = \"bowtie\"\ntype = \"polygon\"\n"
                    "points = [[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]]\nmarker = \"wall\"\n" + kUniform);
  in.expect(in.mesh(), 1, {in.case_file() + ": ", "curve 'bowtie' intersects or touches itself near (0.5"});
}

const std::string kBox = "[[geometry.boundary]]\nname = \"box\"\ntype = \"rectangle\"\nlower = [0.0, 0.0]\n"
                         "upper = [4.0, 4.0]\nmarker = \"wall\"\n";
std::string circle(const std::string& name, double x, double y, double r) {
  return "[[geometry.boundary]]\nname = \"" + name + "\"\ntype = \"circle\"\ncenter = [" + std::to_string(x) + ", " +
         std::to_string(y) + "]\nradius = " + std::to_string(r) + "\nmarker = \"hole\"\n";
}

TEST(Errors, HoleOutsideTheDomain) {
  const BadInput in("hole_outside", kBox + circle("far", 9, 9, 0.5) + kUniform);
  in.expect(in.mesh(), 1, {in.case_file() + ": ", "hole 'far' lies outside the outer boundary 'box'"});
}

TEST(Errors, OverlappingHoles) {
  const BadInput in("overlapping_holes", kBox + circle("a", 2, 2, 0.5) + circle("b", 2.6, 2, 0.5) + kUniform);
  in.expect(in.mesh(), 1, {in.case_file() + ": ", "curves 'a' and 'b' intersect or touch"});
}

const std::string kTriangleWith(const std::string& x) {
  return "[case]\nname = \"t\"\n" + kUniform + "\n[[geometry.boundary]]\nname = \"tri\"\ntype = \"polygon\"\n"
         "points = [[0.0, 0.0], [" + x + ", 0.0], [0.0, 1.0]]\nmarker = \"wall\"\n";  // the boundary on line 8
}

TEST(Errors, NanCoordinateInTheCase) {
  const BadInput in("nan_coordinate", kTriangleWith("nan"));
  in.expect(in.mesh(), 1, {in.case_file() + ":8:", "geometry.boundary[1]: curve 'tri': non-finite coordinate (nan, 0)"});
}

TEST(Errors, InfiniteCoordinateInTheCase) {
  const BadInput in("inf_coordinate", kTriangleWith("inf"));
  in.expect(in.mesh(), 1, {in.case_file() + ":8:", "geometry.boundary[1]: curve 'tri': non-finite coordinate (inf, 0)"});
}

TEST(Errors, NanCoordinateInAPointsFile) {
  const BadInput in("nan_points");
  const fs::path points = in.file("points.txt", "0 0\n1 0\n0.5 nan\n0 1\n");
  in.expect("triangulate " + points.string() + " -o " + (in.out / "mesh.vtu").string(), 1,
            {points.string() + ":3: 'nan' is not a finite number"});
}

TEST(Errors, InfiniteCoordinateInAPolyFile) {
  const BadInput in("inf_poly");
  const fs::path poly = in.file("bad.poly", "3 2 0 0\n1 0 0\n2 1 -inf\n3 0 1\n3 0\n1 1 2\n2 2 3\n3 3 1\n0\n");
  in.expect("mesh " + poly.string() + " --size 0.1 -o " + in.out.string(), 1, {poly.string() + ":3:", "not a finite number"});
}

TEST(Errors, DuplicatePointsOfABoundary) {
  const BadInput in("duplicate_points", "[[geometry.boundary]]\nname = \"quad\"\ntype = \"polygon\"\n"
                    "points = [[0.0, 0.0], [1.0, 0.0], [1.0, 0.0], [0.0, 1.0]]\nmarker = \"wall\"\n" + kUniform);
  in.expect(in.mesh(), 1, {in.case_file() + ":1:", "curve 'quad': points 1 and 2 are the same point (1, 0)"});
}

TEST(Errors, ZeroSize) {
  const BadInput in("zero_size", kDisc + "\n[size]\ntype = \"uniform\"\nh = 0.0\n");
  in.expect(in.mesh(), 1, {in.case_file() + ":10:", "size.h: must be a finite number > 0, got 0"});
}

TEST(Errors, NegativeSize) {
  const BadInput in("negative_size", kDisc + "\n[size]\ntype = \"uniform\"\nh = -0.1\n");
  in.expect(in.mesh(), 1, {in.case_file() + ":10:", "size.h: must be a finite number > 0, got -0.1"});
}

TEST(Errors, NanSize) {
  const BadInput in("nan_size", kDisc + "\n[size]\ntype = \"uniform\"\nh = nan\n");
  in.expect(in.mesh(), 1, {in.case_file() + ":10:", "size.h: must be a finite number > 0, got nan"});
}

TEST(Errors, MoreCellsThanMaxCells) {
  const BadInput in("max_cells", kDisc + "\n[size]\ntype = \"uniform\"\nh = 0.0001\n");
  in.expect(in.mesh() + " --max-cells 1000", 1,
            {in.case_file() + ": ", "the size field 'uniform' predicts about 7.", "more than --max-cells = 1e+03"});
}

TEST(Errors, PluginThatIsNotASharedLibrary) {
  const BadInput in("plugin_not_so", kDisc + "\n[size]\ntype = \"plugin\"\nfile = \"notaplugin.so\"\n");
  in.file("notaplugin.so", "this is text, not an ELF shared library\n");
  in.expect(in.mesh(), 1, {in.case_file() + ":10:", "size.file: the plug-in '" + (in.dir / "notaplugin.so").string() +
                                                        "' is not a loadable shared library"});
}

TEST(Errors, PluginWithoutTheEntryPoint) {
  const BadInput in("plugin_no_entry", kDisc + "\n[size]\ntype = \"plugin\"\nfile = \"" REBAY_NO_ENTRY_LIBRARY "\"\n");
  in.expect(in.mesh(), 1, {in.case_file() + ":10:", "size.file: the plug-in '" REBAY_NO_ENTRY_LIBRARY
                                                    "' has no entry point 'rebay_plugin_register'"});
}

TEST(Errors, VtuWithoutTheNamedArray) {
  // A real VTU from rebay mesh (point arrays boundary_marker and h), asked for an array it lacks.
  const fs::path source = testing::fresh_directory("errors_vtu_source");
  std::ofstream(source / "case.toml") << kDisc + "\n[size]\ntype = \"uniform\"\nh = 0.3\n";
  ASSERT_EQ(testing::run_rebay("mesh " + source.string() + " -o " + source.string()).exit_code, 0);
  const BadInput in("vtu_no_array", kDisc + "\n[size]\ntype = \"background_mesh\"\nfile = \"bg.vtu\"\narray = \"hh\"\n");
  fs::copy_file(source / "mesh.vtu", in.dir / "bg.vtu");
  in.expect(in.mesh(), 1, {in.case_file() + ":10:", "size.file: '" + (in.dir / "bg.vtu").string() +
                                                        "' has no point array 'hh'; its point arrays are:"});
}

TEST(Errors, DivergingSolver) {
  // The wedge with explicit time steps at CFL 50: the first stages produce a negative pressure.
  const BadInput in("diverging_solver", read_bytes(fs::path(REBAY_SOURCE_DIR) / "cases/wedge/case.toml"));
  in.expect("solve " + in.dir.string() + " -o " + in.out.string() +
                " --set 'solver.time=\"explicit\"' --set solver.cfl=50 --set solver.iterations=300",
            1, {in.case_file() + ": ", "euler2d: negative pressure", "cfl"});
}

TEST(Errors, PolyFileWithABadNumber) {
  const BadInput in("poly_bad_number");
  const fs::path poly = in.file("bad.poly", "4 2 0 0\n1 0 0\n2 1 0\n3 1 x\n");
  in.expect("mesh " + poly.string() + " --size 0.1 -o " + in.out.string(), 1, {poly.string() + ":4: y: 'x' is not a finite number"});
}

TEST(Errors, SeligFileWithABadNumber) {
  const BadInput in("selig_bad_number", "[[geometry.boundary]]\nname = \"foil\"\ntype = \"selig\"\nfile = \"foil.dat\"\n" + kUniform);
  in.file("foil.dat", "my foil\n1.0 0.0\n0.5 zz\n0.0 0.0\n0.5 -0.05\n1.0 0.0\n");
  in.expect(in.mesh(), 1, {(in.dir / "foil.dat").string() + ":3: '0.5 zz' is not two finite numbers"});
}

// docs/errors.md has one row per test of this catalogue (the test's name in the first column, as
// `Errors.Name`), and every test of the catalogue has its row.
TEST(ErrorsDoc, OneRowPerTest) {
  const std::string doc = read_bytes(fs::path(REBAY_SOURCE_DIR) / "docs/errors.md");
  ASSERT_FALSE(doc.empty());
  std::set<std::string> documented, tested;
  for (std::size_t at = doc.find("\n| `Errors."); at != std::string::npos; at = doc.find("\n| `Errors.", at + 1)) {
    const std::size_t begin = at + 11;
    documented.insert(doc.substr(begin, doc.find('`', begin) - begin));
  }
  const ::testing::UnitTest& unit = *::testing::UnitTest::GetInstance();
  for (int i = 0; i < unit.total_test_suite_count(); ++i) {
    const ::testing::TestSuite& suite = *unit.GetTestSuite(i);
    if (std::string(suite.name()) != "Errors") continue;
    for (int j = 0; j < suite.total_test_count(); ++j) tested.insert(suite.GetTestInfo(j)->name());
  }
  EXPECT_GE(tested.size(), 20u);
  EXPECT_EQ(documented, tested);
}

}  // namespace
}  // namespace rebay
