#include "multibody/sparse_cholesky.hpp"

#include <cholmod.h>

#include <stdexcept>
#include <vector>

namespace girdle {

struct SparseCholesky::Impl {
  cholmod_common common{};
  cholmod_factor* factor = nullptr;
  // Pattern of the analysed matrix, to know when the analysis can be reused.
  std::vector<int> outer, inner;
  int n = -1;
  Eigen::SparseMatrix<double> upper;  // storage CHOLMOD views

  Impl() {
    cholmod_start(&common);
    common.supernodal = CHOLMOD_SIMPLICIAL;
    common.final_ll = 1;
    common.print = 0;
    common.error_handler = nullptr;
  }
  ~Impl() {
    if (factor) cholmod_free_factor(&factor, &common);
    cholmod_finish(&common);
  }

  cholmod_sparse view() {
    cholmod_sparse a{};
    a.nrow = a.ncol = static_cast<size_t>(upper.rows());
    a.nzmax = static_cast<size_t>(upper.nonZeros());
    a.p = upper.outerIndexPtr();
    a.i = upper.innerIndexPtr();
    a.x = upper.valuePtr();
    a.stype = 1;  // upper triangle stored
    a.itype = CHOLMOD_INT;
    a.xtype = CHOLMOD_REAL;
    a.dtype = CHOLMOD_DOUBLE;
    a.sorted = 1;
    a.packed = 1;
    return a;
  }
};

SparseCholesky::SparseCholesky() : impl_(std::make_unique<Impl>()) {}
SparseCholesky::~SparseCholesky() = default;

bool SparseCholesky::factorize(const Eigen::SparseMatrix<double>& K) {
  Impl& s = *impl_;
  s.upper = K.triangularView<Eigen::Upper>();
  s.upper.makeCompressed();
  const int n = static_cast<int>(K.rows());
  const bool same_pattern = s.factor && n == s.n &&
                            std::equal(s.outer.begin(), s.outer.end(), s.upper.outerIndexPtr()) &&
                            static_cast<int>(s.inner.size()) == s.upper.nonZeros() &&
                            std::equal(s.inner.begin(), s.inner.end(), s.upper.innerIndexPtr());
  cholmod_sparse a = s.view();
  if (!same_pattern) {
    if (s.factor) cholmod_free_factor(&s.factor, &s.common);
    s.factor = cholmod_analyze(&a, &s.common);
    if (!s.factor) throw std::runtime_error("CHOLMOD analysis failed (status " + std::to_string(s.common.status) + ")");
    s.n = n;
    s.outer.assign(s.upper.outerIndexPtr(), s.upper.outerIndexPtr() + n + 1);
    s.inner.assign(s.upper.innerIndexPtr(), s.upper.innerIndexPtr() + s.upper.nonZeros());
  }
  cholmod_factorize(&a, s.factor, &s.common);
  return s.common.status == CHOLMOD_OK && s.factor->minor == static_cast<size_t>(n);
}

Eigen::VectorXd SparseCholesky::solve(const Eigen::VectorXd& b) const {
  Impl& s = *impl_;
  if (!s.factor || b.size() != s.n) throw std::logic_error("SparseCholesky::solve without a matching factorisation");
  Eigen::VectorXd rhs = b;
  cholmod_dense bd{};
  bd.nrow = static_cast<size_t>(s.n);
  bd.ncol = 1;
  bd.nzmax = static_cast<size_t>(s.n);
  bd.d = static_cast<size_t>(s.n);
  bd.x = rhs.data();
  bd.xtype = CHOLMOD_REAL;
  bd.dtype = CHOLMOD_DOUBLE;
  cholmod_dense* x = cholmod_solve(CHOLMOD_A, s.factor, &bd, &s.common);
  if (!x) throw std::runtime_error("CHOLMOD solve failed (status " + std::to_string(s.common.status) + ")");
  Eigen::VectorXd out = Eigen::Map<Eigen::VectorXd>(static_cast<double*>(x->x), s.n);
  cholmod_free_dense(&x, &s.common);
  return out;
}

}  // namespace girdle
