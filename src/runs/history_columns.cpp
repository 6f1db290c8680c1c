#include "runs/history_columns.hpp"

namespace granlab::runs {

namespace {

using io::Cell;
using io::ColumnKind;
using R = const HistoryRow&;

constexpr ColumnKind real = ColumnKind::real;
constexpr ColumnKind integer = ColumnKind::integer;
constexpr ColumnKind text = ColumnKind::text;

// Units as docs/outputs.md writes them; "–" is dimensionless.
const HistoryColumn kColumns[] = {
    {"step", "–", integer, [](R r) -> Cell { return r.state.step; }},
    {"time", "s", real, [](R r) -> Cell { return r.state.time_s; }},
    {"stage", "–", text, [](R r) -> Cell { return r.stage; }},
    {"eps_1", "–", real, [](R r) -> Cell { return r.state.strain.eps_1; }},
    {"eps_2", "–", real, [](R r) -> Cell { return r.state.strain.eps_2; }},
    {"eps_3", "–", real, [](R r) -> Cell { return r.state.strain.eps_3; }},
    {"eps_v", "–", real, [](R r) -> Cell { return r.state.strain.eps_v; }},
    {"sigma_1", "Pa", real, [](R r) -> Cell { return r.state.stress.sigma_1; }},
    {"sigma_2", "Pa", real, [](R r) -> Cell { return r.state.stress.sigma_2; }},
    {"sigma_3", "Pa", real, [](R r) -> Cell { return r.state.stress.sigma_3; }},
    {"q", "Pa", real, [](R r) -> Cell { return r.state.stress.q; }},
    {"p", "Pa", real, [](R r) -> Cell { return r.state.stress.p; }},
    {"stress_ratio", "–", real, [](R r) -> Cell { return r.state.stress.sin_phi_m; }},
    {"phi_m_deg", "°", real, [](R r) -> Cell { return r.state.stress.phi_m_deg; }},
    {"e", "–", real, [](R r) -> Cell { return r.state.void_ratio; }},
    {"CN", "–", real, [](R r) -> Cell { return r.state.coordination.mechanical; }},
    {"n_contacts", "–", integer,
     [](R r) -> Cell { return static_cast<long>(r.state.coordination.contacts); }},
    {"frac_sliding", "–", real, [](R r) -> Cell { return r.state.limits.sliding; }},
    {"frac_rolling", "–", real, [](R r) -> Cell { return r.state.limits.rolling; }},
    {"frac_twisting", "–", real, [](R r) -> Cell { return r.state.limits.twisting; }},
    {"E_n", "J/m³", real, [](R r) -> Cell { return r.state.E_n; }},
    {"E_s", "J/m³", real, [](R r) -> Cell { return r.state.E_s; }},
    {"E_r", "J/m³", real, [](R r) -> Cell { return r.state.E_r; }},
    {"E_t", "J/m³", real, [](R r) -> Cell { return r.state.E_t; }},
    {"E_k", "J/m³", real, [](R r) -> Cell { return r.state.E_k; }},
    {"D_s", "J/m³", real, [](R r) -> Cell { return r.state.D_s; }},
    {"D_r", "J/m³", real, [](R r) -> Cell { return r.state.D_r; }},
    {"D_t", "J/m³", real, [](R r) -> Cell { return r.state.D_t; }},
    {"D_damp", "J/m³", real, [](R r) -> Cell { return r.state.D_damp; }},
    {"D_visc", "J/m³", real, [](R r) -> Cell { return r.state.D_visc; }},
    {"W", "J/m³", real, [](R r) -> Cell { return r.state.W; }},
    {"balance_error", "–", real, [](R r) -> Cell { return r.state.balance_error; }},
    {"unbalanced_ratio", "–", real, [](R r) -> Cell { return r.state.unbalanced_ratio; }},
    {"inertial_number", "–", real, [](R r) -> Cell { return r.state.inertial_number; }},
    {"servo_error", "–", real, [](R r) -> Cell { return r.state.servo_error; }},
};

}  // namespace

std::span<const HistoryColumn> history_columns() { return kColumns; }

std::vector<io::Column> history_header() { return io::columns_of(history_columns()); }

std::vector<io::Cell> history_cells(const std::string& stage, const lab::SampleState& state) {
  return io::cells_of(history_columns(), HistoryRow{stage, state});
}

}  // namespace granlab::runs
