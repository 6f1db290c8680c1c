// Fuzz target `campaign`: a CAMPAIGN.toml, resolved run by run.

#include <fstream>
#include <string>

#include "core/error.hpp"
#include "lab/lab_config.hpp"
#include "runs/campaign.hpp"
#include "targets.hpp"

namespace granlab::fuzz {

namespace {

// The campaign's folder: a base config `ctc_dense.toml` (the embedded default test, as
// examples/paper_study.toml names its base) and a `prepared.state` for `from_state`.
std::string campaign_folder() {
  const std::string dir = scratch_folder("campaign");
  std::ofstream(dir + "/ctc_dense.toml") << lab::embedded_default_test();
  std::ofstream(dir + "/prepared.state") << "";
  return dir;
}

}  // namespace

int fuzz_campaign(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  static const std::string base_dir = campaign_folder();
  try {
    const runs::CampaignSpec spec = runs::read_campaign_text(text, "fuzz_campaign.toml", base_dir);
    (void)runs::campaign_resolved_toml(spec);
  } catch (const Error&) {
  }
  return 0;
}

}  // namespace granlab::fuzz
