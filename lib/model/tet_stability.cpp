#include "model/tet_stability.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace foldkit {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kFace[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};

// The minima over a run of tets, combined in tet order.
struct TetMinima {
  double altitude = kInf;
  Eigen::Index worst_tet = -1;
  double edge2 = kInf;  // squared shortest edge (sqrt is monotone: the root comes at the end)
  double volume = kInf;
  Eigen::Index nonpositive = 0;

  // m covers later tets than *this: an equal altitude keeps the earlier tet,
  // as one pass in tet order does.
  void merge(const TetMinima& m) {
    if (m.altitude < altitude) {
      altitude = m.altitude;
      worst_tet = m.worst_tet;
    }
    edge2 = std::min(edge2, m.edge2);
    volume = std::min(volume, m.volume);
    nonpositive += m.nonpositive;
  }
};

// Tet t with corners p: adds it to the minima and returns its signed volume;
// area[4] gets the areas of the faces opposite each corner (left unset for a
// skipped tet).
double tet_terms(const Eigen::Vector3d (&p)[4], Eigen::Index t, bool skip_nonpositive, TetMinima& m,
                 double* area) {
  const double vol = (p[1] - p[0]).dot((p[2] - p[0]).cross(p[3] - p[0])) / 6.0;
  if (skip_nonpositive && !(vol > 0)) {
    ++m.nonpositive;
    m.volume = std::min(m.volume, vol);
    return vol;
  }
  double amax = 0;
  for (int k = 0; k < 4; ++k) {
    const auto& f = kFace[k];  // the face opposite vertex k
    area[k] = 0.5 * (p[f[1]] - p[f[0]]).cross(p[f[2]] - p[f[0]]).norm();
    amax = std::max(amax, area[k]);
  }
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) m.edge2 = std::min(m.edge2, (p[j] - p[i]).squaredNorm());
  // A flat or inverted tet has altitude 0 (as unstable as a flat one;
  // orientation is reported by min_volume). NaN coordinates count as worst.
  double h = amax > 0 ? 3.0 * std::max(vol, 0.0) / amax : 0.0;
  if (std::isnan(h)) h = 0.0;
  if (h < m.altitude) {
    m.altitude = h;
    m.worst_tet = t;
  }
  m.volume = std::min(m.volume, vol);
  m.nonpositive += !(vol > 0);
  return vol;
}

// Node n's nodal length from its sums, or -1 for a node used by no tet.
double nodal_length(bool flat, double vn, double stiff) {
  if (!flat && !(stiff > 0)) return -1.0;
  return flat ? 0.0 : std::sqrt(vn / stiff);
}

// The nodal minimum over lengths in node order (NaN counts as 0, the last
// NaN names the node), into r.
void nodal_minimum(double h, std::size_t n, TetStability& r) {
  if (h == -1.0) return;
  if (h < r.min_nodal_length || std::isnan(h)) {
    r.min_nodal_length = std::isnan(h) ? 0.0 : h;
    r.worst_node = static_cast<Eigen::Index>(n);
  }
}

void finish(const TetMinima& m, TetStability& r) {
  r.min_altitude = m.altitude;
  r.worst_tet = m.worst_tet;
  r.min_edge = std::sqrt(m.edge2);
  r.min_volume = m.volume;
  r.nonpositive = m.nonpositive;
}

}  // namespace

TetStability tet_stability(const Points& X, const Tets& T, bool skip_nonpositive) {
  TetStabilityScratch scratch;
  return tet_stability(X, T, scratch, skip_nonpositive);
}

TetStability tet_stability(const Points& X, const Tets& T, TetStabilityScratch& scratch,
                           bool skip_nonpositive) {
  if (T.rows() == 0) throw Error("tet stability: no tetrahedra");
  const Eigen::Index nt = T.rows(), nv = X.rows();
  constexpr Eigen::Index kChunk = 4096;
  const Eigen::Index nchunks = (nt + kChunk - 1) / kChunk;
  // Per tet: vol / 4, then the four corners' area^2 / (9 vol) (NaN marks a
  // tet with vol <= 0), computed in parallel with the serial pass's
  // expressions.
  scratch.terms.resize(5 * static_cast<std::size_t>(nt));
  std::vector<TetMinima> part(static_cast<std::size_t>(nchunks));
  double* terms = scratch.terms.data();
  bool bad_index = false;
#pragma omp parallel for schedule(static) if (nchunks > 1) reduction(|| : bad_index)
  for (Eigen::Index c = 0; c < nchunks; ++c) {
    TetMinima& m = part[static_cast<std::size_t>(c)];
    for (Eigen::Index t = c * kChunk; t < std::min(nt, (c + 1) * kChunk); ++t) {
      Eigen::Vector3d p[4];
      for (int k = 0; k < 4; ++k) {
        const int i = T(t, k);
        if (i < 0 || i >= nv) {
          bad_index = true;
          p[k].setZero();
        } else {
          p[k] = X.row(i).transpose();
        }
      }
      double area[4];
      const double vol = tet_terms(p, t, skip_nonpositive, m, area);
      double* out = terms + 5 * t;
      if (!(vol > 0)) {
        out[0] = std::numeric_limits<double>::quiet_NaN();
        continue;
      }
      out[0] = vol / 4.0;
      for (int k = 0; k < 4; ++k) out[1 + k] = area[k] * area[k] / (9.0 * vol);
    }
  }
  if (bad_index)
    for (Eigen::Index t = 0; t < nt; ++t)
      for (int k = 0; k < 4; ++k)
        if (T(t, k) < 0 || T(t, k) >= nv)
          throw Error("tet " + std::to_string(t) + ": vertex index " + std::to_string(T(t, k)) +
                      " out of range");
  TetMinima m;
  for (const TetMinima& pm : part) m.merge(pm);
  // The sums in tet order, as the serial pass adds them (a gather by node
  // would read the per-tet terms at random and cost more than it saves).
  scratch.vn.assign(static_cast<std::size_t>(nv), 0.0);
  scratch.stiff.assign(static_cast<std::size_t>(nv), 0.0);
  scratch.flat.assign(static_cast<std::size_t>(nv), 0);
  double* vn = scratch.vn.data();
  double* stiff = scratch.stiff.data();
  char* flat = scratch.flat.data();
  for (Eigen::Index t = 0; t < nt; ++t) {
    const double* in = terms + 5 * t;
    if (std::isnan(in[0])) {
      if (!skip_nonpositive)
        for (int k = 0; k < 4; ++k) flat[T(t, k)] = 1;
      continue;
    }
    for (int k = 0; k < 4; ++k) {
      const int n = T(t, k);
      vn[n] += in[0];
      stiff[n] += in[1 + k];
    }
  }
  TetStability r;
  r.min_nodal_length = kInf;
  finish(m, r);
  for (std::size_t n = 0; n < static_cast<std::size_t>(nv); ++n)
    nodal_minimum(nodal_length(flat[n] != 0, vn[n], stiff[n]), n, r);
  return r;
}

double cfl_dt_scale(double h, double a, const ModelParams& p) {
  const double mu = std::max(p.mu_grey, p.mu_white);
  return (h / a) / (0.05 * std::sqrt((p.bulk + 4.0 / 3.0 * mu) / p.bulk));
}

DtScaleBounds dt_scale_bounds(const TetStability& st, double a, const ModelParams& p) {
  DtScaleBounds b;
  const double h_eff = a * std::pow(std::max(st.min_altitude, 0.0) / a, kAltitudeExponent);
  const double altitude = kUnstableOverAltitudeCfl * cfl_dt_scale(h_eff, a, p);
  const double nodal = cfl_dt_scale(st.min_nodal_length, a, p);
  b.refuse = std::max(kUnstableOverNodalCfl * nodal, altitude);
  b.estimate = std::min(kStableOverNodalCfl * nodal, 0.5 * altitude);
  return b;
}

}  // namespace foldkit
