#pragma once
// Test support: the small virtual-lab test of the end-to-end tests — 300 spheres in three
// custom layers in a 1 mm x 1 mm box (thin layers jam early, hence the loose targets), a short
// fast shear. About 10 s of preparation on one core.

#include <string>

namespace granlab::testing {

inline std::string tiny_lab_config(const std::string& test, const std::string& final_strain,
                                   const std::string& output_table,
                                   const std::string& strain_rate = "5e-4") {
  return R"(seed = 3
[assembly]
n_particles = 300
box_x = 1.0e-3
box_y = 1.0e-3
[preparation]
sample = "custom"
void_ratios = [1.0, 0.95, 0.9]
compaction_strain_rate = 1e-2
equilibrium_max_steps = 20000
[isotropic]
max_steps = 100000
[shear]
test = ")" + test + R"("
strain_rate = )" + strain_rate + R"(
final_strain = )" + final_strain + "\n[output]\n" + output_table;
}

}  // namespace granlab::testing
