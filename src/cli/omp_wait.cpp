#include "cli/omp_wait.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <unistd.h>

namespace granlab::cli {

void prefer_short_spin(int threads) {
  if (threads < 2 || std::getenv("OMP_WAIT_POLICY") != nullptr ||
      std::getenv("GOMP_SPINCOUNT") != nullptr)
    return;
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  const std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::string> args;
  for (std::size_t a = 0; a < all.size();) {
    const std::size_t z = all.find('\0', a);
    args.push_back(all.substr(a, z == std::string::npos ? std::string::npos : z - a));
    if (z == std::string::npos) break;
    a = z + 1;
  }
  if (args.empty()) return;
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  if (setenv("GOMP_SPINCOUNT", kSpinCount, 1) != 0) return;
  std::fflush(nullptr);
  execv("/proc/self/exe", argv.data());  // returns only on failure: then run as we are
}

}  // namespace granlab::cli
