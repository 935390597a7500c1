#!/usr/bin/env bash
# scripts/pipeline.sh (make demo, make paper): one line per step with the
# overall count k/N and an ETA, N counting only the steps make will run;
# make -f alone keeps the plain "[name] label" lines. A toy fragment on
# pipelines/common.mk's $(call step,...), so it runs in a second.
. "$(dirname "$0")/helpers/common.sh"
root=$(cd "$(dirname "$0")/../.." && pwd)
cat >toy.mk <<MK
include $root/pipelines/common.mk
PIPELINE := toy
all: w/c w/d
w/a: ; @\$(call step,make a (first)) && mkdir -p w && touch \$@
w/b: w/a ; @\$(call step,make b) && touch \$@
w/c: w/b ; @\$(call step,make c) && touch \$@
w/d: w/a ; @\$(call step,make d) && touch \$@
MK
"$root/scripts/pipeline.sh" toy.mk >run1.txt 2>&1 || { cat run1.txt; fail "pipeline.sh failed"; }
cat run1.txt
grep -qx "\[toy\] 4 steps to run" run1.txt || fail "total not announced"
grep -Eqx "\[toy 1/4, 00:0[0-9] elapsed, ETA --:--\] make a \(first\)" run1.txt || fail "first step line"
for k in 2 3 4; do
  grep -Eq "^\[toy $k/4, [0-9:]+ elapsed, ETA [0-9:]+\] make [bcd]$" run1.txt || fail "no line $k/4"
done
grep -Eqx "\[toy 4/4\] done in 00:0[0-9]" run1.txt || fail "no closing line"
# Only what is out of date counts.
rm w/c
"$root/scripts/pipeline.sh" toy.mk >run2.txt 2>&1
grep -qx "\[toy\] 1 steps to run" run2.txt || { cat run2.txt; fail "second total"; }
grep -Eq "^\[toy 1/1, .*\] make c$" run2.txt || { cat run2.txt; fail "second run line"; }
# In parallel every step still gets its own number.
rm -r w
"$root/scripts/pipeline.sh" toy.mk -j3 >run3.txt 2>&1
[ "$(grep -Eo '^\[toy [0-9]/4,' run3.txt | sort | tr '\n' ' ')" = "[toy 1/4, [toy 2/4, [toy 3/4, [toy 4/4, " ] ||
  { cat run3.txt; fail "-j3 numbering"; }
# A failing step: its exit status, and the count so far.
printf 'w/e: ; @$(call step,make e) && false\n' >>toy.mk
rc=0; "$root/scripts/pipeline.sh" toy.mk w/e >run4.txt 2>&1 || rc=$?
[ $rc -ne 0 ] || fail "a failing step did not fail the run"
grep -Eq '^\[toy 1/1\] failed \(exit [0-9]+\)' run4.txt || { cat run4.txt; fail "failure line"; }
# Without pipeline.sh: the plain lines of before.
rm -r w
make --no-print-directory -f toy.mk >plain.txt 2>&1
grep -qx "\[toy\] make a (first)" plain.txt || { cat plain.txt; fail "plain line"; }
echo "pipeline progress ok"
