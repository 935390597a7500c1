// Binary file of Laplace-Beltrami eigenpairs (spangy --eigen-out/--eigen-in),
// so repeated analyses of one surface skip the eigen-solve.
//
// Layout (little-endian): 8 bytes magic "FKEIGEN1"; uint64 vertex count #V;
// uint64 eigenpair count N; uint64 mesh checksum; N float64 eigenvalues;
// #V*N float64 eigenvectors, column by column; uint64 FNV-1a checksum of
// the eigenvalue and eigenvector bytes.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <istream>
#include <string>

#include "mesh/mesh.hpp"

namespace foldkit {

// FNV-1a 64 of the vertex coordinates and triangle indices: a file made for
// another mesh (or the same mesh moved) is refused.
std::uint64_t mesh_checksum(const Points& V, const Tris& F);

// values: N; vectors: #V by N. Written atomically.
void write_eigenpairs(const std::string& path, const Eigen::VectorXd& values,
                      const Eigen::MatrixXd& vectors, std::uint64_t mesh_sum);

// Throws Error naming the file when it is not an eigenpair file, is
// truncated or corrupt, or was made for a different mesh (vertex count or
// checksum differ from `vertices` and `mesh_sum`).
void read_eigenpairs(const std::string& path, Eigen::Index vertices, std::uint64_t mesh_sum,
                     Eigen::VectorXd& values, Eigen::MatrixXd& vectors);

// The same from an open binary stream (what the fuzz target feeds from
// memory); `source` names it in messages as `path` does above.
void read_eigenpairs(std::istream& in, const std::string& source, Eigen::Index vertices,
                     std::uint64_t mesh_sum, Eigen::VectorXd& values, Eigen::MatrixXd& vectors);

// Size in bytes of the file of N eigenpairs on #V vertices: the 32-byte
// header, N eigenvalues, #V N eigenvector entries (8 bytes each) and the
// 8-byte checksum, 40 + 8 N (#V + 1).
std::uintmax_t eigenpairs_file_bytes(Eigen::Index vertices, Eigen::Index eigenpairs);

// The eigenpair count N of a file of `bytes` bytes on #V vertices (the
// inverse of eigenpairs_file_bytes, rounded down), or -1 when bytes is at
// most the 40 bytes of header and checksum. From the size alone: the memory
// estimate before reading; read_eigenpairs checks the file itself.
Eigen::Index eigenpairs_in_file(std::uintmax_t bytes, Eigen::Index vertices);

}  // namespace foldkit
