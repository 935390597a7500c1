#include "measure/volume_fit.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>

#include "core/error.hpp"
#include "io/csv_columns.hpp"
#include "mesh/surface_measures.hpp"

namespace foldkit {

namespace {
const double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string num(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

CurveDeviation deviation_of(const PolyFit& f, const std::vector<VolumeSample>& samples,
                            double (*value)(const VolumeSample&), const std::string& name,
                            const std::string& formula, const std::function<double(double)>& ref,
                            double lo, double hi) {
  CurveDeviation d;
  d.reference = name;
  d.formula = formula;
  const int n = 1001;
  double sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double ga = lo + (hi - lo) * i / (n - 1);
    const double r = ref(ga);
    const double rel = std::fabs(f(ga) - r) / std::fabs(r);
    sum2 += rel * rel;
    if (rel > d.max_rel || i == 0) d.max_rel = rel, d.ga_at_max = ga;
  }
  d.rms_rel = std::sqrt(sum2 / n);
  for (const VolumeSample& s : samples)
    d.data_max_rel =
        std::max(d.data_max_rel, std::fabs(value(s) - ref(s.ga)) / std::fabs(ref(s.ga)));
  if (!std::isfinite(d.max_rel) || !std::isfinite(d.rms_rel))
    throw Error("deviation from the " + name + " curve is not finite (reference is 0 in range?)");
  return d;
}

}  // namespace

VolumeSample volume_sample_from_surface(const Mesh& m, const std::string& source) {
  return with_context(source, [&] {
    if (!m.is_surface()) throw Error("not a triangle surface (run surface-extract on states)");
    if (m.num_cells() == 0) throw Error("the surface has no triangles");
    if (!m.field_data.count("GA"))
      throw Error(
          "field data 'GA' is missing (volume-fit needs surfaces written by "
          "surface-extract, or a CSV table)");
    const Tris t = m.cells;
    const EdgeCounts e = boundary_edge_count(t);
    if (e.boundary > 0 || e.nonmanifold > 0)
      throw Error("the surface is not closed (" + std::to_string(e.boundary) + " boundary edges, " +
                  std::to_string(e.nonmanifold) +
                  " non-manifold edges): its enclosed volume is undefined");
    VolumeSample s;
    s.source = source;
    s.ga = m.field("GA");
    s.volume_ml = enclosed_volume(m.points, t) / 1000.0;
    if (!(s.volume_ml > 0))
      throw Error("enclosed volume is " + num(s.volume_ml) + " ml (inward or degenerate surface)");
    Eigen::Vector3d axis;
    if (m.field_data.count("long_axis_x")) {
      axis = {m.field("long_axis_x"), m.field("long_axis_y"), m.field("long_axis_z")};
    } else {
      // The longest principal axis of the vertices (docs/design.md section 4).
      const Eigen::RowVector3d c = m.points.colwise().mean();
      const Eigen::MatrixXd d = m.points.rowwise() - c;
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(d.transpose() * d);
      axis = es.eigenvectors().col(2);
    }
    s.bll_mm = extent_along(m.points, t, axis);
    s.bll_claimed_mm = m.field_or("bll_mm", kNaN);
    s.bll_model =
        m.field_data.count("bll_model") ? static_cast<int>(std::lround(m.field("bll_model"))) : -1;
    for (double v : {s.ga, s.volume_ml, s.bll_mm})
      if (!std::isfinite(v)) throw Error("a measure of the surface is not finite");
    return s;
  });
}

std::vector<VolumeSample> volume_samples_from_csv(const std::string& text,
                                                  const std::string& source) {
  const CsvColumns t = read_csv_columns(text, source, {"GA", "volume_ml", "bll_mm"});
  std::vector<VolumeSample> out;
  for (std::size_t r = 0; r < t.lines.size(); ++r) {
    VolumeSample s;
    s.ga = t.values[0][r];
    s.volume_ml = t.values[1][r];
    s.bll_mm = t.values[2][r];
    s.bll_claimed_mm = kNaN;
    s.source = source + ":" + std::to_string(t.lines[r]);
    out.push_back(s);
  }
  return out;
}

VolumeFitResult volume_fit(const std::string& label, std::vector<VolumeSample> samples,
                           std::optional<BllModel> model) {
  return with_context("set '" + label + "'", [&] {
    VolumeFitResult r;
    r.label = label;
    for (const VolumeSample& s : samples) {
      for (double v : {s.ga, s.volume_ml, s.bll_mm})
        if (!std::isfinite(v)) throw Error(s.source + ": non-finite value");
      if (!(s.volume_ml > 0) || !(s.bll_mm > 0))
        throw Error(s.source + ": volume and BLL must be positive");
      if (s.ga < kGaMin - 1e-9 || s.ga > kGaMax + 1e-9)
        throw Error(s.source + ": GA " + num(s.ga) + " is outside [22, 44] weeks");
    }
    // One BLL model per set: mixing them would fit a curve through two families.
    int claimed = model ? (*model == BllModel::Wang ? 0 : 1) : -1;
    for (const VolumeSample& s : samples)
      if (s.bll_model >= 0) {
        if (claimed >= 0 && s.bll_model != claimed)
          throw Error(s.source + " was zoomed with the " +
                      to_string(s.bll_model == 0 ? BllModel::Wang : BllModel::Tallinen) +
                      " BLL model, the set with " +
                      to_string(claimed == 0 ? BllModel::Wang : BllModel::Tallinen) +
                      ": use one --set per BLL model");
        claimed = s.bll_model;
      }
    if (claimed >= 0) r.bll_model = claimed == 0 ? BllModel::Wang : BllModel::Tallinen;

    std::stable_sort(samples.begin(), samples.end(),
                     [](const VolumeSample& a, const VolumeSample& b) { return a.ga < b.ga; });
    for (const VolumeSample& s : samples) {
      if (!r.samples.empty() && r.samples.back().ga == s.ga) {
        const VolumeSample& p = r.samples.back();
        if (p.volume_ml != s.volume_ml || p.bll_mm != s.bll_mm)
          throw Error("GA " + num(s.ga) + " appears twice with different values (" + p.source +
                      ": " + num(p.volume_ml) + " ml, " + num(p.bll_mm) + " mm; " + s.source +
                      ": " + num(s.volume_ml) + " ml, " + num(s.bll_mm) +
                      " mm): one sample per GA and set");
        r.notes.push_back("GA " + num(s.ga) + ": " + s.source + " repeats " + p.source +
                          " exactly; counted once");
        continue;
      }
      r.samples.push_back(s);
    }
    if (r.samples.size() < 3)
      throw Error("a quadratic fit needs at least 3 distinct GAs, got " +
                  std::to_string(r.samples.size()));
    r.ga_min = r.samples.front().ga;
    r.ga_max = r.samples.back().ga;

    std::vector<double> ga, vol, bll;
    for (const VolumeSample& s : r.samples) {
      ga.push_back(s.ga);
      vol.push_back(s.volume_ml);
      bll.push_back(s.bll_mm);
    }
    r.volume.fit = polyfit(ga, vol, 2);
    r.bll.fit = polyfit(ga, bll, 2);
    auto get_v = [](const VolumeSample& s) { return s.volume_ml; };
    auto get_b = [](const VolumeSample& s) { return s.bll_mm; };
    r.volume.deviation.push_back(deviation_of(r.volume.fit, r.samples, get_v, "study",
                                              "0.59 GA^2 - 12.77 GA + 53.46", volume_reference_ml,
                                              r.ga_min, r.ga_max));
    r.bll.deviation.push_back(deviation_of(r.bll.fit, r.samples, get_b, "wang",
                                           "-0.067 GA^2 + 7.16 GA - 66.05", bll_wang_mm, r.ga_min,
                                           r.ga_max));
    r.bll.deviation.push_back(deviation_of(r.bll.fit, r.samples, get_b, "tallinen",
                                           "59 / (1 - 0.55 t(GA))", bll_tallinen_mm, r.ga_min,
                                           r.ga_max));

    // Zoom check: measured BLL against the BLL each sample claims.
    r.bll_claim_max_rel = kNaN;
    for (const VolumeSample& s : r.samples) {
      double claim = s.bll_claimed_mm;
      if (!std::isfinite(claim) && r.bll_model) claim = bll_mm(*r.bll_model, s.ga);
      if (!std::isfinite(claim)) continue;
      const double rel = std::fabs(s.bll_mm - claim) / claim;
      r.bll_claim_max_rel =
          std::isnan(r.bll_claim_max_rel) ? rel : std::max(r.bll_claim_max_rel, rel);
    }
    return r;
  });
}

}  // namespace foldkit
