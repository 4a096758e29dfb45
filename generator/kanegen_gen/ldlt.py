"""The LDL^T of b over its structural pattern, planned at generation time and emitted as
straight-line code (templates/dynamics.cpp.j2, run by runtime's engine/emitted_ldlt.hpp).

The plan is the one runtime/include/kanegen/engine/sparse_ldlt.hpp works out at compile time:
minimum degree, ties to the higher index. For b's pattern of a kinematic tree (the branch-induced
sparsity of Featherstone 2005) that eliminates leaves first and makes no fill. Emitting it from
here keeps the C++ compiler out of evaluating the plan and instantiating one lambda per operation,
which was most of the compile time of large trees.

Storage, as in sparse_ldlt.hpp: a[0..N-1] the pivots d_j (elimination order), then L's strictly
lower entries column by column. Every stored entry is a local `double` of the factor function, so
the whole factorisation is register and stack arithmetic; the results are stored once at the end.
"""

from dataclasses import dataclass
from typing import List, Tuple


@dataclass
class Plan:
    n: int
    order: List[int]  # order[k]: the row (and column) of b eliminated k-th
    L: List[List[bool]]  # strictly lower pattern in elimination order
    nnz: int
    fill: int


def plan_elimination(pattern):
    n = len(pattern)
    adj = [[i != j and (pattern[i][j] or pattern[j][i]) for j in range(n)] for i in range(n)]
    done = [False] * n
    by_index = [[False] * n for _ in range(n)]
    order = []
    for _ in range(n):
        best, best_deg = -1, 0
        for v in range(n - 1, -1, -1):
            if done[v]:
                continue
            deg = sum(1 for a in range(n) if not done[a] and adj[v][a])
            if best < 0 or deg < best_deg:
                best, best_deg = v, deg
        done[best] = True
        order.append(best)
        nbrs = [a for a in range(n) if not done[a] and adj[best][a]]
        for a in nbrs:
            by_index[a][best] = True
            for c in nbrs:
                if c != a:
                    adj[a][c] = True
    position = [0] * n
    for k, v in enumerate(order):
        position[v] = k
    L = [[False] * n for _ in range(n)]
    nnz = fill = 0
    for a in range(n):
        for c in range(n):
            if by_index[a][c]:
                L[position[a]][position[c]] = True
                nnz += 1
                if not (pattern[a][c] or pattern[c][a]):
                    fill += 1
    return Plan(n=n, order=order, L=L, nnz=nnz, fill=fill)


# Above this many operations the factorisation is written as loops over a dense lower triangle
# instead: GCC's time on one straight-line function grows faster than its length (the dense
# LDL^T of a 60-link chain, 81,000 operations, took more than 10 CPU minutes), while the loops
# over a compile-time size compile at once and vectorise. Below it (every bundled model, a chain of
# up to 20 links, a binary tree of 31) straight-line code over the pattern is the faster solve.
STRAIGHT_LINE_LIMIT = 4000


@dataclass
class Kernel:
    """The emitted factorisation as records for templates/dynamics.cpp.j2: straight-line over the
    pattern, or (dense) loops over the whole lower triangle in elimination order.
    factor: ("load", slot, b index) | ("zero", slot) | ("pivot", j) | ("scale", slot, j) |
            ("update", slot, slot_ij, slot_kj): a[slot] -= a[slot_ij] * w[slot_kj]
    solve:  ("forward", i, slot, j): x[i] -= a[slot] x[j] | ("divide", j) | ("backward", j, slot, i)"""
    n: int
    stored: int
    nnz: int
    fill: int
    order: List[int]
    dense: bool
    loads: List[Tuple[int, int]]  # (slot, b index) the factorisation reads (straight-line)
    factor: List[Tuple]
    solve: List[Tuple]
    ops: int


def kernel(pattern, limit=STRAIGHT_LINE_LIMIT):
    plan = plan_elimination(pattern)
    n, L = plan.n, plan.L
    index = {}
    e = n
    for j in range(n):
        index[(j, j)] = j
        for i in range(j + 1, n):
            if L[i][j]:
                index[(i, j)] = e
                e += 1
    factor, loads, ops = [], [], 0
    for j in range(n):
        for i in range(j, n):
            if i != j and not L[i][j]:
                continue
            r, c = plan.order[i], plan.order[j]
            if i == j or pattern[r][c] or pattern[c][r]:
                factor.append(("load", index[(i, j)], max(r, c) + n * min(r, c)))
                loads.append((index[(i, j)], max(r, c) + n * min(r, c)))
            else:
                factor.append(("zero", index[(i, j)]))
    for j in range(n):
        factor.append(("pivot", j))
        ops += 1
        rows = [k for k in range(j + 1, n) if L[k][j]]
        for k in rows:
            factor.append(("scale", index[(k, j)], j))
            ops += 1
        for k in rows:
            for i in rows:
                if i >= k:
                    factor.append(("update", index[(i, k)], index[(i, j)], index[(k, j)]))
                    ops += 2
    solve = []
    for j in range(n):
        for i in range(j + 1, n):
            if L[i][j]:
                solve.append(("forward", i, index[(i, j)], j))
                ops += 2
    for j in range(n):
        solve.append(("divide", j))
        ops += 1
    for j in range(n - 1, -1, -1):
        for i in range(n - 1, j, -1):
            if L[i][j]:
                solve.append(("backward", j, index[(i, j)], i))
                ops += 2
    dense = ops > limit
    if dense:  # the loops of the template; storage: pivots, then L column-major, N x N
        factor, solve, e = [], [], n + n * n
    return Kernel(n=n, stored=e, nnz=plan.nnz, fill=plan.fill, order=plan.order, dense=dense, loads=loads,
                  factor=factor, solve=solve, ops=ops)
