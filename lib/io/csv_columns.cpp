#include "io/csv_columns.hpp"

#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "core/text_tokens.hpp"

namespace foldkit {

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) {
    const auto b = cell.find_first_not_of(" \t\r"), e = cell.find_last_not_of(" \t\r");
    out.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
  }
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

namespace {
std::string name_list(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i)
    s += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  return s;
}
}  // namespace

CsvColumns read_csv_columns(const std::string& text, const std::string& source,
                            const std::vector<std::string>& names) {
  std::istringstream in(text);
  std::string line;
  int lineno = 0;
  std::vector<int> col;  // header position of each name; empty until the header
  std::size_t ncols = 0;
  CsvColumns out;
  out.values.resize(names.size());
  while (std::getline(in, line)) {
    ++lineno;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    const std::string where = source + ":" + std::to_string(lineno);
    const std::vector<std::string> cells = split_csv_line(line);
    if (col.empty()) {
      col.assign(names.size(), -1);
      for (std::size_t i = 0; i < cells.size(); ++i)
        for (std::size_t k = 0; k < names.size(); ++k)
          if (cells[i] == names[k] && col[k] < 0) col[k] = static_cast<int>(i);
      for (int c : col)
        if (c < 0)
          throw Error(where + ": header must name the columns " + name_list(names) + "; got '" +
                      line + "'");
      ncols = cells.size();
      continue;
    }
    if (cells.size() != ncols)
      throw Error(where + ": " + std::to_string(cells.size()) + " columns, the header has " +
                  std::to_string(ncols));
    for (std::size_t k = 0; k < names.size(); ++k) {
      const std::string& c = cells[static_cast<std::size_t>(col[k])];
      double v = 0.0;  // the whole cell, in any locale (core/text_tokens)
      if (!parse_double(c, v))
        throw Error(where + ": column " + names[k] + ": '" + c + "' is not a number");
      if (!std::isfinite(v))
        throw Error(where + ": column " + names[k] + " is not finite (" + c + ")");
      out.values[k].push_back(v);
    }
    out.lines.push_back(lineno);
  }
  if (col.empty()) throw Error(source + ": empty table (no header)");
  return out;
}

}  // namespace foldkit
