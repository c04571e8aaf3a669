"""Algebraic constants as ring generators with their minimal polynomials, chosen so that normal forms are unique.

Three kinds of constants, adjoined in this order:

* **cyclotomic**: sines and cosines of rational multiples of π, written over
  one generator ``w = cos(2π/M)`` modulo its minimal polynomial (Ψ_M(2x)/2^D,
  Ψ_M that of 2cos(2π/M), degree D = φ(M)/2); ``cos(2πk/M)`` is a Chebyshev
  polynomial in w and
  ``sin(2πk/M) = cos(2π(M/4 − k)/M)`` (M is a multiple of 4).  Nested radicals
  such as ``sin(2π/5) = sqrt(5/8 + sqrt(5)/8)`` are recognised as ``cos(rπ)``
  (same minimal polynomial, same isolated real root: :mod:`.recognize`) and
  join this field.
* **square roots** ``sqrt(n)``: every radicand is written over one set of
  radicands (:class:`Radicands`): the primes below ``TRIAL_DIVISION_BOUND``
  found by trial division, and a coprime base of what is left, in which no
  element is a perfect power — no integer is ever factored.  The roots of the
  small primes inside Q(ζ_M) (p | M, or p = 2 with 8 | M) are written as Gauss
  sums in w; the others are generators ``r_b`` with ``r_b² = b``.  The b are
  pairwise coprime and none is a square, so no product of some of them is a
  square (their prime factors are disjoint); every prime of M is small, so no
  such product has its square root in Q(ζ_M) either (4 | M), and
  Q(w)(√b₁, …, √b_m) has degree φ(M)/2 · 2^m (Kummer theory): the relations
  generate every relation among the generators.
* **other algebraic numbers** (nested radicals that are not cyclotomic, cube
  roots, ``CRootOf``): a generator modulo the number's minimal polynomial f,
  accepted only when deg f is coprime to the degree of the field built so far
  — then f stays irreducible over it (a theorem), so normal forms stay unique.
  Otherwise the constant is refused with an error that names it.

Nothing here searches for primitive elements or field isomorphisms.  Modular
evaluation uses primes P ≡ 1 (mod Q), Q = lcm(M, 8, 4b, …) over the radicands
b that keep Q ≤ ``MAX_MODULUS_STEP``: then each such ``b`` is a square mod P
(quadratic reciprocity) and Ψ_M splits; the larger radicands are tested at each
candidate P (Euler's criterion).  So every generator has an image in GF(P)
(:mod:`.primefield` finds them), each checked against its relation.  The
primes are drawn at random from [2⁶¹, 2⁶²) (a salt chooses the draw: see
:func:`modular_primes`).

Budgets (checked before the work): ``MAX_CYCLOTOMIC_DEGREE``,
``MAX_ALGEBRAIC_DEGREE``, ``MAX_RADICAND_BITS``, ``MAX_TESTED_RADICANDS``.
"""
from __future__ import annotations

import random
from dataclasses import dataclass, field
from functools import lru_cache
from math import gcd, isqrt

import sympy as sp
from sympy.ntheory import isprime

from ..errors import BudgetExceeded, InputError, NotDecidable
from .primefield import polynomial_root_mod_prime, root_of_unity_mod_prime, sqrt_mod_prime

__all__ = ["ConstantError", "ConstantBudget", "real_cyclotomic", "cos_table", "cyclotomic_degree", "gauss_sum",
           "minimal_poly", "degree_bound", "algebraic_by_form", "modular_primes", "Radicands", "past",
           "MAX_CYCLOTOMIC_DEGREE", "MAX_ALGEBRAIC_DEGREE", "MAX_RADICAND_BITS", "MAX_TESTED_RADICANDS",
           "TRIAL_DIVISION_BOUND", "MAX_MODULUS_STEP"]

#: largest degree φ(M)/2 of the cyclotomic field (cos(π/7): 3; cos 2π/5 with sin 2π/5: 4), checked before
#: the cyclotomic polynomial is built
MAX_CYCLOTOMIC_DEGREE = 48
#: largest degree of another algebraic constant's minimal polynomial
MAX_ALGEBRAIC_DEGREE = 32
#: largest radicand of a square root, in bits (4096 bits: 1234 digits), checked before it is split
MAX_RADICAND_BITS = 4096
#: radicands are divided by every prime below this bound first (every prime dividing a cyclotomic M of
#: degree ≤ MAX_CYCLOTOMIC_DEGREE is below 100, so the roots inside Q(ζ_M) are found among these)
TRIAL_DIVISION_BOUND = 1 << 10
#: the radicands b whose 4b keeps the modulus Q of the primes P ≡ 1 (mod Q) at most this are squares mod P
#: by reciprocity; the others are tested at each candidate P, each one halving the primes that serve
MAX_MODULUS_STEP = 1 << 24
#: largest number of radicands tested at each candidate prime (each halves the primes found: 2⁸ candidates
#: per prime at most, on average)
MAX_TESTED_RADICANDS = 8

_x = sp.Dummy("x")


class ConstantError(NotDecidable):
    """An algebraic constant graspsym cannot adjoin with a proof that normal forms stay unique."""


class ConstantBudget(ConstantError, BudgetExceeded):
    """A constant that could be adjoined, but past a budget of :mod:`.constants` (named, with its value)."""

    def __init__(self, message: str, what: str, limit, needed):
        BudgetExceeded.__init__(self, message, what, limit, needed)


def past(knob: str, value) -> str:
    """How a budget's refusal names it: ``"more than NAME = value (set graspsym.algebra.NAME higher to allow
    more)"``, ``knob`` the module and constant (``"constants.MAX_CYCLOTOMIC_DEGREE"``)."""
    return f"more than {knob.rpartition('.')[2]} = {value}; set graspsym.algebra.{knob} higher to allow more"


def cyclotomic_degree(M: int) -> int:
    """φ(M)/2, the degree of cos(2π/M) over QQ (M ≥ 3); ConstantBudget past
    ``MAX_CYCLOTOMIC_DEGREE``, decided before M is factored (φ(M) ≥ √(M/2) bounds M first).

    >>> cyclotomic_degree(20), cyclotomic_degree(28)
    (4, 6)
    """
    limit = MAX_CYCLOTOMIC_DEGREE
    if M > 2 * (2 * limit) ** 2:                    # φ(M) ≥ √(M/2) > 2·limit: no factoring of a large M
        raise _cyclotomic_budget(M, (isqrt(M // 2) + 1) // 2, "at least ")
    D = int(sp.totient(M)) // 2 if M >= 3 else 1
    if D > limit:
        raise _cyclotomic_budget(M, D)
    return D


def _cyclotomic_budget(M: int, D: int, bound: str = "") -> ConstantBudget:
    return ConstantBudget(f"the angles are multiples of 2π/{M}, whose cosine has degree {bound}{D} over QQ "
                          f"({past('constants.MAX_CYCLOTOMIC_DEGREE', MAX_CYCLOTOMIC_DEGREE)}); use fewer distinct "
                          "fractions of π, or symbols", "cyclotomic degree", MAX_CYCLOTOMIC_DEGREE, D)


def real_cyclotomic(M: int) -> list:
    """Integer coefficients (low to high, monic) of Ψ_M, the minimal polynomial of 2cos(2π/M).

    From the cyclotomic polynomial: Φ_M(z) = z^D Ψ_M(z + 1/z) with D = φ(M)/2 (M ≥ 3).
    """
    phi = [int(c) for c in reversed(sp.Poly(sp.cyclotomic_poly(M, _x), _x).all_coeffs())]   # low to high
    D = (len(phi) - 1) // 2
    rest = {k - D: c for k, c in enumerate(phi)}             # Φ_M(z) / z^D as a Laurent polynomial
    psi = [0] * (D + 1)
    for k in range(D, -1, -1):
        b = rest.get(k, 0)
        psi[k] = b
        if b:
            for j in range(k + 1):                            # subtract b (z + 1/z)^k
                e = k - 2 * j
                rest[e] = rest.get(e, 0) - b * int(sp.binomial(k, j))
    return psi


@dataclass
class Cyclotomic:
    """The field Q(cos(2π/M)): the monic minimal polynomial ``psi`` of w = cos(2π/M) (rational
    coefficients, low to high) and ``cos[k]`` = cos(2πk/M) as coefficients in w.

    ``angles`` (the rationals r of the angles rπ in the input's arguments), ``cosines`` (those of its nested
    radicals recognised as cos(rπ): :mod:`.recognize`) and ``roots`` (the primes p of its √p inside the
    field) say how its elements are shown (:meth:`forms`); they are no part of the field.
    """

    M: int
    psi: list
    cos: list = field(default_factory=list)
    angles: tuple = field(default=(), compare=False)
    cosines: tuple = field(default=(), compare=False)
    roots: tuple = field(default=(), compare=False)
    _forms: object = field(default=None, compare=False, repr=False)

    @property
    def D(self) -> int:
        return len(self.psi) - 1

    def forms(self):
        """The :class:`~.cosforms.CosineForms` that show this field's elements (built once)."""
        if self._forms is None:
            from .cosforms import CosineForms          # (cosforms reads this module's tables)
            self._forms = CosineForms(self)
        return self._forms


def cos_table(M: int, angles=(), cosines=(), roots=()) -> Cyclotomic:
    """``Cyclotomic(M, ψ, cos)`` with ``cos[k]`` = cos(2πk/M) as coefficients (length D) in w = cos(2π/M);
    ``angles``, ``cosines`` and ``roots`` are kept for showing its elements (:class:`Cyclotomic`).

    The degree is checked against ``MAX_CYCLOTOMIC_DEGREE`` first (:func:`cyclotomic_degree`).
    """
    cyclotomic_degree(M)
    Psi = real_cyclotomic(M) if M >= 3 else [-2, 1]
    D = len(Psi) - 1
    psi = [sp.Rational(c, 2 ** (D - j)) for j, c in enumerate(Psi)]       # Ψ(2x)/2^D, monic

    def reduce(p):                                            # p: coefficients in u, reduced mod Ψ_M
        p = list(p) + [0] * max(0, D - len(p))
        for e in range(len(p) - 1, D - 1, -1):
            c = p[e]
            if c:
                for j in range(D):
                    p[e - D + j] -= c * psi[j]
                p[e] = 0
        return p[:D]

    one = [sp.Integer(1)] + [sp.Integer(0)] * (D - 1)
    w = reduce([sp.Integer(0), sp.Integer(1)])
    cos = [one, w]
    for k in range(2, M):                                     # c_{k+1} = 2w c_k − c_{k−1}
        shifted = [sp.Integer(0)] + [2 * c for c in cos[-1]]
        cos.append([a - b for a, b in zip(reduce(shifted), cos[-2])])
    return Cyclotomic(M, psi, cos[:M], tuple(angles), tuple(cosines), tuple(roots))


def gauss_sum(p: int, cyc: Cyclotomic) -> list:
    """sqrt(p) as coefficients in w, for an odd prime p | M or p = 2 with 8 | M (M a multiple of 4)."""
    M = cyc.M
    if p == 2:
        return [2 * c for c in cyc.cos[M // 8]]
    out = [sp.Integer(0)] * cyc.D
    for a in range(1, p):
        chi = sp.legendre_symbol(a, p)
        k = a * M // p
        k = k if p % 4 == 1 else (M // 4 - k) % M          # cos(2πa/p), or sin(2πa/p) for p ≡ 3 mod 4
        out = [o + chi * c for o, c in zip(out, cyc.cos[k])]
    return out


# -- square roots: radicands over one coprime base, nothing factored ---------------------------------
@lru_cache(maxsize=1)
def _small_primes() -> tuple:
    return tuple(sp.primerange(2, TRIAL_DIVISION_BOUND))


class Radicands:
    """The square roots of a set of positive integers, written over one set of radicands.

    Each number n is divided by the primes below ``TRIAL_DIVISION_BOUND``; what is left of all of
    them is refined into a *coprime base* (pairwise coprime integers > 1 whose products give every
    leftover part: gcds only, nothing factored), and a base element that is a perfect power a^k is
    replaced by a.  Then ``sqrt(n) = m · Π sqrt(b)`` over distinct radicands b (:meth:`split`):
    the small primes, and base elements that are pairwise coprime with all their prime factors
    above the bound and none a square.  No product of distinct radicands is a square (their prime
    factors are disjoint), which is what keeps their square roots independent (module docstring).
    A radicand of more than ``MAX_RADICAND_BITS`` bits is refused before any of this.

    >>> R = Radicands([12, 1000003**2 * 1000033, 1000033])
    >>> R.split(12), R.split(1000003**2 * 1000033)
    ((2, [3]), (1000003, [1000033]))
    """

    def __init__(self, numbers=()):
        numbers = sorted({int(n) for n in numbers})
        for n in numbers:
            if n < 1:
                raise InputError(f"numbers: expected positive integers, got {n}")
            if n.bit_length() > MAX_RADICAND_BITS:
                raise ConstantBudget(f"the square root of an integer of {n.bit_length()} bits "
                                     f"({past('constants.MAX_RADICAND_BITS', MAX_RADICAND_BITS)}) is not decided",
                                     "radicand bits", MAX_RADICAND_BITS, n.bit_length())
        self._divided = {n: _trial_divided(n) for n in numbers}
        self.base = _without_powers(_coprime_base([rest for _, rest in self._divided.values()]))
        self._split = {}

    def split(self, n: int) -> tuple:
        """``(m, [b, …])`` with ``sqrt(n) = m·sqrt(b·…)``, the b distinct radicands, increasing.

        ``n`` must be one of the numbers the radicands were made from, or a product of their powers.
        """
        n = int(n)
        hit = self._split.get(n)
        if hit is not None:
            return hit
        small, rest = self._divided.get(n) or _trial_divided(n)
        m, roots = 1, []
        for p, e in small:
            m *= p ** (e // 2)
            if e % 2:
                roots.append(p)
        for b in self.base:                     # n's leftover part is a product of their powers
            e = 0
            while rest % b == 0:
                rest //= b
                e += 1
            if e:
                m *= b ** (e // 2)
                if e % 2:
                    roots.append(b)
        if rest != 1:
            raise InputError(f"n: {n} is not a product of the radicands {self.base}")
        hit = self._split[n] = (m, sorted(roots))
        return hit


def _trial_divided(n: int) -> tuple:
    """``([(p, e), …], rest)``: n's prime factors below TRIAL_DIVISION_BOUND, and the part without them."""
    found = []
    for p in _small_primes():
        if n % p == 0:
            e = 0
            while n % p == 0:
                n //= p
                e += 1
            found.append((p, e))
        if p * p > n:
            break
    if 1 < n < TRIAL_DIVISION_BOUND:           # a prime below the bound, left after the loop stopped early
        found.append((n, 1))
        n = 1
    return found, n


def _coprime_base(numbers) -> list:
    """Pairwise coprime integers > 1 such that every number is a product of their powers (gcds only).

    Each split of a base element b by a number x replaces b and x by g = gcd(x, b), b/g and x/g,
    whose product is x·b/g: the product of everything held falls by g ≥ 2 at each split, so the
    refinement ends after at most log₂ of it.

    >>> _coprime_base([12, 18])
    [2, 3]
    """
    base, queue = [], [n for n in numbers if n > 1]
    while queue:
        x = queue.pop()
        if x == 1:
            continue
        for i, b in enumerate(base):
            g = gcd(x, b)
            if g > 1:
                base.pop(i)
                queue.extend(y for y in (g, b // g, x // g) if y > 1)
                break
        else:
            base.append(x)
    return sorted(base)


def _without_powers(base) -> list:
    """Each base element b = a^k (k as large as it goes) as a, which is then no perfect power, increasing."""
    out = []
    for b in base:
        found = sp.perfect_power(b)
        while found:
            b = int(found[0])
            found = sp.perfect_power(b)
        out.append(b)
    return sorted(out)


def degree_bound(expr) -> int:
    """An upper bound on the degree of an algebraic number: the product of its roots' indices, its ``CRootOf``'s
    degrees and the degrees φ(M)/2 of its sines and cosines of rational multiples of π (a lower bound past
    MAX_CYCLOTOMIC_DEGREE, without factoring M: enough to refuse it).  (Only for numbers :func:`algebraic_by_form`.)

    >>> degree_bound(sp.sqrt(2 + sp.cos(sp.pi / 7))), degree_bound(sp.cbrt(2) + sp.sin(sp.pi / 5))
    (6, 12)
    """
    bound = 1
    for p in sp.preorder_traversal(expr):
        if isinstance(p, sp.Pow) and p.exp.is_Rational and not p.exp.is_Integer:
            bound *= int(p.exp.q)
        elif isinstance(p, sp.CRootOf):
            bound *= sp.degree(p.expr, p.poly.gen)
        elif isinstance(p, (sp.sin, sp.cos)) and (p.args[0] / sp.pi).is_Rational:
            r = p.args[0] / sp.pi
            r = r if isinstance(p, sp.cos) else sp.Rational(1, 2) - r            # sin(rπ) = cos((1/2 − r)π)
            try:                                                                  # cos(rπ): φ(2q)/2, q = den r
                bound *= cyclotomic_degree(2 * int(r.q)) if r.q > 1 else 1
            except ConstantBudget as exc:
                bound *= exc.needed
    return bound


def algebraic_by_form(expr) -> bool:
    """Is the number ``expr`` algebraic by its form: rationals, sums, products, rational powers, ``CRootOf``,
    and sines and cosines of rational multiples of π?  (False for π, e, sin(1), whatever SymPy could take
    minutes over or refuse from deep inside.)

    >>> algebraic_by_form(sp.sqrt(2 + sp.cos(sp.pi / 7))), algebraic_by_form(sp.sqrt(2 + sp.sin(1)))
    (True, False)
    """
    stack = [expr]
    while stack:
        x = stack.pop()
        if x.is_Rational or isinstance(x, sp.CRootOf):
            continue
        if isinstance(x, (sp.sin, sp.cos)):
            if not (x.args[0] / sp.pi).is_Rational:
                return False
            continue
        if not (x.is_Add or x.is_Mul or (x.is_Pow and x.exp.is_Rational)):
            return False
        stack.extend(x.args)
    return True


def minimal_poly(expr) -> list:
    """Rational coefficients (low to high, monic) of the minimal polynomial of an algebraic number.

    Remembered per expression (a pure function of an immutable expression; a grasp's constants
    are asked for again by every matrix of one analysis).
    """
    return list(_minimal_poly(expr))


@lru_cache(maxsize=1024)
def _minimal_poly(expr) -> tuple:
    bound = degree_bound(expr)
    if bound > MAX_ALGEBRAIC_DEGREE:
        raise ConstantBudget(f"the constant {expr} may have degree up to {bound} over QQ "
                             f"({past('constants.MAX_ALGEBRAIC_DEGREE', MAX_ALGEBRAIC_DEGREE)}); graspsym does not "
                             "compute its minimal polynomial", "algebraic degree", MAX_ALGEBRAIC_DEGREE, bound)
    f = sp.Poly(sp.minimal_polynomial(expr, _x), _x)
    lc = f.LC()
    return tuple(sp.Rational(c) / lc for c in reversed(f.all_coeffs()))


# -- primes for modular evaluation ------------------------------------------------------------
_PRIME_CACHE: dict = {}


#: most prime lists kept (one per context and salt: a seeded call draws its own)
_PRIME_CACHE_MAX = 256


def modular_primes(M: int, radicals: tuple, others: tuple, count: int = 6, salt: int = 0) -> list:
    """``count`` primes P with the images in GF(P) of w, the square roots and the other constants.

    Returns a list of ``(P, w_value, {b: sqrt(b) mod P}, [root of f_j mod P])``.  P ≡ 1 mod
    Q = lcm(M, 8, 4b…) over the radicands b that keep Q ≤ ``MAX_MODULUS_STEP``, so each such b
    is a square mod P and cos(2π/M) exists there; the other radicands (at most
    ``MAX_TESTED_RADICANDS``) are tested at each candidate, and the other constants'
    polynomials tried (each has a root for a positive density of primes).  Every image is checked
    against its relation.  The primes are drawn from [2⁶¹, 2⁶²), where P < 2⁶⁴ makes
    ``isprime`` deterministic, by a generator seeded with ``salt`` (the same salt, the same
    primes; remembered per salt).  Raises ConstantError when no prime is found within budget.
    """
    key = (M, radicals, tuple(tuple(f) for f in others), count, salt)
    if key in _PRIME_CACHE:
        return _PRIME_CACHE[key]
    Q = 8
    if M:
        Q = Q * M // gcd(Q, M)
    tested = []
    for b in sorted(radicals):
        step = Q * (4 * b) // gcd(Q, 4 * b)
        if step <= MAX_MODULUS_STEP:
            Q = step
        else:
            tested.append(b)
    if len(tested) > MAX_TESTED_RADICANDS:
        raise ConstantBudget(f"{len(tested)} square roots of large radicands ({tested[0]}, …) need as many "
                             "quadratic residues at each prime of the modular evaluation "
                             f"({past('constants.MAX_TESTED_RADICANDS', MAX_TESTED_RADICANDS)})",
                             "large radicands", MAX_TESTED_RADICANDS, len(tested))
    rng = random.Random(f"modular primes {salt} {key[:4]}")
    low, high = (1 << 61) // Q + 1, (1 << 62) // Q
    found, tried, budget = [], 0, 400 << len(tested)
    while len(found) < count:
        P = Q * rng.randrange(low, high) + 1
        if not isprime(P):
            continue
        tried += 1
        if tried > budget:
            raise ConstantError(f"no prime found among {budget} at which every algebraic constant has an image; "
                                f"the large radicands are {tested}, the minimal polynomials {others}")
        if any(pow(b, (P - 1) // 2, P) != 1 for b in tested):          # Euler's criterion: b a square mod P
            continue
        roots = [polynomial_root_mod_prime(f, P) for f in others]
        if any(r is None for r in roots):
            continue
        value = None
        if M:
            z = root_of_unity_mod_prime(M, P)
            value = (z + pow(z, -1, P)) * pow(2, -1, P) % P          # cos = (z + 1/z)/2
        squares = {b: sqrt_mod_prime(b, P) for b in radicals}
        if any((r * r - b) % P for b, r in squares.items()):           # pragma: no cover - a safety net
            raise ArithmeticError(f"modular_primes: a square root modulo {P} failed its check")
        found.append((P, value, squares, roots))
    if len(_PRIME_CACHE) >= _PRIME_CACHE_MAX:
        _PRIME_CACHE.clear()
    _PRIME_CACHE[key] = found
    return found
