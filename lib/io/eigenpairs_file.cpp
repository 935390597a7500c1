#include "io/eigenpairs_file.hpp"

#include <cstring>
#include <fstream>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace foldkit {

namespace {

constexpr char kMagic[8] = {'F', 'K', 'E', 'I', 'G', 'E', 'N', '1'};

struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  void add(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) {
      h ^= b[i];
      h *= 1099511628211ull;
    }
  }
};

}  // namespace

std::uint64_t mesh_checksum(const Points& V, const Tris& F) {
  Fnv f;
  const std::uint64_t nv = static_cast<std::uint64_t>(V.rows()),
                      nf = static_cast<std::uint64_t>(F.rows());
  f.add(&nv, 8);
  f.add(&nf, 8);
  f.add(V.data(), sizeof(double) * static_cast<std::size_t>(V.size()));
  f.add(F.data(), sizeof(int) * static_cast<std::size_t>(F.size()));
  return f.h;
}

void write_eigenpairs(const std::string& path, const Eigen::VectorXd& values,
                      const Eigen::MatrixXd& vectors, std::uint64_t mesh_sum) {
  if (values.size() != vectors.cols())
    throw Error("writing " + path + ": " + std::to_string(values.size()) + " eigenvalues but " +
                std::to_string(vectors.cols()) + " eigenvectors");
  AtomicFile file(path);
  std::ostream& o = file.stream();
  const std::uint64_t head[3] = {static_cast<std::uint64_t>(vectors.rows()),
                                 static_cast<std::uint64_t>(vectors.cols()), mesh_sum};
  o.write(kMagic, 8);
  o.write(reinterpret_cast<const char*>(head), sizeof head);
  Fnv sum;
  const std::size_t vb = sizeof(double) * static_cast<std::size_t>(values.size());
  const std::size_t mb = sizeof(double) * static_cast<std::size_t>(vectors.size());
  o.write(reinterpret_cast<const char*>(values.data()), static_cast<std::streamsize>(vb));
  sum.add(values.data(), vb);
  o.write(reinterpret_cast<const char*>(vectors.data()), static_cast<std::streamsize>(mb));
  sum.add(vectors.data(), mb);
  o.write(reinterpret_cast<const char*>(&sum.h), 8);
  if (!o) throw Error("writing " + path + ": write failed");
  file.commit();
}

void read_eigenpairs(const std::string& path, Eigen::Index vertices, std::uint64_t mesh_sum,
                     Eigen::VectorXd& values, Eigen::MatrixXd& vectors) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("reading " + path + ": cannot open");
  read_eigenpairs(in, path, vertices, mesh_sum, values, vectors);
}

void read_eigenpairs(std::istream& in, const std::string& path, Eigen::Index vertices,
                     std::uint64_t mesh_sum, Eigen::VectorXd& values, Eigen::MatrixXd& vectors) {
  char magic[8];
  std::uint64_t head[3];
  in.read(magic, 8);
  in.read(reinterpret_cast<char*>(head), sizeof head);
  if (!in || std::memcmp(magic, kMagic, 8) != 0)
    throw Error("reading " + path + ": not a foldkit eigenpair file (bad magic)");
  if (head[0] != static_cast<std::uint64_t>(vertices))
    throw Error("reading " + path + ": eigenpairs are for a mesh of " + std::to_string(head[0]) +
                " vertices, this surface has " + std::to_string(vertices));
  if (head[2] != mesh_sum)
    throw Error("reading " + path +
                ": eigenpairs were computed for a different mesh (checksum mismatch)");
  if (head[1] < 1 || head[1] >= head[0])
    throw Error("reading " + path + ": eigenpair count " + std::to_string(head[1]) +
                " out of range");
  const Eigen::Index N = static_cast<Eigen::Index>(head[1]);
  values.resize(N);
  vectors.resize(vertices, N);
  const std::size_t vb = sizeof(double) * static_cast<std::size_t>(N);
  const std::size_t mb = sizeof(double) * static_cast<std::size_t>(vectors.size());
  in.read(reinterpret_cast<char*>(values.data()), static_cast<std::streamsize>(vb));
  in.read(reinterpret_cast<char*>(vectors.data()), static_cast<std::streamsize>(mb));
  std::uint64_t stored = 0;
  in.read(reinterpret_cast<char*>(&stored), 8);
  if (!in) throw Error("reading " + path + ": file is truncated");
  Fnv sum;
  sum.add(values.data(), vb);
  sum.add(vectors.data(), mb);
  if (sum.h != stored) throw Error("reading " + path + ": data checksum mismatch (corrupt file)");
  if (!values.allFinite() || !vectors.allFinite())
    throw Error("reading " + path + ": eigenpairs contain non-finite values");
}

namespace {
constexpr std::uintmax_t kHeaderBytes = 32, kChecksumBytes = 8;
}  // namespace

std::uintmax_t eigenpairs_file_bytes(Eigen::Index vertices, Eigen::Index eigenpairs) {
  return kHeaderBytes + kChecksumBytes +
         8 * static_cast<std::uintmax_t>(eigenpairs) * (static_cast<std::uintmax_t>(vertices) + 1);
}

Eigen::Index eigenpairs_in_file(std::uintmax_t bytes, Eigen::Index vertices) {
  if (bytes <= kHeaderBytes + kChecksumBytes) return -1;
  return static_cast<Eigen::Index>((bytes - kHeaderBytes - kChecksumBytes) /
                                   (8 * (static_cast<std::uintmax_t>(vertices) + 1)));
}

}  // namespace foldkit
