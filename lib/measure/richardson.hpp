// Discretisation error of a measure from a ladder of mesh refinements:
// observed order of convergence, Richardson extrapolation and the grid
// convergence index (GCI) of the finest mesh, after Roache (1994) and the
// procedure of Celik et al. (2008) for refinement ratios that differ from one
// pair of meshes to the next (docs/design.md section 5.11).
//
// A measure phi(h) of a mesh of representative size h (model units, or
// N^(-1/3) for a 3D mesh of N cells) is assumed to behave as
// phi(h) = phi_0 + C h^p for small h. Three meshes h1 < h2 < h3 give p, and
// with it phi_0 and an error band about the finest value.
#pragma once
#include <string>
#include <vector>

namespace foldkit {

struct LadderPoint {
  double h = 0;      // representative mesh size, > 0
  double value = 0;  // the measure on that mesh
};

// What three meshes say. Index 1 is the finest, 3 the coarsest.
struct RichardsonTriple {
  LadderPoint fine, mid, coarse;
  double r21 = 0, r32 = 0;  // refinement ratios h2 / h1, h3 / h2 (> 1)
  // "converging": the changes shrink monotonically (order > 0);
  // "oscillating": the changes alternate in sign (the order is that of
  //   their magnitudes, Celik's s = -1);
  // "diverging": the change grows under refinement (order <= 0: no
  //   asymptotic range, no extrapolation);
  // "exact": both changes are zero (value exact at all three meshes);
  // "undetermined": one change is zero and the other is not.
  std::string status;
  double order = 0;         // observed order p; NaN unless converging or oscillating
  double extrapolated = 0;  // phi_ext = (r21^p phi1 - phi2) / (r21^p - 1); NaN when p is NaN
  double rel_change = 0;    // e_a = |phi1 - phi2| / |phi1| (inf when phi1 = 0 and phi2 != 0)
  double rel_error_extrapolated = 0;  // |phi_ext - phi1| / |phi_ext|; NaN when p is NaN
  double gci_fine = 0;  // safety e_a / (r21^p - 1): relative error band of phi1; NaN when p is NaN
  int iterations = 0;   // fixed-point iterations for p
};

// Observed order from three meshes with h_fine < h_mid < h_coarse (Celik's
// fixed point p = |ln|e32 / e21| + q(p)| / ln r21, q(p) = ln((r21^p - s) /
// (r32^p - s)), here without the outer absolute value so that growing
// changes are reported as diverging rather than as a positive order).
// `safety` is the GCI factor (1.25 for three or more meshes). Throws Error
// when the sizes are not strictly increasing and positive, or not finite.
RichardsonTriple richardson_triple(LadderPoint fine, LadderPoint mid, LadderPoint coarse,
                                   double safety = 1.25);

// Every consecutive triple of a ladder (any order; sorted here from the
// coarsest to the finest), the last one being that of the three finest
// meshes. Throws Error for fewer than three points or two equal sizes.
std::vector<RichardsonTriple> richardson_ladder(std::vector<LadderPoint> points,
                                                double safety = 1.25);

}  // namespace foldkit
