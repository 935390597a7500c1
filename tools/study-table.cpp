// study-table: gathers per-state measurements into the pipelines' tables.
#include "core/atomic_file.hpp"
#include "core/cli.hpp"
#include "core/error.hpp"
#include "core/provenance.hpp"
#include "measure/study_row_spec.hpp"
#include "measure/study_table.hpp"

#include <iostream>

namespace {
std::vector<std::string> g_rows;
std::string g_csv, g_markdown, g_folding;
}  // namespace

namespace foldkit::cli {

ToolSpec spec() {
  return {"study-table",
          "collect volume, BLL, GI and band powers of many states into tables",
          "Each ROW is HI_MM,SURFACE,GI_JSON,SPANGY_JSON: the initial thickness in mm, the\n"
          "surface written by surface-extract (GA, volume_ml and bll_mm are read from its\n"
          "field data), and the outputs of gi and spangy for it. Prints a text table on\n"
          "stdout; --csv, --markdown and --folding-table write files.",
          {kStudy, kGermanaud2012}};
}

void usage(App& app) {
  app.add_option("ROW", g_rows, "HI_MM,SURFACE,GI_JSON,SPANGY_JSON per state")->required();
  add_output(app, "--csv", g_csv, "write all columns as CSV");
  add_output(app, "--markdown", g_markdown, "write the table as Markdown");
  add_output(app, "--folding-table", g_folding,
             "write B4+B5+B6 in the study's layout (rows Hi, columns GW 22 29 32 34) beside "
             "the study's values, Markdown");
}

void run() {
  std::vector<StudyRow> rows;
  for (const auto& spec : g_rows) {
    const StudyRowSpec r = parse_study_row_spec(spec);
    rows.push_back(read_study_row(r.hi_mm, r.surface, r.gi_json, r.spangy_json));
  }
  if (!g_csv.empty()) write_file_atomic(g_csv, csv_provenance_comment() + study_csv(rows));
  if (!g_markdown.empty()) write_file_atomic(g_markdown, study_text(rows, true));
  if (!g_folding.empty()) write_file_atomic(g_folding, study_folding_markdown(rows));
  std::cout << study_text(rows, false);
}

}  // namespace foldkit::cli
