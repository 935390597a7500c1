# jq -s -r -f collect.jq runs/*.json > spangy_accuracy.csv
# One row per (mesh, N): medians over repeats of wall and CPU time, the band
# powers, and errors against the reference run of the same mesh (its largest
# N; for the bumped icospheres of one degree, the finest subdivision at the
# same N) and against the continuum (unit icospheres: lambda = l(l+1); bump:
# the first-order band power E^2 (L(L+1) - 2)^2 / 4).
def median: sort | if length % 2 == 1 then .[length / 2 | floor]
                   else (.[length / 2 - 1] + .[length / 2]) / 2 end;
def rel(a; b): if a == null or b == null or b == 0 then null else ((a - b) / b | fabs) end;
def mesh_of: .surface | split("/") | last | sub("\\.(vtu|gii|off|vtk)$"; "");
# bands 1..6 of the power list, missing bands as 0 (a band beyond lambda_max
# holds nothing).
def bp(k): if k < (.band_power | length) then .band_power[k] else 0 end;
def fold: bp(4) + bp(5) + bp(6);

[ .[] | . + {mesh: mesh_of} ]
| group_by(.mesh) | map(group_by(.eigenpairs) | map(
    (.[0]) + {runs: length,
              wall: (map(.timings_s.total) | median),
              cpu: (map(.process.user_s + .process.sys_s) | median),
              fac: (map(.timings_s.factorisation) | median),
              lan: (map(.timings_s.eigen_solve) | median),
              curv: (map(.timings_s.curvature) | median),
              asm: (map(.timings_s.assembly) | median),
              spec: (map(.timings_s.spectrum) | median),
              rss: (map(.process.max_rss_kb // 0) | max),
              loadmax: (map(.load_before) | max)}))
| map(. as $rows | ($rows | max_by(.eigenpairs)) as $ref
      | $rows[] | . + {ref: $ref})
| . as $all
| (["mesh","vertices","N","runs","wall_s","cpu_s","factorisation_s","lanczos_s","curvature_s",
    "assembly_s","spectrum_s","slices","max_rss_mb","load_max","lambda_1","lambda_max","ratio",
    "bands","B0","B1","B2","B3","B4","B5","B6","B7","folding_power","sum_c2_over_int_h2",
    "ref_N","err_B1","err_B2","err_B3","err_B4","err_B5","err_B6","err_folding",
    "err_B1_B5_max","err_lambda_1","err_lambda_top","top_l","err_bump_analytic",
    "err_bump_finest"] | @csv),
  ($all[] | . as $r
   | ($r.mesh | test("^ico-s")) as $ico
   | ($r.mesh | test("^bump-")) as $bump
   | (($r.eigenpairs - 1) | sqrt | floor) as $l
   | (if $bump then ($r.mesh | capture("bump-l(?<l>[0-9]+)-e(?<e>[0-9.]+)-s") | {l: (.l | tonumber), e: (.e | tonumber)}) else null end) as $b
   | (if $bump then ($all | map(select(.mesh | startswith($r.mesh | sub("-s[0-9]+$"; "-s")))) | map(select(.eigenpairs == $r.eigenpairs)) | max_by(.vertices)) else null end) as $fine
   # the band that holds L(L+1): k = floor(log4(L(L+1) / lambda_1)) + 1
   | (if $bump then (((($b.l * ($b.l + 1)) / $r.lambda_1) | log) / (4 | log) | floor) + 1 else null end) as $bk
   | [ $r.mesh, $r.vertices, $r.eigenpairs, $r.runs, $r.wall, $r.cpu, $r.fac, $r.lan, $r.curv,
       $r.asm, $r.spec, $r.eigen_solver.slices, ($r.rss / 1024 | floor), $r.loadmax,
       $r.lambda_1, $r.lambda_max, ($r.lambda_max / $r.lambda_1), ($r.band_power | length) ]
     + [range(0; 8) as $k | if $k < ($r.band_power | length) then $r.band_power[$k] else null end]
     + [ ($r | fold), ($r.sum_c2 / $r.integral_h2), $r.ref.eigenpairs ]
     # a plain sphere has H constant: bands 1.. hold rounding noise only
     + [range(1; 7) as $k | if $ico then null else rel($r | bp($k); $r.ref | bp($k)) end]
     + [ (if $ico then null else rel($r | fold; $r.ref | fold) end),
         (if $ico then null else [range(1; 6) as $k | rel($r | bp($k); $r.ref | bp($k))] | map(select(. != null)) | max end),
         (if $ico then rel($r.lambda_1; 2) else null end),
         (if $ico then rel($r.lambda_max; $l * ($l + 1)) else null end),
         (if $ico then $l else null end),
         (if $bump and $bk != null then rel($r.band_power[$bk]; $b.e * $b.e * ($b.l * ($b.l + 1) - 2) * ($b.l * ($b.l + 1) - 2) / 4) else null end),
         (if $bump and $bk != null then rel($r.band_power[$bk]; $fine.band_power[$bk]) else null end) ]
   | @csv)
