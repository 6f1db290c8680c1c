#include "targets.hpp"

namespace granlab::fuzz {

const std::vector<Target>& targets() {
  static const std::vector<Target> list = {
      {"config", fuzz_config},
      {"campaign", fuzz_campaign},
      {"packing", fuzz_packing},
      {"probe_path", fuzz_probe_path},
      {"checkpoint", fuzz_checkpoint},
      {"checkpoint_payload", fuzz_checkpoint_payload},
  };
  return list;
}

}  // namespace granlab::fuzz
