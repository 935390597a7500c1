// The passes of ElasticBody::forces(), included once by each of
// force_passes_{scalar,avx2,avx512}.cpp (force_passes.hpp says why); not a
// header to include anywhere else. The including file defines
//   FOLDKIT_FP_ENTRY   the name of the entry function
//   FOLDKIT_FP_SUB     tets per vector (the lanes of vd): 8 fills an AVX-512
//                      register, 4 an AVX2 one (with 8 on AVX2 every value
//                      takes two of the 16 registers and the kernel
//                      spills), 1 the baseline build's plain doubles
// Everything here has internal linkage, so the vector builds' code is never
// shared with another translation unit; it includes no Eigen.
#include <omp.h>

#include <bit>
#include <cstdint>
#include <cstring>

#include "core/work_claims.hpp"
#include "model/force_passes.hpp"

namespace foldkit {

namespace {
constexpr int kBlock = kForceBlock;
constexpr int kSub = FOLDKIT_FP_SUB;
static_assert(kBlock % kSub == 0);
// The ranges of loop `k` (ForcePass::claims) that this thread claims
// (core/work_claims.hpp: its own contiguous part first, then the backs of
// the others' parts). Each index writes only its own outputs, so the bytes
// do not depend on who ran which range. Each pass ends with a barrier.
struct Claimed {
  WorkClaims& w;
  const int me;
  int lo = 0, hi = 0;
  Claimed(const ForcePass& c, int k) : w(c.claims[k]), me(omp_get_thread_num()) {}
  bool next() { return w.next(me, lo, hi); }
};
// Lanes of kSub doubles as GCC/Clang vector extensions: the same operators
// as on double, element-wise, compiled to one register of the target
// (kSub = 4: ymm, 8: zmm; the scalar build uses kSub = 1, a plain double).
typedef double vd __attribute__((vector_size(8 * kSub)));
typedef std::int64_t vi __attribute__((vector_size(8 * kSub)));

inline vd vload(const double* p) {
  vd v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline vd vsplat(double a) {
  return vd{} + a;
}

// exp(z) for z in [-746, 40] to a few ulp on kSub lanes, branch-free:
// z = k ln2 + r, |r| <= ln2 / 2, exp(r) by its degree-13 Taylor polynomial
// (truncation below 1e-17), times 2^k built in the exponent bits.
inline vd exp_small(vd z) {
  constexpr double log2e = 1.4426950408889634, ln2_hi = 6.93147180369123816490e-01,
                   ln2_lo = 1.90821492927058770002e-10, shifter = 6755399441055744.0;  // 1.5 2^52
  z = z < -700.0 ? vsplat(-700.0) : z;
  const vd kd = z * log2e + shifter;
  const vd k = kd - shifter;
  const vd r = (z - k * ln2_hi) - k * ln2_lo;
  vd p = vsplat(1.0 / 6227020800.0);
  p = p * r + 1.0 / 479001600.0;
  p = p * r + 1.0 / 39916800.0;
  p = p * r + 1.0 / 3628800.0;
  p = p * r + 1.0 / 362880.0;
  p = p * r + 1.0 / 40320.0;
  p = p * r + 1.0 / 5040.0;
  p = p * r + 1.0 / 720.0;
  p = p * r + 1.0 / 120.0;
  p = p * r + 1.0 / 24.0;
  p = p * r + 1.0 / 6.0;
  p = p * r + 0.5;
  p = p * r + 1.0;
  p = p * r + 1.0;
  // The low bits of kd hold k (two's complement); 2^k = (k + 1023) << 52.
  const vi kb = std::bit_cast<vi>(kd);
  const vd two_k = std::bit_cast<vd>((kb + 1023) << 52);
  return p * two_k;
}

// gm of growth_model.hpp with exp_small (same cut-off beyond z = 40), on
// kSub lanes.
inline vd grey_matter_fast(vd ybar, double H_inv, vd gr) {
  const vd z = 10.0 * (ybar * H_inv - 1.0);
  const vd gm = gr / (1.0 + exp_small(z > 40.0 ? vsplat(40.0) : z));
  return z > 40.0 ? vsplat(0.0) : gm;
}

// x[k][r][j] = coordinate r of corner k of tet j (kSub tets from nd, 4
// node indices each) from the padded positions x4 (#V x 4): one 4-lane load
// per corner, transposed in registers (4 x 4 blocks; the scalar build loads
// the three coordinates).
inline void gather_corners(const double* x4, const int* nd, vd (&x)[4][3]) {
#if FOLDKIT_FP_SUB == 1
  for (int k = 0; k < 4; ++k)
    for (int r = 0; r < 3; ++r) x[k][r][0] = x4[4 * nd[k] + r];
#else
  typedef double v4 __attribute__((vector_size(32)));
  auto load4 = [](const double* p) {
    v4 v;
    std::memcpy(&v, p, sizeof v);
    return v;
  };
  for (int k = 0; k < 4; ++k) {
    v4 X[kSub / 4], Y[kSub / 4], Z[kSub / 4];
    for (int q = 0; q < kSub / 4; ++q) {
      const int* n = nd + 16 * q + k;
      const v4 R0 = load4(x4 + 4 * n[0]), R1 = load4(x4 + 4 * n[4]);
      const v4 R2 = load4(x4 + 4 * n[8]), R3 = load4(x4 + 4 * n[12]);
      const v4 t0 = __builtin_shufflevector(R0, R1, 0, 4, 2, 6);  // x0 x1 z0 z1
      const v4 t1 = __builtin_shufflevector(R0, R1, 1, 5, 3, 7);  // y0 y1 . .
      const v4 t2 = __builtin_shufflevector(R2, R3, 0, 4, 2, 6);  // x2 x3 z2 z3
      const v4 t3 = __builtin_shufflevector(R2, R3, 1, 5, 3, 7);  // y2 y3 . .
      X[q] = __builtin_shufflevector(t0, t2, 0, 1, 4, 5);
      Y[q] = __builtin_shufflevector(t1, t3, 0, 1, 4, 5);
      Z[q] = __builtin_shufflevector(t0, t2, 2, 3, 6, 7);
    }
#if FOLDKIT_FP_SUB == 4
    x[k][0] = X[0];
    x[k][1] = Y[0];
    x[k][2] = Z[0];
#else
    static_assert(kSub == 8);
    x[k][0] = __builtin_shufflevector(X[0], X[1], 0, 1, 2, 3, 4, 5, 6, 7);
    x[k][1] = __builtin_shufflevector(Y[0], Y[1], 0, 1, 2, 3, 4, 5, 6, 7);
    x[k][2] = __builtin_shufflevector(Z[0], Z[1], 0, 1, 2, 3, 4, 5, 6, 7);
#endif
  }
#endif
}

// Pass 0 (nodes): positions padded to 4 doubles (x, y, z, 0), so that the
// corner-force pass loads a corner with one 4-lane vector.
inline void padded_positions(const ForcePass& c) {
  const double* x = c.x;
  double* x4 = c.x4;
  for (Claimed r(c, 0); r.next();)
    for (int i = r.lo; i < r.hi; ++i) {
      x4[4 * i] = x[3 * i];
      x4[4 * i + 1] = x[3 * i + 1];
      x4[4 * i + 2] = x[3 * i + 2];
      x4[4 * i + 3] = 0.0;
    }
}

// Pass 1 (tets): current and grown reference volumes, gm; adds the
// inverted tets to `inverted` (shared by the team). Called inside the
// parallel region. The corners come in as the corner-force pass gathers
// them (gather_corners: 4-lane loads and a transpose; the compiler's own
// vectorisation of this loop built each lane by scalar inserts, 20% of the
// passes' time on AVX2). Each thread sums its own count and adds it
// atomically: a reduction clause on the reference parameter of this
// orphaned loop is refused by clang ("reduction variable must be shared"),
// which the ThreadSanitizer build uses; an integer sum is the same in any
// order.
inline void tet_volumes(const ForcePass& c, long& inverted) {
  const int* tp = c.nodes;
  const double *vref = c.vref, *ybar = c.ybar, *gr = c.gr;
  double *vv = c.vv, *gmv = c.gm;
  const double H_inv = c.H_inv, amp = c.amp;
  const int nt = c.nt;
  const bool iso = c.iso;
  long mine = 0;
  for (Claimed r(c, 1); r.next();)
    for (int b = r.lo; b < r.hi; ++b)
      for (int e = b * kBlock; e < (b + 1) * kBlock; e += kSub) {
        vd x[4][3];
        gather_corners(c.x4, tp + 4 * e, x);
        // a_kr = coordinate r of edge k (corner k + 1 minus corner 0).
        const vd a00 = x[1][0] - x[0][0], a01 = x[1][1] - x[0][1], a02 = x[1][2] - x[0][2];
        const vd a10 = x[2][0] - x[0][0], a11 = x[2][1] - x[0][1], a12 = x[2][2] - x[0][2];
        const vd a20 = x[3][0] - x[0][0], a21 = x[3][1] - x[0][1], a22 = x[3][2] - x[0][2];
        const vd det = a00 * (a11 * a22 - a12 * a21) + a01 * (a12 * a20 - a10 * a22) +
                       a02 * (a10 * a21 - a11 * a20);
        const vd gm = grey_matter_fast(vload(ybar + e), H_inv, vload(gr + e));
        const vd g = 1.0 + amp * gm;  // tangential_growth (growth_model.hpp)
        const vd v0 = (iso ? g * g * g : g * g) * vload(vref + e);
        const vd v = det * (1.0 / 6.0);
        for (int j = 0; j < kSub; ++j) {
          vv[2 * (e + j)] = v[j];
          vv[2 * (e + j) + 1] = v0[j];
          mine += (!(det[j] > 0.0) && e + j < nt) ? 1 : 0;
        }
        std::memcpy(gmv + e, &gm, sizeof gm);
      }
#pragma omp atomic
  inverted += mine;
}

// Pass 2 (nodes): nodal volume ratios J_n and grown reference volumes Vn0.
inline void nodal_volumes(const ForcePass& c) {
  const int *off = c.off, *sl = c.sl;
  const double* vv = c.vv;
  double *vn0 = c.vn0, *jn = c.jn;
  for (Claimed r(c, 2); r.next();)
    for (int i = r.lo; i < r.hi; ++i) {
      double s = 0.0, s0 = 0.0;
      for (int k = off[i]; k < off[i + 1]; ++k) {
        const int e = sl[k] >> 2;
        s += vv[2 * e];
        s0 += vv[2 * e + 1];
      }
      vn0[i] = 0.25 * s0;
      jn[i] = s / s0;
    }
}

// Pass 3 (tets): volumetric factor q_e = V0 K (Jv - 1) / 4, and the
// volumetric energy when wanted.
inline void volumetric_factors(const ForcePass& c) {
  const int* tp = c.nodes;
  const double *jn = c.jn, *vv = c.vv;
  double *qv = c.q, *ev = c.energy;
  const double K = c.K;
  const bool want_e = c.want_e;
  for (Claimed r(c, 3); r.next();)
    for (int e = r.lo; e < r.hi; ++e) {
      const int* nd = tp + 4 * e;
      const double jv = 0.25 * (jn[nd[0]] + jn[nd[1]] + jn[nd[2]] + jn[nd[3]]);
      qv[e] = 0.25 * vv[2 * e + 1] * K * (jv - 1.0);
      if (want_e) ev[e] = 0.5 * vv[2 * e + 1] * K * (jv - 1.0) * (jv - 1.0);
    }
}

// Pass 4 (nodes): nodal pressure p_n = sum q_e / Vn0.
inline void nodal_pressures(const ForcePass& c) {
  const int *off = c.off, *sl = c.sl;
  const double *qv = c.q, *vn0 = c.vn0;
  double* pn = c.pn;
  for (Claimed r(c, 4); r.next();)
    for (int i = r.lo; i < r.hi; ++i) {
      double s = 0.0;
      for (int k = off[i]; k < off[i + 1]; ++k) s += qv[sl[k] >> 2];
      pn[i] = s / vn0[i];
    }
}

// inverse_cbrt (tet_mechanics.hpp) on kSub lanes, with the first guess's
// i / 3 done in double arithmetic, which vectorises; the guess is as good.
inline vd inverse_cbrt_vec(vd J) {
  const vi i = std::bit_cast<vi>(J);
  const vi i3 = __builtin_convertvector(__builtin_convertvector(i, vd) * (1.0 / 3.0), vi);
  vd y = std::bit_cast<vd>(static_cast<std::int64_t>(0x553ef0ff289dd796LL) - i3);
  constexpr double third = 1.0 / 3.0;
  for (int k = 0; k < 4; ++k) y = y * (4.0 - J * y * y * y) * third;
  return y;
}

// Corner forces of kSub tets from e0 (within one block; l0 = e0 mod kBlock)
// by the regular closed form dE/dA = V0 P M^T + pbar cof(A) / 6,
// M = (G Ahat)^-1, into out[kForceSlot e ...]; wdev[l] = V0 W_dev. Returns the bit
// mask (bit l of the block) of the lanes that fail its cheap regularity
// bound (their results are to be redone by irregular_tet_forces).
inline unsigned sub_block_forces(const ForcePass& c, int e0, int l0, const double* rb,
                                 double* wdev) {
  const double* pn = c.pn;
  const bool iso = c.iso;
  // Gathers: the tets' corner positions, nodal pressures, gm and V0.
  vd x[4][3], pbar, gm, V0;
  gather_corners(c.x4, c.nodes + 4 * e0, x);
  for (int j = 0; j < kSub; ++j) {
    const int e = e0 + j;
    const int* nd = c.nodes + 4 * e;
    pbar[j] = 0.25 * (pn[nd[0]] + pn[nd[1]] + pn[nd[2]] + pn[nd[3]]);
    gm[j] = c.gm[e];
    V0[j] = c.vv[2 * e + 1];
  }
  // a_rc = A(r, c): row r = coordinate, column c = edge.
  const vd a00 = x[1][0] - x[0][0];
  const vd a10 = x[1][1] - x[0][1];
  const vd a20 = x[1][2] - x[0][2];
  const vd a01 = x[2][0] - x[0][0];
  const vd a11 = x[2][1] - x[0][1];
  const vd a21 = x[2][2] - x[0][2];
  const vd a02 = x[3][0] - x[0][0];
  const vd a12 = x[3][1] - x[0][1];
  const vd a22 = x[3][2] - x[0][2];
  const vd g = 1.0 + c.amp * gm, ig = 1.0 / g, ig2 = ig * ig;
  const vd mu = c.muw * (1.0 - gm) + c.mug * gm;
  // T = M M^T, M = (G Ahat)^-1 = Ahat^-1 (I/g + (1 - 1/g) n n^T), Ahat^-1 n = w.
  const vd kw = iso ? vsplat(0.0) : 1.0 - ig2;
  const vd w0 = vload(rb + 6 * kBlock + l0);
  const vd w1 = vload(rb + 7 * kBlock + l0);
  const vd w2 = vload(rb + 8 * kBlock + l0);
  const vd t00 = ig2 * vload(rb + 0 * kBlock + l0) + kw * w0 * w0;
  const vd t01 = ig2 * vload(rb + 1 * kBlock + l0) + kw * w0 * w1;
  const vd t02 = ig2 * vload(rb + 2 * kBlock + l0) + kw * w0 * w2;
  const vd t11 = ig2 * vload(rb + 3 * kBlock + l0) + kw * w1 * w1;
  const vd t12 = ig2 * vload(rb + 4 * kBlock + l0) + kw * w1 * w2;
  const vd t22 = ig2 * vload(rb + 5 * kBlock + l0) + kw * w2 * w2;
  // B = A M M^T = F M^T.
  const vd b00 = a00 * t00 + a01 * t01 + a02 * t02;
  const vd b01 = a00 * t01 + a01 * t11 + a02 * t12;
  const vd b02 = a00 * t02 + a01 * t12 + a02 * t22;
  const vd b10 = a10 * t00 + a11 * t01 + a12 * t02;
  const vd b11 = a10 * t01 + a11 * t11 + a12 * t12;
  const vd b12 = a10 * t02 + a11 * t12 + a12 * t22;
  const vd b20 = a20 * t00 + a21 * t01 + a22 * t02;
  const vd b21 = a20 * t01 + a21 * t11 + a22 * t12;
  const vd b22 = a20 * t02 + a21 * t12 + a22 * t22;
  // cof(A) = d det(A) / dA: columns a1 x a2, a2 x a0, a0 x a1.
  const vd B00 = a11 * a22 - a21 * a12;
  const vd B10 = a21 * a02 - a01 * a22;
  const vd B20 = a01 * a12 - a11 * a02;
  const vd B01 = a12 * a20 - a22 * a10;
  const vd B11 = a22 * a00 - a02 * a20;
  const vd B21 = a02 * a10 - a12 * a00;
  const vd B02 = a10 * a21 - a20 * a11;
  const vd B12 = a20 * a01 - a00 * a21;
  const vd B22 = a00 * a11 - a10 * a01;
  // J = det A det M, I1 = tr(F F^T) = <A M M^T, A>.
  const vd detM = (iso ? ig2 * ig : ig2) * vload(rb + 9 * kBlock + l0);
  const vd J = (a00 * B00 + a10 * B10 + a20 * B20) * detM;
  const vd I1 = b00 * a00 + b01 * a01 + b02 * a02 + b10 * a10 + b11 * a11 + b12 * a12 + b20 * a20 +
                b21 * a21 + b22 * a22;
  const vi regular = (J > 0.0) & (400.0 * J * J >= I1 * I1);
  unsigned irregular = 0;
  for (int j = 0; j < kSub; ++j) irregular |= regular[j] ? 0u : (1u << (l0 + j));
  const vd Js = regular ? J : vsplat(1.0);
  const vd jm13 = inverse_cbrt_vec(Js);
  const vd jm23 = jm13 * jm13;
  // P = s1 F - s2 cof(F), and cof(F) M^T = det(M) cof(A), so
  // V0 P M^T + pbar cof(A) / 6 = V0 s1 B + (pbar / 6 - V0 s2 det M) cof(A).
  const vd s1 = mu * jm23, s2 = s1 * I1 / (3.0 * Js);
  const vd cb = V0 * s1, cc = pbar * (1.0 / 6.0) - V0 * s2 * detM;
  const vd D00 = cb * b00 + cc * B00;
  const vd D01 = cb * b01 + cc * B01;
  const vd D02 = cb * b02 + cc * B02;
  const vd D10 = cb * b10 + cc * B10;
  const vd D11 = cb * b11 + cc * B11;
  const vd D12 = cb * b12 + cc * B12;
  const vd D20 = cb * b20 + cc * B20;
  const vd D21 = cb * b21 + cc * B21;
  const vd D22 = cb * b22 + cc * B22;
  // Corner forces -dE/dx: node c + 1 gets -D(:, c), node 0 the row sums;
  // only D is stored (9 values per tet, columns), the gather forms the rest
  // (force_passes.hpp). The kSub tets' 9 values are consecutive in out: a
  // transpose.
  const vd o[9] = {D00, D10, D20, D01, D11, D21, D02, D12, D22};
  double* ob = c.out + kForceSlot * e0;
  for (int j = 0; j < kSub; ++j)
    for (int k = 0; k < kForceSlot; ++k) ob[kForceSlot * j + k] = o[k][j];
  const vd wd = V0 * (0.5 * mu * (I1 * jm23 - 3.0));
  std::memcpy(wdev + l0, &wd, sizeof wd);
  return irregular;
}

// Corner forces of block b (kBlock tets from b kBlock), kSub at a time.
inline unsigned block_forces(const ForcePass& c, int b, double* wdev) {
  const int e0 = b * kBlock;
  const double* rb = c.refb + kForceRefRows * e0;
  unsigned irregular = 0;
  for (int h = 0; h < kBlock; h += kSub) irregular |= sub_block_forces(c, e0 + h, h, rb, wdev);
  return irregular;
}

// Pass 5 (tets): corner forces, kBlock tets at a time with the regular
// closed form; tets that fail its regularity bound are redone one by one.
// Adds V0 W_dev to the tets' energies when wanted.
inline void corner_forces(const ForcePass& c) {
  const int nt = c.nt;
  double* ev = c.energy;
  const bool want_e = c.want_e;
  for (Claimed r(c, 5); r.next();)
    for (int b = r.lo; b < r.hi; ++b) {
      const int e0 = b * kBlock;
      double wdev[kBlock];  // V0 W_dev
      const unsigned irregular = block_forces(c, b, wdev);
      if (irregular)
        for (int l = 0; l < kBlock; ++l)
          if ((irregular >> l & 1u) && e0 + l < nt) irregular_tet_forces(c, e0 + l, l, wdev[l]);
      if (want_e)
        for (int l = 0; l < kBlock && e0 + l < nt; ++l) ev[e0 + l] += wdev[l];
    }
}

// Pass 6 (nodes): each node gathers its corner forces in incidence order:
// -D(:, c - 1) of the tet for corner c > 0, the row sums of D (summed in
// the order D(:, 0) + D(:, 1) + D(:, 2)) for corner 0. The vector builds
// hold (fx, fy, fz, -) in one 4-lane register and form both candidates
// for every incidence, keeping one by a blend: the corner is a coin toss
// per incidence, so a branch on it mispredicts a quarter of the time.
// Each lane sees the same additions in the same order as the scalar code.
inline void gather_forces(const ForcePass& c) {
  const int *off = c.off, *sl = c.sl;
  const double* out = c.out;
  double* fp = c.f;
  for (Claimed r(c, 6); r.next();)
    for (int i = r.lo; i < r.hi; ++i) {
#if FOLDKIT_FP_SUB == 1
      double fx = 0.0, fy = 0.0, fz = 0.0;
      for (int k = off[i]; k < off[i + 1]; ++k) {
        const int s = sl[k], corner = s & 3;
        const double* d = out + kForceSlot * (s >> 2);
        if (corner == 0) {
          fx += d[0] + d[3] + d[6];
          fy += d[1] + d[4] + d[7];
          fz += d[2] + d[5] + d[8];
        } else {
          const double* o = d + 3 * (corner - 1);
          fx -= o[0];
          fy -= o[1];
          fz -= o[2];
        }
      }
      fp[3 * i] = fx;
      fp[3 * i + 1] = fy;
      fp[3 * i + 2] = fz;
#else
      typedef double v4 __attribute__((vector_size(32)));
      typedef std::int64_t m4 __attribute__((vector_size(32)));
      auto load4 = [](const double* p) {
        v4 v;
        std::memcpy(&v, p, sizeof v);
        return v;
      };
      v4 f = {0.0, 0.0, 0.0, 0.0};
      for (int k = off[i]; k < off[i + 1]; ++k) {
        const int s = sl[k], corner = s & 3;
        const double* d = out + kForceSlot * (s >> 2);
        const v4 sum = (load4(d) + load4(d + 3)) + load4(d + 6);
        const v4 col = load4(d + 3 * (corner > 0 ? corner - 1 : 0));
        const m4 first = m4{} + (corner == 0 ? std::int64_t{-1} : std::int64_t{0});
        f = first ? f + sum : f - col;
      }
      fp[3 * i] = f[0];
      fp[3 * i + 1] = f[1];
      fp[3 * i + 2] = f[2];
#endif
    }
}

}  // namespace

long FOLDKIT_FP_ENTRY(const ForcePass& c, bool parallel) {
  long inverted = 0;
  // One parallel region; a barrier after each pass orders the passes (the
  // region's end follows the last).
#pragma omp parallel if (parallel)
  {
    padded_positions(c);
#pragma omp barrier
    tet_volumes(c, inverted);
#pragma omp barrier
    nodal_volumes(c);
#pragma omp barrier
    volumetric_factors(c);
#pragma omp barrier
    nodal_pressures(c);
#pragma omp barrier
    corner_forces(c);
#pragma omp barrier
    gather_forces(c);
  }
  return inverted;
}

}  // namespace foldkit
