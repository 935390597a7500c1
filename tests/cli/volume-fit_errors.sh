# volume-fit: every bad input class gives a clear error.
source "${BASH_SOURCE%/*}/helpers/common.sh"
printf 'GA,volume_ml,bll_mm\n22,58,59\n30,200,88\n22,58,59\n' >two.csv
expect_error 1 'at least 3 distinct GAs' -- "$BIN/volume-fit" --csv two.csv
printf 'GA,volume_ml,bll_mm\n22,58,59\n26,110,75\n30,200,88\n26,111,75\n' >rep.csv
expect_error 1 'GA 26 appears twice with different values' -- "$BIN/volume-fit" --csv rep.csv
printf 'GA,volume_ml,bll_mm\n22,58,59\n26,nan,75\n30,200,88\n' >nan.csv
expect_error 1 'nan.csv:3.*not finite' -- "$BIN/volume-fit" --csv nan.csv
printf 'GA,volume_ml,bll_mm\n22,58,59\n26,inf,75\n30,200,88\n' >inf.csv
expect_error 1 'not finite' -- "$BIN/volume-fit" --csv inf.csv
printf 'GA,volume\n22,58\n' >cols.csv
expect_error 1 'header must name' -- "$BIN/volume-fit" --csv cols.csv
printf 'GA,volume_ml,bll_mm\n22,58,59\n26,abc,75\n30,200,88\n' >txt.csv
expect_error 1 'txt.csv:3.*not a number' -- "$BIN/volume-fit" --csv txt.csv
expect_error 2 'no input' -- "$BIN/volume-fit"
expect_error 1 'No such|cannot' -- "$BIN/volume-fit" --csv missing.csv
printf 'GA,volume_ml,bll_mm\n22,58,59\n26,110,75\n30,200,88\n' >ok.csv
expect_error 2 'labelled' -- "$BIN/volume-fit" --csv a=ok.csv --csv a=ok.csv
expect_error 1 'BLL model is unknown' -- "$BIN/volume-fit" --csv ok.csv --check-bll 0.1
"$BIN/volume-fit" --csv ok.csv --bll-model wang --check-bll 0.1 >/dev/null
# A surface without GA (a foreign surface) and an open surface.
printf 'OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n' >tet.off
expect_error 1 "field data 'GA' is missing" -- "$BIN/volume-fit" tet.off tet.off tet.off
