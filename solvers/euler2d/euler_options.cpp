#include "euler2d/euler_options.hpp"

#include <array>
#include <cmath>
#include <utility>

#include "core/error.hpp"

namespace rebay::euler2d {

namespace {

template <class Enum, std::size_t N>
Enum from_name(std::string_view name, const std::array<std::pair<const char*, Enum>, N>& table,
               const char* what) {
  for (const auto& [word, value] : table)
    if (name == word) return value;
  std::string allowed;
  for (const auto& [word, value] : table) allowed += std::string(allowed.empty() ? "" : ", ") + word;
  REBAY_FAIL("unknown " << what << " '" << name << "'; allowed: " << allowed);
}

}  // namespace

FluxScheme flux_scheme_from_name(std::string_view name) {
  static constexpr std::array<std::pair<const char*, FluxScheme>, 3> table{
      {{"roe", FluxScheme::roe}, {"hllc", FluxScheme::hllc}, {"rusanov", FluxScheme::rusanov}}};
  return from_name(name, table, "flux scheme");
}

Limiter limiter_from_name(std::string_view name) {
  static constexpr std::array<std::pair<const char*, Limiter>, 3> table{
      {{"none", Limiter::none},
       {"venkatakrishnan", Limiter::venkatakrishnan},
       {"venkatakrishnan_wang", Limiter::venkatakrishnan_wang}}};
  return from_name(name, table, "limiter");
}

TimeScheme time_scheme_from_name(std::string_view name) {
  static constexpr std::array<std::pair<const char*, TimeScheme>, 5> table{
      {{"implicit", TimeScheme::implicit_euler},
       {"implicit_euler", TimeScheme::implicit_euler},
       {"explicit", TimeScheme::explicit_rk},
       {"explicit_rk", TimeScheme::explicit_rk},
       {"ssp_rk3", TimeScheme::ssp_rk3}}};
  return from_name(name, table, "time scheme");
}

BcKind bc_kind_from_name(std::string_view name) {
  static constexpr std::array<std::pair<const char*, BcKind>, 9> table{
      {{"slip_wall", BcKind::slip_wall},
       {"wall", BcKind::slip_wall},
       {"euler_wall", BcKind::slip_wall},
       {"symmetry", BcKind::symmetry},
       {"far_field", BcKind::far_field},
       {"farfield", BcKind::far_field},
       {"supersonic_inflow", BcKind::supersonic_inflow},
       {"supersonic_outflow", BcKind::supersonic_outflow},
       {"extrapolation", BcKind::supersonic_outflow}}};
  return from_name(name, table, "boundary condition");
}

const char* to_string(FluxScheme f) {
  switch (f) {
    case FluxScheme::roe: return "roe";
    case FluxScheme::hllc: return "hllc";
    case FluxScheme::rusanov: return "rusanov";
  }
  return "?";
}

const char* to_string(TimeScheme t) {
  switch (t) {
    case TimeScheme::implicit_euler: return "implicit_euler";
    case TimeScheme::explicit_rk: return "explicit_rk";
    case TimeScheme::ssp_rk3: return "ssp_rk3";
  }
  return "?";
}

const char* to_string(Limiter l) {
  switch (l) {
    case Limiter::none: return "none";
    case Limiter::venkatakrishnan: return "venkatakrishnan";
    case Limiter::venkatakrishnan_wang: return "venkatakrishnan_wang";
  }
  return "?";
}

const char* to_string(BcKind b) {
  switch (b) {
    case BcKind::slip_wall: return "slip_wall";
    case BcKind::symmetry: return "symmetry";
    case BcKind::far_field: return "far_field";
    case BcKind::supersonic_inflow: return "supersonic_inflow";
    case BcKind::supersonic_outflow: return "supersonic_outflow";
  }
  return "?";
}

void validate(const EulerOptions& o) {
  auto finite = [](double v) { return std::isfinite(v); };
  REBAY_CHECK(finite(o.gamma) && o.gamma > 1.0,
              "euler option gamma = " << o.gamma << " is invalid; it must be > 1 (air: 1.4)");
  REBAY_CHECK(finite(o.mach) && o.mach > 0.0,
              "euler option mach = " << o.mach << " is invalid; it must be > 0");
  REBAY_CHECK(finite(o.alpha_deg) && std::fabs(o.alpha_deg) <= 90.0,
              "euler option alpha_deg = " << o.alpha_deg << " is invalid; allowed [-90, 90]");
  REBAY_CHECK(o.order == 1 || o.order == 2,
              "euler option order = " << o.order << " is invalid; allowed 1 or 2");
  REBAY_CHECK(finite(o.entropy_fix) && o.entropy_fix >= 0.0 && o.entropy_fix < 1.0,
              "euler option entropy_fix = " << o.entropy_fix << " is invalid; allowed [0, 1)");
  REBAY_CHECK(finite(o.limiter_k) && o.limiter_k > 0.0,
              "euler option limiter_k = " << o.limiter_k << " is invalid; it must be > 0");
  REBAY_CHECK(finite(o.cfl_start) && o.cfl_start > 0.0,
              "euler option cfl_start = " << o.cfl_start << " is invalid; it must be > 0");
  REBAY_CHECK(finite(o.cfl_max) && o.cfl_max >= o.cfl_start,
              "euler option cfl_max = " << o.cfl_max << " is invalid; it must be >= cfl_start ("
                                        << o.cfl_start << ")");
  REBAY_CHECK(finite(o.cfl_ramp) && o.cfl_ramp >= 1.0,
              "euler option cfl_ramp = " << o.cfl_ramp << " is invalid; it must be >= 1");
  REBAY_CHECK(finite(o.cfl_min) && o.cfl_min > 0.0,
              "euler option cfl_min = " << o.cfl_min << " is invalid; it must be > 0");
  REBAY_CHECK(o.rk_stages >= 1 && o.rk_stages <= 5,
              "euler option rk_stages = " << o.rk_stages << " is invalid; allowed 1..5");
  REBAY_CHECK(o.max_iterations >= 0,
              "euler option max_iterations = " << o.max_iterations << " is invalid; it must be >= 0");
  REBAY_CHECK(finite(o.tolerance_orders) && o.tolerance_orders > 0.0,
              "euler option tolerance_orders = " << o.tolerance_orders << " must be > 0");
  REBAY_CHECK(finite(o.absolute_tolerance) && o.absolute_tolerance >= 0.0,
              "euler option absolute_tolerance = " << o.absolute_tolerance << " must be >= 0");
  REBAY_CHECK(finite(o.end_time) && o.end_time >= 0.0,
              "euler option end_time = " << o.end_time << " must be >= 0");
  REBAY_CHECK(o.time != TimeScheme::ssp_rk3 || o.end_time > 0.0,
              "euler option end_time = " << o.end_time << ": the unsteady scheme ssp_rk3 needs end_time > 0");
  REBAY_CHECK(finite(o.max_relative_update) && o.max_relative_update > 0.0,
              "euler option max_relative_update = " << o.max_relative_update << " must be > 0");
  REBAY_CHECK(std::isfinite(o.newton_cfl_max) && o.newton_cfl_max >= 0.0,
              "euler option newton_cfl_max = " << o.newton_cfl_max << " must be >= 0 (0: cfl_max)");
  REBAY_CHECK(o.newton_max_iterations >= 1,
              "euler option newton_max_iterations = " << o.newton_max_iterations << " must be >= 1");
  REBAY_CHECK(std::isfinite(o.newton_tolerance) && o.newton_tolerance > 0.0 && o.newton_tolerance < 1.0,
              "euler option newton_tolerance = " << o.newton_tolerance << " allowed (0, 1)");
  REBAY_CHECK(o.gmres_restart >= 1, "euler option gmres_restart = " << o.gmres_restart << " must be >= 1");
  REBAY_CHECK(o.linear_max_iterations >= 1,
              "euler option linear_max_iterations = " << o.linear_max_iterations << " must be >= 1");
  REBAY_CHECK(finite(o.linear_tolerance) && o.linear_tolerance > 0.0 && o.linear_tolerance < 1.0,
              "euler option linear_tolerance = " << o.linear_tolerance << " allowed (0, 1)");
  REBAY_CHECK(finite(o.ilut_drop_tolerance) && o.ilut_drop_tolerance >= 0.0,
              "euler option ilut_drop_tolerance = " << o.ilut_drop_tolerance << " must be >= 0");
  REBAY_CHECK(o.ilut_fill_factor >= 1,
              "euler option ilut_fill_factor = " << o.ilut_fill_factor << " must be >= 1");
  REBAY_CHECK(finite(o.divergence_orders) && o.divergence_orders > 0.0,
              "euler option divergence_orders = " << o.divergence_orders << " must be > 0");
  REBAY_CHECK(finite(o.ref_length) && o.ref_length > 0.0,
              "euler option ref_length = " << o.ref_length << " must be > 0");
  REBAY_CHECK(finite(o.freeze_limiter_orders) && o.freeze_limiter_orders >= 0.0,
              "euler option freeze_limiter_orders = " << o.freeze_limiter_orders << " must be >= 0");
  REBAY_CHECK(o.freeze_limiter_stall >= 0,
              "euler option freeze_limiter_stall = " << o.freeze_limiter_stall << " must be >= 0");
  REBAY_CHECK(!o.far_field_vortex || o.mach < 1.0,
              "euler option far_field_vortex needs a subsonic free stream (mach = " << o.mach << ")");
  REBAY_CHECK(o.threads >= 0, "euler option threads = " << o.threads << " must be >= 0");
}

}  // namespace rebay::euler2d
