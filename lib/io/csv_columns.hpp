// Numeric columns of a CSV table, chosen by their header names: the reader
// of volume-fit's --csv table and slab-onset's --scan-csv.
//
// Blank lines and lines starting with '#' are skipped; the first other line
// is the header. Cells are split at commas and trimmed of blanks and CR.
// Every data row has as many cells as the header, and every chosen cell is a
// finite number written in full (no trailing text; parsed by parse_double,
// core/text_tokens.hpp, whatever the locale). Errors name
// source:line, the column and the cell.
#pragma once
#include <string>
#include <vector>

namespace foldkit {

struct CsvColumns {
  std::vector<std::vector<double>> values;  // one vector per requested name, #rows each
  std::vector<int> lines;                   // #rows: the 1-based line of each row in the text
};

// Reads the columns `names` (in that order) of the CSV `text` (from
// `source`, for messages). Throws Error when the header lacks a name ("header
// must name the columns A, B and C; got '<line>'"), a row's cell count
// differs from the header's, a chosen cell is not a finite number, or there
// is no header.
CsvColumns read_csv_columns(const std::string& text, const std::string& source,
                            const std::vector<std::string>& names);

// The cells of one CSV line, each trimmed of blanks and CR (a trailing comma
// gives a last empty cell).
std::vector<std::string> split_csv_line(const std::string& line);

}  // namespace foldkit
