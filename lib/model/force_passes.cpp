#include "model/force_passes.hpp"

#include <Eigen/Core>

#include "model/growth_model.hpp"
#include "model/tet_mechanics.hpp"

namespace foldkit {

void prepare_force_claims(WorkClaims* claims, int nt, int nv, int nb, int threads) {
  for (int k = 0; k < kForceLoops; ++k) {
    const bool nodes = k % 2 == 0;  // passes 0, 2, 4, 6 run over nodes
    if (nodes)
      claims[k].reset(nv, threads, kForceNodeChunk);
    else if (k == 3)
      claims[k].reset(nt, threads, kForceNodeChunk);  // the volumetric pass: tets
    else
      claims[k].reset(nb, threads, kForceBlockChunk);
  }
}

long run_force_passes(const ForcePass& c, bool parallel, SimdPath path) {
  switch (path) {
    case SimdPath::avx512:
      return force_passes_avx512(c, parallel);
    case SimdPath::avx2:
      return force_passes_avx2(c, parallel);
    default:
      return force_passes_scalar(c, parallel);
  }
}

// Corner forces of tet e (lane l of its block) by the general, inversion-
// safe stress of tet_mechanics.hpp; wdev_l = V0 W_dev.
void irregular_tet_forces(const ForcePass& c, int e, int l, double& wdev_l) {
  const double* xp = c.x;
  const int* nd = c.nodes + 4 * e;
  const double* rb = c.refb + kForceRefRows * (e - l);
  const Eigen::Vector3d x0(xp[3 * nd[0]], xp[3 * nd[0] + 1], xp[3 * nd[0] + 2]);
  Eigen::Matrix3d A, M;
  for (int cc = 0; cc < 3; ++cc)
    for (int r = 0; r < 3; ++r) A(r, cc) = xp[3 * nd[cc + 1] + r] - x0[r];
  const double gm = c.gm[e];
  const double ig = 1.0 / tangential_growth(c.amp, gm);
  const double mu = c.muw * (1.0 - gm) + c.mug * gm;
  const double c1 = c.iso ? 0.0 : 1.0 - ig;
  const double* fb = &c.fallback[12 * e];
  for (int r = 0; r < 3; ++r)
    for (int cc = 0; cc < 3; ++cc)
      M(r, cc) = ig * fb[3 * r + cc] + c1 * rb[(6 + r) * kForceBlock + l] * fb[9 + cc];
  const Eigen::Matrix3d F = A * M;
  Eigen::Matrix3d P;
  const double W = deviatoric_energy_stress(F, mu, P);
  const double* pn = c.pn;
  const double pbar = 0.25 * (pn[nd[0]] + pn[nd[1]] + pn[nd[2]] + pn[nd[3]]);
  Eigen::Matrix3d cofA;
  cofA.col(0) = A.col(1).cross(A.col(2));
  cofA.col(1) = A.col(2).cross(A.col(0));
  cofA.col(2) = A.col(0).cross(A.col(1));
  const Eigen::Matrix3d D = c.vv[2 * e + 1] * (P * M.transpose()) + (pbar / 6.0) * cofA;
  double* o = c.out + kForceSlot * e;
  for (int cc = 0; cc < 3; ++cc)
    for (int r = 0; r < 3; ++r) o[3 * cc + r] = D(r, cc);
  wdev_l = c.vv[2 * e + 1] * W;
}

}  // namespace foldkit
