"""The exact engine: ranks and nullspaces of trigonometric matrices, proven, without ``simplify``.

SymPy's ``Matrix.rank``/``nullspace`` decide pivots with heuristic zero tests
and can take ``sin(q)**2 + cos(q)**2 - 1`` for a pivot.  Here every entry is
mapped into an explicit polynomial ring and:

* the rank is read at random points of the circles ``s, c = 2t/(1+t²),
  (1−t²)/(1+t²)`` over GF(P), P a 61-bit prime: a non-vanishing minor there
  is not in the ideal of the circle relations, which proves the generic rank
  from below (:mod:`.rank`; the points are drawn unpredictably unless a seed
  is given, and the upper bound holds with the probability CONVENTIONS.md states);
* the nullspace is solved fraction-free on the pivot block, reduced modulo
  ``s² + c² − 1`` and verified: the pivot rows vanish by the adjugate
  identity, every dependent row is reduced exactly to zero (this proves the
  rank from above), and all rows are spot-checked modulo P (:mod:`.kernel`);
* a block-angular matrix (a grasp, finger by finger) is solved block by
  block, the leftover rows forming a small coupling system whose minors stay
  unexpanded when they mix fingers (:mod:`.blocks`, :mod:`.minors`).

The modules, bottom up: :mod:`.primefield` (square roots, roots of unity and
polynomial roots modulo a prime), :mod:`.constants` (algebraic constants as
generators with their minimal polynomials; the primes of modular evaluation),
:mod:`.recognize` (nested radicals recognised as cos(rπ)), :mod:`.cosforms` (those
constants shown as cos(7π/30), sin(7π/30), not as powers of cos(π/30)), :mod:`.angles` (the
angle basis: directions independent over QQ), :mod:`.compound` (a chain's sums
of angles as basis angles), :mod:`.flintring` (the FLINT mirror of a ring), :mod:`.products`
(products of ring elements within their budget),
:mod:`.factor` (gcd and factoring in subrings), :mod:`.showing` (ring elements as SymPy
expressions in canonical order), :mod:`.trig` (the ring: sin/cos
and √p as variables, the normal form), :mod:`.entries` (the entries accepted:
checked, surveyed), :mod:`.scan` (what expressions hold, and the ring they call
for), :mod:`.convert` (expressions into the ring), :mod:`.identities`
(``is_zero``, ``reduce_trig``), :mod:`.polymatrix` (ring matrices, exact and
modular evaluation), :mod:`.rank`, :mod:`.minors` (unexpanded determinants),
:mod:`.solve` (Cramer, elimination), :mod:`.kernel` (kernels and their
verification), :mod:`.frames` (a block's rows turned back into its pivot joints'
frame), :mod:`.blocks`, :mod:`.fourier` (readable forms in sums of
angles), :mod:`.nullspace`, :mod:`.lp` (exact feasibility with Farkas
certificates).

The symbols of a matrix are treated as independent (joint angles, lengths);
the generic rank holds away from the singular set that ``nullspace`` reports.
This package depends on SymPy, and on python-flint where it is installed:
:mod:`.flintring` runs the heavy ring arithmetic (products, normal forms,
gcds, factors) in FLINT, a finger's block in the ring of its own generators,
with the same elements as the pure-SymPy path.

>>> import sympy as sp
>>> q = sp.Symbol('q')
>>> M = sp.Matrix([[sp.sin(q)**2 + sp.cos(q)**2 - 1, 0], [0, 1]])
>>> rank(M)
1
>>> nullspace(M).basis
[Matrix([
[1],
[0]])]
"""
from .identities import is_zero, reduce_trig
from .fourier import readable, readable_matrix, sum_of_angles
from .nullspace import Nullspace, nullspace
from .rank import rank

__all__ = ["is_zero", "reduce_trig", "rank", "nullspace", "Nullspace", "readable", "readable_matrix",
           "sum_of_angles"]
