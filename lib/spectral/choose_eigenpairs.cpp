#include "spectral/choose_eigenpairs.hpp"

#include <cmath>
#include <cstdlib>

#include "core/error.hpp"
#include "spectral/sparse_ldlt.hpp"

namespace foldkit {

std::optional<int> parse_eigenpairs(const std::string& text) {
  if (text == "band6") return 0;
  if (text.empty() || text.size() > 9) return std::nullopt;
  for (char c : text)
    if (c < '0' || c > '9') return std::nullopt;
  const int n = std::atoi(text.c_str());
  if (n <= 0) return std::nullopt;
  return n;
}

double weyl_count(double area, double sigma) {
  return area * sigma / (4 * M_PI);
}

int eigenvalues_below(const SparseMatrixd& L, const SparseMatrixd& B, double sigma, double scale) {
  double step = scale * 1e-9;
  std::string why;
  for (int attempt = 0; attempt < 12; ++attempt) {
    SparseMatrixd M = L - sigma * B;
    SparseLDLT f;
    if (f.factor(M)) return f.negative_pivots();
    why = f.failure();
    // Moving sigma by far less than the eigenvalue spacing changes the count
    // only when an eigenvalue sits in between, i.e. at the band's end itself.
    sigma += step;
    step *= 4;
  }
  throw Error("counting eigenvalues below " + std::to_string(sigma) +
              " 1/mm^2: LDL^T of L - sigma B failed at 12 shifts: " + why);
}

EigenpairChoice choose_eigenpairs(const std::function<int(double)>& count_below, double lambda_1,
                                  double area, double end_ratio) {
  if (!(lambda_1 > 0)) throw Error("choosing N: lambda_1 is not positive");
  EigenpairChoice c;
  c.end_ratio = end_ratio;
  c.lambda_1 = lambda_1;
  c.end_lambda = end_ratio * lambda_1;
  c.weyl_estimate = weyl_count(area, c.end_lambda) + 1;
  c.below_end = count_below(c.end_lambda);
  c.eigenpairs = c.below_end + 1;
  return c;
}

nlohmann::ordered_json eigenpair_choice_json(const EigenpairChoice& c) {
  return {{"rule", c.rule},
          {"end_ratio", c.end_ratio},
          {"lambda_1", c.lambda_1},
          {"end_lambda", c.end_lambda},
          {"weyl_estimate", c.weyl_estimate},
          {"below_end", c.below_end},
          {"eigenpairs", c.eigenpairs}};
}

}  // namespace foldkit
