#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "core/params.hpp"
#include "test_scratch.hpp"

namespace rebay {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Params, TypedReadingAndIntegerToDouble) {
  ParamTable t("size", {"case.toml", 3, 1});
  t.set("h", 1, {"case.toml", 4, 5}).set("g", 0.25).set("on", true).set("name", "h");
  t.set("list", std::vector<double>{1, 2, 3});
  EXPECT_EQ(t.get_double("h"), 1.0);
  EXPECT_EQ(t.get_integer("h"), 1);
  EXPECT_EQ(t.get_double("g"), 0.25);
  EXPECT_TRUE(t.get_bool("on"));
  EXPECT_EQ(t.get_string("name"), "h");
  EXPECT_EQ(t.get_doubles("list").size(), 3u);
  EXPECT_EQ(t.get_double("missing", 7.0), 7.0);
  EXPECT_EQ(t.qualified("h"), "size.h");
}

TEST(Params, ErrorsNameFileLineColumnAndKey) {
  ParamTable t("size", {"case.toml", 11, 1});
  t.set("h", -1, {"case.toml", 12, 5});
  EXPECT_EQ(error_of([&] { t.get_positive("h"); }),
            "case.toml:12:5: size.h: must be a finite number > 0, got -1");
  t.set("name", 3.5, {"case.toml", 13, 8});
  EXPECT_EQ(error_of([&] { t.get_string("name"); }),
            "case.toml:13:8: size.name: must be a string, got a number (3.5)");
  EXPECT_NE(error_of([&] { t.get_double("absent"); }).find("case.toml:11:1: size: the key 'absent'"),
            std::string::npos);
}

TEST(Params, ExistingFileResolvesAgainstTheCaseDirectory) {
  const std::filesystem::path dir =
      testing::scratch_path("params");
  std::filesystem::create_directories(dir / "data");
  std::ofstream(dir / "data" / "here.txt") << "x\n";
  ParamTable t("size", {"case.toml", 2, 1});
  t.set("file", "data/here.txt", {"case.toml", 3, 8}).set("absolute", (dir / "data" / "here.txt").string());
  t.set("gone", "data/gone.txt", {"case.toml", 4, 8}).set("folder", "data", {"case.toml", 5, 8});
  EXPECT_EQ(t.get_existing_file("file", dir), dir / "data" / "here.txt");
  EXPECT_EQ(t.get_existing_file("absolute", "/elsewhere"), dir / "data" / "here.txt");
  EXPECT_EQ(error_of([&] { t.get_existing_file("gone", dir); }),
            "case.toml:4:8: size.gone: the file 'data/gone.txt' does not exist (tried " +
                (dir / "data" / "gone.txt").string() + ")");
  EXPECT_NE(error_of([&] { t.get_existing_file("folder", dir); }).find("size.folder: the file 'data' does not exist"),
            std::string::npos);  // a directory is not a file
  std::filesystem::remove_all(dir);
}

TEST(Params, ValidateSuggestsClosestKeyAndChecksTypes) {
  const std::vector<ParamSpec> specs = {
      ParamSpec::required_param("hmax", ParamType::Double, "largest"),
      ParamSpec::with_default("growth", 0.3, "rate")};
  ParamTable t("size", {"case.toml", 1, 1});
  t.set("hmx", 2.0, {"case.toml", 2, 1});
  const std::string e = error_of([&] { t.validate(specs); });
  EXPECT_NE(e.find("case.toml:2:1: size.hmx: unknown key; did you mean 'hmax'?"), std::string::npos) << e;
  ParamTable u("size");
  u.set("hmax", "big");
  EXPECT_NE(error_of([&] { u.validate(specs); }).find("must be a number"), std::string::npos);
  ParamTable v("size");
  EXPECT_NE(error_of([&] { v.validate(specs); }).find("'hmax'"), std::string::npos);
  ParamTable w("size");
  w.set("hmax", 3);  // an integer where a number is expected
  EXPECT_NO_THROW(w.validate(specs));
  const ParamTable full = w.with_defaults(specs);
  EXPECT_EQ(full.get_double("growth"), 0.3);
}

TEST(Params, NestedTables) {
  ParamTable inner;
  inner.set("h", 0.5);
  ParamTable t("size");
  t.set("params", inner, {"c.toml", 9, 10});
  EXPECT_EQ(t.get_table("params").path(), "size.params");
  EXPECT_EQ(t.get_table("params").get_double("h"), 0.5);
}

}  // namespace
}  // namespace rebay
