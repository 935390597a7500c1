#!/usr/bin/env bash
# check-layers.sh [LIBDIR]: checks that lib/ follows the declared layer order
# (docs/design.md section 1). Prints one line per violation, naming the file,
# the line and the include, and exits 1 when there is any; exits 0 silently
# otherwise.
#
# Rules:
#   - every .hpp/.cpp lies in a layer folder (none directly in lib/, none in
#     an undeclared folder);
#   - every project include is written "layer/file.hpp" and names a file
#     that exists;
#   - a file may include its own layer and lower layers only (an include
#     that goes up or sideways against the order below is refused);
#   - nothing in lib/ includes a tool or a test fixture.
set -u
lib=${1:-$(cd "$(dirname "$0")/.." && pwd)/lib}
# Lowest first. Keep in step with docs/design.md section 1.
layers=(core mesh model io meshing spectral measure render compare)
declare -A rank
for i in "${!layers[@]}"; do rank[${layers[$i]}]=$i; done

bad=0
report() { echo "$1"; bad=1; }

while IFS= read -r f; do
  rel=${f#"$lib"/}
  case $rel in
    */*) ;;
    *) report "lib/$rel: lies directly in lib/; put it in a layer folder (${layers[*]})"; continue ;;
  esac
  own=${rel%%/*}
  if [ -z "${rank[$own]+x}" ]; then
    report "lib/$rel: folder '$own' is not a declared layer (${layers[*]})"
    continue
  fi
  # Project includes use quotes; system and library headers use <>.
  while IFS=: read -r line inc; do
    inc=${inc#*\"}; inc=${inc%%\"*}
    case $inc in
      */*) ;;
      *) report "lib/$rel:$line: #include \"$inc\" names no layer; write \"layer/$inc\""; continue ;;
    esac
    dep=${inc%%/*}
    if [ -z "${rank[$dep]+x}" ]; then
      report "lib/$rel:$line: #include \"$inc\" is outside lib/'s layers (a tool or test fixture?)"
      continue
    fi
    if [ ! -f "$lib/$inc" ]; then
      report "lib/$rel:$line: #include \"$inc\" names no file in lib/"
      continue
    fi
    if [ "${rank[$dep]}" -gt "${rank[$own]}" ]; then
      report "lib/$rel:$line: #include \"$inc\" goes up: layer '$own' may include only ${layers[*]:0:$((rank[$own] + 1))}"
    fi
  done < <(grep -n '^[[:space:]]*#[[:space:]]*include[[:space:]]*"' "$f")
done < <(find "$lib" -type f \( -name '*.hpp' -o -name '*.cpp' -o -name '*.h' -o -name '*.cc' \) | sort)
exit $bad
