#pragma once
// LDL^T of a fixed-size symmetric positive definite matrix with a structural zero pattern known at
// compile time (the generated code's b: GeneratedModel::kMassPattern). The elimination order and
// L's pattern (fill included) are constant expressions, and the numeric factorisation and solve are
// straight-line code over the structural non-zeros only: a fold over constexpr operation lists, so
// every index is a constant and nothing outside the pattern is read, written or multiplied.
//
// The order is minimum degree (ties: the higher index), O(N^3) as a constant expression (a greedy
// minimum-fill search is O(N^4) and exceeds the compiler's constexpr budget at 31 speeds). For b's
// pattern of a kinematic tree (the branch-induced sparsity of Featherstone 2005, "Efficient
// factorization of the joint-space inertia matrix for branched kinematic trees") a leaf of a
// subtree never has a larger degree than the subtree's root, and leaves come later in paper
// order, so the ties to the higher index eliminate leaves first (Featherstone's LTDL order) and
// there is no fill; block-diagonal patterns (beam mode families) have none either.
#include <algorithm>
#include <array>
#include <cstddef>
#include <utility>

#include <Eigen/Core>

#include "kanegen/engine/kane_solve.hpp"

namespace kanegen::detail {

template <int N>
using SparsityPattern = std::array<std::array<bool, N>, N>;

// The symbolic factorisation of a pattern.
template <int N>
struct EliminationPlan {
  std::array<int, N> order{};  // order[k]: the row (and column) of b eliminated k-th
  SparsityPattern<N> L{};      // L's strictly lower pattern in elimination order, L[i][j] for i > j
  int nnz = 0;                 // entries of that strictly lower pattern
  int fill = 0;                // of them, the ones not in b's pattern
};

template <int N>
constexpr EliminationPlan<N> plan_elimination(const SparsityPattern<N>& p) {
  EliminationPlan<N> plan{};
  SparsityPattern<N> adj{};  // the elimination graph: b's off-diagonal pattern, then the fill
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) adj[i][j] = i != j && (p[i][j] || p[j][i]);
  std::array<bool, N> done{};
  SparsityPattern<N> by_index{};  // L's pattern by b's indices: by_index[later][earlier]
  for (int k = 0; k < N; ++k) {
    int best = -1, best_deg = 0;
    for (int v = N - 1; v >= 0; --v) {
      if (done[v]) continue;
      int deg = 0;
      for (int a = 0; a < N; ++a) deg += !done[a] && adj[v][a];
      if (best < 0 || deg < best_deg) {
        best = v;
        best_deg = deg;
      }
    }
    done[best] = true;
    plan.order[k] = best;
    for (int a = 0; a < N; ++a) {
      if (done[a] || !adj[best][a]) continue;
      by_index[a][best] = true;
      for (int c = 0; c < N; ++c)
        if (c != a && !done[c] && adj[best][c]) adj[a][c] = true;
    }
  }
  std::array<int, N> position{};
  for (int k = 0; k < N; ++k) position[plan.order[k]] = k;
  for (int a = 0; a < N; ++a)
    for (int c = 0; c < N; ++c)
      if (by_index[a][c]) {
        plan.L[position[a]][position[c]] = true;
        ++plan.nnz;
        if (!(p[a][c] || p[c][a])) ++plan.fill;
      }
  return plan;
}

// One step of the numeric code. Values live in one packed array: the pivots d_j at 0..N-1, then L's
// strictly lower entries column by column (elimination order).
struct LdltOp {
  enum Kind { Load, LoadZero, Pivot, Scale, Update, Forward, Backward, Divide } kind;
  int target, a, b;
};

template <int N>
constexpr std::array<std::array<int, N>, N> packed_index(const EliminationPlan<N>& plan) {
  std::array<std::array<int, N>, N> index{};
  int e = N;
  for (int j = 0; j < N; ++j) {
    index[j][j] = j;
    for (int i = j + 1; i < N; ++i) index[i][j] = plan.L[i][j] ? e++ : -1;
  }
  return index;
}

// Load (every stored entry from b), then per column: its pivot's reciprocal, l_kj = a_kj / d_j
// (keeping a_kj for the update), a_ik -= l_ij a_kj for the pairs i >= k of the column's rows.
template <int N>
constexpr int factor_op_count(const EliminationPlan<N>& plan) {
  int n = N + plan.nnz + N + plan.nnz;
  for (int j = 0; j < N; ++j) {
    int c = 0;
    for (int i = j + 1; i < N; ++i) c += plan.L[i][j];
    n += c * (c + 1) / 2;
  }
  return n;
}

template <int N, int Count>
constexpr std::array<LdltOp, Count> factor_ops(const EliminationPlan<N>& plan, const SparsityPattern<N>& p) {
  const auto index = packed_index(plan);
  std::array<LdltOp, Count> ops{};
  int n = 0;
  for (int j = 0; j < N; ++j)
    for (int i = j; i < N; ++i) {
      if (i != j && !plan.L[i][j]) continue;
      const int r = plan.order[i], c = plan.order[j];
      ops[n++] = (i == j || p[r][c] || p[c][r]) ? LdltOp{LdltOp::Load, index[i][j], r, c}
                                                : LdltOp{LdltOp::LoadZero, index[i][j], 0, 0};
    }
  for (int j = 0; j < N; ++j) {
    ops[n++] = LdltOp{LdltOp::Pivot, j, 0, 0};
    for (int k = j + 1; k < N; ++k)
      if (plan.L[k][j]) ops[n++] = LdltOp{LdltOp::Scale, index[k][j], j, 0};
    for (int k = j + 1; k < N; ++k) {
      if (!plan.L[k][j]) continue;
      for (int i = k; i < N; ++i)
        if (plan.L[i][j]) ops[n++] = LdltOp{LdltOp::Update, index[i][k], index[i][j], index[k][j]};
    }
  }
  return ops;
}

// L z = x (column by column), z_j / d_j, L^T x = w (from the last column back): x in elimination
// order.
template <int N, int Count>
constexpr std::array<LdltOp, Count> solve_ops(const EliminationPlan<N>& plan) {
  const auto index = packed_index(plan);
  std::array<LdltOp, Count> ops{};
  int n = 0;
  for (int j = 0; j < N; ++j)
    for (int i = j + 1; i < N; ++i)
      if (plan.L[i][j]) ops[n++] = LdltOp{LdltOp::Forward, i, index[i][j], j};
  for (int j = 0; j < N; ++j) ops[n++] = LdltOp{LdltOp::Divide, j, 0, 0};
  for (int j = N - 1; j >= 0; --j)
    for (int i = N - 1; i > j; --i)
      if (plan.L[i][j]) ops[n++] = LdltOp{LdltOp::Backward, j, index[i][j], i};
  return ops;
}

template <class F, std::size_t... I>
inline void unroll([[maybe_unused]] F&& f, std::index_sequence<I...>) {
  (f(std::integral_constant<std::size_t, I>{}), ...);
}

// b = P^T L D L^T P over `Pattern` (N x N, symmetric; entries outside it are taken to be zero and
// never read). The diagonal is always factorised, whatever the pattern says of it.
template <int N, const SparsityPattern<N>& Pattern>
class SparseLdlt {
 public:
  using Matrix = Eigen::Matrix<double, N, N>;
  using Vector = Eigen::Matrix<double, N, 1>;
  static constexpr EliminationPlan<N> kPlan = plan_elimination<N>(Pattern);

  // False if b is not positive definite (a pivot is not positive, or not a number).
  bool compute(const Matrix& b) {
    std::array<double, kStored> a{};  // a local: stores into members could alias b for the compiler
    std::array<double, kStored> w{};  // a_kj before scaling, for the updates of its column
    std::array<double, N> inv_d{};
    unroll(
        [&](auto I) {
          constexpr LdltOp op = kFactor[decltype(I)::value];
          if constexpr (op.kind == LdltOp::Load) {
            a[op.target] = b(op.a, op.b);
          } else if constexpr (op.kind == LdltOp::LoadZero) {
            a[op.target] = 0.0;
          } else if constexpr (op.kind == LdltOp::Pivot) {
            inv_d[op.target] = 1.0 / a[op.target];
          } else if constexpr (op.kind == LdltOp::Scale) {
            w[op.target] = a[op.target];
            a[op.target] *= inv_d[op.a];
          } else {
            a[op.target] -= a[op.a] * w[op.b];
          }
        },
        std::make_index_sequence<kFactor.size()>{});
    const bool positive = pivots_positive(a.data(), N);
    a_ = a;
    inv_d_ = inv_d;
    return positive;
  }
  // True if every entry of b in the pattern's lower triangle and on the diagonal is finite: the ones
  // compute() reads (b is symmetric, and outside the pattern the assembly leaves its zeros).
  // 0 * x is 0 for a finite x and NaN otherwise, and a sum of zeros cannot overflow.
  bool finite(const Matrix& b) const {
    double zero = 0.0;
    unroll(
        [&](auto I) {
          constexpr LdltOp op = kFactor[decltype(I)::value];
          if constexpr (op.kind == LdltOp::Load) zero += 0.0 * b(op.a, op.b);
        },
        std::make_index_sequence<kStored>{});
    return zero == 0.0;
  }
  // The diagonal of the Cholesky factor L D^(1/2) (elimination order): sqrt of the pivots.
  double pivot(int j) const { return a_[j]; }
  Vector diagonal() const {
    Vector d;
    for (int j = 0; j < N; ++j) d[j] = a_[j];
    return d.cwiseSqrt();
  }
  // x = b^-1 f; false if x is not finite (tested before the stores: testing `out` after them made the
  // loads wait for the stores, a quarter of a 2x2 solve).
  template <class F>
  bool solve(const F& f, Eigen::Ref<Eigen::VectorXd> out) const {
    std::array<double, N> x{};  // elimination order; a local for the same reason as in compute()
    for (int k = 0; k < N; ++k) x[k] = f[kPlan.order[k]];
    unroll(
        [&](auto I) {
          constexpr LdltOp op = kSolve[decltype(I)::value];
          if constexpr (op.kind == LdltOp::Forward) {
            x[op.target] -= a_[op.a] * x[op.b];
          } else if constexpr (op.kind == LdltOp::Divide) {
            x[op.target] *= inv_d_[op.target];
          } else {
            x[op.target] -= a_[op.a] * x[op.b];
          }
        },
        std::make_index_sequence<kSolve.size()>{});
    const bool finite = all_finite(x.data(), N);
    for (int k = 0; k < N; ++k) out[kPlan.order[k]] = x[k];
    return finite;
  }

  // The operation lists (public for the benchmark that runs them as loops instead).
  static constexpr int kStored = N + kPlan.nnz;
  static constexpr std::array<LdltOp, factor_op_count(kPlan)> kFactor =
      factor_ops<N, factor_op_count(kPlan)>(kPlan, Pattern);
  static constexpr std::array<LdltOp, 2 * kPlan.nnz + N> kSolve = solve_ops<N, 2 * kPlan.nnz + N>(kPlan);

 private:
  std::array<double, kStored> a_{};
  std::array<double, N> inv_d_{};
};

template <int N, const SparsityPattern<N>& P>
bool factor(SparseLdlt<N, P>& c, const Eigen::Matrix<double, N, N>& b) {
  return c.compute(b);
}
template <int N, const SparsityPattern<N>& P>
bool factor_input_finite(const SparseLdlt<N, P>& c, const Eigen::Matrix<double, N, N>& b) {
  return c.finite(b);
}
template <int N, const SparsityPattern<N>& P>
PivotRange factor_pivot_range(const SparseLdlt<N, P>& c) {
  return ldlt_pivot_range(c, N);
}
template <int N, const SparsityPattern<N>& P, class F, class X>
bool factor_solve(const SparseLdlt<N, P>& c, const F& f, X& x) {
  return c.solve(f, x);
}

}  // namespace kanegen::detail
