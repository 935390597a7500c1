# volume-fit on tables: data on the study's curve are fitted exactly (the
# --check passes at 1e-9), scaled data fail the check with exit 1, and two
# labelled tables give one chart.
source "${BASH_SOURCE%/*}/helpers/common.sh"
{
  echo "GA,volume_ml,bll_mm"
  for g in 22 24 26 28 30 32 34; do
    awk -v g=$g 'BEGIN { printf "%d,%.17g,%.17g\n", g, (0.59*g - 12.77)*g + 53.46, (-0.067*g + 7.16)*g - 66.05 }'
  done
} >study.csv
"$BIN/volume-fit" --csv wang=study.csv --check 1e-9 --check-bll 1e-9 -o fit.json --csv-out fit.csv
grep -q '"volume_fit"' fit.json && grep -q '"bll_fit"' fit.json || fail "keys missing"
grep -A3 '"coefficients"' fit.json | head -4
awk -F, 'NR > 1 { d = $6 / $4 - 1; if (d < 0) d = -d; if (d > 1e-9) { print; exit 1 } }' <(grep -v '^#' fit.csv) ||
  fail "fitted volume differs from the data"
grep -q '"r2": 1' fit.json || grep -Eq '"r2": 0\.99999999' fit.json || fail "R^2 is not 1"
# 20% larger volumes: the check fails, the outputs are still written.
awk -F, 'NR == 1 { print; next } { printf "%s,%.17g,%s\n", $1, 1.2 * $2, $3 }' study.csv >big.csv
expect_error 1 'check failed.*deviates from the study' -- \
  "$BIN/volume-fit" --csv big.csv --check 0.1 -o big.json
grep -q '"max_rel": 0.2' big.json || grep -q '"max_rel": 0.19999' big.json || fail "deviation not 0.2: $(grep max_rel big.json)"
# Tallinen's BLL: the --check-bll of a set named tallinen against wang data fails.
expect_error 1 'measured BLL differs' -- "$BIN/volume-fit" --csv tallinen=study.csv --check-bll 0.01
# Two sets on one chart.
if command -v gnuplot >/dev/null; then
  "$BIN/volume-fit" --csv wang=study.csv --csv small=big.csv --chart fit.png -o two.json
  head -c 8 fit.png | od -An -c | grep -q 'P   N   G' || fail "fit.png is not a PNG"
  grep -q '"sets"' two.json || fail "two sets should give a sets array"
  # Without gnuplot on PATH: a clear error before any work.
  expect_error 1 'gnuplot' -- env PATH=/nonexistent "$BIN/volume-fit" --csv study.csv --chart c2.png
  [ ! -e c2.png ] || fail "chart written without gnuplot"
fi
