// Collects per-state measurements (surface field data, gi JSON, spangy JSON)
// into the tables the pipelines print and commit.
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace foldkit {

struct StudyRow {
  double hi_mm = 0, ga = 0;
  double volume_ml = 0, bll_mm = 0, area_mm2 = 0, gi = 0;
  std::vector<double> band_power;       // B0 first, as spangy writes it
  std::optional<double> folding_power;  // B4 + B5 + B6, absent with fewer than 7 bands
};

// Reads one row: the surface (.vtu with field data volume_ml, bll_mm, GA),
// the gi JSON ("gi", "area_mm2") and the spangy JSON ("band_power",
// "folding_power"). Errors name the file and the key.
StudyRow read_study_row(double hi_mm, const std::string& surface, const std::string& gi_json,
                        const std::string& spangy_json);

// CSV: Hi_mm,GA,volume_ml,bll_mm,area_mm2,gi,B0..B6,folding_power (sorted by Hi, GA).
std::string study_csv(std::vector<StudyRow> rows);
// A fixed-width text table for the terminal, and the same as Markdown.
std::string study_text(std::vector<StudyRow> rows, bool markdown);
// The study's table layout: rows Hi, columns GA 22, 29, 32, 34, ours beside
// theirs (Markdown). Cells without data show "-".
std::string study_folding_markdown(const std::vector<StudyRow>& rows);

}  // namespace foldkit
