// The only translation unit that includes CGAL Mesh_3 (slow to compile).
#include "meshing/tetrahedralise.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polyhedral_mesh_domain_3.h>
#include <CGAL/Random.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/make_mesh_3.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <vector>

#include "core/error.hpp"
#include "mesh/boundary.hpp"

namespace foldkit {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using FT = K::FT;
using Point = K::Point_3;
namespace params = CGAL::parameters;

double edge_target(double depth, const TetrahedraliseOptions& o) {
  const double d = std::max(0.0, depth - o.fine_depth);
  return std::min(o.interior_spacing, o.surface_spacing + o.grading * d);
}

void check_options(const TetrahedraliseOptions& o) {
  if (!(o.surface_spacing > 0)) throw Error("surface spacing must be positive");
  if (!(o.interior_spacing >= o.surface_spacing))
    throw Error("interior spacing must be at least the surface spacing");
  if (!(o.fine_depth >= 0) || !(o.grading >= 0))
    throw Error("fine depth and grading must not be negative");
  if (!(o.facet_angle_deg > 0 && o.facet_angle_deg <= 30))
    throw Error("facet angle must be in (0, 30] degrees (Mesh_3 terminates for <= 30)");
  if (!(o.radius_edge_ratio >= 2)) throw Error("radius-edge ratio bound must be >= 2");
  if (!(o.facet_radius_per_edge > 0) || !(o.cell_radius_per_edge > 0))
    throw Error("size factors must be positive");
}

// Runs Mesh_3 on a domain; `depth(p)` is the distance of p below the surface.
template <class Domain, class Depth>
void run_mesh_3(const Domain& domain, const Depth& depth, const TetrahedraliseOptions& o, Points& V,
                Tets& T) {
  using Tr = typename CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;
  using C3t3 = CGAL::Mesh_complex_3_in_triangulation_3<Tr>;
  using Criteria = CGAL::Mesh_criteria_3<Tr>;
  using Index = typename Domain::Index;

  struct CellSize {
    using FT = typename Tr::Geom_traits::FT;
    using Point_3 = typename Tr::Geom_traits::Point_3;
    using Index = typename Domain::Index;
    const Depth* depth;
    const TetrahedraliseOptions* o;
    FT operator()(const Point_3& p, const int, const Index&) const {
      return o->cell_radius_per_edge *
             edge_target((*depth)(Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()),
                                                  CGAL::to_double(p.z()))),
                         *o);
    }
  };
  const double approx = o.approximation > 0 ? o.approximation : 0.1 * o.surface_spacing;
  CellSize cell_size{&depth, &o};
  Criteria criteria(params::facet_angle = o.facet_angle_deg,
                    params::facet_size = o.facet_radius_per_edge * o.surface_spacing,
                    params::facet_distance = approx,
                    params::cell_radius_edge_ratio = o.radius_edge_ratio,
                    params::cell_size = cell_size);
  (void)sizeof(Index);

  // Mesh_3 draws initial points and perturbation directions from random
  // generators; fix them so repeated runs give identical meshes.
  CGAL::get_default_random() = CGAL::Random(0);
  C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria, params::no_perturb(), params::no_exude(),
                                      params::no_lloyd(), params::no_odt());
  if (o.optimise) {
    // No time limits: a time-limited optimiser would make the result depend
    // on machine load.
    CGAL::perturb_mesh_3(c3t3, domain, params::time_limit = 0,
                         params::sliver_bound = o.sliver_bound_deg);
    CGAL::exude_mesh_3(c3t3, params::time_limit = 0, params::sliver_bound = o.sliver_bound_deg);
  }

  // Number vertices in order of first use by the cells of the complex, which
  // the triangulation's (deterministic) storage order fixes.
  const Tr& tr = c3t3.triangulation();
  std::unordered_map<typename Tr::Vertex_handle, int> id;
  std::vector<Eigen::Vector3d> pts;
  std::vector<std::array<int, 4>> cells;
  cells.reserve(c3t3.number_of_cells_in_complex());
  for (auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c) {
    std::array<int, 4> q;
    for (int k = 0; k < 4; ++k) {
      auto v = c->vertex(k);
      auto it = id.find(v);
      if (it == id.end()) {
        const auto& wp = tr.point(v);
        it = id.emplace(v, static_cast<int>(pts.size())).first;
        pts.emplace_back(CGAL::to_double(wp.x()), CGAL::to_double(wp.y()), CGAL::to_double(wp.z()));
      }
      q[k] = it->second;
    }
    cells.push_back(q);
  }
  if (cells.empty()) throw Error("meshing produced no tetrahedra (is the domain empty?)");
  V.resize(static_cast<Eigen::Index>(pts.size()), 3);
  for (std::size_t i = 0; i < pts.size(); ++i) V.row(static_cast<Eigen::Index>(i)) = pts[i];
  T.resize(static_cast<Eigen::Index>(cells.size()), 4);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    auto q = cells[i];
    if (tet_volume(pts[q[0]], pts[q[1]], pts[q[2]], pts[q[3]]) < 0) std::swap(q[2], q[3]);
    for (int k = 0; k < 4; ++k) T(static_cast<Eigen::Index>(i), k) = q[k];
  }
}
}  // namespace

void tetrahedralise_implicit(const ImplicitFunction& f, const Eigen::Vector3d& centre,
                             double radius, const TetrahedraliseOptions& o, Points& V, Tets& T) {
  check_options(o);
  if (!(radius > 0)) throw Error("bounding radius must be positive");
  using Domain = CGAL::Labeled_mesh_domain_3<K>;
  std::function<FT(const Point&)> g = [&f](const Point& p) {
    return FT(f(Eigen::Vector3d(p.x(), p.y(), p.z())));
  };
  // Relative error of the surface intersection search (bisection).
  Domain domain = Domain::create_implicit_mesh_domain(
      g, K::Sphere_3(Point(centre.x(), centre.y(), centre.z()), radius * radius),
      params::relative_error_bound = 1e-7);
  auto depth = [&f](const Eigen::Vector3d& p) { return std::max(0.0, -f(p)); };
  run_mesh_3(domain, depth, o, V, T);
}

void tetrahedralise_surface(const Points& SV, const Tris& SF, const TetrahedraliseOptions& o,
                            Points& V, Tets& T) {
  check_options(o);
  using SurfaceMesh = CGAL::Surface_mesh<Point>;
  using Domain = CGAL::Polyhedral_mesh_domain_3<SurfaceMesh, K>;
  SurfaceMesh sm;
  std::vector<SurfaceMesh::Vertex_index> vi;
  vi.reserve(static_cast<std::size_t>(SV.rows()));
  for (Eigen::Index i = 0; i < SV.rows(); ++i)
    vi.push_back(sm.add_vertex(Point(SV(i, 0), SV(i, 1), SV(i, 2))));
  for (Eigen::Index i = 0; i < SF.rows(); ++i)
    if (sm.add_face(vi[SF(i, 0)], vi[SF(i, 1)], vi[SF(i, 2)]) == SurfaceMesh::null_face())
      throw Error("surface triangle " + std::to_string(i) +
                  " cannot be added (non-manifold or inconsistent orientation)");

  using Tri = K::Triangle_3;
  using Prim = CGAL::AABB_triangle_primitive<K, std::vector<Tri>::const_iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Prim>>;
  std::vector<Tri> tris;
  tris.reserve(static_cast<std::size_t>(SF.rows()));
  auto P = [&](int i) { return Point(SV(i, 0), SV(i, 1), SV(i, 2)); };
  for (Eigen::Index i = 0; i < SF.rows(); ++i)
    tris.emplace_back(P(SF(i, 0)), P(SF(i, 1)), P(SF(i, 2)));
  Tree tree(tris.begin(), tris.end());
  tree.accelerate_distance_queries();
  auto depth = [&tree](const Eigen::Vector3d& p) {
    return std::sqrt(CGAL::to_double(tree.squared_distance(Point(p.x(), p.y(), p.z()))));
  };
  CGAL::Random rng(0);
  Domain domain(sm, &rng);
  run_mesh_3(domain, depth, o, V, T);
}

}  // namespace foldkit
