#pragma once
// A minimal JSON reader for a run's summary.json (docs/outputs.md): one object whose values are
// numbers, strings, booleans, null, arrays of those, or nested objects. The result is flat:
// nested keys are joined with '.', e.g. "stages.shear.steps". Arrays are kept only when all
// their elements are numbers (as a vector of doubles). No units here: the keys carry them.

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace granlab::analysis {

struct FlatJson {
  std::map<std::string, double> numbers;
  std::map<std::string, std::string> strings;
  std::map<std::string, bool> bools;
  std::map<std::string, std::vector<double>> arrays;

  std::optional<double> number(const std::string& key) const;
  std::optional<std::string> string(const std::string& key) const;
  std::optional<bool> boolean(const std::string& key) const;
};

// Parse JSON text whose top level is an object. Throws granlab::Error with the byte offset on
// malformed input. `source` names the text in error messages.
FlatJson parse_flat_json(const std::string& text, const std::string& source = "json");

// Read and parse a file (throws granlab::Error naming the path).
FlatJson read_flat_json(const std::string& path);

}  // namespace granlab::analysis
