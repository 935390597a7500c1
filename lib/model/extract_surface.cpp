#include "model/extract_surface.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <list>
#include <map>
#include <sstream>
#include <vector>

#include "core/error.hpp"
#include "mesh/boundary.hpp"
#include "mesh/surface_measures.hpp"

namespace foldkit {

Hemisphere parse_hemisphere(const std::string& name) {
  if (name == "both") return Hemisphere::Both;
  if (name == "left") return Hemisphere::Left;
  if (name == "right") return Hemisphere::Right;
  throw Error("unknown hemisphere '" + name + "' (expected both, left or right)");
}

std::string to_string(Hemisphere h) {
  return h == Hemisphere::Both ? "both" : h == Hemisphere::Left ? "left" : "right";
}

double left_side_sign(int axis) {
  if (axis < 0 || axis > 2)
    throw Error("midplane axis " + std::to_string(axis) + " is not 0, 1 or 2");
  return axis == 0 ? -1.0 : 1.0;
}

BllModel effective_bll_model(const State& s, const ExtractOptions& opt) {
  if (opt.bll_model) return *opt.bll_model;
  return s.params_set ? s.params.bll_model : BllModel::Wang;
}

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
struct FaceInfo {
  int nesting = -1;
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using Fb0 = CGAL::Constrained_triangulation_face_base_2<K>;
using Fb = CGAL::Triangulation_face_base_with_info_2<FaceInfo, K, Fb0>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;

// Nesting depth of every face from the infinite face, crossing constrained
// edges (the CGAL polygon-triangulation recipe): odd depth = inside a loop.
void mark_nesting(Cdt& cdt) {
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info().nesting = -1;
  std::list<Cdt::Edge> border;
  auto flood = [&](Cdt::Face_handle start, int level) {
    std::list<Cdt::Face_handle> queue{start};
    while (!queue.empty()) {
      Cdt::Face_handle fh = queue.front();
      queue.pop_front();
      if (fh->info().nesting != -1) continue;
      fh->info().nesting = level;
      for (int i = 0; i < 3; ++i) {
        Cdt::Face_handle n = fh->neighbor(i);
        if (n->info().nesting != -1) continue;
        if (cdt.is_constrained(Cdt::Edge(fh, i)))
          border.push_back(Cdt::Edge(fh, i));
        else
          queue.push_back(n);
      }
    }
  };
  flood(cdt.infinite_face(), 0);
  while (!border.empty()) {
    Cdt::Edge e = border.front();
    border.pop_front();
    Cdt::Face_handle n = e.first->neighbor(e.second);
    if (n->info().nesting == -1) flood(n, e.first->info().nesting + 1);
  }
}

struct Clipped {
  std::vector<Eigen::Vector3d> points;  // model units
  std::vector<int> state_vertex;        // -1 for cut vertices
  std::vector<std::array<int, 3>> tris;
  double cap_area = 0.0;  // model units^2
};

// Keeps the part of the surface with sigma (x[axis] - offset) >= 0 and caps
// the cut. `faces` index the state's points.
Clipped clip_and_cap(const Points& x, const Tris& faces, int axis, double offset, double sigma) {
  Clipped c;
  std::map<int, int> vmap;                     // state vertex -> output index
  std::map<std::pair<int, int>, int> cut_map;  // crossing edge -> output index
  auto d = [&](int i) { return sigma * (x(i, axis) - offset); };
  auto keep_vertex = [&](int i) {
    auto [it, fresh] = vmap.try_emplace(i, static_cast<int>(c.points.size()));
    if (fresh) {
      Eigen::Vector3d p = x.row(i).transpose();
      if (d(i) == 0.0) p[axis] = offset;
      c.points.push_back(p);
      c.state_vertex.push_back(i);
    }
    return it->second;
  };
  auto cut_vertex = [&](int a, int b) {
    const std::pair<int, int> key{std::min(a, b), std::max(a, b)};
    auto [it, fresh] = cut_map.try_emplace(key, static_cast<int>(c.points.size()));
    if (fresh) {
      // Interpolate from the smaller index so both neighbours get the same bits.
      const int i = key.first, j = key.second;
      const double di = d(i), dj = d(j);
      Eigen::Vector3d p =
          x.row(i).transpose() + (di / (di - dj)) * (x.row(j).transpose() - x.row(i).transpose());
      p[axis] = offset;
      c.points.push_back(p);
      c.state_vertex.push_back(-1);
    }
    return it->second;
  };
  for (Eigen::Index f = 0; f < faces.rows(); ++f) {
    const int v[3] = {faces(f, 0), faces(f, 1), faces(f, 2)};
    int n_in = 0, n_out = 0;
    for (int k : v) {
      if (d(k) > 0) ++n_in;
      if (d(k) < 0) ++n_out;
    }
    if (n_in == 0) continue;  // all out or on the plane
    if (n_out == 0) {
      c.tris.push_back({keep_vertex(v[0]), keep_vertex(v[1]), keep_vertex(v[2])});
      continue;
    }
    // Sutherland-Hodgman against the half-space d >= 0, order preserved.
    std::vector<int> poly;
    for (int k = 0; k < 3; ++k) {
      const int a = v[k], b = v[(k + 1) % 3];
      if (d(a) >= 0) poly.push_back(keep_vertex(a));
      if ((d(a) > 0 && d(b) < 0) || (d(a) < 0 && d(b) > 0)) poly.push_back(cut_vertex(a, b));
    }
    for (std::size_t k = 1; k + 1 < poly.size(); ++k) {
      const std::array<int, 3> t{poly[0], poly[k], poly[k + 1]};
      const Eigen::Vector3d n =
          (c.points[t[1]] - c.points[t[0]]).cross(c.points[t[2]] - c.points[t[0]]);
      if (n.squaredNorm() > 0) c.tris.push_back(t);
    }
  }
  if (c.tris.empty()) throw Error("nothing of the surface lies on that side of the midplane");

  // Boundary edges of the kept part: directed edges whose reverse is absent.
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : c.tris)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  std::vector<std::pair<int, int>> open;
  for (const auto& [e, count] : directed)
    if (!directed.count({e.second, e.first})) open.push_back(e);
  if (open.empty()) return c;  // the hemispheres were not connected

  const int u = (axis + 1) % 3, w = (axis + 2) % 3;
  for (const auto& [a, b] : open)
    if (c.points[a][axis] != offset || c.points[b][axis] != offset)
      throw Error("the surface is not closed: it has boundary edges off the midplane");
  Cdt cdt;
  std::map<int, Cdt::Vertex_handle> handle;
  auto insert = [&](int i) {
    auto it = handle.find(i);
    if (it != handle.end()) return it->second;
    Cdt::Vertex_handle vh = cdt.insert(K::Point_2(c.points[i][u], c.points[i][w]));
    vh->info() = i;
    handle[i] = vh;
    return vh;
  };
  for (const auto& [a, b] : open) {
    Cdt::Vertex_handle va = insert(a), vb = insert(b);
    if (va == vb) throw Error("midplane cut: two cut vertices coincide in the plane");
    cdt.insert_constraint(va, vb);
  }
  if (cdt.number_of_vertices() != handle.size())
    throw Error("midplane cut: the cut loops intersect each other (self-intersecting surface)");
  for (const auto& [i, vh] : handle)
    if (vh->info() != i) throw Error("midplane cut: two cut vertices coincide in the plane");
  mark_nesting(cdt);
  // Outward for the kept side is towards -sigma along the axis.
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info().nesting % 2 != 1) continue;
    std::array<int, 3> t{f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()};
    Eigen::Vector3d n = (c.points[t[1]] - c.points[t[0]]).cross(c.points[t[2]] - c.points[t[0]]);
    if (sigma * n[axis] > 0) std::swap(t[1], t[2]);
    c.cap_area += 0.5 * n.norm();
    c.tris.push_back(t);
  }
  return c;
}

}  // namespace

Frame parse_frame(const std::string& name) {
  if (name == "bll") return Frame::Bll;
  if (name == "subject") return Frame::Subject;
  throw Error("unknown frame '" + name + "' (bll or subject)");
}

Mesh extract_surface(const State& s, const ExtractOptions& opt) {
  const Tris faces = boundary_faces(s.tets);
  if (faces.rows() == 0) throw Error("the state's tet mesh has no boundary faces");
  const double extent = extent_along(s.x, faces, s.long_axis);
  if (!(extent > 0) || !std::isfinite(extent))
    throw Error("the surface has zero extent along the long axis");
  const BllModel model = effective_bll_model(s, opt);
  const double bll = bll_mm(model, s.ga);
  if (!(bll > 0) || !std::isfinite(bll))
    throw Error("BLL model " + to_string(model) + " gives " + std::to_string(bll) + " mm at GA " +
                std::to_string(s.ga));
  const double zoom = bll / extent;

  Clipped c;
  if (opt.hemisphere == Hemisphere::Both) {
    const std::vector<int> used = face_vertices(faces);
    std::vector<int> remap(static_cast<std::size_t>(s.x.rows()), -1);
    for (std::size_t i = 0; i < used.size(); ++i) {
      remap[used[i]] = static_cast<int>(i);
      c.points.push_back(s.x.row(used[i]).transpose());
      c.state_vertex.push_back(used[i]);
    }
    for (Eigen::Index f = 0; f < faces.rows(); ++f)
      c.tris.push_back({remap[faces(f, 0)], remap[faces(f, 1)], remap[faces(f, 2)]});
  } else {
    if (s.hemispheres != 2)
      throw Error("--hemisphere " + to_string(opt.hemisphere) +
                  " needs a whole brain; this state is a half brain (hemispheres = 1)");
    const double left = left_side_sign(s.midplane_axis);
    const double sigma = opt.hemisphere == Hemisphere::Left ? left : -left;
    c = with_context("cutting at the midplane", [&] {
      return clip_and_cap(s.x, faces, s.midplane_axis, s.midplane_offset, sigma);
    });
  }

  Mesh m;
  m.points.resize(static_cast<Eigen::Index>(c.points.size()), 3);
  for (std::size_t i = 0; i < c.points.size(); ++i)
    m.points.row(static_cast<Eigen::Index>(i)) = zoom * c.points[i].transpose();
  m.cells.resize(static_cast<Eigen::Index>(c.tris.size()), 3);
  for (std::size_t i = 0; i < c.tris.size(); ++i)
    for (int k = 0; k < 3; ++k) m.cells(static_cast<Eigen::Index>(i), k) = c.tris[i][k];
  DataArray sv;
  sv.type = ScalarType::Int32;
  sv.values.assign(c.state_vertex.begin(), c.state_vertex.end());
  m.point_data["state_vertex"] = sv;

  const Tris t = m.cells;
  m.set_field("GA", s.ga);
  m.set_field("t", s.t);
  m.set_field("zoom", zoom);
  m.set_field("bll_mm", bll);
  m.set_field("bll_model", model == BllModel::Wang ? 0.0 : 1.0);
  m.set_field("area_mm2", total_area(m.points, t));
  m.set_field("volume_ml", enclosed_volume(m.points, t) / 1000.0);
  m.set_field("long_axis_x", s.long_axis.x());
  m.set_field("long_axis_y", s.long_axis.y());
  m.set_field("long_axis_z", s.long_axis.z());
  m.set_field("hemisphere", opt.hemisphere == Hemisphere::Both   ? 0.0
                            : opt.hemisphere == Hemisphere::Left ? 1.0
                                                                 : 2.0);
  m.set_field("cap_area_mm2", c.cap_area * zoom * zoom);
  m.set_field("frame", opt.frame == Frame::Subject ? 1.0 : 0.0);
  m.set_field("subject_scale", s.maxd);
  m.set_field("cog_x", s.cog.x());
  m.set_field("cog_y", s.cog.y());
  m.set_field("cog_z", s.cog.z());
  if (opt.frame == Frame::Subject)
    for (std::size_t i = 0; i < c.points.size(); ++i)
      m.points.row(static_cast<Eigen::Index>(i)) = (s.cog + s.maxd * c.points[i]).transpose();
  return m;
}

}  // namespace foldkit
