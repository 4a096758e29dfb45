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


@dataclass
class Kernel:
    """The emitted factorisation: C++ statements of factor() and solve(), and the plan's figures."""
    n: int
    stored: int
    nnz: int
    fill: int
    order: List[int]
    loads: List[Tuple[int, int, int]]  # (slot, row, column of b) the factorisation reads
    factor: List[str]
    solve: List[str]
    ops: int


def kernel(pattern):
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
    a = lambda s: "a%d" % s
    factor, loads, ops = [], [], 0
    for j in range(n):
        for i in range(j, n):
            if i != j and not L[i][j]:
                continue
            r, c = plan.order[i], plan.order[j]
            s = index[(i, j)]
            if i == j or pattern[r][c] or pattern[c][r]:
                factor.append("double %s = b[%d];" % (a(s), max(r, c) + n * min(r, c)))
                loads.append((s, max(r, c), min(r, c)))
            else:
                factor.append("double %s = 0.0;  // fill" % a(s))
    for j in range(n):
        factor.append("const double inv_d%d = 1.0 / %s;" % (j, a(j)))
        ops += 1
        rows = [k for k in range(j + 1, n) if L[k][j]]
        for k in rows:
            s = index[(k, j)]
            factor.append("const double w%d = %s;" % (s, a(s)))
            factor.append("%s *= inv_d%d;" % (a(s), j))
            ops += 1
        for k in rows:
            for i in rows:
                if i >= k:
                    factor.append("%s -= %s * w%d;" % (a(index[(i, k)]), a(index[(i, j)]), index[(k, j)]))
                    ops += 2
    factor += ["out[%d] = %s;" % (s, a(s)) for s in range(e)]
    factor += ["inv_d[%d] = inv_d%d;" % (j, j) for j in range(n)]
    solve = []
    for j in range(n):
        for i in range(j + 1, n):
            if L[i][j]:
                solve.append("x[%d] -= a[%d] * x[%d];" % (i, index[(i, j)], j))
                ops += 2
    for j in range(n):
        solve.append("x[%d] *= inv_d[%d];" % (j, j))
        ops += 1
    for j in range(n - 1, -1, -1):
        for i in range(n - 1, j, -1):
            if L[i][j]:
                solve.append("x[%d] -= a[%d] * x[%d];" % (j, index[(i, j)], i))
                ops += 2
    return Kernel(n=n, stored=e, nnz=plan.nnz, fill=plan.fill, order=plan.order, loads=loads,
                  factor=factor, solve=solve, ops=ops)
