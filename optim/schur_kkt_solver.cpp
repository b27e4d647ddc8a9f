#include "optim/schur_kkt_solver.hpp"

#include <algorithm>
#include <cstdlib>
#include <numeric>
#include <stdexcept>
#include <string>

extern "C" {
void dpbtrf_(const char* uplo, const int* n, const int* kd, double* ab, const int* ldab, int* info);
void dpbtrs_(const char* uplo, const int* n, const int* kd, const int* nrhs, const double* ab, const int* ldab,
             double* b, const int* ldb, int* info);
}

namespace girdle {
namespace {

// Smallest share of S_jj a Cholesky pivot may keep before the row counts as dependent
// (about 500 rounding units).
constexpr double kPivotFloor = 1e-13;

// Breadth-first search from `start` over the nodes not yet `taken`, marking those it reaches
// with `stamp`; returns them in visiting order and, in `depth`, the level of the last one.
std::vector<int> breadthFirst(int start, const std::vector<std::vector<int>>& adj, const std::vector<char>& taken,
                              std::vector<int>& mark, int stamp, int& depth) {
  std::vector<int> order{start}, level{0};
  mark[start] = stamp;
  for (std::size_t head = 0; head < order.size(); ++head) {
    for (int j : adj[order[head]]) {
      if (!taken[j] && mark[j] != stamp) {
        mark[j] = stamp;
        order.push_back(j);
        level.push_back(level[head] + 1);
      }
    }
  }
  depth = level.back();
  return order;
}

// Reverse Cuthill–McKee order of an undirected graph whose adjacency lists are sorted by
// ascending degree. Each component starts at a pseudo-peripheral node: the search is repeated
// from the last node it reached until it gets no deeper.
std::vector<int> reverseCuthillMcKee(const std::vector<std::vector<int>>& adj) {
  const int n = static_cast<int>(adj.size());
  std::vector<int> by_degree(n);
  std::iota(by_degree.begin(), by_degree.end(), 0);
  std::stable_sort(by_degree.begin(), by_degree.end(), [&](int a, int b) { return adj[a].size() < adj[b].size(); });
  std::vector<char> taken(n, 0);
  std::vector<int> mark(n, -1), order;
  order.reserve(n);
  int stamp = 0;
  for (int start : by_degree) {
    if (taken[start]) continue;
    int depth = -1;
    std::vector<int> component;
    for (int round = 0; round < 5; ++round) {
      int d = 0;
      std::vector<int> found = breadthFirst(start, adj, taken, mark, stamp++, d);
      if (d <= depth) break;
      depth = d;
      component = std::move(found);
      start = component.back();
    }
    for (int j : component) taken[j] = 1;
    order.insert(order.end(), component.begin(), component.end());
  }
  std::reverse(order.begin(), order.end());
  return order;
}

}  // namespace

SchurKktSolver::SchurKktSolver(int n, std::span<const int> rows, std::span<const int> cols, double max_band_doubles)
    : n_(n), max_band_doubles_(max_band_doubles), rows_(rows.begin(), rows.end()), cols_(cols.begin(), cols.end()) {
  if (rows.size() != cols.size()) throw std::invalid_argument("SchurKktSolver: rows and cols differ in length");
  for (std::size_t k = 0; k < rows_.size(); ++k) {
    if (rows_[k] < 0 || rows_[k] >= n || cols_[k] < 0 || cols_[k] >= n)
      throw std::invalid_argument("SchurKktSolver: entry " + std::to_string(k) + " out of range");
    if (rows_[k] == cols_[k]) diag_triplets_.push_back(static_cast<int>(k));
  }
}

bool SchurKktSolver::analyse(const std::vector<char>& is_primal) {
  analysed_ = false;
  is_primal_ = is_primal;
  primal_.clear();
  dual_.clear();
  local_.assign(n_, -1);
  for (int i = 0; i < n_; ++i) {
    std::vector<int>& group = is_primal[i] ? primal_ : dual_;
    local_[i] = static_cast<int>(group.size());
    group.push_back(i);
  }
  const int np = primalCount(), nd = dualCount();

  // A (duals × primals) by primal column, duplicates merged.
  std::vector<std::vector<std::pair<int, int>>> col(np);  // (dual local, triplet)
  for (std::size_t k = 0; k < rows_.size(); ++k) {
    const int r = rows_[k], c = cols_[k];
    if (r == c) continue;
    if (is_primal[r] == is_primal[c]) {
      reason_ = std::string("entry (") + std::to_string(r) + ", " + std::to_string(c) + ") joins two " +
                (is_primal[r] ? "primal" : "dual") + " indices";
      return false;
    }
    const int p = is_primal[r] ? r : c, d = is_primal[r] ? c : r;
    col[local_[p]].push_back({local_[d], static_cast<int>(k)});
  }
  // Graph of S = A H⁻¹ Aᵀ on the duals: two duals are adjacent if a primal column has both.
  std::vector<std::vector<int>> row_cols(nd);
  for (int p = 0; p < np; ++p) {
    std::sort(col[p].begin(), col[p].end());
    for (std::size_t e = 0; e < col[p].size(); ++e)
      if (e == 0 || col[p][e].first != col[p][e - 1].first) row_cols[col[p][e].first].push_back(p);
  }
  std::vector<std::vector<int>> adj(nd);
  std::vector<int> stamp(nd, -1);
  for (int i = 0; i < nd; ++i) {
    stamp[i] = i;
    for (int p : row_cols[i])
      for (const auto& [j, k] : col[p])
        if (stamp[j] != i) {
          stamp[j] = i;
          adj[i].push_back(j);
        }
  }
  for (auto& a : adj) std::sort(a.begin(), a.end(), [&](int x, int y) { return adj[x].size() < adj[y].size(); });
  // Two candidate orders, the narrower band wins: reverse Cuthill–McKee, and the duals sorted
  // by the first and last primal they touch. The second follows the caller's own variable
  // order; for the sharing NLP (variables frame by frame) it puts each frame's rows next to
  // the activation rows that leave the frame (half-bandwidth 57 against RCM's 148 on the
  // coupled 100 Hz abduction).
  std::vector<int> by_primal(nd);
  std::iota(by_primal.begin(), by_primal.end(), 0);
  auto span_of = [&](int d) {
    return row_cols[d].empty() ? std::pair{np, np} : std::pair{row_cols[d].front(), row_cols[d].back()};
  };
  std::stable_sort(by_primal.begin(), by_primal.end(), [&](int x, int y) { return span_of(x) < span_of(y); });
  auto bandwidth_of = [&](const std::vector<int>& order, std::vector<int>& pos) {
    pos.assign(nd, 0);
    for (int k = 0; k < nd; ++k) pos[order[k]] = k;
    int kd = 0;
    for (int i = 0; i < nd; ++i)
      for (int j : adj[i]) kd = std::max(kd, std::abs(pos[i] - pos[j]));
    return kd;
  };
  std::vector<int> rcm_pos;
  const int kd_rcm = bandwidth_of(reverseCuthillMcKee(adj), rcm_pos);
  kd_ = bandwidth_of(by_primal, band_pos_);
  if (kd_rcm < kd_) {
    kd_ = kd_rcm;
    band_pos_ = std::move(rcm_pos);
  }
  if (static_cast<double>(kd_ + 1) * nd > max_band_doubles_) {
    reason_ = "the ordered Schur complement has half-bandwidth " + std::to_string(kd_) + " for " + std::to_string(nd) +
              " duals (band storage over the limit)";
    return false;
  }

  // Column storage with one entry per (dual, primal) pair, sorted by band position; triplet k
  // adds to entry col_triplet_[k].
  col_start_.assign(np + 1, 0);
  col_dual_.clear();
  col_triplet_.assign(rows_.size(), -1);
  for (int p = 0; p < np; ++p) {
    for (auto& [d, k] : col[p]) d = band_pos_[d];
    std::sort(col[p].begin(), col[p].end());
    for (std::size_t e = 0; e < col[p].size(); ++e) {
      if (e == 0 || col[p][e].first != col[p][e - 1].first) col_dual_.push_back(col[p][e].first);
      col_triplet_[col[p][e].second] = static_cast<int>(col_dual_.size()) - 1;
    }
    col_start_[p + 1] = static_cast<int>(col_dual_.size());
  }
  reason_.clear();
  analysed_ = true;
  return true;
}

SchurKktSolver::Status SchurKktSolver::factorize(std::span<const double> values) {
  factorised_ = false;
  if (values.size() != rows_.size()) throw std::invalid_argument("SchurKktSolver::factorize: wrong number of values");
  diag_.assign(n_, 0.0);
  for (int k : diag_triplets_) diag_[rows_[k]] += values[k];
  split_.resize(n_);
  for (int i = 0; i < n_; ++i) split_[i] = diag_[i] > 0.0;
  if ((!analysed_ || split_ != is_primal_) && !analyse(split_)) return Status::kNotApplicable;

  const int np = primalCount(), nd = dualCount(), ld = kd_ + 1;
  h_.resize(np);
  for (int p = 0; p < np; ++p) h_[p] = diag_[primal_[p]];
  a_.assign(col_dual_.size(), 0.0);
  for (std::size_t k = 0; k < rows_.size(); ++k)
    if (col_triplet_[k] >= 0) a_[col_triplet_[k]] += values[k];

  // S = A H⁻¹ Aᵀ + D in lower band storage: S(i, j), i ≥ j, at band_[j ld + i − j]. A column's
  // entries are sorted by band position, so e2 ≥ e1 gives i ≥ j.
  band_.assign(static_cast<std::size_t>(ld) * nd, 0.0);
  double* band = band_.data();
  for (int d = 0; d < nd; ++d) band[static_cast<std::size_t>(band_pos_[d]) * ld] -= diag_[dual_[d]];
  for (int p = 0; p < np; ++p) {
    const double inv_h = 1.0 / h_[p];
    const int end = col_start_[p + 1];
    for (int e1 = col_start_[p]; e1 < end; ++e1) {
      const double w = a_[e1] * inv_h;
      double* column = band + static_cast<std::size_t>(col_dual_[e1]) * (ld - 1);  // + i gives S(i, j)
      for (int e2 = e1; e2 < end; ++e2) column[col_dual_[e2]] += w * a_[e2];
    }
  }
  if (nd > 0) {
    pivot_scale_.resize(nd);
    for (int j = 0; j < nd; ++j) pivot_scale_[j] = band[static_cast<std::size_t>(j) * ld];
    int info = 0;
    dpbtrf_("L", &nd, &kd_, band, &ld, &info);
    if (info != 0) return Status::kSingular;
    // A pivot that kept almost nothing of its diagonal (L_jj² = S_jj − Σ L_jk²) is rounding
    // noise of a dependent row, not information: singular, as a pivoting LDLᵀ would say.
    for (int j = 0; j < nd; ++j) {
      const double l = band[static_cast<std::size_t>(j) * ld];
      if (l * l <= kPivotFloor * pivot_scale_[j]) return Status::kSingular;
    }
  }
  factorised_ = true;
  return Status::kOk;
}

void SchurKktSolver::solve(std::span<double> b) const {
  if (!factorised_ || static_cast<int>(b.size()) != n_)
    throw std::logic_error("SchurKktSolver::solve without a matching factorisation");
  const int np = primalCount(), nd = dualCount(), ld = kd_ + 1;
  // S y = A H⁻¹ r_P − r_D, then x = H⁻¹ (r_P − Aᵀ y).
  work_.assign(nd, 0.0);
  for (int d = 0; d < nd; ++d) work_[band_pos_[d]] = -b[dual_[d]];
  for (int p = 0; p < np; ++p) {
    const double t = b[primal_[p]] / h_[p];
    for (int e = col_start_[p]; e < col_start_[p + 1]; ++e) work_[col_dual_[e]] += a_[e] * t;
  }
  if (nd > 0) {
    int info = 0;
    const int one = 1;
    dpbtrs_("L", &nd, &kd_, &one, band_.data(), &ld, work_.data(), &nd, &info);
  }
  for (int p = 0; p < np; ++p) {
    double r = b[primal_[p]];
    for (int e = col_start_[p]; e < col_start_[p + 1]; ++e) r -= a_[e] * work_[col_dual_[e]];
    b[primal_[p]] = r / h_[p];
  }
  for (int d = 0; d < nd; ++d) b[dual_[d]] = work_[band_pos_[d]];
}

}  // namespace girdle
