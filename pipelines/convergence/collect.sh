#!/usr/bin/env bash
# Collects run.json files into one CSV row per run, with relative errors
# against the reference run of the same thickness: the finest surface spacing
# at --density 0.01 and --dt-scale 1 (or below, if the finest mesh needed a
# smaller step); a spacing ladder at a larger step (family "spacing dt-scale
# X", with " hc <mm> mm" when the contact distance was fixed by
# --contact-distance-mm) against its own finest mesh. VARY (default 0.05): the spacing of the dt-scale variations.
# Columns: family (spacing, dt-scale or density: the varied parameter), the
# settings, H/a (initial cortical thickness over the model mesh spacing), cost,
# measures at 29 and 34 GW, errors e_<measure>_<ga> = |x - x_ref| / |x_ref|
# (gix = GI - 1, the excess area, a stricter view of GI). Folding power is
# B4 + B5 + B6 with a band that N = 1500 eigenpairs do not reach counted 0.
# Usage: collect.sh RUN.json...
set -euo pipefail
jq -s -r --argjson vary "${VARY:-0.05}" '
  # A band the N eigenpairs do not reach (null) holds no computed power: 0.
  def b6: (.B6 // 0);
  def fold: .B4 + .B5 + b6;
  def rel(a; b): if b == 0 then null else ((a - b) / b | fabs) end;
  def hc: if (.hc_mm // null) == null then "" else " hc \(.hc_mm) mm" end;
  def family: if .dt_scale != 1 and .spacing == $vary then "dt-scale"
              elif .density != 0.01 then "density"
              elif .dt_scale > 1 then "spacing dt-scale \(.dt_scale)\(hc)" else "spacing" end;
  # Reference: the finest spacing at density 0.01 and dt-scale <= 1 (a finest
  # mesh that needs a smaller step to stay stable still counts as finest).
  (map(select(.dt_scale <= 1 and .density == 0.01)) | group_by(.hi_mm)
   | map({key: (.[0].hi_mm | tostring), value: (min_by([.spacing, -.dt_scale]))}) | from_entries) as $ref1
  # A ladder at a larger step (family "spacing dt-scale X") has its own
  # finest mesh as reference.
  | (map(select(.dt_scale > 1 and .spacing != $vary and .density == 0.01))
   | group_by([.hi_mm, .dt_scale, (.hc_mm // null)])
   | map({key: "\(.[0].hi_mm) \(.[0].dt_scale)\(.[0] | hc)", value: min_by(.spacing)}) | from_entries) as $refdt
  | def ref: if (family | startswith("spacing dt-scale")) then $refdt["\(.hi_mm) \(.dt_scale)\(hc)"]
             else $ref1[.hi_mm | tostring] end;
  (["case", "family", "hi_mm", "spacing", "mesh_spacing", "h_over_a", "dt_scale", "density",
      "tets", "nodes", "steps34", "cpu29_s", "cpu34_s", "inverted34", "ref",
      "volume29", "gi29", "fold29", "b6_29", "volume34", "gi34", "fold34", "b6_34",
      "e_volume29", "e_gi29", "e_gix29", "e_fold29", "e_b6_29",
      "e_volume34", "e_gi34", "e_gix34", "e_fold34", "e_b6_34"] | @csv),
    (sort_by(.hi_mm, family, .spacing, .dt_scale, .density)[]
     | ref as $r
     | [.case, family, .hi_mm, .spacing, .mesh_spacing, (.hi_mm / 59 / .mesh_spacing), .dt_scale,
        .density, .tets, .nodes, .steps34, .cpu29_s, .cpu34_s, .inverted34, $r.case,
        .ga29.volume_ml, .ga29.gi, (.ga29 | fold), (.ga29 | b6),
        .ga34.volume_ml, .ga34.gi, (.ga34 | fold), (.ga34 | b6),
        rel(.ga29.volume_ml; $r.ga29.volume_ml), rel(.ga29.gi; $r.ga29.gi),
        rel(.ga29.gi - 1; $r.ga29.gi - 1), rel(.ga29 | fold; $r.ga29 | fold),
        rel(.ga29 | b6; $r.ga29 | b6),
        rel(.ga34.volume_ml; $r.ga34.volume_ml), rel(.ga34.gi; $r.ga34.gi),
        rel(.ga34.gi - 1; $r.ga34.gi - 1), rel(.ga34 | fold; $r.ga34 | fold),
        rel(.ga34 | b6; $r.ga34 | b6)] | @csv)
' "$@"
