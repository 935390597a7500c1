# montage: reads PNGs written by an independent encoder (every filter type,
# RGB and RGBA) and places them on the grid at the documented offsets.
source "${BASH_SOURCE%/*}/helpers/common.sh"
H="$PY ${BASH_SOURCE%/*}/helpers/render_png.py"
for f in 0 1 2 3 4; do $H write f$f.png 20 10 $f; done
$H write rgba.png 20 10 rgba
"$BIN/montage" f0.png f1.png f2.png f3.png f4.png rgba.png -o m.png --cols 3 --padding 4 -q
# 3 columns of 20 + 4 padding, plus 4: 76; 2 rows of 10 + 4, plus 4: 32.
[ "$($H decode m.png)" = "76 32 3" ] || fail "size $($H decode m.png)"
# Every input's pixel (5, 3) lands at (4 + c * 24 + 5, 4 + r * 14 + 3).
want=$($PY -c "print(*[(5 * 7 + 3 * 3 + k * 50 + 15 % 11) & 255 for k in range(3)])")
for i in 0 1 2 3 4; do
  r=$((i / 3)) c=$((i % 3))
  got=$($H pixel m.png $((4 + c * 24 + 5)) $((4 + r * 14 + 3)))
  [ "$got" = "$want" ] || fail "image $i (filter $i): pixel $got, expected $want"
done
[ "$($H pixel m.png 0 0)" = "255 255 255" ] || fail "background"
# --columns is the same option as --cols: one column stacks the images.
"$BIN/montage" f0.png f1.png -o one.png --columns 1 --padding 4 -q
[ "$($H decode one.png)" = "28 32 3" ] || fail "--columns 1: $($H decode one.png)"
# Labels add rows of text; the picture grows and stays decodable.
"$BIN/montage" f0.png f1.png -o l.png --col-label "GA 29" "GA 32" --row-label "Hi 2.48" --title T -q
read -r w h c <<<"$($H decode l.png)"
[ "$w" -gt 48 ] && [ "$h" -gt 32 ] || fail "labelled montage $w x $h"
echo ok
