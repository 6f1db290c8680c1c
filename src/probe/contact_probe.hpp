#pragma once
// The single-contact test rig (the paper's Fig. 7): drives the contact law through a
// prescribed loading path, without any engine, and records forces, moments and energies.

#include <iosfwd>
#include <string>
#include <vector>

#include "contact/law.hpp"
#include "contact/model.hpp"
#include "core/vec3.hpp"

namespace granlab::probe {

// The pair being probed: two spheres, or a sphere (i) on a wall (j).
struct ProbeSetup {
  contact::ModelParams model;
  contact::WallModel wall_model;  // used when wall = true
  double r_i = 1.0e-4;            // [m]
  double r_j = 1.0e-4;            // [m], ignored when wall = true
  bool wall = false;
  double dt = 1.0e-2;             // [s]
  contact::ContactParams params() const;
};

// One step in the fixed contact frame whose z axis is n (from j to i).
struct FrameIncrement {
  double du_n = 0.0;  // overlap increment [m]
  Vec3 du_s;          // displacement of i rel. j at the contact (x, y; z ignored) [m]
  Vec3 dtheta_r;      // rolling rotation increment of i rel. j (x, y; z ignored) [rad]
  double dtheta_t = 0.0;  // twisting rotation increment of i rel. j about n [rad]
};

// One step in the global frame: both bodies' state at the end of the step.
struct BodyState {
  Vec3 x;  // centre (for a wall: a point of the plane z' = const, normal +z) [m]
  Vec3 v;  // velocity [m/s]
  Vec3 w;  // angular velocity [rad/s] (a wall may not spin)
};
struct KinematicStep {
  BodyState i, j;
};

// What the probe records after each step.
struct ProbeRow {
  long step = 0;
  double u_n = 0.0;                   // overlap [m] (≤ 0: open)
  contact::ContactResult result;      // forces and moments on i (zero when open)
  contact::ElasticEnergy elastic;     // stored energy per direction [J]
  contact::Dissipation dissipated;    // cumulative dissipation since the start [J]
};

std::vector<ProbeRow> run_frame(const ProbeSetup& setup, const std::vector<FrameIncrement>& path);
std::vector<ProbeRow> run_kinematic(const ProbeSetup& setup,
                                    const std::vector<KinematicStep>& path);

// CSV output (columns as documented in docs/contact-probe.md).
void write_frame_csv(std::ostream& out, const std::vector<ProbeRow>& rows);
void write_kinematic_csv(std::ostream& out, const std::vector<ProbeRow>& rows);

// Path files (a header row, then one row per step); errors name the file and line.
std::vector<FrameIncrement> read_frame_path(const std::string& file);
std::vector<KinematicStep> read_kinematic_path(const std::string& file);

// CASE.toml: mode, dt, path, [model], [pair], [wall].
enum class ProbeMode { frame, kinematic };
struct ProbeCase {
  ProbeMode mode = ProbeMode::frame;
  ProbeSetup setup;
  std::string path_file;  // resolved relative to the case file's folder
};
ProbeCase read_probe_case(const std::string& case_file);

}  // namespace granlab::probe
