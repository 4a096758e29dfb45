"""The exported model (kanegen-export's JSON) as typed records: the generator's only view of a model."""

import copy
from dataclasses import dataclass, field, replace
from typing import List, Optional, Tuple


@dataclass(frozen=True)
class Dof:
    """One joint angle or translation: `axis` of n^{k*}, `coord`/`speed` -1 where it has none."""
    index: int
    name: str
    axis: int
    mode: str  # free, locked or prescribed
    locked_value: float
    coord: int
    speed: int

    @property
    def free(self):
        return self.mode == "free"


@dataclass(frozen=True)
class InvariantBlock:
    """One block of a body's invariant pattern as the runtime lays it out (invariant_layout())."""
    name: str
    rows: int
    cols: int
    offset: int


@dataclass
class Body:
    number: int  # paper numbering, 1-based; `index` is the runtime's 0-based one
    name: str
    parent: int
    flexible: bool
    n_modes: int
    modal_coord: int
    modal_speed: int
    families: List[str]
    quaternion: bool
    quat_coord: int
    quat_speed: int
    angles: List[Dof]
    translations: List[Dof]
    joint_position: Tuple[float, float, float]
    joint_on_beam: bool
    joint_arc_length: float
    R_PJ: List[List[float]]
    invariant_pattern: str
    invariant_layout: List[InvariantBlock]
    n_membrane_elements: int
    has_damping: bool
    phi_mask: Optional[List[List[int]]] = None  # connection-point shapes' non-zeros (joint on a beam)
    psi_mask: Optional[List[List[int]]] = None
    K_pattern: str = ""
    G_axial_patterns: List[str] = field(default_factory=list)

    @property
    def index(self):
        return self.number - 1

    @property
    def axial_modes(self):
        return [r for r, f in enumerate(self.families) if f == "axial"]


@dataclass(frozen=True)
class Speed:
    index: int
    name: str
    kind: str
    body: int
    prescribed: bool
    index_in_set: int  # position in y (free) or in the prescribed set


@dataclass(frozen=True)
class Load:
    body: int
    kind: str  # force or torque
    frame: str  # world or body
    has_profile: bool


@dataclass
class ExportedModel:
    name: str
    content_hash: str
    gravity: Tuple[float, float, float]
    gravity_zero: bool
    geometric_stiffening: bool
    nq: int
    nu: int
    ny: int
    np: int
    bodies: List[Body]
    speeds: List[Speed]
    coordinates: List[str]
    loads: List[Load]

    def body(self, k):
        """Body k in the paper's numbering (1-based)."""
        return self.bodies[k - 1]

    def free_speeds(self):
        return [s.index for s in self.speeds if not s.prescribed]

    def prescribed_speeds(self):
        return [s.index for s in self.speeds if s.prescribed]


def _dof(d):
    return Dof(index=d["index"], name=d["name"], axis=d["axis"], mode=d["mode"],
               locked_value=float(d["locked_value"]), coord=d["coord"], speed=d["speed"])


def _body(b):
    mask = b.get("joint_shape_mask")
    return Body(number=b["number"], name=b["name"], parent=b["parent"], flexible=b["flexible"],
                n_modes=b["n_modes"], modal_coord=b["modal_coord"], modal_speed=b["modal_speed"],
                families=list(b["families"]), quaternion=b["quaternion"], quat_coord=b["quat_coord"],
                quat_speed=b["quat_speed"], angles=[_dof(d) for d in b["angles"]],
                translations=[_dof(d) for d in b["translations"]],
                joint_position=tuple(b["joint_position"]), joint_on_beam=b["joint_on_beam"],
                joint_arc_length=float(b["joint_arc_length"]), R_PJ=b["R_PJ"],
                invariant_pattern=b["invariant_pattern"],
                invariant_layout=[InvariantBlock(**blk) for blk in b["invariant_layout"]],
                n_membrane_elements=b["n_membrane_elements"], has_damping=b["has_damping"],
                phi_mask=mask["phi"] if mask else None, psi_mask=mask["psi"] if mask else None,
                K_pattern=b.get("K_pattern", ""), G_axial_patterns=list(b.get("G_axial_patterns", [])))


def from_json(d):
    """The export JSON (a dict) as an ExportedModel."""
    return ExportedModel(
        name=d["name"], content_hash=d["content_hash"], gravity=tuple(float(x) for x in d["gravity"]),
        gravity_zero=d["gravity_zero"], geometric_stiffening=d["options"]["geometric_stiffening"],
        nq=d["nq"], nu=d["nu"], ny=d["ny"], np=d["np"],
        bodies=[_body(b) for b in d["bodies"]],
        speeds=[Speed(index=s["index"], name=s["name"], kind=s["kind"], body=s["body"],
                      prescribed=s["prescribed"], index_in_set=s["index_in_set"]) for s in d["speeds"]],
        coordinates=list(d["coordinates"]),
        loads=[Load(body=l["body"], kind=l["kind"], frame=l["frame"], has_profile=l["has_profile"])
               for l in d["loads"]])


def everything_present(model):
    """The same topology with every joint's six DOFs free (Euler parameters), gravity on, and full
    connection-point shapes: the reference the --report compares with."""
    full = copy.deepcopy(model)
    if full.gravity_zero:
        full.gravity, full.gravity_zero = (0.0, 0.0, -9.81), False
    coords, speeds = [], []

    def add(kind, body, name):
        speeds.append(Speed(index=len(speeds), name=name, kind=kind, body=body, prescribed=False,
                            index_in_set=len(speeds)))
        return len(speeds) - 1

    for b in full.bodies:
        b.quaternion, b.angles, b.quat_coord = True, [], len(coords)
        coords += ["%s.q%s" % (b.name, c) for c in "wxyz"]
        b.quat_speed = add("rotation", b.number, b.name + ".w1")
        add("rotation", b.number, b.name + ".w2")
        add("rotation", b.number, b.name + ".w3")
    for b in full.bodies:
        b.translations = []
        for a in range(3):
            name = "%s.t%d" % (b.name, a + 1)
            b.translations.append(Dof(index=a, name=name, axis=a, mode="free", locked_value=0.0,
                                      coord=len(coords), speed=add("translation", b.number, name)))
            coords.append(name)
    for b in full.bodies:
        if b.n_modes:
            b.modal_coord, b.modal_speed = len(coords), len(speeds)
            for r in range(b.n_modes):
                coords.append("%s.mode%d" % (b.name, r + 1))
                add("modal", b.number, coords[-1])
        if b.joint_on_beam:
            M = full.body(b.parent).n_modes
            b.phi_mask, b.psi_mask = [[1] * M for _ in range(3)], [[1] * M for _ in range(3)]
    return replace(full, speeds=speeds, coordinates=coords, nq=len(coords), nu=len(speeds), ny=len(speeds), np=0)
