"""The drawing of an animated system: where its walls, blocks, springs and dashpots are.

Pure geometry in drawing units (numpy only), so that it is tested without a figure. The
masses sit on one horizontal line, :data:`PITCH` apart at rest, the left wall at 0. A
system is drawn as a chain when its matrices are one: ``M`` diagonal, ``K`` tridiagonal
with off-diagonals ``<= 0`` (the springs ``-K[i, i+1]`` between neighbours), and springs
to the ground (the row sums of ``K``) at the two end masses only, the left one to the left
wall, the right one to a right wall. ``C`` of the same form adds the dashpots; a ``C``
of another form (Rayleigh's ``alpha M``, modal damping) is not a set of dashpots, and is
not drawn. Any other system (couplings beyond neighbours, springs to the ground from an
inner mass) is drawn as independent blocks on one track each, without springs: a drawing
of springs that do not exist would mislead.

Displacements ``x`` [m] are drawn as ``scale * x`` drawing units, with one ``scale`` for
the whole animation (:func:`drawing_scale`); under base excitation the walls and the
ground move by ``ground_scale * y(t)`` and the blocks by ``scale * z + ground_scale * r y``,
with one scale for both unless the ground moves far more (:func:`drawing_scales`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: Distance between neighbouring masses at rest, and block size [drawing units].
PITCH, BLOCK_WIDTH, BLOCK_HEIGHT = 1.0, 0.4, 0.36
#: The largest displacement of the animation is drawn as this share of :data:`PITCH`, so
#: that two neighbours moving towards each other keep a gap of 1 - 0.4 - 2 x 0.25 = 0.1.
TRAVEL = 0.25
#: Vertical offset of a spring and of its parallel dashpot from the line of the masses.
OFFSET = 0.09
#: Tolerance relative to the largest entry for a zero in ``K`` or ``C``.
RTOL = 1e-9


@dataclass(frozen=True)
class Link:
    """A spring or dashpot from ``left`` to ``right``: a mass index, or -1 for the left
    wall and ``n`` for the right wall; ``value`` in N/m or N s/m."""

    left: int
    right: int
    value: float


@dataclass(frozen=True)
class Layout:
    """What is drawn of an ``n``-DOF system, at rest.

    Attributes
    ----------
    chain : bool
        Masses on one line joined by :attr:`springs` and :attr:`dampers`; else one track
        per mass and no links.
    rest : ndarray, shape (n, 2)
        Block centres at rest [drawing units].
    springs, dampers : tuple of Link
    right_wall : bool
        Whether a spring or dashpot holds the last mass to a wall on the right.
    damping_drawn : bool
        Whether every dashpot of ``C`` is drawn (``False``: ``C`` is not a chain of
        dashpots, or the system not a chain, and ``C`` is not zero).
    """

    chain: bool
    rest: np.ndarray
    springs: tuple[Link, ...]
    dampers: tuple[Link, ...]
    right_wall: bool
    damping_drawn: bool

    @property
    def n_dof(self) -> int:
        return self.rest.shape[0]

    @property
    def wall_x(self) -> tuple[float, float]:
        """The left and right walls' x at rest (the right one only if :attr:`right_wall`)."""
        return 0.0, PITCH * (self.n_dof + 1)


def _links(A: np.ndarray) -> tuple[Link, ...] | None:
    """The chain links of a symmetric matrix ``A``, or ``None`` when it is not a chain's."""
    n = A.shape[0]
    tol = RTOL * max(float(np.max(np.abs(A))), np.finfo(float).tiny)
    if np.any(np.abs(np.triu(A, 2)) > tol) or np.any(np.diag(A, 1) > tol):
        return None
    ground = A.sum(axis=1)
    if np.any(ground < -tol) or (n > 2 and np.any(ground[1:-1] > tol)):
        return None
    links = []
    if ground[0] > tol:
        links.append(Link(-1, 0, float(ground[0])))
    links += [Link(k, k + 1, float(-A[k, k + 1])) for k in range(n - 1) if -A[k, k + 1] > tol]
    if n > 1 and ground[-1] > tol:
        links.append(Link(n - 1, n, float(ground[-1])))
    return tuple(links)


def layout(M: np.ndarray, C: np.ndarray, K: np.ndarray) -> Layout:
    """The :class:`Layout` of the system ``M, C, K`` (arrays of shape (n, n))."""
    n = M.shape[0]
    springs = _links(K) if np.count_nonzero(M - np.diag(np.diag(M))) == 0 else None
    if springs is not None and n == 1 and not springs:
        springs = None  # a free mass: nothing to hold it, drawn alone on its track
    if springs is None:
        rest = np.column_stack([np.full(n, PITCH), -PITCH * 0.8 * np.arange(n)])
        return Layout(False, rest, (), (), False, not np.any(C))
    dampers = _links(C) if np.any(C) else ()
    drawn = dampers is not None
    dampers = dampers or ()
    right = any(link.right == n for link in (*springs, *dampers))
    rest = np.column_stack([PITCH * np.arange(1, n + 1), np.zeros(n)])
    return Layout(True, rest, springs, tuple(dampers), right, drawn)


def drawing_scale(*displacements: np.ndarray) -> float:
    """Drawing units per metre: the largest ``|x|`` of all ``displacements`` [m] drawn as
    :data:`TRAVEL` x :data:`PITCH`; 1 when nothing moves."""
    peak = max((float(np.max(np.abs(d))) for d in displacements if np.size(d)), default=0.0)
    return TRAVEL * PITCH / peak if peak > 0 and np.isfinite(peak) else 1.0


#: Above this ratio of the ground's largest displacement to the largest relative one, the
#: two are drawn to separate scales (a record's metres of drift would hide millimetres).
GROUND_RATIO = 10.0


def drawing_scales(relative: np.ndarray, ground: np.ndarray, absolute: np.ndarray):
    """``(scale of the motion relative to the ground, scale of the ground)`` [drawing units
    per metre]: one scale (the true picture) while the ground's peak is at most
    :data:`GROUND_RATIO` times the relative one, else each drawn to :data:`TRAVEL`."""
    peak_z = float(np.max(np.abs(relative))) if np.size(relative) else 0.0
    peak_y = float(np.max(np.abs(ground))) if np.size(ground) else 0.0
    if peak_y <= GROUND_RATIO * peak_z:
        common = drawing_scale(absolute, ground)
        return common, common
    return drawing_scale(relative), drawing_scale(ground)


def block_centres(lay: Layout, shift: np.ndarray) -> np.ndarray:
    """Block centres, shape (n, 2), for drawn displacements ``shift`` [drawing units],
    shape (n,) (``scale * x``; under base excitation ``scale * z + ground_scale * r y``)."""
    centres = lay.rest.copy()
    centres[:, 0] += shift
    return centres


def link_ends(lay: Layout, link: Link, centres: np.ndarray, ground: float) -> tuple[float, float]:
    """The x of a link's two ends: a block's side, or a wall moved by ``ground``."""
    walls = lay.wall_x
    half = 0.5 * BLOCK_WIDTH
    left = walls[0] + ground if link.left < 0 else centres[link.left, 0] + half
    right = walls[1] + ground if link.right >= lay.n_dof else centres[link.right, 0] - half
    return left, right


def zigzag(x0: float, x1: float, y: float, coils: int = 5, width: float = 0.06):
    """A spring from ``x0`` to ``x1`` at height ``y``: straight leads of 15 % at each end,
    ``coils`` zig-zags between that stretch with the ends; ``(xs, ys)`` of shape
    (2 coils + 3,)."""
    lead = 0.15 * (x1 - x0)
    inner = np.linspace(x0 + lead, x1 - lead, 2 * coils + 1)
    xs = np.concatenate([[x0], inner, [x1]])
    ups = np.where(np.arange(inner.size) % 2 == 1, width, -width)
    ups[0] = ups[-1] = 0.0
    ys = np.concatenate([[y], y + ups, [y]])
    return xs, ys


def dashpot(x0: float, x1: float, y: float, rest_length: float, height: float = 0.05):
    """A dashpot from ``x0`` to ``x1`` at height ``y``: a cylinder fixed to the right end,
    a piston on a rod of fixed length from the left end, that slides into it; ``(xs, ys)``
    with ``nan`` between the separate strokes."""
    rod = 0.5 * rest_length
    cylinder = 0.45 * rest_length
    mouth = x1 - 0.2 * rest_length
    piston = x0 + rod
    h = height
    nan = np.nan
    xs = [x1, mouth, nan, mouth - cylinder, mouth, mouth, mouth - cylinder]
    ys = [y, y, nan, y + h, y + h, y - h, y - h]
    xs += [nan, x0, piston, nan, piston, piston]
    ys += [nan, y, y, nan, y - 0.75 * h, y + 0.75 * h]
    return np.array(xs), np.array(ys)
