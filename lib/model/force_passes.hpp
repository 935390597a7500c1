// The seven passes of ElasticBody::forces() (elastic_body.hpp) over one set of
// arrays, compiled three times for three instruction sets (docs/design.md
// section 8.1): force_passes_scalar.cpp (x86-64 baseline, not vectorised),
// force_passes_avx2.cpp (AVX2 + FMA, 4 tets per vector) and
// force_passes_avx512.cpp (AVX-512, 8 tets per vector), all from the one
// source force_passes_body.hpp; run_force_passes() picks one by
// core/simd_path.hpp.
//
// Each tet's arithmetic is the same sequence of operations on every path;
// the paths differ only where the compiler fuses a multiply and an add
// (the AVX2 and AVX-512 builds may, the baseline has no FMA), so they agree
// to rounding (tests/unit/test_force_passes.cpp states the bound), and each
// path gives the same bytes for any thread count (no floating-point sum
// depends on the split of the loops).
#pragma once
#include "core/simd_path.hpp"
#include "core/work_claims.hpp"

namespace foldkit {

constexpr int kForceBlock = 8;     // tets per block of the per-block reference rows
constexpr int kForceRefRows = 10;  // rows of kForceBlock doubles per block
// Doubles per tet of the corner-force slots: D = dE/dA (3 x 3, by columns);
// the corner forces are -D(:, c) at node c + 1 and the row sums at node 0,
// formed by the gather (docs/design.md section 8.1: 72 bytes per tet
// written and read back instead of 96).
constexpr int kForceSlot = 9;
// Doubles beyond the last slot: the vector gather loads 4 doubles from a
// slot's third column, one past the slot (lanes it discards).
constexpr int kForceSlotPad = 1;
// The passes' loops (0 pads the positions, ..., 6 gathers the forces) and
// their claims (core/work_claims.hpp): node loops in chunks of 256 nodes,
// tet loops in chunks of 32 blocks (256 tets; the volumetric pass, which
// runs over tets, in chunks of 256), so every tet loop splits the tets at
// the same places.
constexpr int kForceLoops = 7;
constexpr int kForceNodeChunk = 256;
constexpr int kForceBlockChunk = 256 / kForceBlock;

// The arrays and constants of one forces() call. Shapes: #V nodes, #T tets,
// #Tp = #T rounded up to whole blocks (padding tets copy the last tet).
struct ForcePass {
  const double* x;   // #V x 3 positions, row-major, model units
  double* x4;        // #V x 4 scratch: the positions padded (x, y, z, 0)
  const int* nodes;  // #Tp x 4 node indices
  int nt, nv, nb;    // #T, #V, #Tp / kForceBlock
  bool iso, want_e;
  double H_inv, amp, K, mug, muw;  // 1 / H(t), alpha(t), bulk, shear moduli
  const int* off;                  // incidence offsets (#V + 1)
  const int* sl;                   // incidence slots: 4 e + corner
  // #Tp each: reference volume, ybar, mask; per block kForceRefRows x
  // kForceBlock: S (6), w (3), 1 / det(Ahat); #Tp x 12 fallback: Ahat^-1
  // row-major (9), n (3)
  const double *vref, *ybar, *gr, *refb, *fallback;
  // outputs: vv #Tp x 2 (current volume, grown reference volume), gm, q,
  // energy #Tp; jn, vn0, pn #V
  double *vv, *gm, *q, *energy, *jn, *vn0, *pn;
  double* out;  // #Tp x kForceSlot (+ kForceSlotPad): D(r, c) at [kForceSlot e + 3 c + r]
  double* f;    // #V x 3 forces, row-major
  // kForceLoops claims, reset for the team by prepare_force_claims()
  WorkClaims* claims;
};

// Resets the claims of the seven loops for a team of `threads` (1 when the
// passes run serially).
void prepare_force_claims(WorkClaims* claims, int nt, int nv, int nb, int threads);

// All seven passes (pass 0 pads the positions; one OpenMP region when parallel, else serial);
// returns the number of tets with det(A) <= 0.
long run_force_passes(const ForcePass& c, bool parallel, SimdPath path);

// The passes on one instruction set (call only on a CPU that supports it).
long force_passes_scalar(const ForcePass& c, bool parallel);
long force_passes_avx2(const ForcePass& c, bool parallel);
long force_passes_avx512(const ForcePass& c, bool parallel);

// Corner forces of tet e (lane l of its block) by the general, inversion-
// safe stress of tet_mechanics.hpp; wdev_l = V0 W_dev. Built once, for the
// baseline (its Eigen code must not be instantiated by the vector builds,
// whose copies the linker could otherwise pick for every caller).
void irregular_tet_forces(const ForcePass& c, int e, int l, double& wdev_l);

}  // namespace foldkit
