"""Fitting schedules: full, hierarchical (paper §VI-D, Table II) and combined (§VI-E).

A schedule is data: a tuple of :class:`Stage`, each naming the DOF it optimises, the body
parts it makes visible and its inertia sampling ``N`` (eq. 10). The same loop runs every
schedule (:meth:`Fitter.run_stages`). Stages with the same ``group`` depend only on earlier
groups — the head, left-arm and right-arm sub-chains are independent given the torso — and
are run in lockstep with all their particles in one GPU batch (beyond the paper, its §VII);
``batched=False`` runs them one after another as the paper does.

Visibility: a stage sees the parts fitted by earlier groups plus its own; parts not yet fitted
are hidden (§VI-D). In sequential mode a stage also sees the siblings fitted before it.
"""

import time
from contextlib import contextmanager
from dataclasses import dataclass, field, replace

import numpy as np

from .body import ALL_PARTS, JOINT_INDEX, PART_NAMES, descends, hidden_closure
from .fitness import (
    ARM_PROBE_MM,
    ARM_PROBE_MOVES,
    get_fitness,
    quality_report,
    residual_pieces,
    with_arm_slack,
    xor,
)
from .hull import SilhouetteTest
from .keypoints import KEYPOINT_JOINTS, KEYPOINT_PART, model_keypoint_joints
from .optimisers import PSOOptimiser
from .pso import PSOResult, run_swarms_batched
from .skeleton import DOF_NAMES, SEATED

# The paper's DOF keep their indices in the seated body's vector, so its index serves both.
DOF_INDEX = SEATED.dof_index
BETA0 = DOF_INDEX["beta0"]  # the torso's facing: its twist about the spine (eq. 3)


@dataclass(frozen=True)
class Stage:
    """One optimisation stage.

    Attributes
    ----------
    name : str
    dofs : tuple of str
        DOF names optimised (the rest stay at their current values).
    parts : tuple of str
        Body parts this stage makes visible (added to those already fitted).
    n_changes : int
        ``N`` of the exponential inertia schedule (eq. 10): more for harder stages.
    group : str
        Stages sharing a group are independent and may run in one batch.
    w_start : float or None
        Starting inertia (the combined step uses 0.5); None = ``A``.
    init_sigma : float or None
        If set, the swarm starts around the current pose: Gaussian with this standard deviation
        as a fraction of each DOF's range (clipped), the current pose itself is particle 0.
    restarts : int
        Independent swarms run together in the same batch; the best one is kept.
    screen : int
        With a :class:`glpose.hull.SilhouetteTest` (``Fitter(hull=...)``), this many uniform
        random candidates are screened before the swarm starts and it starts from the
        ``n_particles`` whose bones lie most inside the silhouettes: the limb's small basin
        is found by geometry instead of by chance, for no fitness evaluations. 0 = start
        uniformly at random (the paper). A Fitter without a hull refuses a stage that asks
        for a screen or a preselection (ValueError), rather than skip it without a word.
    preselect : int
        With ``screen``: the swarm starts from the ``n_particles`` best **by the fitness** of
        the ``preselect`` best-screened candidates, evaluated in one batch (``preselect``
        fitness evaluations). The hull cannot tell a forearm hanging beside the torso from
        one folded in front of it (both lie inside every silhouette); the fitness can.
        0 = start from the screen's best directly.
    pivot : tuple of str
        Joints whose mean position stays where it was while the stage's (root orientation)
        DOF change: the root location moves with them (clipped to its bounds). Rotating the
        torso about its centre found by the location stage, not about the waist, removes
        the lean/shift ambiguity of an upright torso placed on a leaning one (beyond the
        paper, whose stage 2 turns the torso about the fixed root). Empty = no pivot.
    hold : tuple of str
        Joints whose world positions stay where they were while the stage's DOF change:
        the DOF in ``hold_by`` are re-solved to keep them (:func:`hold_joints`). Moving the
        torso with the arms held lets a local swarm take the coupled step "torso down,
        shoulders and arms where they are" that it could not find one block at a time
        (beyond the paper; :func:`refinement` sets it). Empty = no hold.
    hold_by : tuple of str
        DOF names re-solved to hold ``hold`` (the stage's own DOF are never among them).
    mirror : bool
        After this stage, carry two hypotheses through the following stages: the stage's
        result and its mirror, the torso turned half a turn about its own spine (``beta0``
        + 180 degrees, the innermost rotation of eq. 3). Silhouettes barely tell a torso's
        front from its back; the arms, which bend only forwards at the elbow, and the head
        do. The hypothesis with the lower whole-body cost is kept at the first ``decide``
        stage (or at the end of the schedule): a beam of two, not a prior on the facing.
    decide : bool
        Keep the best hypothesis of the beam before this stage runs (see ``mirror``).
    coarse : bool
        Evaluated at the coarse fidelity: on the Fitter's ``coarse`` evaluator, one
        subdivision level down at half the resolution scale (beyond the paper; see
        :func:`coarse_stages`), where the Fitter has one; otherwise like any stage.
    """

    name: str
    dofs: tuple
    parts: tuple
    n_changes: int
    group: str
    w_start: float = None
    init_sigma: float = None
    restarts: int = 1
    screen: int = 0
    preselect: int = 0
    pivot: tuple = ()
    hold: tuple = ()
    hold_by: tuple = ()
    mirror: bool = False
    decide: bool = False
    coarse: bool = False


# N per stage: the paper samples the 4-DOF upper-arm stages more densely (§VI-D); we use
# N = 20 for 2-3 DOF stages and N = 35 for the 4-DOF ones.
#
# Beyond the paper (each measured on the accuracy benchmark, benchmarks/accuracy.py):
# * the torso turns about its centre (``pivot``): stage 1 places an upright torso on the
#   observed one, which for a leaning person puts the waist where the torso's middle is;
#   turning about the fixed waist (the paper) cannot undo that shift, turning about the
#   torso centre can;
# * each 4-DOF upper-arm swarm starts from the best of 2,000 random arms screened by the
#   silhouettes' visual hull (``screen``; no fitness evaluations): with the forearm hidden,
#   an upper arm laid along the observed forearm can score better than the true one, and a
#   swarm started anywhere finds that basin as often as the right one; the lower-arm stages
#   screen 500 forearms the same way and start from the 10 fittest of the 40 best
#   (``preselect``), because a forearm folded in front of the torso is as "inside the hull"
#   as the true one;
# * ``combined`` runs a refinement pass (:func:`refinement`, blocks that hold the parts
#   below them) between the hierarchy and the 20-D step, and ends with a held compass
#   search (:class:`CompassStage`); a second refinement pass in its place was worse.
# ``paper-hierarchical`` and ``paper-combined`` are Table II as printed: one swarm per stage,
# uniform starts, the waist fixed in stage 2.
TORSO_CENTRE = ("root", "clavicle_neck")  # joints whose mean is the torso's centre
HIERARCHICAL = (
    Stage("root location", ("root_x", "root_y", "root_z"), ("torso",), 20, "torso-location"),
    Stage("root orientation", ("alpha0", "beta0", "gamma0"), ("torso",), 20, "torso-orientation",
          pivot=TORSO_CENTRE, mirror=True),
    Stage("neck and head", ("alpha1", "gamma1"), ("head",), 20, "upper"),
    Stage("left upper arm", ("alpha2", "gamma2", "alpha3", "gamma3"), ("left_upper_arm",), 35,
          "upper", screen=2000),
    Stage("right upper arm", ("alpha5", "gamma5", "alpha6", "gamma6"), ("right_upper_arm",), 35,
          "upper", screen=2000),
    Stage("left lower arm", ("beta3", "alpha4"), ("left_lower_arm",), 20, "lower", screen=500,
          preselect=40),
    Stage("right lower arm", ("beta6", "alpha7"), ("right_lower_arm",), 20, "lower",
          screen=500, preselect=40),
)
PAPER_HIERARCHICAL = tuple(replace(s, restarts=1, screen=0, preselect=0, pivot=(),
                                   mirror=False) for s in HIERARCHICAL)
FULL = (Stage("full", DOF_NAMES, PART_NAMES, 60, "full"),)
COMBINED_STEP = Stage("combined", DOF_NAMES, PART_NAMES, 40, "combined", w_start=0.5,
                      init_sigma=0.03)
# The seated body (beyond the paper): each leg is a sub-chain like an arm, fitted in the same
# lockstep batches, the thigh (flexion, abduction) with the arms' upper arms from hull-screened
# starts and the shank (the thigh's twist, knee flexion) with the forearms.
LEG_STAGES = (
    Stage("left thigh", ("alpha8", "gamma8"), ("left_thigh",), 20, "upper", screen=2000),
    Stage("right thigh", ("alpha10", "gamma10"), ("right_thigh",), 20, "upper", screen=2000),
    Stage("left shank", ("beta8", "alpha9"), ("left_shank",), 20, "lower", screen=500,
          preselect=40),
    Stage("right shank", ("beta10", "alpha11"), ("right_shank",), 20, "lower", screen=500,
          preselect=40),
)
# (Tried and not kept: the torso stages seeing seated thighs as well, on the thought that a
# torso with its lap points the way it faces. On random rigs, seed 0, the first 7 poses: 2
# within 50 mm against 5 without; only the location stage seeing them, the legs starting
# seated: the same 2 of 7, and 3 of the first 8 of seed 1 as without. The thighs drawn at a
# seated default pull the root towards where they fit, not where the waist is. The orientation
# stage alone seeing them, the thighs started forward: random rigs on silhouettes 15 -> 23 of
# 32 within 50 mm, but the README's Utrecht track without keypoints 116 -> 243 mm, the torso
# leaning back 22 degrees and the thighs down into the chair; ARCHITECTURE.md, "The seated
# body's facing".)
SEATED_HIERARCHICAL = HIERARCHICAL[:5] + LEG_STAGES[:2] + HIERARCHICAL[5:] + LEG_STAGES[2:]


def refinement(stages, n_changes=10, sigma=0.02, label="refine"):
    """A block-coordinate pass over ``stages`` (beyond the paper): each stage's DOF again, as a
    local swarm around the current pose with **every part visible** (w = 0.5, Gaussian start
    of ``sigma`` of each range, N = ``n_changes``), sub-chains still batched. The hierarchy
    fits each part with its descendants hidden, which biases it (an upper arm without its
    forearm, a torso pulled towards the hidden head and arms); seeing the whole body, each
    block corrects what that bias left, in a space small enough for 10 particles.

    Each block **holds** the joints of the parts hanging from its own (``Stage.hold``),
    re-solving the DOF of the later stages that fit those parts: a torso block moves the
    torso with the head and arms kept in place, an upper-arm block moves the upper arm with
    the wrist kept in place. Without it a block can only move its descendants rigidly with
    it, which the already fitted limbs veto. Stage names and groups are prefixed with
    ``label`` (a second pass gets another, so the two read apart in plots and results).
    "Every part" is every part the stages fit (the seated body's legs with its stages)."""
    out = []
    whole = tuple(p for p in ALL_PARTS if any(p in s.parts for s in stages))
    for s in stages:
        below = [t for t in stages if any(descends(p, q) for p in t.parts for q in s.parts)]
        hold = tuple(j for t in below for p in t.parts for j in ALL_PARTS[p][0])
        hold_by = tuple(n for t in below for n in t.dofs if n not in s.dofs)
        out.append(replace(s, name=f"{label} {s.name}", parts=whole, n_changes=n_changes,
                           group=f"{label} {s.group}", w_start=0.5, init_sigma=sigma,
                           restarts=1, screen=0, preselect=0, hold=tuple(dict.fromkeys(hold)),
                           hold_by=tuple(dict.fromkeys(hold_by)), mirror=False,
                           decide=False))
    out[0] = replace(out[0], decide=True)  # the facing hypotheses are decided by now
    return tuple(out)


REFINEMENT = refinement(HIERARCHICAL)
SEATED_REFINEMENT = refinement(SEATED_HIERARCHICAL)


class _NoSwarm:
    """What the schedule loop reads of a stage, for a stage that runs no swarm: it starts no
    facing beam (``mirror``), decides none (``decide``) and screens no starts (``screen``,
    ``preselect``)."""

    mirror = False
    decide = False
    screen = 0
    preselect = 0
    coarse = False


@dataclass(frozen=True)
class CompassStage(_NoSwarm):
    """A held compass search (beyond the paper): the last stage of ``combined``.

    A compass (pattern) search (Hooke & Jeeves 1961; Kolda, Lewis & Torczon 2003) over
    ``moves``, each a one-DOF :class:`Stage` with its own hold: every iteration tries each
    move at ``+step`` and ``-step`` from the current pose (all of them in one evaluator
    batch, the whole body visible), takes the best improvement or, if cheaper, all the
    improving moves applied in turn (one more evaluation), multiplies the step of an
    improving move by ``expand`` and halves the step of a move that improved neither way. It
    stops when every step is below ``min_step`` or after ``budget`` evaluations. Steps are
    fractions of each DOF's search range; ``beta0`` wraps round its full circle.

    The swarms before it end near the truth but not on it: measured on random rigs the true
    pose costs 10-30 % less than where ``combined`` stopped. A swarm of 10 in 2-4 DOF stops
    once its inertia has decayed, and the coupled errors it leaves (a clavicle pushed forward
    with the upper arm flexed less to reach the same elbow, a torso turned with the arms
    reaching back) are along directions no single block moves. The holds make those moves
    single steps: a clavicle move keeps the elbow and wrist where they are by re-solving the
    arm below it, a torso move keeps the head and hands (:func:`hold_joints`).

    Duck-types as a stage for the schedule loop (``group``, ``parts``, ``dofs`` and the
    flags of :class:`_NoSwarm`)."""

    name: str
    moves: tuple
    budget: int = 1000
    step: float = 0.08
    min_step: float = 0.004
    expand: float = 1.5
    group: str = "compass"
    parts: tuple = PART_NAMES
    coarse: bool = False

    @property
    def dofs(self):
        return tuple(dict.fromkeys(m.dofs[0] for m in self.moves))


_ARM_CHAINS = ((("alpha2", "gamma2"), ("alpha3", "gamma3", "beta3", "alpha4"),
                ("l_elbow", "l_wrist")),
               (("alpha5", "gamma5"), ("alpha6", "gamma6", "beta6", "alpha7"),
                ("r_elbow", "r_wrist")))
# Fitter.arm_slack's moves: fixed unit directions in an arm's six DOF (its clavicle's two,
# the shoulder's three, the elbow), drawn once from a fixed seed so that every fit is probed
# alike, and the bisection steps that scale each to ARM_PROBE_MM.
ARM_PROBE_DIRECTIONS = np.random.default_rng(0).normal(size=(ARM_PROBE_MOVES, 6))
ARM_PROBE_DIRECTIONS /= np.linalg.norm(ARM_PROBE_DIRECTIONS, axis=1, keepdims=True)
ARM_PROBE_BISECTIONS = 20
_ARM_PROBE_JOINTS = (("l_shoulder", "l_elbow", "l_wrist"), ("r_shoulder", "r_elbow", "r_wrist"))
_ARM_PROBE_SIZE = 1 + len(_ARM_PROBE_JOINTS) * ARM_PROBE_MOVES  # the fit and every move
_TORSO_DOFS = ("root_x", "root_y", "root_z", "alpha0", "beta0", "gamma0")
_LEG_CHAINS = ((("alpha8", "gamma8", "beta8", "alpha9"), ("l_knee", "l_ankle")),
               (("alpha10", "gamma10", "beta10", "alpha11"), ("r_knee", "r_ankle")))


def compass_moves(blocks=REFINEMENT):
    """The moves of :data:`COMPASS`: every DOF of the refinement blocks alone, with its
    block's hold (a torso DOF holds the head, shoulders, elbows and wrists, the clavicles
    re-solved; an upper-arm DOF holds the elbow and wrist by the forearm); each clavicle DOF
    holding the elbow and wrist by the whole arm below it; and each torso DOF holding the
    head top, elbows and wrists by the neck and arm DOF (the clavicles turn with the torso),
    and, for blocks with legs, the knees and ankles by the leg DOF (a seated person who sinks
    or leans keeps the feet where they are)."""
    moves = [replace(s, name=f"move {d}", dofs=(d,), pivot=()) for s in blocks for d in s.dofs]
    whole = blocks[0].parts
    for clavicle, below, held in _ARM_CHAINS:
        moves += [Stage(f"move {d} (arm held)", (d,), whole, 10, "compass", hold=held,
                        hold_by=below) for d in clavicle]
    limbs = ("alpha1", "gamma1") + _ARM_CHAINS[0][1] + _ARM_CHAINS[1][1]
    hands = ("head_top",) + _ARM_CHAINS[0][2] + _ARM_CHAINS[1][2]
    if any(d in s.dofs for s in blocks for d in _LEG_CHAINS[0][0]):
        limbs += _LEG_CHAINS[0][0] + _LEG_CHAINS[1][0]
        hands += _LEG_CHAINS[0][1] + _LEG_CHAINS[1][1]
    moves += [Stage(f"move {d} (hands held)", (d,), whole, 10, "compass", hold=hands,
                    hold_by=limbs) for d in _TORSO_DOFS]
    return tuple(moves)


COMPASS = CompassStage("compass", compass_moves())
SEATED_COMPASS = CompassStage("compass", compass_moves(SEATED_REFINEMENT),
                              parts=SEATED_REFINEMENT[0].parts)
# Before the beam decides (REFINEMENT's first block), each facing hypothesis is polished with
# a short compass: the arms fitted to a torso turned 20-40 degrees off can make the wrong
# facing cost less than the right one until both are polished (random rigs, seed 1: 10 of 16
# poses within 50 mm against 7 without it; seed 0: 11 of 16 either way).
HYPOTHESIS_COMPASS = replace(COMPASS, name="compass hypothesis", group="compass hypothesis",
                             budget=300)
SEATED_HYPOTHESIS_COMPASS = replace(SEATED_COMPASS, name=HYPOTHESIS_COMPASS.name,
                                    group=HYPOTHESIS_COMPASS.group,
                                    budget=HYPOTHESIS_COMPASS.budget)
ARMS = (("left_upper_arm", "left_lower_arm"), ("right_upper_arm", "right_lower_arm"))


@dataclass(frozen=True)
class ArmHypotheses(_NoSwarm):
    """Other forearms for each arm (beyond the paper), tried before the last compass.

    Where ``combined`` fails on random rigs with an arm in the wrong basin, the upper arm is
    often nearly right and the forearm is not: folded back onto the upper arm (elbow flexion
    at its bound) or swung round the upper arm's axis (11 of 22 such failures over two seeds
    had the upper arm within ~25 degrees). From the fitted pose every arm tries the forearms of a
    grid over its upper-arm twist (``beta3``/``beta6``) and elbow flexion
    (``alpha4``/``alpha7``), which keeps the elbow where it is and moves the wrist round it,
    from the upper arm's angles as they are and from their other Euler solution where that
    lies within the bounds (:func:`euler_twin`: the twist's bounds reach only half the
    circle in either). The grid is scored in one batch with the whole body visible; the best
    grid point of each arm that puts the wrist more than ``min_move`` metres from where it
    was is polished by a compass of that arm's moves (``budget`` evaluations), and it is
    kept if the whole body then costs less; the last compass then polishes the whole body
    around it. Duck-types as a stage for the schedule loop."""

    name: str = "arm hypotheses"
    twists_deg: tuple = (-60.0, -20.0, 20.0, 60.0)
    flexions_deg: tuple = (10.0, 45.0, 80.0, 115.0, 145.0)
    min_move: float = 0.1
    budget: int = 100
    twin: bool = True  # the grid from the upper arm's other Euler solution too
    group: str = "arm hypotheses"
    parts: tuple = PART_NAMES
    coarse: bool = False

    @property
    def dofs(self):
        return tuple(d for _, chain, _ in _ARM_CHAINS for d in chain)


ARM_HYPOTHESES = ArmHypotheses()


def _arm_moves(dofs, compass=COMPASS):
    """The moves of ``compass`` (default :data:`COMPASS`) of the DOF ``dofs`` (an arm's
    clavicle, upper arm and elbow, or both arms')."""
    return tuple(m for m in compass.moves if m.dofs[0] in dofs)
LEGS = (("left_thigh", "left_shank"), ("right_thigh", "right_shank"))
# A failing limb is fitted again whole (Fitter._limb_screen): every DOF that places it (an
# arm's clavicle, upper arm and elbow; a leg's hip and knee) from one screen, the end joint
# whose distance tells the starts apart.
LIMB_CHAINS = {ARMS[0]: (_ARM_CHAINS[0][0] + _ARM_CHAINS[0][1], "l_wrist"),
               ARMS[1]: (_ARM_CHAINS[1][0] + _ARM_CHAINS[1][1], "r_wrist"),
               LEGS[0]: (_LEG_CHAINS[0][0], "l_ankle"),
               LEGS[1]: (_LEG_CHAINS[1][0], "r_ankle")}
LIMB_SCREEN = 20000  # a failing limb's restart: this many random limbs screened by the hull, ...
LIMB_PRESELECT = 150  # ... the best of them scored by the fitness (the whole body, one batch), ...
LIMB_STARTS = 3  # ... compasses of the limb's moves from this many of the fittest ...
LIMB_APART = 0.1  # ... whose end joints lie this far apart (metres), ...
LIMB_COMPASS = 250  # ... each of at most this many evaluations
LIMB_PRESELECT_MIN = 50  # where the budget is short, fewer scored per limb, but no fewer than this
# The seated body keeps the restart it had before the larger screen and the limbs' gains
# scored together (Fitter._limb_screen): on its random rigs they moved nothing (8 of 16
# within 50 mm either way) at 27 % more time, and on the Utrecht recording, where every
# frame is poor and the cost prefers arms off the person's, they made 3 of 4 seeds' tracks
# worse (ARCHITECTURE.md, "The search on any rig").
SEATED_LIMB_SCREEN = 4000
FACING_TURNS = (np.pi, np.pi / 2, -np.pi / 2)  # the beam's facing scan (Fitter._facing_scan):
# the first hypothesis turned by these (turned_round), ...
FACING_TORSO_COMPASS = 100  # ... each turned torso polished by a compass of the torso moves
# (hands held) of at most this many evaluations, ...
FACING_PRESELECT = 50  # ... then each one's arms screened and this many per arm scored
RESTART_BUDGET = 2500  # evaluations Fitter.recover may spend on a poor fit ...
FIT_BUDGET = 8000  # ... as long as the whole fit stays within this many evaluations
# The seated body's fit costs about 10,000 before any recovery (its four leg stages, the
# 28-D steps): the same recovery budget on top of that.
SEATED_FIT_BUDGET = 12500
RESTART_COMPASS_MIN = 100  # the least budget worth a compass from a limb's screened start
FACING_COMPASS_BUDGET = 800  # a poor fit's other facing hypothesis: its compass ...
FACING_COMPASS_MIN = 300  # ... runs if at least this much of the budget is left
TURNED_BUDGET = 600  # a poor fit turned round (turned_round), polished by a compass of this ...
TURNED_PROBE = 1  # ... given up after this many iterations (about 60 evaluations) ...
TURNED_PROMISING = 1.4  # ... unless it costs less than this times the fit by then ...
TURNED_MIN = 200  # ... tried if at least this much of the budget is left; where it is not
# kept, the turned torso polished by its torso moves and its arms screened, if the budget left
# holds this much:
TURNED_SCREEN_MIN = 700
SWEEP_AFTER = 1  # a poor fit's torso sweep (Fitter.recover), after this many limb restarts:
SWEEP_TURNS = tuple(2 * np.pi * k / 12 for k in range(1, 12))  # its torso turned by each of
# these (turned_round; 30 degrees apart, the fit's own facing left out), ...
SWEEP_PRESELECT = 10  # ... each torso's arms screened and this many per arm scored, then
# each torso with both arms at their best (Fitter._limbs_paired), ...
SWEEP_COMPASS = 500  # ... the fittest polished by a compass of at most this many evaluations,
SWEEP_MIN = ((len(SWEEP_TURNS) + 1) * 2 * SWEEP_PRESELECT + len(SWEEP_TURNS)
             + len(SWEEP_TURNS) + 1 + 100)  # ... where the budget holds its screens (each
# torso's arms, each turned torso itself, each torso's pair) and 100 of compass
CLAVICLE_GRID = 6  # a fit that is not poor (Fitter.polish): each clavicle over a grid of this
# many values of each DOF, the arm below it held, ...
POLISH_COMPASS = 300  # ... then a compass of at most this many evaluations from its best
POLISH_MIN = 100  # the least budget worth a polish's compass
FINE_COMPASS = 600  # the fine compass (Fitter.fine_compass): at most this many evaluations ...
FINE_STEP = 0.04  # ... its steps starting at this share of each range ...
FINE_MIN = 100  # ... run where the budget left holds this many; then ...
FINE_ARM_HYPOTHESES = replace(ARM_HYPOTHESES, name="fine arm hypotheses",
                              group="fine arm hypotheses", min_move=0.04)  # ... other
# forearms at the cameras' resolution, a wrist 40 mm from where it was enough (the near misses
# the fine compass leaves are wrists 50-120 mm off), where the budget holds them all ...
FINE_LAST_COMPASS = 400  # ... and, where they moved an arm, a compass of at most this many ...
FINE_LAST_STEP = 0.02  # ... from this share of each range


def compass_overrun(moves):
    """The most evaluations a compass of ``moves`` (:meth:`Fitter._compass`) may spend past its
    budget: its last iteration's batch, every move both ways, and the improving moves applied
    together."""
    return 2 * len(moves) + 1


def arm_hypotheses_cost(stage, compass=COMPASS):
    """The most evaluations :meth:`Fitter._arm_hypotheses` of the :class:`ArmHypotheses`
    ``stage`` may spend: the pose's own cost, each arm's grid (twice with ``twin``) and its
    compass (``stage.budget``, its start's cost and its overrun)."""
    grid = len(stage.twists_deg) * len(stage.flexions_deg) * (2 if stage.twin else 1)
    moves = _arm_moves(_ARM_CHAINS[0][0] + _ARM_CHAINS[0][1], compass)
    return 1 + len(_ARM_CHAINS) * (grid + stage.budget + 1 + compass_overrun(moves))


def scans_facing(stages, decide, legs):
    """Whether the beam's second hypothesis over ``stages`` (:meth:`Fitter.run_beam`, its
    ``decide`` stage at index ``decide``, ``len(stages)`` for none) is the facing scan
    (:meth:`Fitter._facing_scan`, for a Fitter with a hull): a ``decide`` stage follows and
    the body has no ``legs``; else it is the mirrored branch."""
    return decide < len(stages) and not legs


def limb_restart_estimate(n_limbs, together=True):
    """Evaluations a restart of one of ``n_limbs`` limbs may spend (:meth:`Fitter._limb_screen`):
    each limb's residual render and preselection, the compasses from its starts, and, with
    ``together`` (the upper body), the limbs' best scored together."""
    together = together and n_limbs > 1
    return n_limbs * (1 + LIMB_PRESELECT) + LIMB_STARTS * LIMB_COMPASS + int(together)


def limb_preselect(left, n_limbs):
    """Candidates per limb a screen of ``n_limbs`` limbs (:meth:`Fitter._limb_screen`) may
    score with ``left`` evaluations, keeping :data:`RESTART_COMPASS_MIN` for a compass:
    :data:`LIMB_PRESELECT` where the budget holds it, fewer where it is short (after the turned
    fit, say), 0 where not even :data:`LIMB_PRESELECT_MIN` fits. Each limb also costs one
    render of its residual."""
    preselect = min(LIMB_PRESELECT, (left - RESTART_COMPASS_MIN) // max(n_limbs, 1) - 1)
    return int(preselect) if preselect >= LIMB_PRESELECT_MIN else 0


def coarse_stages(stages):
    """``stages`` marked to run at the coarse fidelity (``Stage.coarse``; beyond the paper):
    on the Fitter's ``coarse`` evaluator where it has one (``glpose fit --coarse``), else at
    its evaluator's fidelity like any stage.

    On llvmpipe a batch's time goes mostly into setting up triangles on one thread (measured
    with ``glpose bench`` and perf: about 145 ns per triangle and view), so the fidelity that
    pays is the subdivision level, with the resolution: level 0 at half the scale evaluates
    about 3.6 times faster than level 1 (the demo: 0.48 against 1.74 ms per evaluation),
    where half the scale at level 1 gains nothing. ``combined`` marks every stage but the
    last compass, which then polishes the pose at the fidelity asked for; every cost the
    schedule compares across stages (the beam's decision, a restart kept or not, the
    result's cost and quality) is taken at that fidelity (:class:`Fitter`). It is not the
    default: on random rigs it fails more poses (ARCHITECTURE.md, "Coarse to fine")."""
    return tuple(replace(s, coarse=True) for s in stages)


SCHEDULES = {
    "hierarchical": HIERARCHICAL,
    "full": FULL,
    # each facing hypothesis polished before the beam decides, one refinement pass, the 20-D
    # step with N = 30, other forearms for each arm (all marked coarse: coarse_stages), then
    # the held compass search
    "combined": coarse_stages(HIERARCHICAL + (HYPOTHESIS_COMPASS,) + REFINEMENT
                              + (replace(COMBINED_STEP, n_changes=30), ARM_HYPOTHESES))
    + (COMPASS,),
    "paper-hierarchical": PAPER_HIERARCHICAL,
    "paper-combined": PAPER_HIERARCHICAL + (COMBINED_STEP,),
}
# The seated body's schedules: the same with the leg stages, the whole-body stages over all
# 28 DOF and 10 parts. The paper's experiments (paper-*) have no seated form.
_SEATED_WHOLE = SEATED_REFINEMENT[0].parts
SEATED_COMBINED_STEP = replace(COMBINED_STEP, dofs=SEATED.dof_names, parts=_SEATED_WHOLE)
SEATED_ARM_HYPOTHESES = replace(ARM_HYPOTHESES, parts=_SEATED_WHOLE)
SEATED_SCHEDULES = {
    "hierarchical": SEATED_HIERARCHICAL,
    "full": (replace(FULL[0], dofs=SEATED.dof_names, parts=_SEATED_WHOLE),),
    "combined": coarse_stages(SEATED_HIERARCHICAL + (SEATED_HYPOTHESIS_COMPASS,)
                              + SEATED_REFINEMENT
                              + (replace(SEATED_COMBINED_STEP, n_changes=30),
                                 SEATED_ARM_HYPOTHESES))
    + (SEATED_COMPASS,),
}
SCHEDULES_BY_BODY = {"upper": SCHEDULES, "seated": SEATED_SCHEDULES}


def get_schedule(name, body="upper"):
    """Stages of a named schedule for a body (``"upper"``: the paper's; ``"seated"``: with
    legs); unknown names list the valid ones."""
    schedules = SCHEDULES_BY_BODY[body]
    try:
        return schedules[name]
    except KeyError:
        raise ValueError(f"unknown method {name!r} for the {body} body; valid: "
                         f"{', '.join(schedules)}") from None


@dataclass
class FitResult:
    """Outcome of a fit: the pose vector (radians, metres), its cost, per-stage optimiser runs,
    the final pose's pixel counts ``(model (C,), overlap (C,))`` with every part visible, the
    facing ``hypotheses`` of the beam (:meth:`Fitter.run_beam`) and the poses of those not kept
    (``alternatives``, where the beam decided), the ``quality`` figure (:meth:`Fitter.assess`)
    what :meth:`Fitter.recover` tried (``restarts``) and what :meth:`Fitter.polish` tried
    (``polish``). ``cost``, ``counts`` and
    ``quality`` are at the fidelity asked for (the Fitter's ``evaluator``), whatever
    fidelity the stages ran at."""

    pose: np.ndarray
    cost: float
    stages: list = field(default_factory=list)
    evaluations: int = 0
    seconds: float = 0.0
    counts: tuple = None
    hypotheses: list = field(default_factory=list)
    quality: dict = None
    restarts: list = field(default_factory=list)
    alternatives: list = field(default_factory=list)  # poses (D,) of the hypotheses not kept
    polish: list = field(default_factory=list)  # what Fitter.polish tried
    attempts: list = field(default_factory=list)  # Fitter.fit's attempts (Fitter.attempts)
    attempt_poses: list = field(default_factory=list)  # their poses (D,), not in result JSON
    coarse_evaluations: int = 0  # of ``evaluations``, those at the coarse fidelity (fit)
    fine: dict = None  # what Fitter.fine_compass did (None: it did not run)
    fine_evaluations: int = 0  # of ``evaluations``, those at the cameras' resolution (fit)


class Fitter:
    """Runs fitting schedules against an evaluator.

    Parameters
    ----------
    evaluator : glpose.evaluator.Evaluator
        With observed silhouettes set; provides ``evaluate_transforms(T) -> (model, overlap)``
        and ``observed_pixels``.
    model : glpose.body.BodyModel
    bounds : (2, D) float
        Search box (radians, metres), e.g. :func:`glpose.skeleton.dof_bounds`.
    fitness : str
        Name in :data:`glpose.fitness.FITNESSES`.
    n_particles : int
    seed : int
    progress : callable, optional
        ``progress(stage_name, iteration, gbest, w, evaluations)`` after every iteration.
    hull : glpose.hull.SilhouetteTest, optional
        Enables the stages' ``screen``.
    restart_budget : int
        Evaluations :meth:`fit` may spend on :meth:`recover` when a fit is poor (0 = never
        recover, and never :meth:`polish` a fit that is not poor either).
    optimiser : callable, optional
        The stage optimiser (:mod:`glpose.optimisers`): default the paper's PSO
        (:class:`~glpose.optimisers.PSOOptimiser`); e.g. ``CMAOptimiser(budgets)`` runs the
        same schedule, screens, holds and preselection with CMA-ES.
    attempts : int
        How many times :meth:`fit` may fit a pose that stays poor, each attempt from scratch
        within :data:`FIT_BUDGET` (:data:`SEATED_FIT_BUDGET`); the cheapest is kept. 1 (the
        default) keeps a whole fit within that budget.
    coarse : glpose.evaluator.Evaluator, optional
        Evaluates the stages marked ``coarse`` (:func:`coarse_stages`), with the same
        observed silhouettes as ``evaluator`` (:meth:`glpose.evaluator.Evaluator.coarser`);
        without it they run on ``evaluator`` like any other. Whatever the stages ran on,
        the costs a fit compares across stages and reports (:attr:`FitResult.cost`, the
        beam's decision, a recovery kept or not, :meth:`assess`) are taken on ``evaluator``.
    fine : glpose.evaluator.Evaluator, optional
        The same silhouettes at the cameras' own resolution
        (:meth:`glpose.evaluator.Evaluator.finer`): the last step of a fit that recovers and
        polishes (:meth:`fine_compass`) runs on it; without it there is no such step.
    keypoints : glpose.keypoints.Keypoints, optional
        The frame's 2-D keypoint detections (beyond the paper): every cost the fit takes is
        then the fitness plus the detections' ``weight`` times
        :meth:`glpose.keypoints.Keypoints.cost` of the joints whose parts the stage shows; the
        quality figures stay the silhouettes'.

    Attributes
    ----------
    evaluations : int
        Fitness evaluations so far, at either fidelity.
    coarse_evaluations : int
        Those of them on the ``coarse`` evaluator.
    fine_evaluations : int
        Those of them on the ``fine`` evaluator.
    """

    def __init__(self, evaluator, model, bounds, fitness="xor", n_particles=10, seed=0,
                 progress=None, hull=None, optimiser=None, restart_budget=RESTART_BUDGET,
                 coarse=None, attempts=1, fine=None, keypoints=None):
        self.evaluator, self.model = evaluator, model
        self.keypoints = keypoints
        self.coarse, self.fine = coarse, fine
        self._active = evaluator  # the evaluator of the stage group running now
        self.bounds = np.asarray(bounds, dtype=np.float64)
        if self.bounds.shape != (2, model.n_dof):
            raise ValueError(f"the {model.body} body's search bounds have shape "
                             f"(2, {model.n_dof}), got {self.bounds.shape}")
        self.whole = model.part_names  # every part: the whole-body evaluations
        self.compass = SEATED_COMPASS if model.skeleton.has_legs else COMPASS
        self.fitness_name = fitness
        self.fitness = get_fitness(fitness)
        self.n_particles = n_particles
        self.rng = np.random.default_rng(seed)
        self.progress = progress
        self.hull = hull
        self.optimiser = optimiser if optimiser is not None else PSOOptimiser()
        self.restart_budget = int(restart_budget)
        if int(attempts) < 1:
            raise ValueError(f"attempts must be at least 1, got {attempts}")
        self.attempts = int(attempts)
        self.evaluations = 0
        # The evaluation count a schedule's compasses may not take the fit past (None: no
        # limit); fit() sets it so that the whole fit keeps to FIT_BUDGET.
        self.compass_limit = None
        self.coarse_evaluations = 0
        self.fine_evaluations = 0

    # --- objective -------------------------------------------------------------------
    def costs(self, poses, visible):
        """Costs (P,) of full poses (P, D) with the given visible parts."""
        return self.costs_batch([(poses, visible)])[0]

    def costs_batch(self, items, counts=False):
        """Costs of several (poses (P_i, 20), visible) groups in one evaluator call; with
        ``counts`` also the pixel counts ``(model (P, C), overlap (P, C))`` of all of them."""
        T = np.concatenate([self.model.joint_transforms(p, v) for p, v in items])
        ev = self._active  # the coarse evaluator inside a coarse stage group (_fidelity)
        # each group (a swarm's particles) has its fixed parts drawn once (Evaluator notes)
        model_px, overlap_px = ev.evaluate_transforms(T, groups=[len(p) for p, _ in items])
        cost = self.fitness(model_px, overlap_px, ev.observed_pixels)
        if self.keypoints is not None and self.keypoints.weight:
            cost = cost + self.keypoints.weight * self._keypoint_costs(items)
        self.evaluations += len(cost)
        if ev is self.coarse:
            self.coarse_evaluations += len(cost)
        elif ev is self.fine:
            self.fine_evaluations += len(cost)
        if counts:
            return cost, (model_px, overlap_px)
        out, start = [], 0
        for poses, _ in items:
            out.append(cost[start : start + len(poses)])
            start += len(poses)
        return out

    def _keypoint_costs(self, items):
        """:meth:`glpose.keypoints.Keypoints.cost` of each (poses, visible) group's poses,
        counting the keypoints whose :data:`~glpose.keypoints.KEYPOINT_PART` shows."""
        out = []
        for poses, visible in items:
            joints = model_keypoint_joints(self.model, poses)  # (P, J, 3), NaN: no such joint
            hidden = set(hidden_closure(visible, self.model.parts))
            shown = np.isfinite(joints[..., 0]) & np.array(
                [KEYPOINT_PART[j] not in hidden for j in KEYPOINT_JOINTS])
            out.append(self.keypoints.cost(np.nan_to_num(joints), shown))
        return np.concatenate(out)

    def _fidelity(self, coarse):
        """Within it, :meth:`costs_batch` evaluates on the :attr:`coarse` evaluator if
        ``coarse`` (and there is one), else on :attr:`evaluator`."""
        return self._on(self.coarse if coarse and self.coarse is not None else self.evaluator)

    @contextmanager
    def _on(self, evaluator):
        """Within it, :meth:`costs_batch` evaluates on ``evaluator``."""
        before = self._active
        self._active = evaluator
        try:
            yield
        finally:
            self._active = before

    # --- schedules -------------------------------------------------------------------
    def _swarm(self, stage, pose, init=None):
        idx = np.array([DOF_INDEX[n] for n in stage.dofs])
        bounds = self.bounds[:, idx]
        if init is None and stage.init_sigma is not None:
            sigma = stage.init_sigma * (bounds[1] - bounds[0])
            centre = pose[idx]
            init = centre + sigma * self.rng.standard_normal((self.n_particles, len(idx)))
            init[0] = centre
        return idx, self.optimiser(stage, bounds, self.n_particles, self.rng.integers(2**63),
                                   init)

    def _screened_swarms(self, stages, pose, fitted, visible):
        """One swarm per stage; a stage with ``screen`` (and a :attr:`hull`) starts from the
        candidates whose bones lie most inside the silhouettes (:meth:`_hull_screen`), or
        with ``preselect`` from the best of those by the fitness (with ``visible[k]`` the
        parts stage ``k`` sees; every stage's candidates in one batch)."""
        if self.hull is None:  # a setting that cannot apply is an error, not a no-op
            asking = [st.name for st in stages if st.screen or st.preselect]
            if asking:
                raise ValueError(
                    f"stage(s) {', '.join(asking)} screen their starts against the silhouettes "
                    "(Stage.screen, Stage.preselect) but this Fitter has no hull: pass "
                    "Fitter(hull=SilhouetteTest(rig, masks)) or set screen=0, preselect=0")
        residual = None
        if any(st.screen for st in stages):
            residual = self._residual(pose, fitted)
        inits = [self._hull_screen(st, pose, residual, max(st.preselect, self.n_particles))
                 if residual is not None and st.screen else None for st in stages]
        chosen = [k for k, st in enumerate(stages) if st.preselect and inits[k] is not None]
        costs = self.costs_batch([(self._place(stages[k], pose, inits[k]), visible[k])
                                  for k in chosen]) if chosen else []
        for k, c in zip(chosen, costs):
            inits[k] = inits[k][np.argsort(c, kind="stable")[: self.n_particles]]
        return [self._swarm(st, pose, init=init) for st, init in zip(stages, inits)]

    def _residual(self, pose, fitted):
        """Observed pixels the parts fitted so far leave unexplained, as a
        :class:`~glpose.hull.SilhouetteTest` in the evaluator's cameras (one render)."""
        ev = self.evaluator
        observed = ev.observed_masks
        if observed is None:  # set_observed not called: nothing to screen against
            return None
        if fitted:
            drawn = ev.render_masks(pose[None], tuple(sorted(fitted)))[0]
            self.evaluations += 1
        else:
            drawn = np.zeros_like(observed)
        return SilhouetteTest(ev.cameras, [(o & ~m)[: c.height, : c.width] for o, m, c in
                                           zip(observed, drawn, ev.cameras)], dilate_px=1)

    def _hull_screen(self, stage, pose, residual=None, keep=None):
        """The ``keep`` (default ``n_particles``) best of ``stage.screen`` uniform candidates
        by the share of points on the stage's bones (quarter points of every bone of its
        parts) that are consistent with every silhouette, ties broken by the share of
        (point, camera) hits on ``residual``, the pixels the fitted parts leave unexplained
        (:meth:`_residual`). Only kinematics and projections on the CPU: no fitness
        evaluations are spent."""
        idx = np.array([DOF_INDEX[n] for n in stage.dofs])
        lo, hi = self.bounds[:, idx]
        keep = keep or self.n_particles
        X = self.rng.uniform(lo, hi, (max(stage.screen, keep), len(idx)))
        joints = self.model.joint_positions(self._place(stage, pose, X))  # (M, 12, 3)
        bones = [(JOINT_INDEX[j], c) for part in stage.parts for j in ALL_PARTS[part][0]
                 for c in self.model.skeleton.children[JOINT_INDEX[j]]]
        t = np.array([0.25, 0.5, 0.75, 1.0])[None, :, None, None]
        a = joints[:, [j for j, _ in bones]][:, None]
        b = joints[:, [c for _, c in bones]][:, None]
        points = a + t * (b - a)
        share = self.hull.consistent(points).mean(axis=(1, 2))
        if residual is not None:  # ties broken by the unexplained pixels the bones reach
            share = share + 0.5 * residual.hits(points).mean(axis=(1, 2, 3))
        order = np.argsort(-share, kind="stable")
        return X[order[:keep]]

    def _place(self, stage, pose, X):
        """Full poses (M, D) with the stage's DOF at ``X`` (M, d) and the others from
        ``pose``; with a ``pivot``, the root location shifted to keep the pivot in place;
        with a ``hold``, the ``hold_by`` DOF re-solved to keep the held joints in place."""
        return self._place_many([(stage, X)], pose)[0]

    def _place_many(self, tried, pose):
        """:meth:`_place` of several stages' values from the same ``pose``: ``tried`` is a
        list of ``(stage, X)``; returns the list of their full poses. The stages that hold
        the same joints by the same DOF (a compass's moves of one refinement block, or its
        torso moves with the hands held) are re-solved in one :func:`hold_joints` call:
        each pose's solve is its own, so the poses are those of one stage at a time, at a
        few forward-kinematics calls instead of a few per stage (solved one stage at a time
        they were 18 % of a tracked Utrecht frame's fit under the profiler; together, the
        frame's fit is about 6 % faster)."""
        placed, holds = [], {}
        at_pose = None  # joint positions of ``pose``: the pivots' and the holds' reference
        for stage, X in tried:
            poses = np.repeat(pose[None], len(X), axis=0)
            poses[:, [DOF_INDEX[n] for n in stage.dofs]] = X
            if stage.pivot or stage.hold:
                at_pose = self.model.joint_positions(pose) if at_pose is None else at_pose
            if stage.pivot:  # before the hold: the held joints follow the shifted root
                pivot = [JOINT_INDEX[j] for j in stage.pivot]
                after = self.model.joint_positions(poses)[:, pivot].mean(axis=1)
                poses[:, :3] = np.clip(poses[:, :3] + at_pose[pivot].mean(axis=0) - after,
                                       *self.bounds[:, :3])
            if stage.hold:
                holds.setdefault((stage.hold, stage.hold_by), []).append(len(placed))
            placed.append(poses)
        for (hold, hold_by), members in holds.items():
            joints = [JOINT_INDEX[j] for j in hold]
            solved = hold_joints(self.model, np.concatenate([placed[i] for i in members]),
                                 joints, at_pose[joints], [DOF_INDEX[n] for n in hold_by],
                                 self.bounds)
            bounds = np.cumsum([0] + [len(placed[i]) for i in members])
            for i, a, b in zip(members, bounds[:-1], bounds[1:]):
                placed[i] = solved[a:b]
        return placed

    def _evaluate_swarms(self, items, pose, swarms, visible, names, stages):
        """Costs of the active swarms' positions ``items`` [(i, X_i)], in one batch."""
        evaluated = [(self._place(stages[i], pose, X), visible[i]) for i, X in items]
        costs = self.costs_batch(evaluated)
        if self.progress:  # one line per batch: the best of its active swarms
            live = [swarms[i][1] for i, _ in items]
            best = min(min(sw.gbest_cost, float(c.min())) for sw, c in zip(live, costs))
            label = sorted({names[i] for i, _ in items}, key=names.index)
            self.progress(" + ".join(label) if len(label) < 3 else f"{len(label)} sub-chains",
                          max(sw.iterations for sw in live), best,
                          max(sw.schedule.w for sw in live), self.evaluations)
        return costs

    def run_stages(self, stages, start_pose, batched=True, fitted=()):
        """Run ``stages`` from ``start_pose`` (D,) with the parts ``fitted`` already fitted
        (visible from the start); returns a :class:`FitResult`. A ``mirror`` stage starts a
        beam of two facing hypotheses (:meth:`run_beam`)."""
        for k, stage in enumerate(stages):
            if stage.mirror and k + 1 < len(stages):
                return self.run_beam(stages, k, start_pose, batched, fitted)
        return self._run_stages(stages, start_pose, batched, fitted)

    def run_beam(self, stages, k, start_pose, batched=True, fitted=()):
        """Stages up to the ``mirror`` stage ``k``, then the stages up to the next ``decide``
        stage once from its result, and a second hypothesis: where a ``decide`` stage follows,
        the Fitter has a hull and the body no legs, the facing scan of that result
        (:meth:`_facing_scan`: turned half and a quarter round, the hypothesis compass of
        the ``decide`` stage's predecessor on the fittest); else the same stages once more
        from the mirrored torso (``beta0`` + 180 degrees). Then the rest from the hypothesis
        with the lower whole-body cost.

        The result's ``hypotheses`` lists each one's facing (``beta0``, degrees) and cost."""
        t0, evals0 = time.perf_counter(), self.evaluations
        decide = next((j for j in range(k + 1, len(stages)) if stages[j].decide), len(stages))
        head = self._run_stages(stages[: k + 1], start_pose, batched, fitted)
        seen = set(fitted) | {p for st in stages[: k + 1] for p in st.parts}
        branches = [self._run_stages(stages[k + 1 : decide], head.pose, batched, seen)]
        if self.hull is not None and scans_facing(stages, decide, self.model.skeleton.has_legs):
            branches.append(self._facing_scan(branches[0], stages[decide - 1]))
        else:
            start = head.pose.copy()
            start[BETA0] = wrap_angle(start[BETA0] + np.pi)
            branches.append(self._run_stages(stages[k + 1 : decide], start, batched, seen))
        best = min(range(len(branches)), key=lambda b: branches[b].cost)
        fit = branches[best]
        fit.stages = head.stages + fit.stages
        if decide < len(stages):
            seen |= {p for st in stages[k + 1 : decide] for p in st.parts}
            tail = self.run_stages(stages[decide:], fit.pose, batched, seen)
            fit = replace(tail, stages=fit.stages + tail.stages)
        fit.hypotheses = [{"beta0_deg": float(np.degrees(b.pose[BETA0])), "cost": b.cost,
                           "kept": j == best} for j, b in enumerate(branches)]
        fit.alternatives = [b.pose for j, b in enumerate(branches) if j != best]
        fit.evaluations = self.evaluations - evals0
        fit.seconds = time.perf_counter() - t0
        return fit

    def _facing_scan(self, branch, polish):
        """The beam's other facing hypothesis for the upper body (beyond the paper): the
        pose of ``branch`` (the hypothesis fitted from the torso stages' facing) turned by
        each of :data:`FACING_TURNS` (:func:`turned_round`: half round, its limbs taking the
        other side's, and a quarter either way, each limb kept where it was), each turned
        torso polished by a compass of the torso moves with the head top, elbows and wrists
        held (:attr:`torso_moves`, at most :data:`FACING_TORSO_COMPASS` evaluations); then
        both arms of each screened again by the visual hull, :data:`FACING_PRESELECT` per arm
        and torso scored by the whole body (:meth:`_limb_screen`, its compasses skipped); the
        fittest pose of the fittest torso (for a quarter turn, the turned torso itself where
        that costs less) is polished by ``polish`` (the hypothesis compass) and returned as a
        :class:`FitResult`.

        On random rigs the torso stages end a quarter round off about as often as the beam
        keeps the wrong one of a mirrored pair: arms held forward or across fill a silhouette
        that a torso turned a quarter covers as well, and the mirrored branch cannot reach
        it. This costs about 1,000 evaluations against the mirrored branch's 2,200
        (ARCHITECTURE.md, "The search on any rig")."""
        t0, evals0 = time.perf_counter(), self.evaluations
        with self._fidelity(polish.coarse):
            torsos = [self._torso_compass("facing torso compass", turned_round(
                self.model, branch.pose, self.bounds, turn))[0] for turn in FACING_TURNS]
            pose, _, records, _, _ = self._limb_screen(torsos[0], np.inf, ARMS, lambda: 0,
                                                       FACING_PRESELECT, torsos[1:])
        fit = self._run_stages((polish,), pose, fitted=self.whole)
        fit.stages = records[:1] + fit.stages
        fit.evaluations = self.evaluations - evals0
        fit.seconds = time.perf_counter() - t0
        return fit

    def _run_stages(self, stages, start_pose, batched=True, fitted=()):
        t0, evals0 = time.perf_counter(), self.evaluations
        pose = np.array(start_pose, dtype=np.float64).copy()
        fitted = set(fitted)
        results = []
        groups = []
        for stage in stages:
            if groups and groups[-1][0].group == stage.group and batched:
                groups[-1].append(stage)
            else:
                groups.append([stage])
        for group in groups:
            with self._fidelity(group[0].coarse):
                first = len(results)
                pose = self._run_group(group, pose, fitted, results, batched)
                for out in results[first:]:
                    out.coarse = self._active is not self.evaluator
            fitted |= {p for st in group for p in st.parts}
        pose[BETA0] = wrap_angle(pose[BETA0])
        with self._fidelity(False):  # what a run reports is at the fidelity asked for
            cost, (m, o) = self.costs_batch([(pose[None], self.whole)], counts=True)
        return FitResult(pose, float(cost[0]), results, self.evaluations - evals0,
                         time.perf_counter() - t0, (m[0], o[0]))

    def _run_group(self, group, pose, fitted, results, batched):
        """Run one group of stages from ``pose`` with the parts ``fitted`` before it (in
        sequential mode the set grows by each stage's parts); appends the stages' records
        to ``results`` and returns the new pose."""
        if isinstance(group[0], CompassStage):
            for stage in group:
                if self.compass_limit is not None:  # the whole fit keeps to its budget
                    room = self.compass_limit - self.evaluations - compass_overrun(stage.moves)
                    stage = replace(stage, budget=max(0, min(stage.budget, room)))
                pose, out = self._compass(stage, pose)
                results.append(out)
            return pose
        if isinstance(group[0], ArmHypotheses):
            for stage in group:
                pose, out = self._arm_hypotheses(stage, pose)
                results.append(out)
            return pose
        before = set(fitted)
        # batched: the whole group in one lockstep batch; sequential: stage by stage
        for unit in ([group] if batched else [[s] for s in group]):
            members = [k for k, st in enumerate(unit) for _ in range(st.restarts)]
            visible = [tuple(sorted((before if batched else fitted) | set(unit[k].parts)))
                       for k in members]
            stages = [unit[k] for k in members]
            swarms = self._screened_swarms(stages, pose, before if batched else fitted,
                                           visible)
            out = run_swarms_batched(
                lambda items, sw=swarms, vis=visible, names=[s.name for s in stages]:
                self._evaluate_swarms(items, pose, sw, vis, names, stages),
                [sw for _, sw in swarms])
            placed = pose.copy()
            for k, st in enumerate(unit):  # keep the best restart of every stage
                best = min((j for j, m in enumerate(members) if m == k),
                           key=lambda j: out[j].best_cost)
                moved = self._place(st, pose, out[best].best_position[None])[0]
                changed = moved != pose
                placed[changed] = moved[changed]
                out[best].stage = st.name
                results.append(out[best])
            pose = placed
            if not batched:
                fitted |= {p for st in unit for p in st.parts}
        return pose

    def _compass(self, stage, pose, give_up=None):
        """Run a :class:`CompassStage` from ``pose`` (D,); returns the pose and a
        :class:`~glpose.pso.PSOResult` record of the run (``w_trace``: the mean step, as a
        fraction of each range, that each iteration tried). ``give_up`` ``(iterations,
        cost)``: stop after that many iterations if the pose still costs more."""
        moves = stage.moves
        dof = np.array([DOF_INDEX[m.dofs[0]] for m in moves])
        lo, hi = self.bounds[:, dof]
        span = hi - lo
        circle = span >= 2 * np.pi - 1e-9  # beta0: wrap instead of clipping at +-180 degrees
        step, floor = stage.step * span, stage.min_step * span
        evals0 = self.evaluations
        cost = float(self.costs(pose[None], self.whole)[0])
        trace, steps, iterations = [cost], [], 0
        while self.evaluations - evals0 < stage.budget:
            if give_up and iterations >= give_up[0] and cost > give_up[1]:
                break
            active = np.flatnonzero(step >= floor)
            if not len(active):
                break
            tried, who = [], []
            for k in active:
                x = pose[dof[k]] + np.array([step[k], -step[k]])
                x = wrap_angle(x) if circle[k] else np.clip(x, lo[k], hi[k])
                x = x[x != pose[dof[k]]]
                if len(x):
                    tried.append((moves[k], x[:, None]))
                    who += [(k, v) for v in x]
            steps.append(float(np.mean(step[active] / span[active])))
            placed = (np.concatenate(self._place_many(tried, pose)) if tried
                      else np.empty((0, len(pose))))
            costs = self.costs(placed, self.whole) if tried else []
            best = {}
            for (k, x), c, p in zip(who, costs, placed):
                if c < cost and (k not in best or c < best[k][0]):
                    best[k] = (float(c), x, p)
            step[np.setdiff1d(active, list(best))] *= 0.5
            iterations += 1
            if best:
                order = sorted(best, key=lambda k: best[k][0])
                new_cost, _, new_pose = best[order[0]]
                if len(order) > 1:  # every improving move, one after another
                    joint = pose
                    for k in order:
                        joint = self._place(moves[k], joint, np.array([[best[k][1]]]))[0]
                    c = float(self.costs(joint[None], self.whole)[0])
                    if c < new_cost:
                        new_cost, new_pose = c, joint
                step[order] *= stage.expand
                pose, cost = new_pose, new_cost
            trace.append(cost)
            if self.progress:
                self.progress(stage.name, iterations, cost, steps[-1], self.evaluations)
        pose = pose.copy()
        pose[BETA0] = wrap_angle(pose[BETA0])
        out = PSOResult(pose[[DOF_INDEX[n] for n in stage.dofs]], cost, iterations,
                        self.evaluations - evals0, np.array(trace), np.array(steps + [np.nan]),
                        hit_iteration_cap=bool(np.any(step >= floor)), stage=stage.name)
        return pose, out

    def fit(self, method="combined", start_pose=None, batched=True):
        """Fit with a named schedule (:data:`SCHEDULES`). ``start_pose`` (D,) gives the values
        of DOF not yet optimised (default: the centre of the bounds for the root, zero angles
        clipped to the bounds). The result carries its :meth:`assess` ``quality``; a poor fit
        is recovered (:meth:`recover`), and one that is not poor, then or after its recovery,
        polished (:meth:`polish`) and, if still doubtful, recovered as a poor one would be
        (``recover(doubtful=True)``); last, where the Fitter has a :attr:`fine` evaluator,
        the fine compass (:meth:`fine_compass`); all within :data:`FIT_BUDGET`; the
        schedule's compasses too stop short of it (:attr:`compass_limit`).

        A fit still poor after all that is fitted again from scratch, the schedule, recovery
        and polish again within a budget of their own (its screens and swarms drawn afresh
        from the Fitter's random state), up to :attr:`attempts` times in all, stopping at the
        first attempt that is not poor; the attempt with the lowest whole-body cost is kept
        (beyond the paper). ``attempts`` on the result lists each one's cost, evaluations and
        poor flag; its ``evaluations`` are all the attempts'."""
        stages = get_schedule(method, self.model.body)
        if start_pose is None:
            start_pose = default_start(self.bounds)
        coarse0, evals0, t0 = self.coarse_evaluations, self.evaluations, time.perf_counter()
        fine0 = self.fine_evaluations
        tried = []
        while len(tried) < self.attempts and (not tried or tried[-1].quality["poor"]):
            tried.append(self._attempt(stages, start_pose, batched))
        fit = min(tried, key=lambda f: f.cost)  # the first of equals
        fit.attempts = [{"cost": f.cost, "evaluations": f.evaluations,
                         "poor": f.quality["poor"], "kept": f is fit} for f in tried]
        fit.attempt_poses = [f.pose for f in tried]
        fit.evaluations = self.evaluations - evals0
        fit.coarse_evaluations = self.coarse_evaluations - coarse0
        fit.fine_evaluations = self.fine_evaluations - fine0
        fit.seconds = time.perf_counter() - t0
        return fit

    def _attempt(self, stages, start_pose, batched):
        """One attempt of :meth:`fit`: the schedule, its assessment, then the recovery of a
        poor fit or the polish of one that is not, the recovery of one still doubtful
        after that, and the fine compass, within :meth:`_fit_budget`."""
        # The schedule's compasses stop where the rest of the fit (the final counts and the
        # assessment) would pass the budget: a schedule's swarms run as long as eq. 10 says,
        # and on random rigs one fit in a hundred ended 40-60 evaluations past it.
        self.compass_limit = self.evaluations + self._fit_budget() - self._closing_evaluations()
        try:
            fit = self.run_stages(stages, start_pose, batched=batched)
        finally:
            self.compass_limit = None
        evals1 = self.evaluations
        fit.quality = self.assess(fit.pose)
        fit.evaluations += self.evaluations - evals1  # counted against the budget too
        if self.restart_budget and any(s.screen for s in stages):
            if fit.quality["poor"]:
                fit = self.recover(fit)
            if not fit.quality["poor"]:
                fit = self.polish(fit)
            if fit.quality["doubtful"] and not fit.quality["poor"]:
                fit = self.recover(fit, doubtful=True)
            fit = self.fine_compass(fit)
        if self._probe_kept_back or self._fit_budget() - fit.evaluations >= _ARM_PROBE_SIZE:
            evals1 = self.evaluations
            fit.quality = with_arm_slack(fit.quality, self.arm_slack(fit.pose))
            fit.evaluations += self.evaluations - evals1
        return fit

    def recover(self, fit, doubtful=False):
        """Act on a poor fit (:func:`glpose.fitness.quality_report`): the limb (an arm, or
        one of the seated body's legs too) whose fresh screen pays most is fitted again whole
        with the rest of the body in place and visible (:meth:`_limb_screen`, every limb
        screened together: the quality figure's part precisions often single out the wrong
        arm), again while the fit is poor (at most one try per limb; every limb where the
        budget holds their screens, else the limbs not yet moved, each with fewer candidates
        where the budget is short: :func:`limb_preselect`), at most :attr:`restart_budget`
        evaluations in all and no more than keeps the whole fit within :data:`FIT_BUDGET`
        (:data:`SEATED_FIT_BUDGET`), room kept for the last kept pose's assessment. The fit
        turned round (:func:`turned_round`, polished by
        a compass of at most :data:`TURNED_BUDGET`, given up after :data:`TURNED_PROBE`
        iterations unless it then costs less than :data:`TURNED_PROMISING` times the fit) is
        tried before the limbs when the budget left cannot hold both it and a limb's restart
        (:func:`limb_restart_estimate`), else after them, if the fit is still poor; where it
        is not kept and the budget left holds :data:`TURNED_SCREEN_MIN`, the turned torso is
        polished by its torso moves with the hands held (:attr:`torso_moves`, at most
        :data:`FACING_TORSO_COMPASS`) and both arms are screened again on it
        (:meth:`_limb_screen`; the upper body only): its arms, moved to where the wrong
        torso's were, are what made the probe give up. Then, if
        the fit is still poor, the facing hypothesis the beam did not keep
        (``fit.alternatives``) is polished by the compass with what is left (at most
        :data:`FACING_COMPASS_BUDGET`): on random rigs it was rarely kept, where the limb
        restarts it used to go before were starved of budget.
        After :data:`SWEEP_AFTER` limb restart, while the fit is still poor and the budget
        left holds :data:`SWEEP_MIN`, the torso sweep (the upper body only): the fit's torso
        turned by each of :data:`SWEEP_TURNS` (:func:`turned_round`, 30 degrees apart), both
        arms of each screened (:meth:`_limb_screen`, :data:`SWEEP_PRESELECT` per arm and
        torso scored by the whole body, then each torso with both arms at their best
        together: :meth:`_limbs_paired`; its compasses skipped), the fittest polished by a
        compass of every move (at most :data:`SWEEP_COMPASS`): on random rigs most failures
        left had the torso off (facing 16-180 degrees) and arms fitted to it, where a limb
        restart on the same torso cannot help (ARCHITECTURE.md, "The torso sweep"). Each new
        pose is kept if its whole-body cost is lower.
        ``fit.restarts`` records what was tried; ``fit.quality`` is updated.

        With ``doubtful`` (:meth:`_attempt`: a fit that is doubtful after its polish, the
        budget it left unspent), the same while the fit is poor or doubtful, and a pose is
        kept only if it is not poor. On random rigs 10 of the 33 failures of five seeds
        were doubtful and not poor with 1,000-1,800 evaluations left (ARCHITECTURE.md,
        "The search on any rig").
        """
        t0, evals0 = time.perf_counter(), self.evaluations
        limbs = ARMS + (LEGS if self.model.skeleton.has_legs else ())

        def wanting():  # the fit still to be mended
            return fit.quality["poor"] or (doubtful and fit.quality["doubtful"])

        def left():  # evaluations this recovery may still spend
            return self._budget_left(fit, evals0, self.restart_budget)

        def turned():  # the fit turned round, its limbs held (turned_round), polished
            if not wanting() or left() < TURNED_MIN:
                return
            start = turned_round(self.model, fit.pose, self.bounds)
            pose, out = self._compass_within(  # given up early unless near the fit's cost
                "turned compass", start, left(), cap=TURNED_BUDGET,
                give_up=(TURNED_PROBE, TURNED_PROMISING * fit.cost))
            if self._keep_if_better(fit, pose, out.best_cost, [out], {
                    "parts": sorted(self.whole), "turned": True,
                    "facing_deg": float(np.degrees(pose[BETA0])),
                    "evaluations": out.evaluations}, keep_poor=not doubtful):
                return
            if left() < TURNED_SCREEN_MIN or self.model.skeleton.has_legs:
                return
            # not kept: the turned torso polished with the hands held, its arms screened
            # (the upper body's; the seated body's were not measured so)
            evals1 = self.evaluations
            torso, out = self._torso_compass("turned torso compass", start, left())
            preselect = limb_preselect(left(), len(ARMS))
            if not preselect:
                return
            pose, cost, stages, _, _ = self._limb_screen(torso, out.best_cost, ARMS, left,
                                                         preselect)
            if out.best_cost < cost:
                pose, cost = torso, out.best_cost
            self._keep_if_better(fit, pose, cost, [out] + stages, {
                "parts": sorted(self.whole), "turned": True, "screened": True,
                "facing_deg": float(np.degrees(pose[BETA0])),
                "evaluations": self.evaluations - evals1}, keep_poor=not doubtful)

        def sweep():  # the torso turned every 30 degrees, its arms screened, the best polished
            if not wanting() or left() < SWEEP_MIN or self.model.skeleton.has_legs:
                return
            evals1 = self.evaluations
            torsos = [turned_round(self.model, fit.pose, self.bounds, t) for t in SWEEP_TURNS]
            pose, _, stages, _, h = self._limb_screen(torsos[0], np.inf, ARMS, lambda: 0,
                                                      SWEEP_PRESELECT, torsos[1:], pairs=True)
            pose, out = self._compass_within("sweep compass", pose, left(), cap=SWEEP_COMPASS)
            self._keep_if_better(fit, pose, out.best_cost, stages + [out], {
                "parts": sorted(self.whole), "sweep": True,
                "turn_deg": float(np.degrees(SWEEP_TURNS[h])),
                "facing_deg": float(np.degrees(pose[BETA0])),
                "evaluations": self.evaluations - evals1}, keep_poor=not doubtful)

        # With the budget for a limb and the turned fit, the limbs are fitted again first and
        # the turned fit tried after; without it (the usual case within FIT_BUDGET), the
        # turned fit first: a limb fitted again on a torso facing backwards cannot fix it.
        both = (limb_restart_estimate(len(limbs), together=self._limbs_together)
                + TURNED_BUDGET <= left())
        if not both:
            turned()
        moved, swept, tries = [], False, 0
        for _ in limbs:  # one limb at a time, the one whose screen pays most; as many tries
            if tries == SWEEP_AFTER and not swept:
                sweep()
                swept = True
            if not wanting():
                break
            # every limb again (a limb just moved may move further from its new pose), or
            # where the budget holds fewer, those not moved yet
            some = (list(limbs) if limb_preselect(left(), len(limbs)) == LIMB_PRESELECT
                    else [x for x in limbs if x not in moved])
            preselect = limb_preselect(left(), len(some)) if some else 0
            if not preselect:
                break
            evals1 = self.evaluations
            pose, cost, stages, limb, _ = self._limb_screen(fit.pose, fit.cost, some, left,
                                                            preselect)
            tries += 1
            if not self._keep_if_better(fit, pose, cost, stages, {
                    "parts": sorted(limb), "evaluations": self.evaluations - evals1},
                    keep_poor=not doubtful):
                break
            moved += [x for x in limbs if set(x) <= set(limb)]  # one limb, or several
        if not swept:
            sweep()
        if both:
            turned()
        for alternative in fit.alternatives:  # the facing the beam did not keep, polished
            if not wanting() or left() < FACING_COMPASS_MIN:
                break
            pose, out = self._compass_within("facing compass", alternative, left(),
                                             cap=FACING_COMPASS_BUDGET)
            self._keep_if_better(fit, pose, out.best_cost, [out], {
                "parts": sorted(self.whole), "facing_deg": float(np.degrees(pose[BETA0])),
                "evaluations": out.evaluations}, keep_poor=not doubtful)
        fit.evaluations += self.evaluations - evals0
        fit.seconds += time.perf_counter() - t0
        return fit

    def polish(self, fit):
        """Polish a fit that is not poor (beyond the paper): for each arm in turn, the two
        DOF of its clavicle over a :data:`CLAVICLE_GRID` × :data:`CLAVICLE_GRID` grid of
        their range, the elbow and wrist held (the arm below re-solved, as the compass's
        clavicle moves do: :func:`hold_joints`), scored by the whole-body fitness in one
        batch; from the fittest grid pose, a compass of every move (at most
        :data:`POLISH_COMPASS` evaluations), kept if the whole body then costs less and the
        fit is still not poor (a lower cost with a forearm hidden in every view is no
        polish; :meth:`_keep_if_better`). Within
        :data:`FIT_BUDGET` (:data:`SEATED_FIT_BUDGET`), room kept for the last kept pose's
        assessment; an arm is skipped when the budget left cannot hold its grid and
        :data:`POLISH_MIN` evaluations of compass. ``fit.polish`` records each try.

        The fits that miss by a little and are not flagged end mostly with a shoulder
        50-90 mm off: the clavicle pushed forward or up and the upper arm turned so that
        elbow and hand stay where the silhouettes put them, at a cost a few per cent above
        the truth's. The last compass stops there: its steps along the clavicle are local,
        and the shoulder lies inside the torso's silhouette in most views. A grid over the
        clavicle's whole range puts a start in the other basin; the compass from it moves
        the torso and both arms with it (ARCHITECTURE.md, "The search on any rig")."""
        t0, evals0 = time.perf_counter(), self.evaluations

        def left():  # evaluations this polish may still spend
            return self._budget_left(fit, evals0)

        for (clavicle, below, held), arm in zip(_ARM_CHAINS, ARMS):
            if left() < (CLAVICLE_GRID ** len(clavicle) + POLISH_MIN
                         + compass_overrun(self.compass.moves)):
                break
            evals1 = self.evaluations
            index = [DOF_INDEX[d] for d in clavicle]
            axes = [np.linspace(lo, hi, CLAVICLE_GRID) for lo, hi in self.bounds[:, index].T]
            grid = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, len(index))
            stage = Stage("polish grid", clavicle, self.whole, 0, "polish", hold=held,
                          hold_by=below)
            candidates = self._place(stage, fit.pose, grid)
            costs = self.costs(candidates, self.whole)
            k = int(np.argmin(costs))
            side = arm[0].split("_")[0]
            records = [PSOResult(grid[k], float(costs[k]), 1, self.evaluations - evals1,
                                 np.array([costs[k]]), np.array([np.nan]),
                                 stage=f"polish {side} clavicle grid")]
            pose, out = self._compass_within(f"polish {side} clavicle", candidates[k], left(),
                                             cap=POLISH_COMPASS)
            records.append(out)
            self._keep_if_better(fit, pose, out.best_cost, records, {
                "parts": sorted(arm), "clavicle_deg": [float(v) for v in np.degrees(grid[k])],
                "evaluations": self.evaluations - evals1}, log=fit.polish, keep_poor=False)
        fit.evaluations += self.evaluations - evals0
        fit.seconds += time.perf_counter() - t0
        return fit

    def fine_compass(self, fit):
        """The last step of a fit (beyond the paper), on the :attr:`fine` evaluator (the
        cameras' own resolution): a compass of every move from the fit's pose, its steps
        starting at :data:`FINE_STEP` of each range, at most :data:`FINE_COMPASS`
        evaluations; then, where the budget holds them (:func:`arm_hypotheses_cost`), other
        forearms for each arm (:data:`FINE_ARM_HYPOTHESES`) and, where they moved one, a
        compass of at most :data:`FINE_LAST_COMPASS` from :data:`FINE_LAST_STEP`; all within
        :data:`FIT_BUDGET` (:data:`SEATED_FIT_BUDGET`), skipped where the budget left cannot
        hold :data:`FINE_MIN`. The pose it ends at is kept unless it makes a fit that was
        not poor poor; its ``cost``, ``counts`` and ``quality`` are then taken on
        :attr:`evaluator` again, where the new pose may cost a little more: a fit at a
        fraction of the resolution settles where the coarser pixels, and their share of the
        silhouettes' damage, put it. Measured on random rigs, the true pose costs 3-17 %
        less than a good fit at the cameras' resolution (median 6 %), and about the same at
        half of it; the near misses left after the fine compass cost 2-14 % more than the
        truth there, a forearm in another basin (ARCHITECTURE.md, "The fine compass").
        ``fit.fine`` records the step (None where it did not run)."""
        if self.fine is None:
            return fit
        t0, evals0 = time.perf_counter(), self.evaluations
        overrun = compass_overrun(self.compass.moves)

        def left():  # evaluations this step may still spend
            return self._budget_left(fit, evals0)

        if left() - overrun < FINE_MIN:
            return fit
        with self._on(self.fine):
            pose, out = self._compass_within("fine compass", fit.pose, left(),
                                             cap=FINE_COMPASS, step=FINE_STEP)
            fine_before = float(out.gbest_trace[0])  # the fit's pose at the fine fidelity
            fine_after, stages, hypotheses = float(out.best_cost), [out], False
            if left() >= arm_hypotheses_cost(FINE_ARM_HYPOTHESES, self.compass):
                trial, out = self._arm_hypotheses(FINE_ARM_HYPOTHESES, pose)
                stages.append(out)
                if out.best_cost < fine_after:
                    hypotheses = True
                    if left() - overrun >= FINE_MIN:
                        trial, out = self._compass_within(
                            "fine last compass", trial, left(), cap=FINE_LAST_COMPASS,
                            step=FINE_LAST_STEP)
                        stages.append(out)
                    pose, fine_after = trial, float(out.best_cost)
        record = {"evaluations": self.evaluations - evals0, "fine_cost_before": fine_before,
                  "fine_cost_after": fine_after, "arm_hypotheses": hypotheses,
                  "cost_before": fit.cost, "kept": False}
        if fine_after < fine_before:
            cost, counts, quality = self._assessed(pose)
            if fit.quality["poor"] or not quality["poor"]:
                self._adopt(fit, pose, cost, counts, quality, stages)
                record["kept"] = True
            record["cost_after"] = cost
        fit.fine = record
        fit.evaluations += self.evaluations - evals0
        fit.seconds += time.perf_counter() - t0
        return fit

    def _budget_left(self, fit, evals0, cap=None):
        """Evaluations a step after ``fit``'s stages (:meth:`recover`, :meth:`polish`), begun
        when :attr:`evaluations` was ``evals0``, may still spend: what keeps the whole fit
        within :data:`FIT_BUDGET` (:data:`SEATED_FIT_BUDGET`), and the step within ``cap``,
        less room for the last kept pose's counts and assessment (:meth:`_keep_if_better`)."""
        budget = self._fit_budget()
        room = budget - fit.evaluations if cap is None else min(cap, budget - fit.evaluations)
        return room - (self.evaluations - evals0) - self._closing_evaluations()

    def _fit_budget(self):
        """The evaluations a whole fit may spend: :data:`FIT_BUDGET`, or
        :data:`SEATED_FIT_BUDGET` for a body with legs."""
        return SEATED_FIT_BUDGET if self.model.skeleton.has_legs else FIT_BUDGET

    def _torso_compass(self, name, pose, left=np.inf):
        """A torso turned (:func:`turned_round`) and polished: a compass of
        :attr:`torso_moves` (the hands held) from ``pose``, at most
        :data:`FACING_TORSO_COMPASS` evaluations and within ``left``
        (:meth:`_compass_within`); the facing scan's and the turned fit's screen."""
        return self._compass_within(name, pose, left, moves=self.torso_moves,
                                    cap=FACING_TORSO_COMPASS)

    @property
    def torso_moves(self):
        """The compass moves of the torso's DOF with the head top, elbows and wrists (and the
        knees and ankles) held, the clavicles turning with the torso (:func:`compass_moves`)."""
        clavicles = {d for clavicle, _, _ in _ARM_CHAINS for d in clavicle}
        return tuple(m for m in self.compass.moves if m.dofs[0] in _TORSO_DOFS and m.hold
                     and not clavicles & set(m.hold_by))

    @property
    def _limbs_together(self):
        """Whether a limb restart (:meth:`_limb_screen`) screens :data:`LIMB_SCREEN` limbs and
        scores the limbs' gains together: the upper body's; the seated body keeps one limb per
        try from :data:`SEATED_LIMB_SCREEN`."""
        return not self.model.skeleton.has_legs

    def _closing_evaluations(self):
        """Evaluations kept back for a pose's final counts and its :meth:`assess` (the whole
        body, the torso alone and the body without each other part), and, where
        :attr:`_probe_kept_back`, the final pose's :meth:`arm_slack`."""
        return len(self.whole) + 2 + (_ARM_PROBE_SIZE if self._probe_kept_back else 0)

    @property
    def _probe_kept_back(self):
        """Whether the search keeps :meth:`arm_slack`'s evaluations back, so that every fit
        is probed: the upper body's. The seated body's fits spend their whole budget where
        they are poor (on the Utrecht recording, every frame), and 129 evaluations fewer for
        the search moved the README's track from 110 to 614 mm (the first frame turned
        round); it probes only where the budget has the room left."""
        return not self.model.skeleton.has_legs

    def arm_slack(self, pose):
        """How firmly the silhouettes place each arm of ``pose`` (D,) (beyond the paper): the
        poses of :func:`arm_probe_poses` and ``pose`` itself scored in one batch of 1 + 2 x
        :data:`ARM_PROBE_MOVES` evaluations on :attr:`evaluator` by their whole-body XOR
        costs (:func:`glpose.fitness.xor`, whatever the Fitter's fitness), and each arm's
        cheapest set against the pose's: ``min / cost - 1``. Returns ``{"left": ...,
        "right": ...}``, for :func:`glpose.fitness.with_arm_slack`."""
        moved = arm_probe_poses(self.model, pose)
        with self._fidelity(False):
            _, (m, o) = self.costs_batch([(np.concatenate([pose[None], *moved]), self.whole)],
                                         counts=True)
        cost = xor(m, o, self.evaluator.observed_pixels)
        cheapest = cost[1:].reshape(len(moved), -1).min(axis=1)
        return {side: float(c / max(cost[0], 1e-12) - 1.0)
                for side, c in zip(("left", "right"), cheapest)}

    def _limb_screen(self, pose, cost, limbs, left, preselect=LIMB_PRESELECT, torsos=(),
                     pairs=False):
        """Fit the limbs ``limbs`` (each its parts, a key of :data:`LIMB_CHAINS`) of ``pose``
        (whole-body cost ``cost``) again (beyond the paper; :meth:`recover`), the rest of the
        body in place and visible. For each limb, :data:`LIMB_SCREEN` (the seated body:
        :data:`SEATED_LIMB_SCREEN`) uniform random values of every DOF that places it are
        screened by the visual hull, ties broken by the pixels the
        rest of the body leaves unexplained (:meth:`_hull_screen`), and the ``preselect`` best
        (:data:`LIMB_PRESELECT`, fewer where the budget is short) are scored by the whole-body
        fitness (every limb's in one batch). The limbs' compass
        moves then polish the fittest :data:`LIMB_STARTS` of all of them, a limb's starts
        with end joints (wrist, ankle) at least :data:`LIMB_APART` apart, each within
        :data:`LIMB_COMPASS` evaluations and what ``left()`` says the budget still holds.
        Where more than one arm found a pose cheaper than ``pose``, each arm's best is also
        scored together (one evaluation; the arms' DOF are disjoint), so that the gain of the
        arm that was wrong is not lost to a polish of one that was nearly right (not for the
        seated body: :data:`SEATED_LIMB_SCREEN`).
        With ``torsos`` (other poses (D,), the facing scan's turned torsos:
        :meth:`_facing_scan`), every torso's limbs are screened the same way (``preselect``
        each) and scored in the same batch with each torso itself,
        and the torso holding the fittest candidate is the one whose limbs go on (its own cost
        in place of ``cost``). With ``pairs`` too, every torso is also scored with all its
        limbs at their best candidates at once (:meth:`_limbs_paired`), and a pair can be the
        fittest candidate, and the pose returned.
        Returns the best pose, its cost, the run records, the parts it moved (one limb's, the
        limbs' together, or the whole body where another torso was chosen) and the index of
        the torso chosen (0: ``pose``'s; k: ``torsos[k - 1]``).

        The hierarchy fits an upper arm with its forearm hidden and then the forearm from
        there; when that went wrong on random rigs, fitting the same stages again from fresh
        screens mostly found the same wrong basin (of 22 arm failures over three seeds, 13
        were restarted so and all 13 stayed wrong). Screening the whole limb at once, with
        the whole body scoring it, puts a start in the true basin far more often; its
        few fittest starts then need a polish before their costs tell them apart. The limbs
        are screened together because the quality figure often singles out the wrong arm: a
        wrong arm hidden in front of the torso is all inside the silhouettes."""
        evals0 = self.evaluations
        screen = LIMB_SCREEN if self._limbs_together else SEATED_LIMB_SCREEN
        hypotheses = [pose] + list(torsos)
        placed, owner, torso = [], [], []
        for h, start in enumerate(hypotheses):
            for n, limb in enumerate(limbs):
                dofs = LIMB_CHAINS[limb][0]
                stage = Stage("restart screen", dofs, limb, 0, "restart screen", screen=screen)
                residual = self._residual(start, set(self.whole) - set(limb))
                placed.append(self._place(stage, start,
                                          self._hull_screen(stage, start, residual, preselect)))
                owner += [n] * len(placed[-1])
                torso += [h] * len(placed[-1])
            if h:  # another torso: itself, its limbs as they are, is a candidate too
                placed.append(start[None])
                owner.append(-1)
                torso.append(h)
        candidates, owner, torso = np.concatenate(placed), np.array(owner), np.array(torso)
        costs = self.costs(candidates, self.whole)
        paired = None
        if pairs and torsos and len(limbs) > 1:  # every torso with each limb's best at once
            paired = self._limbs_paired(hypotheses, limbs, candidates, costs, owner, torso)
        h = int(torso[np.argmin(costs)]) if torsos else 0  # the torso whose limbs fit best
        if paired is not None and paired[1].min() < costs.min():
            h = int(np.argmin(paired[1]))
        picked = torso == h
        if h:
            itself = np.flatnonzero(picked & (owner == -1))[0]
            pose, cost = hypotheses[h], float(costs[itself])
            picked &= owner != -1
        candidates, owner, costs = candidates[picked], owner[picked], costs[picked]
        joints = self.model.joint_positions(candidates)
        ends = joints[np.arange(len(owner)), [JOINT_INDEX[LIMB_CHAINS[limbs[n]][1]]
                                              for n in owner]]
        order = np.argsort(costs, kind="stable")
        starts = [order[owner[order] == n][0] for n in range(len(limbs))]  # each limb's best
        starts = sorted(starts, key=lambda k: costs[k])[:LIMB_STARTS]
        for k in order:  # then the fittest, a limb's starts apart
            if len(starts) >= LIMB_STARTS:
                break
            if all(owner[j] != owner[k] or np.linalg.norm(ends[k] - ends[j]) >= LIMB_APART
                   for j in starts):
                starts.append(k)
        k = starts[0]
        best, best_cost, moved = candidates[k], float(costs[k]), limbs[owner[k]]
        if h and cost <= best_cost:  # the other torso as it is fits better than its limbs
            best, best_cost = pose, cost
        shown = (moved,)  # the limbs whose DOF the screen's record shows
        if paired is not None and paired[1][h] < best_cost:  # its limbs' bests together
            best, best_cost = paired[0][h], float(paired[1][h])
            shown = limbs
            moved = tuple(p for limb in limbs for p in limb)
        records = [PSOResult(best[[DOF_INDEX[d] for limb in shown for d in LIMB_CHAINS[limb][0]]],
                             best_cost, 1, self.evaluations - evals0, np.array([best_cost]),
                             np.array([np.nan]), stage="restart screen")]
        own = {}  # each limb's best pose and cost so far
        for k in order:
            own.setdefault(owner[k], (candidates[k], float(costs[k])))
        for k in starts:
            if left() < RESTART_COMPASS_MIN:
                break
            limb = limbs[owner[k]]
            name = "restart " + " and ".join(p.replace("_", " ") for p in limb)
            trial, out = self._compass_within(name, candidates[k], left(), cap=LIMB_COMPASS,
                                              moves=_arm_moves(LIMB_CHAINS[limb][0],
                                                               self.compass))
            records.append(out)
            if out.best_cost < own[owner[k]][1]:
                own[owner[k]] = (trial, float(out.best_cost))
            if out.best_cost < best_cost:
                best, best_cost, moved = trial, float(out.best_cost), limb
        better = sorted(n for n in own if own[n][1] < cost)
        if len(better) > 1 and self._limbs_together and left() >= 1:  # the gains together
            index = {n: [DOF_INDEX[d] for d in LIMB_CHAINS[limbs[n]][0]] for n in better}
            together = pose.copy()
            for n, i in index.items():
                together[i] = own[n][0][i]
            dofs = [i for n in better for i in index[n]]
            c = float(self.costs(together[None], self.whole)[0])
            records.append(PSOResult(together[dofs], c, 1, 1, np.array([c]),
                                     np.array([np.nan]), stage="restart limbs together"))
            if c < best_cost:
                best, best_cost = together, c
                moved = tuple(p for n in better for p in limbs[n])
        if h:  # the torso turned: the whole body has moved
            moved = tuple(self.whole)
        return best, best_cost, records, moved, h

    def _limbs_paired(self, hypotheses, limbs, candidates, costs, owner, torso):
        """For :meth:`_limb_screen` with ``pairs``: each torso of ``hypotheses`` with every
        limb at its best screened candidate on that torso (the limbs' DOF are disjoint), all
        scored in one batch. Returns the poses (H, D) and their whole-body costs (H,).

        A torso turned to the right facing still carries the limbs fitted to the wrong one:
        each limb's candidates are scored with the others where they were, so the right torso
        can lose the screen to a wrong one until its limbs are scored together
        (ARCHITECTURE.md, "The swept torsos' arms scored together")."""
        poses = np.array(hypotheses, dtype=np.float64)
        for h in range(len(hypotheses)):
            for n, limb in enumerate(limbs):
                mine = np.flatnonzero((torso == h) & (owner == n))
                if len(mine):
                    dofs = [DOF_INDEX[d] for d in LIMB_CHAINS[limb][0]]
                    poses[h, dofs] = candidates[mine[np.argmin(costs[mine])], dofs]
        return poses, self.costs(poses, self.whole)

    def _arm_hypotheses(self, stage, pose):
        """Run an :class:`ArmHypotheses` stage from ``pose`` (D,): returns the pose and a
        :class:`~glpose.pso.PSOResult` record (its trace: the cost before and after)."""
        evals0 = self.evaluations
        cost = float(self.costs(pose[None], self.whole)[0])
        trace = [cost]
        grid = np.radians([(t, f) for t in stage.twists_deg for f in stage.flexions_deg])
        candidates, owner = [], []
        for a, (_, chain, (_, wrist)) in enumerate(_ARM_CHAINS):
            twist, flexion = DOF_INDEX[chain[2]], DOF_INDEX[chain[3]]
            twists = np.clip(grid[:, 0], *self.bounds[:, twist])
            flexions = np.clip(grid[:, 1], *self.bounds[:, flexion])
            twin = (euler_twin(pose, [DOF_INDEX[d] for d in chain[:3]], self.bounds)
                    if stage.twin else None)
            for base in [pose] + ([twin] if twin is not None else []):  # both solutions
                c = np.repeat(base[None], len(grid), axis=0)
                c[:, twist], c[:, flexion] = twists, flexions
                candidates.append(c)
                owner += [a] * len(grid)
        candidates, owner = np.concatenate(candidates), np.array(owner)
        costs = self.costs(candidates, self.whole)
        joints = self.model.joint_positions(np.concatenate([pose[None], candidates]))
        for a, (clavicle, chain, (_, wrist)) in enumerate(_ARM_CHAINS):
            w = JOINT_INDEX[wrist]
            moved = np.linalg.norm(joints[1:, w] - joints[0, w], axis=1) > stage.min_move
            pick = np.flatnonzero((owner == a) & moved)
            if not len(pick):
                continue
            start = candidates[pick[np.argmin(costs[pick])]]
            moves = _arm_moves(clavicle + chain, self.compass)
            trial, out = self._compass_within(
                f"{stage.name} {'left' if a == 0 else 'right'}", start,
                stage.budget + compass_overrun(moves), moves=moves)
            if out.best_cost < cost:
                pose, cost = trial, float(out.best_cost)
            trace.append(cost)
        out = PSOResult(pose[[DOF_INDEX[n] for n in stage.dofs]], cost, len(trace) - 1,
                        self.evaluations - evals0, np.array(trace),
                        np.full(len(trace), np.nan), stage=stage.name)
        return pose.copy(), out

    def _compass_within(self, name, pose, left, moves=None, cap=None, give_up=None, step=None):
        """:meth:`_compass` of ``moves`` from ``pose`` that spends at most ``left``
        evaluations: its budget (at most ``cap``) leaves room for the one batch a compass
        may run past its budget; its steps start at ``step`` of each range (default: the
        :attr:`compass`'s)."""
        moves = self.compass.moves if moves is None else moves
        budget = left - compass_overrun(moves)
        stage = replace(self.compass, name=name, group=name, moves=moves,
                        budget=budget if cap is None else min(cap, budget),
                        step=self.compass.step if step is None else step)
        return self._compass(stage, pose, give_up)

    def _keep_if_better(self, fit, pose, cost, stages, record, log=None, keep_poor=True):
        """Adopt ``pose`` into ``fit`` if its whole-body ``cost`` is lower (with its stage
        records, counts and a new assessment) and, unless ``keep_poor``, its assessment is
        not poor; log the try in ``log`` (default ``fit.restarts``; a pose refused for being
        poor is logged with ``"poor": true``). Returns whether it was kept."""
        better = kept = cost < fit.cost
        if better:  # an unchanged pose keeps its quality: no second assessment
            _, counts, quality = self._assessed(pose)
            kept = keep_poor or not quality["poor"]
        (fit.restarts if log is None else log).append(
            {**record, "cost_before": fit.cost, "cost_after": float(cost), "kept": bool(kept),
             **({"poor": True} if better and not kept else {})})
        if kept:
            self._adopt(fit, pose, cost, counts, quality, stages)
        return kept

    def _assessed(self, pose):
        """A pose's whole-body cost, counts ``(model (C,), overlap (C,))`` and
        :meth:`assess`, all on :attr:`evaluator`."""
        with self._fidelity(False):
            cost, (m, o) = self.costs_batch([(pose[None], self.whole)], counts=True)
            return float(cost[0]), (m[0], o[0]), self.assess(pose)

    @staticmethod
    def _adopt(fit, pose, cost, counts, quality, stages):
        """Make ``pose`` ``fit``'s, with its cost, counts and quality, the stage records
        ``stages`` added to the fit's."""
        fit.pose, fit.cost, fit.counts, fit.quality = pose, float(cost), counts, quality
        fit.stages = fit.stages + list(stages)

    def assess(self, pose):
        """:func:`glpose.fitness.quality_report` of a pose (D,), in one batch of 1 + 6 (the
        seated body: 1 + 10) evaluations: the whole body; the torso alone; and for every
        other part the body without it (hiding a part hides the parts hanging from it),
        whose difference to the whole body is what the part, with its children, adds to
        each camera's picture. Then one draw of the whole body read back for
        :func:`glpose.fitness.residual_pieces` (not counted among the evaluations: it moves no
        pose, so the fit and its budget are those without it)."""
        others = [p for p in self.whole if p != "torso"]
        items = [(pose[None], self.whole), (pose[None], ("torso",))]
        items += [(pose[None], tuple(q for q in self.whole if q != p)) for p in others]
        with self._fidelity(False):
            _, (m, o) = self.costs_batch(items, counts=True)
        ev = self.evaluator
        names = [c.name for c in ev.cameras]
        part_m = np.concatenate([m[1:2], m[0] - m[2:]])
        part_o = np.concatenate([o[1:2], o[0] - o[2:]])
        pieces = None
        if ev.observed_masks is not None:  # where the model and the silhouettes disagree
            drawn = ev.render_masks(pose[None], self.whole)[0]
            crop = [(slice(0, c.height), slice(0, c.width)) for c in ev.cameras]
            pieces = residual_pieces(
                [d[s] for d, s in zip(drawn, crop)],
                [o_[s] for o_, s in zip(ev.observed_masks, crop)],
                None if ev.ignore_masks is None else [i[s] for i, s in
                                                      zip(ev.ignore_masks, crop)], ev.scale)
        return quality_report(names, m[0], o[0], ev.observed_pixels, ["torso"] + others,
                              part_m, part_o, ev.observed_outline, ev.scale, pieces)


def hold_joints(model, poses, joints, target, dofs, bounds, iterations=3, step=1e-4,
                damping=1e-4):
    """Re-solve the DOF ``dofs`` of ``poses`` (M, D) so that the world positions of
    ``joints`` come as close as they can to ``target`` (len(joints), 3), in metres.

    Damped Gauss-Newton (Levenberg-Marquardt with a fixed damping) on the joint-position
    residual, batched over the M poses: forward-difference Jacobians of ``step`` rad (m),
    ``iterations`` steps, the DOF clipped to ``bounds`` (2, D) after each. Joints the DOF
    cannot reach (a fixed bone length, a joint above them) keep their residual; the least
    squares solution spreads it. Only forward kinematics, no fitness evaluations. Returns
    the updated copy of ``poses``.
    """
    poses = np.array(poses, dtype=np.float64, copy=True)
    dofs = np.asarray(dofs, dtype=np.int64)
    if len(dofs) == 0:
        return poses
    lo, hi = np.asarray(bounds)[:, dofs]
    m, k = len(poses), len(dofs)
    for _ in range(iterations):
        probe = np.repeat(poses[:, None], k + 1, axis=1)  # the pose, then one DOF moved each
        probe[:, 1 + np.arange(k), dofs] += step
        at = model.joint_positions(probe.reshape(-1, poses.shape[1]))[:, joints]
        at = at.reshape(m, k + 1, -1)
        residual = at[:, 0] - np.ravel(target)  # (M, 3J)
        jac = (at[:, 1:] - at[:, :1]) / step  # (M, k, 3J)
        normal = jac @ jac.transpose(0, 2, 1) + damping * np.eye(k)
        delta = np.linalg.solve(normal, -(jac @ residual[..., None]))[..., 0]
        poses[:, dofs] = np.clip(poses[:, dofs] + delta, lo, hi)
    return poses


_MIRRORED_DOFS = tuple(zip(_ARM_CHAINS[0][0] + _ARM_CHAINS[0][1],
                           _ARM_CHAINS[1][0] + _ARM_CHAINS[1][1])) + tuple(
    zip(_LEG_CHAINS[0][0], _LEG_CHAINS[1][0]))


def arm_probe_poses(model, pose):
    """For each arm of ``pose`` (D,) (left, right), the :data:`ARM_PROBE_MOVES` poses
    (Fitter.arm_slack's probe): the arm moved along each of :data:`ARM_PROBE_DIRECTIONS` in
    its clavicle's, shoulder's and elbow's DOF, scaled by bisection on the forward kinematics
    (at most a quarter turn) so that the farthest of its shoulder, elbow and wrist goes
    :data:`glpose.fitness.ARM_PROBE_MM` from where it was; the rest of the body where it was.
    Returns a list of two (ARM_PROBE_MOVES, D) arrays."""
    pose = np.asarray(pose, np.float64)
    J0 = model.joint_positions(pose[None])[0]
    out = []
    for (clavicle, arm, _), joints in zip(_ARM_CHAINS, _ARM_PROBE_JOINTS):
        dofs = [DOF_INDEX[d] for d in clavicle + arm]
        idx = [JOINT_INDEX[j] for j in joints]

        def moved(scale):
            trial = np.repeat(pose[None], ARM_PROBE_MOVES, axis=0)
            trial[:, dofs] += scale[:, None] * ARM_PROBE_DIRECTIONS
            return trial

        lo, hi = np.zeros(ARM_PROBE_MOVES), np.full(ARM_PROBE_MOVES, np.pi / 2)
        for _ in range(ARM_PROBE_BISECTIONS):
            mid = 0.5 * (lo + hi)
            away = model.joint_positions(moved(mid))[:, idx] - J0[idx]
            near = np.linalg.norm(away, axis=-1).max(axis=1) < ARM_PROBE_MM / 1000.0
            lo, hi = np.where(near, mid, lo), np.where(near, hi, mid)
        out.append(moved(hi))
    return out


def turned_round(model, pose, bounds, turn=np.pi):
    """The pose turned by ``turn`` (radians; default half round) about the torso's spine, its
    limbs where they were.

    Silhouettes barely tell a torso's front from its back, and a fit that settles facing
    backwards still has its elbows, wrists (knees, ankles) and head top about where the
    silhouettes put them, on the wrong side's limbs with impossible bends. This turns the
    torso by ``turn`` (``beta0``, the innermost rotation of eq. 3: lean and tilt stay in
    the world); for a half turn each limb gives the other side its DOF values (the same
    meaning on both sides). It then re-solves each arm's shoulder and elbow (each leg's hip
    and knee) so that its elbow and wrist (knee and ankle) come to where the other side's
    were (a half turn) or where its own were (any other turn: a torso that settled a quarter
    round, its arms where the silhouettes put them), from its angles and from their other
    Euler solution (:func:`euler_twin`) where that lies within the bounds, and the neck so
    that the head top stays (:func:`hold_joints`). Returns the new pose (D,), within
    ``bounds``."""
    pose = np.asarray(pose, dtype=np.float64)
    skeleton = model.skeleton
    joints = model.joint_positions(pose[None])[0]
    out = pose.copy()
    out[BETA0] = wrap_angle(pose[BETA0] + turn)
    half = bool(np.isclose(abs(wrap_angle(turn)), np.pi))
    if half:
        for a, b in _MIRRORED_DOFS:
            if a in skeleton.dof_index:
                ia, ib = skeleton.dof_index[a], skeleton.dof_index[b]
                out[ia], out[ib] = pose[ib], pose[ia]
    out = np.clip(out, bounds[0], bounds[1])
    chains = [(chain, held) for _, chain, held in _ARM_CHAINS] + list(_LEG_CHAINS)
    sides = [(0, 1), (1, 0)] + ([(2, 3), (3, 2)] if skeleton.has_legs else [])
    pairs = [(chains[i], chains[j if half else i]) for i, j in sides]
    index = skeleton.joint_index
    for (chain, held), (_, there) in pairs:
        target = joints[[index[j] for j in there]]
        kept = [index[j] for j in held]
        dofs = [skeleton.dof_index[d] for d in chain]
        # from the limb's angles and from their other Euler solution where that lies within
        # the bounds (an arm's twist reaches only half the forearms round the elbow in
        # either): the one that brings the held joints closer is kept
        twin = euler_twin(out, dofs[:3], bounds)
        starts = np.stack([out] + ([np.clip(twin, *bounds)] if twin is not None else []))
        solved = hold_joints(model, starts, kept, target, dofs, bounds, iterations=10)
        miss = np.linalg.norm(model.joint_positions(solved)[:, kept] - target, axis=2).sum(1)
        out = solved[int(np.argmin(miss))]
    top = index["head_top"]
    out = hold_joints(model, out[None], [top], joints[top][None],
                      [skeleton.dof_index[d] for d in ("alpha1", "gamma1")], bounds,
                      iterations=5)[0]
    return out


def euler_twin(pose, joint, bounds):
    """``pose`` with one joint's angles in their other Euler solution, or None where that
    lies outside ``bounds`` (2, D). ``joint`` gives the indices of its ``(alpha, gamma,
    beta)``. In eq. 3's order ``Rx(a) Rz(g) Ry(b)`` equals ``Rx(a + 180) Rz(180 - g)
    Ry(b + 180)`` (degrees, modulo 360; also with the right side's signs), so both turn the
    bone the same way and differ only in what the twist ``b`` reaches within its bounds.
    The twist is turned half round too (and may then lie outside its bounds: a stage that
    fits it sets it)."""
    ia, ig, ib = joint
    out = np.array(pose, dtype=np.float64)
    lo, hi = bounds
    for i, value in ((ia, pose[ia] + np.pi), (ig, np.pi - pose[ig])):
        wrapped = wrap_angle(value)
        choices = [v for v in (wrapped, wrapped + 2 * np.pi, wrapped - 2 * np.pi)
                   if lo[i] <= v <= hi[i]]
        if not choices:
            return None
        out[i] = choices[0]
    out[ib] = wrap_angle(pose[ib] + np.pi)
    return out


def wrap_angle(angle):
    """An angle (radians) wrapped into [-pi, pi)."""
    return (angle + np.pi) % (2 * np.pi) - np.pi


def default_start(bounds):
    """Start pose (D,): root at the centre of its box, every angle 0 clipped to its bounds."""
    start = np.zeros(bounds.shape[1])
    start[:3] = 0.5 * (bounds[0, :3] + bounds[1, :3])
    return np.clip(start, bounds[0], bounds[1])
