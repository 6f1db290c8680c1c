// The declared architecture is the real one: every module's includes match the dependencies
// that CMakeLists.txt declares for it (granlab_module(NAME DEPS ...), written at configure time
// to module_graph.txt), in both directions:
//   - an include of another module, or of an external library, that is not declared fails;
//   - a declared dependency that no file of the module includes fails.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "support/run_granlab.hpp"

namespace {

namespace fs = std::filesystem;
using Graph = std::map<std::string, std::set<std::string>>;

// External libraries: how a source shows it uses one, and the CMake target that provides it.
struct External {
  std::regex use;
  std::string target;
};

const std::vector<External>& externals() {
  static const std::vector<External> list = {
      {std::regex(R"(#\s*include\s*<omp\.h>|#\s*pragma\s+omp\b)"), "OpenMP::OpenMP_CXX"},
      {std::regex(R"(#\s*include\s*<fmt/)"), "fmt::fmt"},
      {std::regex(R"(#\s*include\s*<toml\+\+/)"), "PkgConfig::TOMLPP"},
      {std::regex(R"(#\s*include\s*<CLI/)"), "CLI11::CLI11"},
      {std::regex(R"(#\s*include\s*<nlohmann/)"), "nlohmann_json::nlohmann_json"},
  };
  return list;
}

// module_graph.txt: one line per module, "name: dep dep ...", deps as CMake targets.
Graph declared_graph() {
  Graph g;
  std::ifstream in(GRANLAB_MODULE_GRAPH);
  EXPECT_TRUE(in) << "cannot read " << GRANLAB_MODULE_GRAPH;
  std::string line;
  while (std::getline(in, line)) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    auto& deps = g[line.substr(0, colon)];
    std::istringstream rest(line.substr(colon + 1));
    std::string d;
    while (rest >> d) deps.insert(d.rfind("granlab_", 0) == 0 ? d.substr(8) : d);
  }
  return g;
}

// What the files of src/<module>/ use: other modules (by #include "other/...") and externals.
Graph used_graph(const Graph& modules) {
  Graph g;
  const std::regex quoted(R"(#\s*include\s*"([a-z_]+)/)");
  for (const auto& [name, _] : modules) {
    auto& uses = g[name];
    for (const auto& entry : fs::directory_iterator(fs::path(GRANLAB_SOURCE_DIR) / "src" / name)) {
      const std::string text = granlab::testing::read_file(entry.path());
      for (std::sregex_iterator it(text.begin(), text.end(), quoted), end; it != end; ++it) {
        const std::string other = (*it)[1];
        if (other != name) uses.insert(other);
      }
      for (const auto& ext : externals())
        if (std::regex_search(text, ext.use)) uses.insert(ext.target);
    }
  }
  return g;
}

TEST(ModuleGraph, EverySourceFolderIsADeclaredModule) {
  const Graph declared = declared_graph();
  ASSERT_FALSE(declared.empty());
  for (const auto& entry : fs::directory_iterator(fs::path(GRANLAB_SOURCE_DIR) / "src")) {
    if (!entry.is_directory()) continue;
    EXPECT_TRUE(declared.count(entry.path().filename().string()))
        << "src/" << entry.path().filename().string()
        << "/ is not a module of CMakeLists.txt (granlab_module)";
  }
}

TEST(ModuleGraph, IncludesAreExactlyTheDeclaredDependencies) {
  const Graph declared = declared_graph();
  const Graph used = used_graph(declared);
  for (const auto& [name, deps] : declared) {
    const auto& uses = used.at(name);
    for (const auto& u : uses)
      EXPECT_TRUE(deps.count(u)) << "module " << name << " includes " << u
                                 << " but CMakeLists.txt does not declare it";
    for (const auto& d : deps)
      EXPECT_TRUE(uses.count(d)) << "module " << name << " declares " << d
                                 << " but none of its files includes it";
  }
}

TEST(ModuleGraph, DeclaredGraphHasNoCycle) {
  const Graph declared = declared_graph();
  std::map<std::string, int> mark;  // 0 new, 1 on the path, 2 done
  std::function<bool(const std::string&)> acyclic = [&](const std::string& m) {
    if (mark[m] == 1) return false;
    if (mark[m] == 2) return true;
    mark[m] = 1;
    if (const auto it = declared.find(m); it != declared.end())
      for (const auto& d : it->second)
        if (declared.count(d) && !acyclic(d)) return false;
    mark[m] = 2;
    return true;
  };
  for (const auto& [name, _] : declared) EXPECT_TRUE(acyclic(name)) << "cycle through " << name;
}

TEST(ModuleGraph, ContactDependsOnCoreMathOnly) {
  const Graph declared = declared_graph();
  ASSERT_TRUE(declared.count("contact"));
  EXPECT_EQ(declared.at("contact"), std::set<std::string>{"core"});
}

}  // namespace
