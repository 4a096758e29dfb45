"""Topology of an exported model: tree array (paper notation) and the DOF map."""


class Topology:
    def __init__(self, model):
        self.model = model
        self.n = len(model.bodies)
        self.parent = [0] + [b.parent for b in model.bodies]  # parent[k], index 0 unused
        for k in range(1, self.n + 1):
            if not 0 <= self.parent[k] < k:
                raise ValueError("bodies not in paper order: parent of %d is %d" % (k, self.parent[k]))

    def path(self, k):
        """k, Gamma^1(k), ..., down to the body on ground."""
        out = []
        while k:
            out.append(k)
            k = self.parent[k]
        return out

    def body(self, k):
        return self.model.body(k)

    def body_speeds(self, k):
        """Extended speed indices that belong to body k's joint (and modes), sorted."""
        b = self.body(k)
        s = []
        if b.quaternion:
            s += [b.quat_speed + a for a in range(3)]
        s += [a.speed for a in b.angles if a.speed >= 0]
        s += [t.speed for t in b.translations if t.speed >= 0]
        if b.n_modes:
            s += [b.modal_speed + r for r in range(b.n_modes)]
        return sorted(s)

    def path_speeds(self, k):
        """Speeds whose columns of W_k, V_k can be non-zero: the joint and modal speeds on the path
        (a body's own modal speeds do not move its origin or frame, but its children's joints)."""
        s = set()
        for j in self.path(k):
            b = self.body(j)
            own = set(self.body_speeds(j))
            if j == k and b.n_modes:
                own -= set(range(b.modal_speed, b.modal_speed + b.n_modes))
            s |= own
        return sorted(s)

    def free_speeds(self):
        return self.model.free_speeds()

    def prescribed_speeds(self):
        return self.model.prescribed_speeds()

    def tree_array(self):
        """gamma[i][k] = Gamma^i(k) (0 past the root) and H[k], as in the paper."""
        H = [0] * (self.n + 1)
        for k in range(1, self.n + 1):
            H[k] = len(self.path(k)) - 1
        hmax = max(H[1:]) if self.n else 0
        gamma = [[0] * (self.n + 1) for _ in range(hmax + 1)]
        for k in range(1, self.n + 1):
            for i, j in enumerate(self.path(k)):
                gamma[i][k] = j
        return gamma, H
