// The scratch files and folders of the fuzz entry points: one per process and tag, removed
// when the process ends normally.

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include "targets.hpp"

namespace granlab::fuzz {

namespace fs = std::filesystem;

namespace {

// Paths made by this process, removed at exit.
class Scratch {
 public:
  ~Scratch() {
    std::error_code ec;
    for (const auto& [tag, path] : paths_) fs::remove_all(path, ec);
  }
  const fs::path& path(const std::string& tag) {
    auto it = paths_.find(tag);
    if (it == paths_.end()) {
      const fs::path p = fs::temp_directory_path() /
                         ("granlab-fuzz-" + std::to_string(::getpid()) + "-" + tag);
      it = paths_.emplace(tag, p).first;
    }
    return it->second;
  }

 private:
  std::map<std::string, fs::path> paths_;
};

Scratch& scratch() {
  static Scratch s;
  return s;
}

}  // namespace

std::string scratch_file(const std::string& tag, const std::uint8_t* data, std::size_t size) {
  const fs::path& p = scratch().path(tag);
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write the scratch file %s\n", p.c_str());
    std::abort();  // not a finding of the reader, but nothing is tested without the file
  }
  return p.string();
}

std::string scratch_folder(const std::string& tag) {
  const fs::path& p = scratch().path(tag);
  std::error_code ec;
  fs::create_directories(p, ec);
  return p.string();
}

}  // namespace granlab::fuzz
