// The shipped cases on reduced settings (few cycles, coarse targets), through the rebay program:
// each run's VTU files and PVD read back (rebay's VTU reader, VTK's XML parser) with the named
// arrays, and a figure checked per case: the wedge's shock pressure ratio, angle and resolution,
// NACA 0012's CL, CD and shock position, the cylinder's entropy error falling per cycle, the forward
// step reaching its end time with a bow shock, the multi-element airfoil's lift. Also rebay check,
// rebay solve and the --resume path.
#include <gtest/gtest.h>

#include <vtkSmartPointer.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLUtilities.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "../app/run_command.hpp"
#include "adapt_test_util.hpp"
#include "io/mesh_formats.hpp"
#include "vtk/vtu_reader.hpp"

namespace rebay {
namespace {

constexpr double kPi = 3.14159265358979323846;
const std::filesystem::path kCases = std::filesystem::path(REBAY_SOURCE_DIR) / "cases";

// history.csv as rows of named columns.
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  double at(std::size_t row, const std::string& column) const {
    const auto it = std::find(header.begin(), header.end(), column);
    EXPECT_NE(it, header.end()) << column;
    return rows.at(row).at(static_cast<std::size_t>(it - header.begin()));
  }
};

Table read_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  Table t;
  std::string line;
  std::getline(in, line);
  std::stringstream h(line);
  for (std::string cell; std::getline(h, cell, ',');) t.header.push_back(cell);
  while (std::getline(in, line)) {
    std::stringstream r(line);
    std::vector<double> row;
    for (std::string cell; std::getline(r, cell, ',');) row.push_back(std::stod(cell));
    t.rows.push_back(row);
  }
  return t;
}

// Runs `rebay run` and checks the outputs every run writes; returns the final cycle's VTU.
VtuMesh run_case(const std::string& name, const std::string& arguments, std::filesystem::path* out = nullptr) {
  const std::filesystem::path dir = testing::fresh_directory("case_" + name);
  const testing::CommandResult r = testing::run_rebay("run " + (kCases / name).string() + " -o " + dir.string() + " " + arguments);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  if (out) *out = dir;
  const Table history = read_csv(dir / "history.csv");
  EXPECT_FALSE(history.rows.empty()) << r.output;
  // Every mesh after the first comes from local re-insertion in the previous triangulation.
  for (std::size_t k = 1; k < history.rows.size(); ++k) {
    EXPECT_EQ(history.at(k, "adapted"), 1.0) << "cycle " << k;
    EXPECT_GT(history.at(k, "kept_fraction"), 0.0) << "cycle " << k;
  }
  // The PVD lists every cycle's VTU; each opens with the named arrays.
  vtkSmartPointer<vtkXMLDataElement> root;
  root.TakeReference(vtkXMLUtilities::ReadElementFromFile((dir / (name + ".pvd")).string().c_str()));
  EXPECT_NE(root, nullptr) << "no " << name << ".pvd";
  if (!root) return {};
  vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
  EXPECT_NE(collection, nullptr);
  if (!collection) return {};
  EXPECT_EQ(collection->GetNumberOfNestedElements(), static_cast<int>(history.rows.size()));
  VtuMesh last;
  for (int k = 0; k < collection->GetNumberOfNestedElements(); ++k) {
    const std::string file = collection->GetNestedElement(k)->GetAttribute("file");
    EXPECT_EQ(file, "cycle_00" + std::to_string(k) + ".vtu");
    last = read_vtu(dir / file);
    EXPECT_EQ(last.mesh2.num_points(), static_cast<Index>(history.at(static_cast<std::size_t>(k), "points")));
    for (const char* array : {"density", "velocity", "pressure", "mach", "entropy", "h", "indicator", "status", "removed_next"})
      EXPECT_NE(last.fields.find_point_field(array), nullptr) << file << " lacks " << array;
    EXPECT_NE(last.fields.find_cell_field("sigma"), nullptr) << file;
    EXPECT_TRUE(std::filesystem::exists(dir / ("cycle_00" + std::to_string(k) + ".png")));
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "convergence.png"));
  const std::string summary = adapt_test::read_text(dir / "summary.json");
  EXPECT_NE(summary.find("\"cycles_completed\": " + std::to_string(history.rows.size())), std::string::npos) << summary;
  return last;
}

const Field& field(const VtuMesh& m, const char* name) { return *m.fields.find_point_field(name); }

// The wedge's figures on a mesh: the mean p2/p1 between the shock and the ramp, the shock angle
// (least squares through the p = (p1 + p2)/2 crossings), and the ratio of the mean length of the
// edges crossing that level to the median length of the edges at least 0.1 away from the shock.
struct WedgeFigures {
  double plateau = 0, angle_deg = 0, resolution = 0;
};
WedgeFigures wedge_figures(const VtuMesh& m) {
  const Field& p = field(m, "pressure");
  const double p1 = 1.0 / 1.4;
  WedgeFigures w;
  double sum = 0;
  int n = 0;
  for (Index v = 0; v < m.mesh2.num_points(); ++v) {
    const Vec2& x = m.mesh2.points[v];
    const double a = std::atan2(x.y(), x.x()) * 180.0 / kPi;
    if (x.norm() < 0.3 || x.x() > 0.95 || a < 19.0 || a > 41.0) continue;
    sum += p.as_double(v) / p1, ++n;
  }
  w.plateau = sum / std::max(n, 1);
  const double mid = 0.5 * (p1 + w.plateau * p1);
  double sx = 0, sy = 0, sxx = 0, sxy = 0, cross_len = 0;
  int crossings = 0;
  std::vector<double> far;
  const Mesh2& mesh = m.mesh2;
  const double beta = 45.34 * kPi / 180.0;
  const Vec2 normal(-std::sin(beta), std::cos(beta));
  for (Index t = 0; t < mesh.num_triangles(); ++t)
    for (int k = 0; k < 3; ++k) {
      const Index a = mesh.tri2vert[3 * t + k], b = mesh.tri2vert[3 * t + (k + 1) % 3];
      if (a > b) continue;  // interior edges twice, boundary edges once: fine for statistics
      const double pa = p.as_double(a) - mid, pb = p.as_double(b) - mid;
      const Vec2 xa = mesh.points[a], xb = mesh.points[b];
      const double len = (xb - xa).norm();
      const Vec2 c = 0.5 * (xa + xb);
      if ((pa < 0) != (pb < 0)) {
        const Vec2 x = xa + (pa / (pa - pb)) * (xb - xa);
        if (x.x() < 0.3 || x.x() > 0.9) continue;
        sx += x.x(), sy += x.y(), sxx += x.x() * x.x(), sxy += x.x() * x.y(), cross_len += len, ++crossings;
      } else if (std::fabs(normal.dot(c)) > 0.1 && c.x() > 0.3 && c.x() < 0.9 && c.y() > 0.3 * c.x()) {
        far.push_back(len);
      }
    }
  const double slope = (crossings * sxy - sx * sy) / (crossings * sxx - sx * sx);
  w.angle_deg = std::atan(slope) * 180.0 / kPi;
  std::sort(far.begin(), far.end());
  w.resolution = far.empty() ? 1.0 : (cross_len / crossings) / far[far.size() / 2];
  return w;
}

TEST(ShippedCases, WedgeShockRatioAngleAndResolution) {
  // The shipped setting (4 adaptations up to 8000 points, a few seconds): the resolution criterion needs
  // the last cycles.
  const VtuMesh m = run_case("wedge", "");
  if (m.mesh2.num_points() == 0) return;
  const WedgeFigures w = wedge_figures(m);
  std::printf("[wedge] %d points: p2/p1 = %.4f, shock angle %.2f deg, h across / h away = %.3f\n",
              m.mesh2.num_points(), w.plateau, w.angle_deg, w.resolution);
  EXPECT_NEAR(w.plateau, 2.1947, 0.01 * 2.1947);
  EXPECT_NEAR(w.angle_deg, 45.34, 1.0);
  EXPECT_LE(w.resolution, 0.1);  // issue 6: the size across the shock at most 1/10 of the size away
}

// Upper-surface shock of an airfoil VTU: the largest x (in [0.3, 0.98]) where the wall Mach number
// falls through 1 between neighbouring wall points on the upper side.
double upper_shock_x(const VtuMesh& m, const std::string& marker) {
  const Mesh2& mesh = m.mesh2;
  const Field& mach = field(m, "mach");
  const auto it = std::find(mesh.marker_names.begin(), mesh.marker_names.end(), marker);
  if (it == mesh.marker_names.end()) return -1;
  const Index id = static_cast<Index>(it - mesh.marker_names.begin());
  double x_shock = -1;
  for (Index e = 0; e < mesh.num_boundary_edges(); ++e) {
    if (mesh.bedge2marker[e] != id) continue;
    const Index a = mesh.bedge2vert[2 * e], b = mesh.bedge2vert[2 * e + 1];
    const Vec2 xa = mesh.points[a], xb = mesh.points[b];
    if (xa.y() <= 0 || xb.y() <= 0) continue;
    const double ma = mach.as_double(a), mb = mach.as_double(b);
    if ((ma - 1) * (mb - 1) >= 0) continue;
    const double x = xa.x() + (ma - 1) / (ma - mb) * (xb.x() - xa.x());
    if (x > 0.3 && x < 0.98) x_shock = std::max(x_shock, x);
  }
  return x_shock;
}

TEST(ShippedCases, Naca0012LiftDragAndShock) {
  std::filesystem::path dir;
  const VtuMesh m = run_case("naca0012", "--cycles 1 --set adaptation.complexity=3000", &dir);
  if (m.mesh2.num_points() == 0) return;
  const Table h = read_csv(dir / "history.csv");
  const std::size_t last = h.rows.size() - 1;
  const double cl = h.at(last, "CL"), cd = h.at(last, "CD"), x = upper_shock_x(m, "airfoil");
  std::printf("[naca0012] %d points: CL %.4f, CD %.5f, upper shock x/c %.3f\n", m.mesh2.num_points(), cl, cd, x);
  // A coarse reduced run: AGARD AR-211 ranges of issue 5, widened for 3000 points.
  EXPECT_GT(cl, 0.30);
  EXPECT_LT(cl, 0.42);
  EXPECT_GT(cd, 0.015);
  EXPECT_LT(cd, 0.040);
  EXPECT_GT(x, 0.55);
  EXPECT_LT(x, 0.72);
}

TEST(ShippedCases, CylinderEntropyErrorFallsPerCycle) {
  std::filesystem::path dir;
  run_case("cylinder", "--cycles 2 --set adaptation.complexity=[1500,3000]", &dir);
  const Table h = read_csv(dir / "history.csv");
  ASSERT_EQ(h.rows.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) std::printf("[cylinder] cycle %zu: %g points, entropy L2 %.3e\n", k, h.at(k, "points"), h.at(k, "entropy_l2"));
  EXPECT_LT(h.at(1, "entropy_l2"), h.at(0, "entropy_l2"));
  EXPECT_LT(h.at(2, "entropy_l2"), h.at(1, "entropy_l2"));
}

TEST(ShippedCases, ForwardStepReachesItsEndTimeWithABowShock) {
  std::filesystem::path dir;
  const VtuMesh m = run_case("forward_step",
                             "--cycles 1 --set solver.end_time=0.4 --set adaptation.complexity=2500 "
                             "--set size.h=0.05",
                             &dir);
  if (m.mesh2.num_points() == 0) return;
  const Table h = read_csv(dir / "history.csv");
  EXPECT_NEAR(h.at(h.rows.size() - 1, "time"), 0.4, 1e-9);
  const Field& rho = field(m, "density");
  double rho_max = 0, rho_min = 1e30;
  for (std::size_t i = 0; i < rho.num_tuples(); ++i) rho_max = std::max(rho_max, rho.as_double(i)), rho_min = std::min(rho_min, rho.as_double(i));
  std::printf("[forward_step] %d points, density %.3f .. %.3f\n", m.mesh2.num_points(), rho_min, rho_max);
  EXPECT_GT(rho_min, 0.0);
  EXPECT_GT(rho_max, 3.0);  // behind the bow shock (normal Mach 3 shock: 3.86)
}

TEST(ShippedCases, MultiElementAirfoilAdaptsAndLifts) {
  std::filesystem::path dir;
  run_case("multi_element_airfoil",
           "--cycles 1 --set size.h0=0.015 --set adaptation.complexity=3000 --set solver.iterations=300", &dir);
  const Table h = read_csv(dir / "history.csv");
  ASSERT_EQ(h.rows.size(), 2u);
  std::printf("[multi_element_airfoil] CL %.4f -> %.4f\n", h.at(0, "CL"), h.at(1, "CL"));
  EXPECT_GT(h.at(1, "CL"), 0.5);
}

TEST(Commands, CheckReportsOkOrTheErrorWithFileLineAndKey) {
  const testing::CommandResult ok = testing::run_rebay("check " + (kCases / "naca0012").string());
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_NE(ok.output.find("OK"), std::string::npos) << ok.output;
  const std::string text = adapt_test::flow_case_text("\n[solver]\nflx = \"roe\"\n");
  const auto bad = adapt_test::write_case("cli_bad", text);
  const testing::CommandResult e = testing::run_rebay("check " + bad.string());
  EXPECT_EQ(e.exit_code, 1);
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(text.find("flx")), '\n'));
  EXPECT_NE(e.output.find("case.toml:" + std::to_string(line) + ":7: solver.flx: unknown key; did you mean 'flux'?"),
            std::string::npos)
      << e.output;
  const testing::CommandResult fields = testing::run_rebay("fields");
  EXPECT_EQ(fields.exit_code, 0);
  EXPECT_NE(fields.output.find("hessian"), std::string::npos);
  EXPECT_NE(fields.output.find("loehner"), std::string::npos);
}

TEST(Commands, SolveWritesSolutionAndHistory) {
  const std::filesystem::path dir = testing::fresh_directory("solve_wedge");
  const testing::CommandResult r = testing::run_rebay("solve " + (kCases / "wedge").string() + " -o " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const VtuMesh m = read_vtu(dir / "solution.vtu");
  for (const char* array : {"density", "velocity", "pressure", "mach", "entropy"})
    EXPECT_NE(m.fields.find_point_field(array), nullptr) << array;
  EXPECT_EQ(m.fields.find_point_field("velocity")->components, 2);
  const Table h = read_csv(dir / "history.csv");
  EXPECT_EQ(h.header, (std::vector<std::string>{"iteration", "res_rho", "res_rhou", "res_rhov", "res_rhoE", "CL", "CD",
                                                "CM", "cfl", "linear_iterations", "seconds"}));
  EXPECT_GT(h.rows.size(), 5u);
  EXPECT_LT(h.at(h.rows.size() - 1, "res_rho"), 1e-5 * h.at(0, "res_rho"));
  EXPECT_NEAR(wedge_figures(m).plateau, 2.1947, 0.03 * 2.1947);
}

TEST(Commands, ResumeContinuesFromTheLastCycle) {
  const std::filesystem::path dir = testing::fresh_directory("resume_wedge");
  const std::string base = "run " + (kCases / "wedge").string() + " -o " + dir.string() +
                           " --set adaptation.complexity=[1500,2000] --set solver.iterations=200";
  const testing::CommandResult first = testing::run_rebay(base + " --cycles 1");
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const testing::CommandResult second = testing::run_rebay(base + " --cycles 2 --resume");
  ASSERT_EQ(second.exit_code, 0) << second.output;
  EXPECT_NE(second.output.find("resuming from cycle_001.vtu"), std::string::npos) << second.output;
  const Table h = read_csv(dir / "history.csv");
  ASSERT_EQ(h.rows.size(), 3u);
  EXPECT_EQ(h.at(2, "cycle"), 2.0);
  EXPECT_TRUE(std::filesystem::exists(dir / "cycle_002.vtu"));
  // The restarted solve began near convergence: fewer iterations than from the free stream.
  EXPECT_LT(h.at(2, "iterations"), h.at(0, "iterations") + 20);
}

TEST(Commands, RunErrorsNameTheCaseFile) {
  // The first mesh would exceed max_points (a size-field error raised while meshing): the message
  // names the case file, as `rebay mesh` and `rebay solve` do.
  const std::filesystem::path dir = testing::fresh_directory("run_error");
  const testing::CommandResult r = testing::run_rebay("run " + (kCases / "naca0012").string() + " -o " + dir.string() +
                                                      " --set adaptation.max_points=100");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find((kCases / "naca0012" / "case.toml").string()), std::string::npos) << r.output;
}

// output.formats: every cycle is also written for SU2 and Gmsh, with the VTU's mesh and markers.
TEST(Commands, RunWritesTheCaseFormatsPerCycle) {
  const std::filesystem::path dir = testing::fresh_directory("run_formats");
  const testing::CommandResult r = testing::run_rebay(
      "run " + (kCases / "wedge").string() + " -o " + dir.string() +
      " --cycles 1 --format su2 --format msh-binary");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (int cycle = 0; cycle <= 1; ++cycle) {
    const std::string stem = "cycle_00" + std::to_string(cycle);
    const VtuMesh vtu = read_vtu(dir / (stem + ".vtu"));
    for (const char* ext : {".su2", ".msh"}) {
      const MeshData other = read_mesh(dir / (stem + ext));
      EXPECT_EQ(other.mesh2.num_points(), vtu.mesh2.num_points()) << stem << ext;
      EXPECT_EQ(other.mesh2.tri2vert, vtu.mesh2.tri2vert) << stem << ext;
      EXPECT_EQ(other.mesh2.num_boundary_edges(), vtu.mesh2.num_boundary_edges()) << stem << ext;
      std::vector<std::string> a = other.mesh2.marker_names, b = vtu.mesh2.marker_names;
      std::sort(a.begin(), a.end()), std::sort(b.begin(), b.end());
      EXPECT_EQ(a, b) << stem << ext;
    }
  }
}

// estimator = "plugin": rebay run writes estimator_input.vtu (the mesh with every sensor) and hands its
// path to the plug-in's provider as `solution`; the plug-in's field makes the next mesh.
TEST(Commands, PluginEstimatorReadsTheSolutionFile) {
  const std::filesystem::path dir = testing::fresh_directory("plugin_estimator");
  const testing::CommandResult r = testing::run_rebay(
      "run " + (kCases / "wedge").string() + " -o " + dir.string() +
      " --cycles 1 --set 'adaptation.estimator=\"plugin\"' --set 'adaptation.estimator_params={file=\"" +
      std::string(REBAY_TEST_ESTIMATOR_PLUGIN) + "\", params={h=0.04}}'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const VtuMesh input = read_vtu(dir / "estimator_input.vtu");
  for (const char* array : {"mach", "density", "pressure", "entropy", "velocity", "total_enthalpy"})
    EXPECT_NE(input.fields.find_point_field(array), nullptr) << array;
  const VtuMesh next = read_vtu(dir / "cycle_001.vtu");
  const Field& h = field(next, "h");
  for (std::size_t i = 0; i < h.num_tuples(); ++i) ASSERT_NEAR(h.as_double(i), 0.04, 1e-12);
  // A case whose plug-in provider lacks the `solution` key is told so.
  const testing::CommandResult bad = testing::run_rebay(
      "run " + (kCases / "wedge").string() + " -o " + dir.string() +
      " --cycles 1 --set 'adaptation.estimator=\"plugin\"' --set 'adaptation.estimator_params={file=\"" +
      std::string(REBAY_TEST_ESTIMATOR_PLUGIN) + "\", params={hh=0.04}}'");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.output.find("hh: unknown key; did you mean 'h'?"), std::string::npos) << bad.output;
}

// Ctrl-C during a run: the process stops with 130 (or finishes first), every cycle listed in the PVD
// and history.csv is complete and readable, and no temporary file is left.
TEST(Commands, InterruptLeavesOnlyCompleteCycles) {
  const std::filesystem::path dir = testing::fresh_directory("interrupt_wedge");
  const std::string run = std::string(REBAY_BINARY) + " run " + (kCases / "wedge").string() + " -o " + dir.string() +
                          " --set adaptation.complexity=[3000,6000,9000,12000]";
  const std::string script = "sh -c '" + run + " > /dev/null 2>&1 & pid=$!; sleep 4; kill -INT $pid; wait $pid; echo exit=$?'";
  FILE* pipe = popen(script.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
  pclose(pipe);
  const std::size_t at = output.find("exit=");
  ASSERT_NE(at, std::string::npos) << output;
  const int code = std::stoi(output.substr(at + 5));
  EXPECT_TRUE(code == 130 || code == 0) << output;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
  if (!std::filesystem::exists(dir / "history.csv")) return;  // stopped during the first solve
  const Table h = read_csv(dir / "history.csv");
  vtkSmartPointer<vtkXMLDataElement> root;
  root.TakeReference(vtkXMLUtilities::ReadElementFromFile((dir / "wedge.pvd").string().c_str()));
  ASSERT_NE(root, nullptr);
  vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
  ASSERT_NE(collection, nullptr);
  EXPECT_EQ(collection->GetNumberOfNestedElements(), static_cast<int>(h.rows.size()));
  for (int k = 0; k < collection->GetNumberOfNestedElements(); ++k)
    EXPECT_EQ(read_vtu(dir / collection->GetNestedElement(k)->GetAttribute("file")).mesh2.num_points(),
              static_cast<Index>(h.at(static_cast<std::size_t>(k), "points")));
  if (code == 130) {
    EXPECT_NE(adapt_test::read_text(dir / "summary.json").find("\"interrupted\": true"), std::string::npos);
  }
}

}  // namespace
}  // namespace rebay
