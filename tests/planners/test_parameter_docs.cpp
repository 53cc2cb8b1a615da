// The parameter tables of docs/design.md and README.md say what the rows say: every row, in
// order, with its type and default, and nothing that is not a row.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "fdit/planners/parameter_table.h"

namespace fdit::planners {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(std::string(FDIT_SOURCE_DIR) + "/" + path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The text from the heading `start` to the next heading of its level or above.
std::string section(const std::string& text, const std::string& start) {
  const auto from = text.find("\n" + start + "\n");
  if (from == std::string::npos) return "";
  const std::string level = start.substr(0, start.find(' '));
  auto end = text.size();
  for (std::string h = "\n#"; h.size() <= level.size() + 1; h += "#") {
    const auto next = text.find(h + " ", from + start.size() + 1);
    if (next != std::string::npos) end = std::min(end, next);
  }
  return text.substr(from, end - from);
}

// A default as the docs write it: its first word, without backticks ("`elliptical` (fdit)").
std::string firstWord(std::string cell) {
  cell.erase(std::remove(cell.begin(), cell.end(), '`'), cell.end());
  const auto end = cell.find_first_of(" ,:");
  return cell.substr(0, end);
}

// The rows of fdit, whose defaults the docs give (eit differs in `neighbours` only).
Settings fditSettings() {
  Settings s;
  s.neighbours.search = NeighbourSearch::kElliptical;
  return s;
}
struct FditRows {
  Settings settings = fditSettings();
  std::vector<ParameterRow> rows = parameterTable(settings);
};

TEST(ParameterDocs, DesignsTableHasEveryRowInOrderWithItsTypeAndDefault) {
  const std::string table = section(slurp("docs/design.md"), "### Parameters");
  ASSERT_FALSE(table.empty());
  const FditRows fdit;
  std::vector<std::string> names;
  std::istringstream lines(table);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("| `", 0) != 0) continue;
    // Cells split at "|" but not at "\|" (a pipe inside a cell).
    std::vector<std::string> cells;
    std::string cell;
    for (std::size_t i = 1; i < line.size(); ++i) {
      if (line[i] == '|' && line[i - 1] != '\\') {
        cells.push_back(cell.substr(cell.find_first_not_of(' '),
                                    cell.find_last_not_of(' ') - cell.find_first_not_of(' ') + 1));
        cell.clear();
      } else {
        cell += line[i];
      }
    }
    ASSERT_GE(cells.size(), 3u) << line;
    const std::string name = cells[0].substr(1, cells[0].size() - 2);
    names.push_back(name);
    const auto row = std::find_if(fdit.rows.begin(), fdit.rows.end(),
                                  [&](const ParameterRow& r) { return r.name == name; });
    ASSERT_NE(row, fdit.rows.end()) << "docs/design.md lists " << name << ", which is no row";
    EXPECT_EQ(cells[1], typeName(row->type)) << name;
    EXPECT_EQ(firstWord(cells[2]), row->default_text) << name;
  }
  std::vector<std::string> rows;
  for (const ParameterRow& r : fdit.rows) rows.push_back(r.name);
  EXPECT_EQ(names, rows) << "docs/design.md's table and the rows differ in names or order";
}

TEST(ParameterDocs, ReadmeNamesEveryRowAndTheDefaultsItGives) {
  const std::string text = section(slurp("README.md"), "### FDIT* parameters (`--set name=value`)");
  ASSERT_FALSE(text.empty());
  const FditRows fdit;
  std::set<std::string> rows, named;
  for (const ParameterRow& r : fdit.rows) rows.insert(r.name);
  const std::regex word("`([a-z_0-9]+)`");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), word); it != std::sregex_iterator();
       ++it) {
    const std::string name = (*it)[1];
    EXPECT_TRUE(rows.count(name)) << "README names `" << name << "`, which is no row";
    named.insert(name);
  }
  EXPECT_EQ(named, rows) << "README leaves out a row";
  // "`keep` last|best [last]": the bracket holds the default.
  const std::regex with_default("`([a-z_0-9]+)`(?: [^\\[`,;]+)? \\[([^\\]]+)\\]");
  int defaults = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), with_default);
       it != std::sregex_iterator(); ++it, ++defaults) {
    const std::string name = (*it)[1];
    for (const ParameterRow& r : fdit.rows) {
      if (r.name == name) {
        EXPECT_EQ(firstWord((*it)[2]), r.default_text) << name;
      }
    }
  }
  EXPECT_GT(defaults, 20);
}

}  // namespace
}  // namespace fdit::planners
