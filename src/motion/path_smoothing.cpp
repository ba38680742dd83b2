#include "motion/path_smoothing.hpp"

#include "core/error.hpp"

#include <cholmod.h>

#include <memory>

namespace srp::motion {

namespace {

// RAII over one cholmod_common workspace.
class Cholmod {
 public:
  Cholmod() { cholmod_start(&common_); common_.print = 0; }
  ~Cholmod() { cholmod_finish(&common_); }
  Cholmod(const Cholmod&) = delete;
  Cholmod& operator=(const Cholmod&) = delete;
  cholmod_common* operator->() { return &common_; }
  cholmod_common* get() { return &common_; }

 private:
  cholmod_common common_{};
};

// Solves (D^T D + alpha I) X = D^T (-B) + alpha X0 for the m interior states, D the second-difference
// operator restricted to the unknowns and B its boundary terms. Returns false if CHOLMOD fails.
bool solve_interior(const JointPath& path, double alpha, JointPath& out) {
  const int K = int(path.size()), m = K - 2, n = int(path.front().size());
  Cholmod cm;
  // Rows r = 0..K-3 of D act on x_r, x_{r+1}, x_{r+2} (global indices); unknown j = global j + 1.
  // Normal matrix entries (lower triangle) from the pentadiagonal structure of D^T D.
  cholmod_triplet* t = cholmod_allocate_triplet(size_t(m), size_t(m), size_t(3 * m), -1, CHOLMOD_REAL, cm.get());
  if (!t) return false;
  auto add = [&](int i, int j, double v) {
    const size_t k = t->nnz++;
    static_cast<int*>(t->i)[k] = i;
    static_cast<int*>(t->j)[k] = j;
    static_cast<double*>(t->x)[k] = v;
  };
  const double coeff[3] = {1, -2, 1};
  Eigen::MatrixXd dense_diag = Eigen::MatrixXd::Zero(m, 3);  // (j, offset 0..2): entry (j + offset, j)
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(m, n);
  for (int r = 0; r < K - 2; ++r) {
    // Boundary part of row r: terms on x_0 or x_{K-1}.
    Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
    for (int a = 0; a < 3; ++a) {
      const int g = r + a;
      if (g == 0 || g == K - 1) b += coeff[a] * path[size_t(g)];
    }
    for (int a = 0; a < 3; ++a) {
      const int ua = r + a - 1;
      if (ua < 0 || ua >= m) continue;
      rhs.row(ua) -= coeff[a] * b.transpose();
      for (int c = 0; c <= a; ++c) {
        const int uc = r + c - 1;
        if (uc < 0 || uc >= m) continue;
        dense_diag(uc, ua - uc) += coeff[a] * coeff[c];  // (ua, uc), ua >= uc
      }
    }
  }
  for (int j = 0; j < m; ++j) {
    add(j, j, dense_diag(j, 0) + alpha);
    for (int o = 1; o <= 2; ++o)
      if (j + o < m && dense_diag(j, o) != 0) add(j + o, j, dense_diag(j, o));
    rhs.row(j) += alpha * path[size_t(j + 1)].transpose();
  }
  cholmod_sparse* a = cholmod_triplet_to_sparse(t, t->nnz, cm.get());
  cholmod_free_triplet(&t, cm.get());
  if (!a) return false;
  cholmod_factor* factor = cholmod_analyze(a, cm.get());
  bool ok = factor && cholmod_factorize(a, factor, cm.get()) && cm->status == CHOLMOD_OK;
  cholmod_dense* b = ok ? cholmod_allocate_dense(size_t(m), size_t(n), size_t(m), CHOLMOD_REAL, cm.get()) : nullptr;
  cholmod_dense* x = nullptr;
  if (b) {
    Eigen::Map<Eigen::MatrixXd>(static_cast<double*>(b->x), m, n) = rhs;
    x = cholmod_solve(CHOLMOD_A, factor, b, cm.get());
  }
  ok = ok && x;
  if (ok) {
    const Eigen::Map<const Eigen::MatrixXd> sol(static_cast<const double*>(x->x), m, n);
    out.assign(path.begin(), path.end());
    for (int j = 0; j < m; ++j) out[size_t(j + 1)] = sol.row(j).transpose();
  }
  cholmod_free_dense(&x, cm.get());
  cholmod_free_dense(&b, cm.get());
  cholmod_free_factor(&factor, cm.get());
  cholmod_free_sparse(&a, cm.get());
  return ok;
}

}  // namespace

double squared_acceleration(const JointPath& path) {
  double sum = 0;
  for (size_t i = 1; i + 1 < path.size(); ++i) sum += (path[i - 1] - 2 * path[i] + path[i + 1]).squaredNorm();
  return sum;
}

SmoothingResult smooth_path(const JointPath& input, const StateValidity& valid, const SmoothingOptions& options) {
  SmoothingResult result;
  result.path = densify_path(input, options.max_step);
  if (result.path.size() < 4) {
    result.path = input;
    return result;
  }
  const JointPath dense = result.path;
  JointPath candidate;
  for (double alpha : options.alphas) {
    if (!solve_interior(dense, alpha, candidate)) continue;
    if (!path_valid(candidate, valid, options.check_resolution)) continue;
    result.path = candidate;
    result.smoothed = true;
    result.alpha = alpha;
    return result;
  }
  result.path = input;
  return result;
}

}  // namespace srp::motion
