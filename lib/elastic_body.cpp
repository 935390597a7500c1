#include "elastic_body.hpp"

#include "error.hpp"
#include "growth_model.hpp"

namespace foldkit {

ElasticBody::ElasticBody(const Points& X, const Tets& tets, const Points& normal,
                         const Eigen::VectorXd& y, const Eigen::VectorXd& mask,
                         const ModelParams& params, bool isotropic_growth)
    : nv_(X.rows()),
      nt_(tets.rows()),
      tets_(tets),
      ref_(tet_reference(X, tets, normal, y, mask)),
      inc_(incidence(tets, X.rows())),
      p_(params),
      iso_(isotropic_growth) {
  vv_.resize(2 * nt_);
  gm_.resize(nt_);
  q_.resize(nt_);
  energy_.resize(nt_);
  jn_.resize(nv_);
  vn0_.resize(nv_);
  pn_.resize(nv_);
  slots_.resize(12 * nt_);
}

namespace {
constexpr int kParallelMinTets = 4096;
inline Eigen::Vector3d row(const double* x, int i) {
  return Eigen::Vector3d(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
}
}  // namespace

long ElasticBody::forces(const Points& x, double t, Points& f, double* energy) {
  if (x.rows() != nv_) throw Error("ElasticBody::forces: position count mismatch");
  const double H = cortical_thickness(p_, t), amp = growth_amplitude(p_, t);
  const double K = p_.bulk, mug = p_.mu_grey, muw = p_.mu_white;
  const double* xp = x.data();
  const int* tp = tets_.data();
  const int nt = static_cast<int>(nt_), nv = static_cast<int>(nv_);
  const bool want_e = energy != nullptr;
  long inverted = 0;
  // Threads only pay off on real meshes; tiny test meshes run serially.
  const bool par = nt >= kParallelMinTets;

  const int* off = inc_.offset.data();
  const int* sl = inc_.slots.data();
  double* out = slots_.data();
  f.resize(nv_, 3);
  double* fp = f.data();
  // One parallel region; the implicit barrier after each loop orders the
  // passes.
#pragma omp parallel if (par)
  {
    // Pass 1 (tets): current and grown reference volumes, gm.
#pragma omp for schedule(static) reduction(+ : inverted)
    for (int e = 0; e < nt; ++e) {
      const int* nd = tp + 4 * e;
      const Eigen::Vector3d x0 = row(xp, nd[0]);
      const Eigen::Vector3d a0 = row(xp, nd[1]) - x0, a1 = row(xp, nd[2]) - x0,
                            a2 = row(xp, nd[3]) - x0;
      const double det = a0.dot(a1.cross(a2));
      vv_[2 * e] = det / 6.0;
      const double gm = grey_matter_indicator(ref_.ybar[e], H, ref_.mask[e]);
      const double g = tangential_growth(amp, gm);
      vv_[2 * e + 1] = (iso_ ? g * g * g : g * g) * ref_.volume[e];
      gm_[e] = gm;
      if (!(det > 0.0)) ++inverted;
    }

    // Pass 2 (nodes): nodal volume ratios and grown reference volumes.
#pragma omp for schedule(static)
    for (int i = 0; i < nv; ++i) {
      double s = 0.0, s0 = 0.0;
      for (int k = off[i]; k < off[i + 1]; ++k) {
        const int e = sl[k] >> 2;
        s += vv_[2 * e];
        s0 += vv_[2 * e + 1];
      }
      vn0_[i] = 0.25 * s0;
      jn_[i] = s / s0;
    }

    // Pass 3 (tets): volumetric factor q_e = V0 K (Jv - 1) / 4.
#pragma omp for schedule(static)
    for (int e = 0; e < nt; ++e) {
      const int* nd = tp + 4 * e;
      const double jv = 0.25 * (jn_[nd[0]] + jn_[nd[1]] + jn_[nd[2]] + jn_[nd[3]]);
      q_[e] = 0.25 * vv_[2 * e + 1] * K * (jv - 1.0);
      if (want_e) energy_[e] = 0.5 * vv_[2 * e + 1] * K * (jv - 1.0) * (jv - 1.0);
    }

    // Pass 4 (nodes): nodal pressure p_n = sum q_e / Vn0.
#pragma omp for schedule(static)
    for (int i = 0; i < nv; ++i) {
      double s = 0.0;
      for (int k = off[i]; k < off[i + 1]; ++k) s += q_[sl[k] >> 2];
      pn_[i] = s / vn0_[i];
    }

    // Pass 5 (tets): dE/dA = V0 P M^T + pbar cof(A) / 6, M = (G Ahat)^-1.
#pragma omp for schedule(static)
    for (int e = 0; e < nt; ++e) {
      const int* nd = tp + 4 * e;
      const double pbar = 0.25 * (pn_[nd[0]] + pn_[nd[1]] + pn_[nd[2]] + pn_[nd[3]]);
      const Eigen::Vector3d x0 = row(xp, nd[0]);
      Eigen::Matrix3d A;
      A.col(0) = row(xp, nd[1]) - x0;
      A.col(1) = row(xp, nd[2]) - x0;
      A.col(2) = row(xp, nd[3]) - x0;
      const double gm = gm_[e];
      const double g = tangential_growth(amp, gm), ig = 1.0 / g;
      const double mu = muw * (1.0 - gm) + mug * gm;
      const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> Ai(
          &ref_.ahat_inv[9 * e]);
      Eigen::Matrix3d M;
      if (iso_) {
        M = ig * Ai;
      } else {
        const Eigen::Map<const Eigen::Vector3d> w(&ref_.w[3 * e]), n(&ref_.n[3 * e]);
        // (G Ahat)^-1 = Ahat^-1 G^-1, G^-1 = I/g + (1 - 1/g) n n^T.
        M = ig * Ai + ((1.0 - ig) * w) * n.transpose();
      }
      const Eigen::Matrix3d F = A * M;
      Eigen::Matrix3d P;
      const double W = deviatoric_energy_stress(F, mu, P);
      Eigen::Matrix3d cofA;
      cofA.col(0) = A.col(1).cross(A.col(2));
      cofA.col(1) = A.col(2).cross(A.col(0));
      cofA.col(2) = A.col(0).cross(A.col(1));
      const Eigen::Matrix3d D = vv_[2 * e + 1] * (P * M.transpose()) + (pbar / 6.0) * cofA;
      double* o = out + 12 * e;
      const Eigen::Vector3d s = D.col(0) + D.col(1) + D.col(2);
      for (int c = 0; c < 3; ++c) {
        o[c] = s[c];
        o[3 + c] = -D(c, 0);
        o[6 + c] = -D(c, 1);
        o[9 + c] = -D(c, 2);
      }
      if (want_e) energy_[e] += vv_[2 * e + 1] * W;
    }

    // Pass 6 (nodes): gather corner forces.
#pragma omp for schedule(static)
    for (int i = 0; i < nv; ++i) {
      double fx = 0.0, fy = 0.0, fz = 0.0;
      for (int k = off[i]; k < off[i + 1]; ++k) {
        const double* o = out + 3 * sl[k];
        fx += o[0];
        fy += o[1];
        fz += o[2];
      }
      fp[3 * i] = fx;
      fp[3 * i + 1] = fy;
      fp[3 * i + 2] = fz;
    }

  }  // omp parallel

  if (want_e) {
    double s = 0.0;
    for (int e = 0; e < nt; ++e) s += energy_[e];
    *energy = s;
  }
  return inverted;
}

}  // namespace foldkit
