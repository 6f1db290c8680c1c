// End to end: three fake run folders (synthetic history, summary, fabric, psd, particle
// snapshots) → `granlab figure report` through the binary; the CSVs (and, where matplotlib is
// installed, the PNGs) must exist.
#include <gtest/gtest.h>
#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;

namespace {

const char* kHistoryHeader =
    "step,time,stage,eps_1,eps_2,eps_3,eps_v,sigma_1,sigma_2,sigma_3,q,p,stress_ratio,phi_m_deg,e,"
    "CN,n_contacts,frac_sliding,frac_rolling,frac_twisting,E_n,E_s,E_r,E_t,E_k,D_s,D_r,D_t,D_damp,"
    "D_visc,W,balance_error,unbalanced_ratio,inertial_number,servo_error";

// `e_before_shear` < 0: summary.json without the key (the report then reads e of the first
// shear row, 0.65 here).
void fake_run(const fs::path& dir, const std::string& test, double beta, double s3,
              double e_before_shear = -1.0) {
  fs::create_directories(dir / "snapshots");
  const std::string e0 =
      e_before_shear < 0 ? "" : fmt::format(R"("e_before_shear": {}, )", e_before_shear);
  std::ofstream(dir / "summary.json") << fmt::format(
      R"({{"title": "fake", "test": "{}", "sample": "dense", "e_ini_target": 0.65, {}"beta": {},
  "zeta_c": 2.1, "mu": 0.5, "rolling": true, "twisting": true, "equal_stiffness": false,
  "sigma3": {}, "peak_phi_deg": null, "stages": {{"shear": {{"steps": 10}}}}, "uniformity": {{"void_ratios": [0.6, 0.61]}}}})",
      test, e0, beta, s3);
  std::ofstream h(dir / "history.csv");
  h << kHistoryHeader << "\n";
  h << "1,1,isotropic,0,0,0,0,1,1,1,0,1,0,0,0.65,4,100,0,0,0,1,0,0,0,0,0,0,0,0,0,0,0,0,nan,0\n";
  for (int k = 0; k <= 40; ++k) {
    const double eps = 0.0025 * k;  // to 10 %
    const double ratio = (0.3 + beta) * (1 - std::exp(-eps / 0.01)) * (1 + 0.3 * std::exp(-eps / 0.03));
    const double s1 = s3 * (1 + ratio) / (1 - ratio), q = s1 - s3, p = (s1 + 2 * s3) / 3;
    const double phi = std::asin(ratio) * 180 / M_PI, e = 0.65 + 0.5 * beta * eps;
    const double W = 1000 * eps;
    h << fmt::format("{},{},shear,{},0,0,0,{},{},{},{},{},{},{},{},{},100,0.1,0.1,0.1,{},1,1,1,0,{},{},{},{},0,{},0,0,1e-4,0.01\n",
                     10 + k, 10 + k, eps, s1, s3, s3, q, p, ratio, phi, e, 4.5 - beta, 5 + eps,
                     0.6 * W, 0.2 * W, 0.1 * W, 0.05 * W, W);
  }
  std::ofstream f(dir / "fabric.csv");
  f << "step,eps_1,plane,set,contacts";
  for (int b = 0; b < 72; ++b) f << fmt::format(",bin{:02}", b);
  f << "\n";
  for (int k = 0; k <= 40; k += 10)
    for (const char* plane : {"xz", "xy"})
      for (const char* set : {"all", "sliding", "rolling", "twisting"}) {
        f << fmt::format("{},{},{},{},100", 10 + k, 0.0025 * k, plane, set);
        for (int b = 0; b < 72; ++b) f << "," << (b == 18 || b == 54 ? 0.5 : 0.0);
        f << "\n";
      }
  std::ofstream(dir / "psd.csv") << "# D10 = 1\ndiameter_m,percent_finer,percent_finer_prescribed\n"
                                    "0.00016,0,0\n0.0002,40,41\n0.00026,100,100\n";
  std::ofstream pvd(dir / "snapshots.pvd");
  pvd << "<VTKFile><Collection>\n";
  for (int s = 0; s < 2; ++s) {
    pvd << fmt::format("<DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"snapshots/particles_{:03}.vtu\"/>\n",
                       0.1 * s, s);
    std::ofstream c(dir / "snapshots" / fmt::format("particles_{:03}.csv", s));
    c << "id,x,y,z,radius,layer,ux,uy,uz,contacts,sliding_contacts\n";
    int id = 0;
    for (int k = 0; k < 24; ++k)
      for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 12; ++i) {
          const double x = (i + 0.5 + 0.03 * ((id * 7) % 5)) * 1e-4, y = (j + 0.5 + 0.3 * (i % 2)) * 1e-4,
                       z = (k + 0.5 + 0.03 * ((id * 3) % 4)) * 1e-4;
          const double slip = (s == 1 && test == "psc" && z - 12e-4 > (x - 6e-4)) ? 5e-5 : 0.0;
          c << fmt::format("{},{},{},{},4.5e-5,{},{},0,{},4,0\n", id++, x, y, z, 1 + k / 5,
                           slip * 0.7, slip * 0.7);
        }
  }
  pvd << "</Collection></VTKFile>\n";
}

bool has_matplotlib() {
  return std::system("/usr/bin/python3 -c 'import matplotlib, numpy' >/dev/null 2>&1") == 0;
}

}  // namespace

TEST(FigureCli, ReportOnFakeRuns) {
  const fs::path root = fs::temp_directory_path() / fmt::format("granlab_fig_e2e_{}", ::getpid());
  fs::remove_all(root);
  fake_run(root / "runs" / "a", "ctc", 0.1, 100e3);
  fake_run(root / "runs" / "b", "ctc", 0.3, 100e3, 0.672);  // sheared 0.022 off its target
  fake_run(root / "runs" / "nested" / "c", "ctc", 0.3, 200e3);
  fake_run(root / "runs" / "d", "psc", 0.3, 100e3);
  const fs::path out = root / "out";
  const std::string cmd = fmt::format("'{}' figure report --runs '{}' --out '{}' > '{}' 2>&1",
                                      GRANLAB_BINARY, (root / "runs").string(), out.string(),
                                      (root / "log.txt").string());
  const int rc = std::system(cmd.c_str());
  std::ifstream log(root / "log.txt");
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  const bool plots = has_matplotlib();
  if (plots) {
    EXPECT_EQ(rc, 0) << text;
  }
  for (const char* f : {"fig09_psd.csv", "fig10_section.csv", "fig11_curves.csv", "fig12_curves.csv",
                        "fig12_band.csv", "fig13_section.csv", "fig14_strength.csv",
                        "fig15_fabric.csv", "fig16_loci.csv", "fig16_cs.csv", "fig16_csl.csv",
                        "fig20_energy.csv", "report.md"})
    EXPECT_TRUE(fs::exists(out / f)) << f << "\n" << text;
  // Figs. 17 and 19 have no runs here: skipped with a message, not an error
  EXPECT_NE(text.find("Fig. 17: skipped"), std::string::npos) << text;
  // report.md: target and reached void ratio before shearing side by side, b marked
  std::ifstream rep(out / "report.md");
  const std::string report((std::istreambuf_iterator<char>(rep)), std::istreambuf_iterator<char>());
  EXPECT_NE(report.find("| e target | e before shear |"), std::string::npos) << report;
  EXPECT_NE(report.find("| 0.65 | 0.6720 ⚠ (+0.0220) |"), std::string::npos) << report;
  EXPECT_NE(report.find("| a | ctc | dense | 0.1 | 2.1 | rolling+twisting | 100 | 0.65 | 0.6500 |"),
            std::string::npos)
      << report;
  // the figure CSVs carry both, for the labels
  std::ifstream curves(out / "fig11_curves.csv");
  std::string header;
  std::getline(curves, header);
  EXPECT_EQ(header.rfind("run,test,sample,e_ini,e_before_shear,beta,zeta_c,variant,sigma3_Pa,", 0),
            0u)
      << header;
  std::ifstream csl(out / "fig16_csl.csv");
  const std::string csl_text((std::istreambuf_iterator<char>(csl)), std::istreambuf_iterator<char>());
  EXPECT_NE(csl_text.find("ctc,0.3,2,2,1,"), std::string::npos) << csl_text;  // fitted
  std::ifstream band(out / "fig12_band.csv");
  std::string line, last;
  while (std::getline(band, line)) last = line;
  EXPECT_NE(last.find("psc"), std::string::npos) << last;
  // a single figure whose runs are missing is an error
  EXPECT_NE(std::system(fmt::format("'{}' figure 19 --runs '{}' --out '{}' >/dev/null 2>&1",
                                    GRANLAB_BINARY, (root / "runs").string(), out.string()).c_str()),
            0);
  if (!plots) GTEST_SKIP() << "no matplotlib under /usr/bin/python3: PNGs not checked";
  for (const char* f : {"fig04_rolling.png", "fig06_twisting.png", "fig07_contact_responses.png",
                        "fig09_psd.png", "fig10_section.png", "fig11_ctc_beta.png",
                        "fig12_psc_ctc.png", "fig13_section.png", "fig14_friction_angles.png",
                        "fig15_fabric.png", "fig16_csl.png", "fig20_energy.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f << "\n" << text;
  if (!std::getenv("GRANLAB_KEEP")) fs::remove_all(root);
}
