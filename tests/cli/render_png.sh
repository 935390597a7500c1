# render: PNG decoded by an independent (Python stdlib) decoder: size,
# background, covered fraction of a fitted sphere, colouring by a point array,
# same bytes for --threads 1 and 2.
source "${BASH_SOURCE%/*}/helpers/common.sh"
H="$PY ${BASH_SOURCE%/*}/helpers/render_png.py"
$H sphere sphere.vtk 3

"$BIN/render" sphere.vtk -o t1.png --width 160 --height 120 --threads 1 --quiet
"$BIN/render" sphere.vtk -o t2.png --width 160 --height 120 --threads 2 --quiet
cmp t1.png t2.png || fail "render bytes differ between --threads 1 and 2"
[ "$($H decode t1.png)" = "160 120 3" ] || fail "size: $($H decode t1.png)"
[ "$($H pixel t1.png 0 0)" = "255 255 255" ] || fail "background: $($H pixel t1.png 0 0)"
# Fitted with a 4% margin: a disc of diameter 0.92 * 120 px.
cov=$($H coverage t1.png 255 255 255)
want=$($PY -c "import math; print(math.pi * (0.46 * 120) ** 2 / (160 * 120))")
$PY -c "import sys; c, w = $cov, $want; sys.exit(0 if abs(c - w) < 0.02 * w + 2 / 19200 * 160 else 1)" \
  || fail "covered fraction $cov, expected about $want"
read -r r g b <<<"$($H pixel t1.png 80 60)"
[ "$r" -lt 250 ] && [ "$r" -gt 60 ] || fail "centre pixel $r $g $b is not a shaded surface"

# Colour by height (z / 20 on the sphere, in [-1, 1]): lateral view has
# superior up, so the top is red (positive) and the bottom blue.
"$BIN/render" sphere.vtk -o h.png --width 160 --height 160 --color-by height --range -1 1 --ao 0 -q
read -r r g b <<<"$($H pixel h.png 80 30)"
[ "$r" -gt "$((b + 40))" ] || fail "top should be red, got $r $g $b"
read -r r g b <<<"$($H pixel h.png 80 130)"
[ "$b" -gt "$((r + 40))" ] || fail "bottom should be blue, got $r $g $b"

# Background colour and fixed scale: 0.5 mm/pixel makes the 40 mm sphere
# 80 px across in a 200 px image.
"$BIN/render" sphere.vtk -o s.png --width 200 --height 200 --fixed-scale 0.5 --background '#000000' -q
[ "$($H pixel s.png 0 0)" = "0 0 0" ] || fail "black background"
cov=$($H coverage s.png 0 0 0)
$PY -c "import sys, math; sys.exit(0 if abs($cov - math.pi * 40 ** 2 / 200 ** 2) < 0.01 else 1)" \
  || fail "fixed-scale coverage $cov"
echo ok
