#pragma once
// Test support: the tables of a Markdown doc, to check that the docs list what the code writes.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace granlab::testing {

// The rows of the Markdown tables under the heading `heading` (a whole line, e.g.
// "## history.csv"), up to the next heading of the same or a higher level: one vector per
// table, each row its cells (trimmed, header and separator rows left out).
inline std::vector<std::vector<std::vector<std::string>>> doc_tables(
    const std::filesystem::path& doc, const std::string& heading) {
  std::ifstream in(doc);
  std::vector<std::vector<std::vector<std::string>>> tables;
  const std::size_t level = heading.find_first_not_of('#');
  bool inside = false, in_table = false;
  for (std::string line; std::getline(in, line);) {
    if (line == heading) {
      inside = true;
      continue;
    }
    if (!inside) continue;
    const std::size_t hashes = line.find_first_not_of('#');
    if (hashes > 0 && hashes != std::string::npos && hashes <= level && line[hashes] == ' ') break;
    if (line.rfind('|', 0) != 0) {
      in_table = false;
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream ls(line.substr(1));
    for (std::string c; std::getline(ls, c, '|');) {
      const auto b = c.find_first_not_of(' '), e = c.find_last_not_of(' ');
      cells.push_back(b == std::string::npos ? "" : c.substr(b, e - b + 1));
    }
    if (!in_table) {  // the header row; the separator row follows
      tables.emplace_back();
      in_table = true;
      std::getline(in, line);
      continue;
    }
    tables.back().push_back(cells);
  }
  return tables;
}

// `name` without its backticks.
inline std::string unquoted(const std::string& name) {
  return name.size() >= 2 && name.front() == '`' && name.back() == '`'
             ? name.substr(1, name.size() - 2)
             : name;
}

}  // namespace granlab::testing
