#!/usr/bin/env bash
# The fuzz campaign of results/fuzz (docs/design.md section 6): every target
# of `make fuzz` up to FUZZ_GOAL executions (default 10^7), in chunks of
# FUZZ_CHUNK executions (default 250000) taken round-robin, at nice 10, so an
# interrupted campaign loses at most one chunk: run the script again and it
# resumes from results/fuzz/campaign.tsv (one line per finished chunk). The
# corpora stay in $FUZZ_BUILD/corpus/<target>. A target with a finding
# (an input in $FUZZ_BUILD/findings/<target>/) is skipped until the finding is
# fixed and the input removed. After every chunk the table in
# results/fuzz/README.md is rewritten from campaign.tsv.
#
# Flavour: the campaign fuzzes a build with UBSan alone at -O2
# ($FUZZ_BUILD, default build-fuzz-fast), 3 to 13 times the executions per
# second of the ASan+UBSan build of `make fuzz` (measured in
# results/fuzz/README.md), and after every chunk replays the target's whole
# corpus once through the ASan+UBSan build (build-fuzz, `-runs=0`): an input
# that reads out of bounds without crashing is then reported there. The
# replay's verdict is the last column of campaign.tsv.
# FUZZ_CAMPAIGN_ASAN=1 fuzzes the ASan+UBSan build itself (no replay needed).
#   scripts/fuzz-campaign.sh            build (make fuzz-build) and run
#   FUZZ_GOAL=1000000 scripts/fuzz-campaign.sh vtu png   a smaller goal, some targets
set -u
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
asan_build=build-fuzz
if [ "${FUZZ_CAMPAIGN_ASAN:-0}" = 1 ]; then
  export FUZZ_BUILD=${FUZZ_BUILD:-$asan_build}
  flavour="address,undefined -O1"
  nice -n 10 make -s -j2 FUZZ_BUILD="$FUZZ_BUILD" fuzz-build || exit 1
else
  export FUZZ_BUILD=${FUZZ_BUILD:-build-fuzz-fast}
  flavour="undefined -O2"
  nice -n 10 make -s -j2 FUZZ_BUILD="$FUZZ_BUILD" FUZZ_OPT=-O2 \
    FUZZ_SAN="-fsanitize=undefined -fno-sanitize-recover=all" fuzz-build || exit 1
fi
nice -n 10 make -s -j2 FUZZ_BUILD="$asan_build" fuzz-build || exit 1
goal=${FUZZ_GOAL:-10000000} chunk=${FUZZ_CHUNK:-250000}
tsv=results/fuzz/campaign.tsv
targets=("$@")
[ ${#targets[@]} -eq 0 ] && read -r -a targets <<<"$(make -s fuzz-list)"
[ -f "$tsv" ] || printf 'date\ttarget\texecs\texec_per_s\tcov\tft\tcorpus\tfindings\tflavour\tasan_replay\n' >"$tsv"

# replay TARGET: the target's campaign corpus once through the ASan+UBSan
# build; prints "ok (N inputs)" or "FOUND: <first report line>".
replay() {
  local t=$1 corpus=$FUZZ_BUILD/corpus/$1 log
  [ "$FUZZ_BUILD" = "$asan_build" ] && { echo "not needed"; return; }
  log=$asan_build/logs/$t.replay.$$.log
  mkdir -p "$asan_build/logs" "$asan_build/findings/$t"
  if nice -n 10 "$asan_build/bin/fuzz_$t" -runs=0 -rss_limit_mb=1024 -timeout=10 \
    -artifact_prefix="$asan_build/findings/$t/" "$corpus" >"$log" 2>&1; then
    echo "ok ($(find "$corpus" -type f | wc -l) inputs)"
  else
    echo "FOUND: $(grep -m1 -E 'ERROR|invariant violated|deadly signal|uncaught' "$log")"
  fi
}
done_execs() { awk -F'\t' -v t="$1" 'NR > 1 && $2 == t { s += $3 } END { print s + 0 }' "$tsv"; }

table() {
  local cpu flags
  cpu=$(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //')
  flags=$(grep -m1 '^flags' /proc/cpuinfo | grep -o -w -E 'avx2|avx512f' | sort -u | tr '\n' ' ')
  {
    echo "<!-- campaign:begin (written by scripts/fuzz-campaign.sh from campaign.tsv) -->"
    echo "Machine: $cpu ($(nproc) cores, flags: ${flags:-no avx2/avx512f}), shared; updated $(date -u '+%Y-%m-%d %H:%M UTC')."
    echo
    echo "| target | executions | of goal | exec/s (last chunk) | cov | ft | corpus files | findings | flavours | ASan+UBSan replay of the corpus (last) |"
    echo "|---|---:|---:|---:|---:|---:|---:|---:|---|---|"
    for t in "${targets[@]}"; do
      awk -F'\t' -v t="$t" -v goal="$goal" 'NR > 1 && $2 == t { s += $3; e = $4; c = $5; f = $6; n = $7; x = $8
          if (!($9 in seen)) { seen[$9] = 1; fl = fl (fl == "" ? "" : "; ") $9 }; r = $10 }
        END { printf "| %s | %d | %.0f%% | %s | %s | %s | %s | %s | %s | %s |\n", t, s, 100 * s / goal, e, c, f, n, x, fl, r }' "$tsv"
    done
    echo "<!-- campaign:end -->"
  } >results/fuzz/table.md.tmp
  if grep -q 'campaign:begin' results/fuzz/README.md 2>/dev/null; then
    awk 'FNR == NR { t = t $0 "\n"; next } /campaign:begin/ { printf "%s", t; skip = 1 } !skip { print } /campaign:end/ { skip = 0 }' \
      results/fuzz/table.md.tmp results/fuzz/README.md >results/fuzz/README.md.tmp &&
      mv results/fuzz/README.md.tmp results/fuzz/README.md
  else
    cat results/fuzz/table.md.tmp >>results/fuzz/README.md
  fi
  rm -f results/fuzz/table.md.tmp
}

while :; do
  progressed=0
  for t in "${targets[@]}"; do
    have=$(done_execs "$t")
    [ "$have" -ge "$goal" ] && continue
    if [ -n "$(find "$FUZZ_BUILD/findings/$t" "$asan_build/findings/$t" -type f 2>/dev/null)" ]; then
      echo "campaign: $t has an unfixed finding in $FUZZ_BUILD/findings/$t; skipped" >&2
      continue
    fi
    # A new campaign corpus starts from what the ASan+UBSan runs found.
    if [ ! -d "$FUZZ_BUILD/corpus/$t" ] && [ -d "$asan_build/corpus/$t" ]; then
      mkdir -p "$FUZZ_BUILD/corpus" && cp -r "$asan_build/corpus/$t" "$FUZZ_BUILD/corpus/$t"
    fi
    n=$((goal - have < chunk ? goal - have : chunk))
    line=$(nice -n 10 scripts/fuzz-run.sh runs "$n" "$t" | tail -n1)
    # target execs exec/s cov ft corpus findings status...
    read -r _ execs eps cov ft files found _ <<<"$line"
    verdict=$(replay "$t")
    printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$(date -u +%FT%TZ)" "$t" "$execs" "$eps" "$cov" \
      "$ft" "$files" "$found" "$flavour" "$verdict" >>"$tsv"
    echo "campaign: $line" >&2
    table
    progressed=1
  done
  [ $progressed -eq 0 ] && break
done
table
echo "campaign: finished (goal $goal executions per target, or blocked by findings)" >&2
