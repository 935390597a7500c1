#include "io/checkpoint.hpp"

#include <sys/stat.h>

#include <cmath>
#include <cstring>

#include "core/error.hpp"
#include "io/mesh_io.hpp"
#include "io/state_io.hpp"

namespace foldkit {

namespace {
struct Fnv {
  std::uint64_t h = 14695981039346656037ull;
  void bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ c[i]) * 1099511628211ull;
  }
  void value(double v) { bytes(&v, sizeof v); }
  void value(long long v) { bytes(&v, sizeof v); }
  template <class M>
  void matrix(const M& m) {
    const long long r = m.rows(), c = m.cols();
    value(r);
    value(c);
    bytes(m.data(), sizeof(*m.data()) * static_cast<std::size_t>(m.size()));
  }
};

constexpr double kHalf = 4294967296.0;  // 2^32: each half is an exact double
}  // namespace

std::uint64_t state_fingerprint(const State& s) {
  Fnv f;
  f.matrix(s.x);
  f.matrix(s.X);
  f.matrix(s.v);
  f.matrix(s.y);
  f.matrix(s.contact_anchor);
  f.matrix(s.velocity_mask);
  f.matrix(s.tets);
  f.matrix(s.tet_normal);
  f.matrix(s.growth_mask);
  for (double v : {s.t, s.mesh_spacing, s.cog.x(), s.cog.y(), s.cog.z(), s.maxd, s.long_axis.x(),
                   s.long_axis.y(), s.long_axis.z(), s.midplane_offset})
    f.value(v);
  f.value(s.step);
  f.value(static_cast<long long>(s.hemispheres));
  f.value(static_cast<long long>(s.midplane_axis));
  f.value(static_cast<long long>(s.params_set));
  if (s.params_set) {
    const ModelParams& p = s.params;
    for (double v : {p.thickness_initial, p.thickening, p.alpha, p.mu_grey, p.mu_white, p.bulk,
                     p.density, p.damping, p.dt_scale, p.contact_stiffness, p.contact_distance})
      f.value(v);
    f.value(static_cast<long long>(p.contact));
    f.value(static_cast<long long>(p.bll_model == BllModel::Wang ? 0 : 1));
  }
  return f.h;
}

void write_checkpoint(const State& s, const CheckpointTag& tag, const std::string& path) {
  Mesh m = state_to_mesh(s);
  m.set_field("checkpoint_source_hi", static_cast<double>(tag.source >> 32));
  m.set_field("checkpoint_source_lo", static_cast<double>(tag.source & 0xffffffffull));
  m.set_field("checkpoint_to_step", static_cast<double>(tag.to_step));
  write_mesh(m, path, "vtu");
}

std::optional<State> read_checkpoint(const std::string& path, const CheckpointTag& tag,
                                     std::string& why) {
  why.clear();
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) return std::nullopt;
  const Mesh m = read_state_mesh(path);  // as stored: see state_io.hpp
  const double hi = m.field_or("checkpoint_source_hi", -1);
  const double lo = m.field_or("checkpoint_source_lo", -1);
  const double to = m.field_or("checkpoint_to_step", -1);
  if (hi < 0 || lo < 0 || to < 0 || hi >= kHalf || lo >= kHalf) {
    why = "'" + path + "' is not a grow checkpoint (no checkpoint_* field data)";
    return std::nullopt;
  }
  const std::uint64_t source =
      (static_cast<std::uint64_t>(hi) << 32) | static_cast<std::uint64_t>(lo);
  if (source != tag.source || std::llround(to) != tag.to_step) {
    why = "checkpoint '" + path + "' belongs to another segment (other input or --to-ga)";
    return std::nullopt;
  }
  try {
    return state_from_mesh(m);
  } catch (const Error& e) {
    throw Error("reading " + path + ": " + e.what());
  }
}

}  // namespace foldkit
