// Element-size limits of grow's explicit time step: the thinnest tet and node
// of a reference mesh, and the dt-scale a CFL estimate allows for them
// (results/stability/grow.md has the measurements behind the constants).
//
// Altitude of a tet: 3 V / A_max, V its volume and A_max its largest face
// area, i.e. the smallest of its four vertex-to-opposite-face heights. It is
// small for every bad shape (sliver, cap, needle, wedge), where the shortest
// edge misses slivers and caps.
//
// Nodal CFL length of node i: h_i = sqrt(Vn_i / S_i), Vn_i = sum_e V_e / 4
// (grow's lumped mass is rho Vn_i) and S_i = sum_e V_e / h_ei^2 over the
// incident tets, h_ei the altitude of tet e from node i (|grad N_i| = 1 /
// h_ei). The diagonal stiffness of node i is at most (K + 4/3 mu) S_i, so
// its linear frequency is at most c / h_i: a thin tet raises S_i by ~ A / h
// but barely changes Vn_i, so in this estimate a lone sliver costs
// sqrt(h / a) of the time step, not h / a (measured: even less, below).
//
// CFL estimate: dt_cfl = h / c, c = sqrt((K + 4/3 mu) / rho) the P-wave
// speed, mu the larger of mu_grey and mu_white. With grow's
// dt = 0.05 dt_scale sqrt(rho a^2 / K) the dt-scale at which dt = dt_cfl is
// (h / a) / (0.05 sqrt((K + 4/3 mu) / K)), 17.5 h / a for the default
// constants.
#pragma once
#include <Eigen/Core>

#include <vector>

#include "mesh/mesh.hpp"
#include "model/model_params.hpp"

namespace foldkit {

// Bounds on the stable dt-scale, fitted to the largest stable dt-scale
// measured on 15 meshes (results/stability/grow.md: the default brain at
// spacings 0.2, 0.08 and 0.05, with and without sliver removal, with one tet
// flattened to 1e-2, 1e-3 and 1e-4 a; Tallinen's sphere5.mesh and
// brain_simp_red.mesh; a cube grid with one tet flattened to 1 ... 1e-6 a;
// grow 22 -> 26 or 30 GW). Two regimes: the linear one follows the nodal
// CFL dt-scale (measured limits 2.1 to 5.2 times it while the thinnest tet
// is above 1e-4 a), but a very flat tet's stiff mode saturates once it flips,
// so its cost levels off at about (h_min / a)^0.2 (measured limits 0.5 to
// 0.97 times 1.26 cfl_dt_scale(a (h_min / a)^0.2), except where the nodal
// term is the larger).
//  - refuse: above the larger of 6 times the nodal CFL dt-scale and
//    1.26 cfl_dt_scale(a (h_min / a)^0.2) every measured run blew up.
//  - estimate: the smaller of 3 times the nodal CFL dt-scale and half the
//    altitude bound; no measured limit was below it.
constexpr double kAltitudeExponent = 0.2;
constexpr double kUnstableOverAltitudeCfl = 1.26;
constexpr double kUnstableOverNodalCfl = 6.0;
constexpr double kStableOverNodalCfl = 3.0;

struct TetStability {
  double min_altitude = 0;       // smallest tet altitude 3 V / A_max, model units
  Eigen::Index worst_tet = -1;   // the tet (row of T) where it is attained
  double min_edge = 0;           // shortest tet edge, model units
  double min_volume = 0;         // smallest signed tet volume, model units^3
  Eigen::Index nonpositive = 0;  // tets with volume <= 0
  double min_nodal_length = 0;   // smallest nodal CFL length h_i, model units
  Eigen::Index worst_node = -1;  // the node (row of X) where it is attained
};

// X #V by 3 reference positions (model units), T #T by 4 vertex indices.
// The tets' terms, then their sums per node in tet order (deterministic).
// Nodes used by no tet are skipped; a flat or inverted tet gives altitude
// and nodal length 0. Throws Error when T is empty or an index is out of
// range. skip_nonpositive (for a deformed mesh, X = current positions):
// tets with volume <= 0 are counted in `nonpositive` and otherwise ignored,
// since the inversion-safe branch gives them a restoring force of bounded
// slope (docs/design.md section 4.6), not the unbounded stiffness of a flat
// tet in this estimate.
TetStability tet_stability(const Points& X, const Tets& T, bool skip_nonpositive = false);

// Working arrays of the form below, kept between calls so that a call on a
// large mesh allocates nothing: per tet vol / 4 and its corners' V / h^2
// terms (5 #T), per node the sums and a flat flag (#V each).
struct TetStabilityScratch {
  std::vector<double> terms, vn, stiff;
  std::vector<char> flat;
};

// The same, with its working arrays kept in scratch; grow's deformed-mesh
// bound, computed at every sub-stepped base step. The tets are processed in
// parallel (fixed chunks of tets, minima merged in tet order), the nodal
// sums added in tet order: the same bits for any thread count.
TetStability tet_stability(const Points& X, const Tets& T, TetStabilityScratch& scratch,
                           bool skip_nonpositive = false);

// The dt-scale at which grow's dt equals the CFL limit h / c of a length h
// (model units) in a mesh of spacing a (model units).
double cfl_dt_scale(double h, double a, const ModelParams& p);

struct DtScaleBounds {
  double estimate = 0;  // largest dt-scale expected to be stable
  double refuse = 0;    // above this every measured run blew up
};
// a: mesh spacing, model units.
DtScaleBounds dt_scale_bounds(const TetStability& st, double a, const ModelParams& p);

}  // namespace foldkit
