#include "model/slab_onset.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/error.hpp"
#include "model/elastic_body.hpp"
#include "model/growth_model.hpp"
#include "model/simulation.hpp"
#include "model/tet10_body.hpp"

namespace foldkit {

namespace {
// c1 = (2 / Lx) int w cos(pi X / Lx) dX over the top profile (trapezoid);
// the top is the set of nodes of the y = min, z = max reference plane.
struct TopProfile {
  std::vector<int> nodes;  // sorted by X
  double x0 = 0, length = 1;
};

TopProfile top_profile(const Points& X) {
  const double ymin = X.col(1).minCoeff(), zmax = X.col(2).maxCoeff();
  const double tol = 1e-9 * (1.0 + std::fabs(zmax));
  TopProfile t;
  for (Eigen::Index i = 0; i < X.rows(); ++i)
    if (X(i, 1) < ymin + tol && X(i, 2) > zmax - tol) t.nodes.push_back(static_cast<int>(i));
  std::sort(t.nodes.begin(), t.nodes.end(), [&](int a, int b) { return X(a, 0) < X(b, 0); });
  if (t.nodes.size() < 3) throw Error("mode_growth: fewer than 3 top nodes");
  t.x0 = X(t.nodes.front(), 0);
  t.length = X(t.nodes.back(), 0) - t.x0;
  return t;
}

void cosine_and_mean(const TopProfile& t, const Points& X, const Points& x, double& c1,
                     double& mean) {
  c1 = 0.0;
  mean = 0.0;
  for (std::size_t k = 0; k + 1 < t.nodes.size(); ++k) {
    const int a = t.nodes[k], b = t.nodes[k + 1];
    const double dx = X(b, 0) - X(a, 0);
    const double wa = x(a, 2) - X(a, 2), wb = x(b, 2) - X(b, 2);
    const double ca = std::cos(std::numbers::pi * (X(a, 0) - t.x0) / t.length);
    const double cb = std::cos(std::numbers::pi * (X(b, 0) - t.x0) / t.length);
    c1 += 0.5 * dx * (wa * ca + wb * cb);
    mean += 0.5 * dx * (wa + wb);
  }
  c1 *= 2.0 / t.length;
  mean /= t.length;
}
}  // namespace

ModeGrowth mode_growth(const State& s, const ModelParams& p0, const ModeGrowthParams& m) {
  if (!(m.strain >= 0 && m.strain < 1)) throw Error("mode_growth: strain must be in [0, 1)");
  if (p0.thickening != 0) throw Error("mode_growth: thickening must be 0");
  if (!(m.duration > m.ramp && m.ramp > 0)) throw Error("mode_growth: need duration > ramp > 0");
  if (s.velocity_mask.rows() != s.X.rows()) throw Error("mode_growth: scene has no velocity_mask");
  ModelParams p = p0;
  const double gm0 = grey_matter_indicator(0.0, p.thickness_initial, 1.0);
  p.alpha = (1.0 / (1.0 - m.strain) - 1.0) / gm0;
  const bool quad = m.element == SlabElement::Quadratic;

  // Nodes, masks and the element of the chosen kind.
  Points X = s.X, vmask = s.velocity_mask;
  Eigen::VectorXd y = s.y;
  Tet10Mesh q10;
  if (quad) {
    q10 = tet10_mesh(s.X, s.tets);
    const Eigen::Index nv = s.X.rows(), nn = q10.X.rows();
    X = q10.X;
    vmask.conservativeResize(nn, 3);
    y.conservativeResize(nn);
    for (Eigen::Index e = 0; e < q10.tets.rows(); ++e)
      for (int k = 0; k < 6; ++k) {
        const int a = q10.tets(e, kTet10Edge[k][0]), b = q10.tets(e, kTet10Edge[k][1]);
        const int mid = q10.tets(e, 4 + k);
        // An edge node is held where both corners are (bottom, roller, y).
        vmask.row(mid) = vmask.row(a).cwiseMax(vmask.row(b));
        y[mid] = 0.5 * (s.y[a] + s.y[b]);
      }
    (void)nv;
  }
  const Eigen::Index nv = X.rows();
  const TopProfile top = top_profile(X);

  // Two runs side by side: the base state (unseeded) and the seeded one;
  // their difference is the perturbation of the base state, free of the
  // base state's own (static) non-uniformity near the roller ends.
  // Seed: w = A cos(pi X / Lx) exp(-pi depth / Lx), the decay of the mode.
  Points x[2] = {X, X}, v[2] = {Points::Zero(nv, 3), Points::Zero(nv, 3)}, f(nv, 3);
  const double zmax = X.col(2).maxCoeff();
  for (Eigen::Index i = 0; i < nv; ++i)
    x[1](i, 2) += vmask(i, 2) * m.seed *
                  std::cos(std::numbers::pi * (X(i, 0) - top.x0) / top.length) *
                  std::exp(-std::numbers::pi * (zmax - X(i, 2)) / top.length);

  std::unique_ptr<ElasticBody> lin;
  std::unique_ptr<Tet10Body> qb;
  if (quad)
    qb = std::make_unique<Tet10Body>(X, q10.tets, s.tet_normal, y, s.growth_mask, p);
  else
    lin = std::make_unique<ElasticBody>(X, s.tets, s.tet_normal, y, s.growth_mask, p);

  const double dt = time_step(p, quad ? 0.5 * s.mesh_spacing : s.mesh_spacing);
  const long steps = static_cast<long>(std::ceil(m.duration / dt));
  const double limit = kMaxStepFraction * s.mesh_spacing * (quad ? 0.5 : 1.0);
  std::vector<double> ts, lc;
  const long every = std::max(1L, steps / 2000);
  std::vector<double> vq;
  ModeGrowth r;
  double c1[2] = {0, 0}, mean[2] = {0, 0};
  for (long n = 0; n < steps; ++n) {
    const double time = static_cast<double>(n) * dt;
    const double tg = std::min(1.0, time / m.ramp);  // growth's model time
    for (int run = m.subtract_base ? 0 : 1; run < 2; ++run) {
      long inv = 0;
      const std::vector<double>* V0;
      if (quad) {
        qb->forces(x[run], tg, f, &inv);
        if (run == 0 || !m.subtract_base) vq = qb->lumped_volume0(tg);
        V0 = &vq;
      } else {
        inv = lin->forces(x[run], tg, f);
        V0 = &lin->nodal_volume0();
      }
      r.inverted = std::max(r.inverted, inv);
      double vmax2 = 0.0;
      Points &xr = x[run], &vr = v[run];
      for (Eigen::Index i = 0; i < nv; ++i) {
        const double Vi = (*V0)[static_cast<std::size_t>(i)];
        const double inv_m = 1.0 / (p.density * Vi);
        double s2 = 0.0;
        for (int c = 0; c < 3; ++c) {
          double vc = vr(i, c) + (f(i, c) - p.damping * Vi * vr(i, c)) * inv_m * dt;
          vc *= vmask(i, c);
          vr(i, c) = vc;
          xr(i, c) += vc * dt;
          s2 += vc * vc;
        }
        vmax2 = std::max(vmax2, s2);
      }
      if (!(std::sqrt(vmax2) * dt <= limit))
        throw Error("mode_growth: dynamics unstable at step " + std::to_string(n) +
                    " (try a smaller dt scale)");
    }
    if ((n + 1) % every == 0 && time >= m.duration * (2.0 / 3.0)) {
      for (int run = 0; run < 2; ++run) cosine_and_mean(top, X, x[run], c1[run], mean[run]);
      ts.push_back(time + dt);
      lc.push_back(std::log(std::fabs(c1[1] - c1[0]) + 1e-300));
    }
  }
  for (int run = 0; run < 2; ++run) cosine_and_mean(top, X, x[run], c1[run], mean[run]);
  r.c1 = c1[1] - c1[0];
  r.thickening = mean[m.subtract_base ? 0 : 1];
  r.steps = steps;
  // Least-squares slope of ln|c1| over the last third of the run, where the
  // faster components of the seed have decayed and the slowest mode remains.
  const double nm = static_cast<double>(ts.size());
  if (nm < 4) throw Error("mode_growth: run too short to fit a growth rate");
  double st = 0, sl = 0, stt = 0, stl = 0;
  for (std::size_t k = 0; k < ts.size(); ++k) {
    st += ts[k];
    sl += lc[k];
    stt += ts[k] * ts[k];
    stl += ts[k] * lc[k];
  }
  r.rate = (nm * stl - st * sl) / (nm * stt - st * st);
  return r;
}

double increasing_root(const std::function<double(double)>& f, double x0, double x1, double tol,
                       int max_evals, int* evals) {
  int n = 0;
  double f0 = f(x0), f1 = f(x1);
  n = 2;
  for (int k = 0; k < 8 && f0 > 0 && f1 > 0 && n < max_evals; ++k, ++n) {
    const double d = x1 - x0;
    x1 = x0;
    f1 = f0;
    x0 -= d;
    f0 = f(x0);
  }
  for (int k = 0; k < 8 && f0 < 0 && f1 < 0 && n < max_evals; ++k, ++n) {
    const double d = x1 - x0;
    x0 = x1;
    f0 = f1;
    x1 += d;
    f1 = f(x1);
  }
  if (evals) *evals = n;
  if ((f0 > 0) == (f1 > 0)) return f0 > 0 ? x0 : x1;  // no bracket: best end
  int side = 0;
  double xr = x0 - f0 * (x1 - x0) / (f1 - f0);
  while (x1 - x0 > tol && n < max_evals) {
    xr = x0 - f0 * (x1 - x0) / (f1 - f0);
    const double fr = f(xr);
    ++n;
    if (fr < 0) {
      x0 = xr;
      f0 = fr;
      if (side == -1) f1 *= 0.5;
      side = -1;
    } else {
      x1 = xr;
      f1 = fr;
      if (side == 1) f0 *= 0.5;
      side = 1;
    }
  }
  if (evals) *evals = n;
  return x0 - f0 * (x1 - x0) / (f1 - f0);
}

}  // namespace foldkit
