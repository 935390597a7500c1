// The elastic energy of the growing brain and its exact gradient
// (docs/design.md section 4, "Mechanics"):
//
//   E(x; t) = sum_e V0_e [ W_dev(F_e) + K/2 (Jv_e - 1)^2 ]
//
//   V0_e   grown reference volume det(G_e) Vref_e
//   F_e    A_e (G_e Ahat_e)^-1, W_dev from tet_mechanics.hpp (with its
//          inversion-safe extension)
//   Jv_e   mean of J_n = Vn / Vn0 over the tet's 4 nodes (anti-locking):
//          Vn  = sum over incident tets of det(A_e)/24   (current)
//          Vn0 = sum over incident tets of V0_e / 4      (grown reference)
//   mu_e   mu_white (1 - gm_e) + mu_grey gm_e, gm_e and G_e from
//          growth_model.hpp at time t.
//
// forces() returns f = -dE/dx exactly (the nodal coupling of Jv included).
// Assembly is deterministic for any thread count: each tet writes its four
// corner values to its own slots, each node gathers its slots in the fixed
// order of an Incidence list.
#pragma once
#include <array>
#include <vector>

#include "core/simd_path.hpp"
#include "core/work_claims.hpp"
#include "mesh/incidence.hpp"
#include "mesh/mesh.hpp"
#include "model/force_passes.hpp"
#include "model/state.hpp"
#include "model/tet_mechanics.hpp"

namespace foldkit {

class ElasticBody {
 public:
  // X #V x 3 reference positions, tets #T x 4 (positive), normal #T x 3 unit
  // tet normals, y #V distance to surface, mask #T growth mask; model units.
  // isotropic_growth replaces G by g I (det g^3): a test hook for the
  // stress-free isotropic growth check.
  ElasticBody(const Points& X, const Tets& tets, const Points& normal, const Eigen::VectorXd& y,
              const Eigen::VectorXd& mask, const ModelParams& params,
              bool isotropic_growth = false);

  // f (#V x 3, resized) = -dE/dx at positions x (#V x 3) and time t.
  // Returns the number of tets with det(A) <= 0 (inverted or flat). When
  // energy is not null, *energy = E (summed in a fixed order).
  long forces(const Points& x, double t, Points& f, double* energy = nullptr);

  // Vn0 of every node at the t of the last forces() call (#V, model units^3).
  const std::vector<double>& nodal_volume0() const { return vn0_; }
  Eigen::Index num_points() const { return nv_; }
  Eigen::Index num_tets() const { return nt_; }

  // The instruction set of the force passes (force_passes.hpp): simd_path()
  // (FOLDKIT_SIMD) unless set; set_simd_path throws Error if the CPU lacks it.
  SimdPath simd() const { return path_; }
  void set_simd_path(SimdPath p);

 private:
  static constexpr int kLanes = 8;
  Eigen::Index nv_, nt_, ntp_;  // ntp_: nt_ rounded up to whole blocks
  Tets tets_;
  Incidence inc_;
  ModelParams p_;
  bool iso_;
  SimdPath path_;
  // Tets are processed in blocks of kLanes (vectorised across tets); the
  // last block is padded with copies of the last tet, whose results are
  // never gathered.
  // per tet (ntp_): the 4 node indices; reference volume, ybar, mask
  std::vector<int> nodes_;
  std::vector<double> vref_, ybar_, gr_;
  // per block, rows of kLanes: S = Ahat^-1 Ahat^-T (6: 00 01 02 11 12 22),
  // w (3), 1 / det(Ahat) (1). With M = (G Ahat)^-1, M M^T =
  // S / g^2 + (1 - 1/g^2) w w^T, so the kernel never forms M or F.
  std::vector<double> refb_;
  // per tet: Ahat^-1 (9, row-major) and n (3), for the scalar fallback only
  std::vector<double> fallback_;
  // per tet: (current volume, grown reference volume) interleaved, since
  // the nodal gather reads both; gm; volumetric factor q; energy
  std::vector<double> vv_, gm_, q_, energy_;
  // per node: J_n, Vn0, pressure p_n
  std::vector<double> jn_, vn0_, pn_;
  std::vector<double> x4_;  // #V x 4: positions padded for vector loads
  std::vector<double>
      slots_;  // kForceSlot #Tp + kForceSlotPad: D = dE/dA per tet (force_passes.hpp)
  std::array<WorkClaims, kForceLoops> claims_;  // the passes' loop claims
};

}  // namespace foldkit
