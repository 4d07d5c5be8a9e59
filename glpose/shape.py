"""Subject shape: fixed segment lengths and girths (paper §V-B: "Limb lengths are fixed").

A shape scales the skeleton's bones (:func:`glpose.skeleton.joint_offsets`) and the skin
(:meth:`SubjectShape.local_scale`). Defaults describe an average adult; a user measures
their own subject and writes a JSON file ``{"torso_length": 0.5, ...}`` (metres; missing
entries keep the defaults, unknown ones are errors). ``"units": "mm"`` or ``"cm"`` in the file
says the values are in that unit instead; values outside :data:`PLAUSIBLE_METRES` are refused
as a probable unit error.
"""

from dataclasses import asdict, dataclass, fields

import numpy as np

from .errors import InputError
from .fileio import write_json
from .skeleton import SEATED, _finite, _read_json

UNITS = {"m": 1.0, "metres": 1.0, "meters": 1.0, "cm": 0.01, "mm": 0.001}  # metres per unit
PLAUSIBLE_METRES = (0.01, 3.0)  # metres: any human segment length or girth lies in this range


@dataclass(frozen=True)
class SubjectShape:
    """Segment lengths and girths, all in metres.

    Lengths are joint-to-joint distances of the skeleton; girths are circumferences
    (tape-measure values). Every value must be positive and finite.
    """

    torso_length: float = 0.48  # root (waist) to clavicle (top of the sternum)
    shoulder_width: float = 0.36  # between the two shoulder joints
    shoulder_drop: float = 0.03  # shoulder joints below the clavicle
    neck_length: float = 0.10  # clavicle to head base (skull base, at jaw level)
    head_height: float = 0.20  # head base to the top of the head
    upper_arm_length: float = 0.29  # shoulder to elbow
    forearm_length: float = 0.26  # elbow to wrist
    waist_girth: float = 0.84
    chest_girth: float = 0.96
    neck_girth: float = 0.37
    head_girth: float = 0.57
    upper_arm_girth: float = 0.29
    forearm_girth: float = 0.25
    # the seated body's legs (glpose.skeleton.SEATED); the paper's body ignores them
    hip_width: float = 0.18  # between the two hip joints
    hip_drop: float = 0.09  # hip joints below the waist (root)
    thigh_length: float = 0.43  # hip to knee
    shank_length: float = 0.43  # knee to ankle
    thigh_girth: float = 0.52
    calf_girth: float = 0.36

    def __post_init__(self):
        for f in fields(self):
            value = getattr(self, f.name)
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise ValueError(f"shape entry {f.name!r} must be a number, got {value!r}")
            if not _finite(value) or value <= 0:
                raise ValueError(f"shape entry {f.name!r} must be positive and finite, "
                                 f"got {value!r}")

    # --- files ---------------------------------------------------------------------
    def to_dict(self):
        return asdict(self)

    @classmethod
    def from_dict(cls, data, path=None):
        """Build from ``{name: metres}``; missing names keep the defaults.

        Raises
        ------
        InputError
            On unknown names (listing the valid ones) or invalid values.
        """
        if not isinstance(data, dict):
            raise InputError("a shape file is a JSON object of name: metres", path)
        data = dict(data)
        units = data.pop("units", "m")
        if not isinstance(units, str) or units.strip().lower() not in UNITS:
            raise InputError(f"unknown units {units!r}; valid: {', '.join(UNITS)}", path)
        scale = UNITS[units.strip().lower()]
        valid = [f.name for f in fields(cls)]
        unknown = sorted(set(data) - set(valid))
        if unknown:
            raise InputError(
                f"unknown shape entries {', '.join(unknown)}; valid: {', '.join(valid)}", path
            )
        try:
            shape = cls(**data)
        except ValueError as e:
            raise InputError(str(e), path) from None
        shape = cls(**{k: float(v) * scale for k, v in shape.to_dict().items()
                       if k in data}) if scale != 1.0 else shape
        lo, hi = PLAUSIBLE_METRES
        wrong = {k: getattr(shape, k) for k in data if not lo <= getattr(shape, k) <= hi}
        if wrong:
            name, value = next(iter(wrong.items()))
            raise InputError(
                f"shape entry {name!r} is {value:g} m, outside the human range {lo:g}-{hi:g} m; "
                f'if the file is in millimetres or centimetres, say so: "units": "mm"', path)
        return shape

    @classmethod
    def load(cls, path):
        """Read a shape JSON file (metres)."""
        return cls.from_dict(_read_json(path), path)

    def save(self, path, overwrite=False):
        """Write the shape as JSON atomically (refuses to overwrite unless asked)."""
        write_json(path, {"units": "m", **self.to_dict()}, overwrite=overwrite)

    # --- skin scaling --------------------------------------------------------------
    def local_scale(self, joint, local, reference):
        """Scale skin points from the reference shape to this one, in a joint's frame.

        A skin point bound to a joint (eq. 4) is stored in that joint's local frame for the
        reference shape; along the bone (local ``y``) it scales with the segment length,
        across it with the girth. Torso points blend waist and chest girth by height.

        Parameters
        ----------
        joint : str
            Joint name the points are bound to.
        local : (N, 3) float
            Points in the joint's frame for ``reference``, metres.
        reference : SubjectShape
            The shape the points were modelled for.

        Returns
        -------
        (N, 3) float64
            The points for this shape.
        """
        local = np.asarray(local, dtype=np.float64)
        ratio = {f.name: getattr(self, f.name) / getattr(reference, f.name) for f in fields(self)}
        sx = sz = np.ones(len(local))
        if joint == "root":
            sy = ratio["torso_length"]
            t = np.clip(local[:, 1] / (0.55 * reference.torso_length), 0.0, 1.0)
            sx = sz = (1 - t) * ratio["waist_girth"] + t * ratio["chest_girth"]
        elif joint == "clavicle_neck":
            sy, sx = ratio["neck_length"], np.full(len(local), ratio["neck_girth"])
        elif joint in ("head_base", "head_top"):
            sy, sx = ratio["head_height"], np.full(len(local), ratio["head_girth"])
        elif joint in ("clavicle_left", "clavicle_right"):
            sy, sx = ratio["shoulder_width"], np.full(len(local), ratio["chest_girth"])
        elif joint.endswith("_shoulder"):
            sy, sx = ratio["upper_arm_length"], np.full(len(local), ratio["upper_arm_girth"])
        elif joint.endswith(("_elbow", "_wrist")):
            sy, sx = ratio["forearm_length"], np.full(len(local), ratio["forearm_girth"])
        elif joint.endswith("_hip"):
            sy, sx = ratio["thigh_length"], np.full(len(local), ratio["thigh_girth"])
        elif joint.endswith(("_knee", "_ankle")):
            sy, sx = ratio["shank_length"], np.full(len(local), ratio["calf_girth"])
        else:
            raise ValueError(f"unknown joint {joint!r}; joints: {', '.join(SEATED.joint_names)}")
        if joint != "root":
            sz = sx
        return local * np.stack([sx, np.full(len(local), sy), sz], axis=1)
