"""Compound angles: the sums of angles a kinematic chain calls for, to take as basis angles.

A chain of parallel joints turns its links by θ2, θ2 + θ3, θ2 + θ3 + θ4, …; over the joint angles
themselves, cos(θ2 + … + θk) is a polynomial of 2^(k−2) terms, and every product the kernel forms
multiplies them.  Taking those sums as basis angles instead makes each one a single generator
(:meth:`.angles.AngleBasis.rebase` keeps the change of basis unimodular: the same ring of functions).
The choice of which sums to take is a heuristic (it decides speed, never a result): they are the
angles n·θ of the subexpressions that are a single harmonic, A cos(n·θ) + B sin(n·θ), found by
Fourier coefficients computed modulo a prime with random values for everything else
(:func:`compound_angles`).

>>> import sympy as sp
>>> t1, t2, t3 = sp.symbols("theta1:4", real=True)
>>> exprs = [sp.cos(t1 + t2) * t3, sp.sin(t1 + t2 + t3) + sp.cos(t1)]
>>> basis = AngleBasis([t1, t1 + t2, t1 + t2 + t3])
>>> compound_angles(exprs, basis)
[(1, 1, 1), (1, 1, 0)]
>>> basis.rebase(compound_angles(exprs, basis)) and basis.angles
[theta1, theta1 + theta2, theta1 + theta2 + theta3]
"""
from __future__ import annotations

from functools import lru_cache

import sympy as sp

from .angles import AngleBasis

__all__ = ["compound_angles", "compound_rebase"]

_P = (1 << 61) - 31         # a prime ≡ 1 (mod 4), so −1 has a square root _I modulo it
_I = next(t for t in (pow(a, (_P - 1) // 4, _P) for a in range(2, 64)) if t * t % _P == _P - 1)
_HARMONICS_MAX = 8          # a subexpression with more than this many pairs ±n of harmonics is not followed up
_BITS = 40                  # bits per direction of a packed harmonic vector
_SAMPLE = 8                 # entries compound_rebase estimates the terms of


def _packed(mult: dict) -> int:
    """A harmonic vector {direction: multiple} as one integer Σ n_k 2^(40k) (signed digits): sums are sums."""
    return sum(m << (_BITS * k) for k, m in mult.items())


@lru_cache(maxsize=65536)
def _unpacked(key: int) -> tuple:
    """The sorted ((direction, multiple), …) of a packed harmonic vector."""
    out, k, half, mask = [], 0, 1 << (_BITS - 1), (1 << _BITS) - 1
    while key:
        d = key & mask
        if d >= half:
            d -= 1 << _BITS
        if d:
            out.append((k, d))
        key = (key - d) >> _BITS
        k += 1
    return tuple(out)


class _Spectrum:
    """Fourier coefficients ``{harmonic: c}`` of subexpressions, memoised; ``None`` past the cap.

    A harmonic is a packed integer vector (:func:`_packed`); a coefficient is the image in GF(P)
    of a complex number of GF(P)[i] under i ↦ _I (a ring map: sums and products of coefficients
    are the images of theirs; a non-zero coefficient maps to zero with probability about 1/P).
    """

    def __init__(self, basis: AngleBasis, rng):
        self.basis, self.rng = basis, rng
        self.memo, self.values = {}, {}
        self.half = pow(2, -1, _P)

    def _random(self, e):
        if e not in self.values:
            self.values[e] = {0: self.rng.randrange(1, _P)}
        return self.values[e]

    def __call__(self, e):
        out = self.memo.get(e, False)
        if out is not False:
            return out
        if e.is_Rational:
            out = {0: int(e.p) * pow(int(e.q), -1, _P) % _P} if e else {}
        elif e.is_Add:
            out = {}
            for a in e.args:
                f = self(a)
                if f is None:
                    out = None
                    break
                for k, c in f.items():
                    out[k] = (out.get(k, 0) + c) % _P
            if out is not None:
                out = {k: c for k, c in out.items() if c}
        elif e.is_Mul or (e.is_Pow and e.exp.is_Integer and 0 <= e.exp <= _HARMONICS_MAX):
            factors = e.args if e.is_Mul else [e.base] * int(e.exp)
            out, scalar = None, 1            # out None: no harmonic factor yet (a constant product)
            for a in factors:
                f = self(a)
                if f is None:
                    out = scalar = None
                    break
                if not scalar:               # a zero factor met: the product is zero (its factors still read)
                    continue
                if len(f) == 1 and 0 in f:  # a constant factor (symbols, numbers: most of a product's)
                    scalar = scalar * f[0] % _P
                elif not f:
                    scalar = 0
                else:
                    out = f if out is None else _convolve(out, f)
                    if len(out) > 2 * _HARMONICS_MAX:
                        out = scalar = None
                        break
            if scalar is not None:
                out = {} if not scalar else ({0: scalar} if out is None else
                                             {k: c * scalar % _P for k, c in out.items()})
        elif isinstance(e, (sp.sin, sp.cos)):
            out = self._trig(e)
        else:                        # symbols, π, constants: a random value (only the angles' harmonics matter)
            out = self._random(e)
        if out is not None and len(out) > 2 * _HARMONICS_MAX:
            out = None
        self.memo[e] = out
        return out

    def _trig(self, e):
        mult, r_pi = self.basis.direction_parts(e.args[0])
        v = _packed(mult)
        h = self.half
        # e^{iα} for the π part: a random a + ib (only which harmonics occur matters), e^{−iα} its conjugate
        a, b = (1, 0) if not r_pi else (self.rng.randrange(1, _P), self.rng.randrange(1, _P))
        w, w_ = (a + b * _I) * h % _P, (a - b * _I) * h % _P
        if isinstance(e, sp.cos):                 # (e^{i(x+α)} + e^{−i(x+α)}) / 2
            pos, neg = w, w_
        else:                                      # (e^{i(x+α)} − e^{−i(x+α)}) / 2i, and 1/i = −i
            pos, neg = -w * _I % _P, w_ * _I % _P
        if v == 0:
            return {0: (pos + neg) % _P}
        return {v: pos, -v: neg}


def _convolve(f, g):
    out = {}
    for n, a in f.items():
        for m, c in g.items():
            k = n + m
            out[k] = (out.get(k, 0) + a * c) % _P
    return {k: c for k, c in out.items() if c}


def compound_angles(exprs, basis: AngleBasis, seed: int = 0) -> list:
    """Integer vectors over ``basis.directions``: the angles ``n·θ`` of subexpressions that are one harmonic.

    Ordered for :meth:`AngleBasis.rebase`: more angles summed first (those save the most terms),
    then the more often met.  Vectors with one entry (the directions themselves) are left out.
    """
    return _candidates(exprs, basis, seed)[0]


def compound_rebase(exprs, basis: AngleBasis, seed: int = 0) -> bool:
    """Rebase ``basis`` on :func:`compound_angles` of ``exprs``; False when that makes them longer (then the
    caller discards the rebased basis and keeps the directions).

    Sums of angles shorten a chain's entries (θ2 + θ3 + θ4 one generator), but in a dense matrix whose entries
    mix many angles, alone and in pairs (a·cos q3 cos q6 + b·sin(q3 + q7)), a basis of pair sums writes each
    single angle as a long combination of them: entries of 4 terms became 300.  So the entries' terms are
    estimated over both bases (:func:`_estimate`, with the harmonics the search computed) and the sums kept
    unless they cost more than four times as many (the estimate is rough: a grasp's sums, up to 2.7x over by
    it for the DLR/HIT II hand, are kept as they were; the dense matrices of benchmarks/chains.py are 8-190x over).

    >>> import random, sympy as sp
    >>> rng, q = random.Random(3), sp.symbols("q1:8", real=True)
    >>> pick = lambda: q[rng.randrange(7)]
    >>> dense = [rng.choice([-2, 1, 3]) * sp.cos(pick()) * sp.cos(pick()) + rng.choice([-1, 2]) * sp.sin(pick() + pick())
    ...          + rng.randint(-2, 2) for _ in range(24)]
    >>> compound_rebase(dense, AngleBasis(sorted({f.args[0] for e in dense for f in e.atoms(sp.sin, sp.cos)}, key=str)))
    False
    >>> t1, t2 = sp.symbols("theta1:3", real=True)
    >>> compound_rebase([sp.cos(t1) * sp.cos(t2) - sp.sin(t1) * sp.sin(t2)], AngleBasis([t1, t2]))
    True
    """
    vectors, spec = _candidates(exprs, basis, seed)
    if not vectors:
        return True
    # estimated on at most _SAMPLE entries, evenly spread (a hand's matrices have thousands, alike finger by finger)
    entries = [e for e in exprs if not e.is_Atom]
    sample = entries[::max(1, len(entries) // _SAMPLE)]
    before = _estimate(sample, spec, lambda v: dict(_unpacked(v)))
    if not basis.rebase(vectors):        # no candidate makes a unimodular change: the basis is unchanged
        return True
    after = _estimate(sample, spec, lambda v: basis._new_coordinates(dict(_unpacked(v))))
    return after <= 4 * before


def _estimate(exprs, spec, coordinates) -> int:
    """The terms of ``exprs`` written out over a basis, estimated (a heuristic: it decides speed, never a result).

    ``coordinates(v)``: the multiples ``{basis angle: n}`` of a packed harmonic vector v.  A sine or cosine of
    ``Σ n_k θ_k`` is counted as ``2^(k−1) Π ⌈(|n_k| + 1)/2⌉`` terms.  A subexpression counts the lesser of its
    spectrum's harmonics so counted (what it reduces to: sin(φ − θ1 − θ2) + sin(φ − θ1), written as products
    of a chain's sines and cosines) and its structure's count (sums adding, products multiplying:
    cos q1 cos q2 is one term, though its spectrum has two harmonics).
    """
    memo, cap, widths = {}, 1 << 40, {}

    def harmonic(v) -> int:
        out = widths.get(v)
        if out is None:
            mult = coordinates(v)
            out = 1 << max(len(mult) - 1, 0)
            for n in mult.values():
                out *= (abs(n) + 2) // 2
            widths[v] = out
        return out

    def terms(e) -> int:
        out = memo.get(e)
        if out is not None:
            return out
        if e.is_Atom:
            out = 1
        elif isinstance(e, (sp.sin, sp.cos)):
            v = _packed(spec.basis.direction_parts(e.args[0])[0])
            out = harmonic(v) if v else 1
        else:
            if e.is_Add:
                out = sum(terms(a) for a in e.args)
            elif e.is_Mul:
                out = 1
                for a in e.args:
                    out = min(out * terms(a), cap)
            elif e.is_Pow and e.exp.is_Integer and e.exp > 0:
                out = min(terms(e.base) ** min(int(e.exp), 40), cap)
            else:
                out = sum(terms(a) for a in e.args) or 1
            f = spec.memo.get(e)
            if f is not None:
                out = min(out, sum(harmonic(v) for v in f if v > 0) + (1 if 0 in f else 0))
        memo[e] = out
        return out
    return sum(terms(e) for e in exprs)


def _candidates(exprs, basis: AngleBasis, seed: int = 0) -> tuple:
    """``(vectors, spectra)``: :func:`compound_angles` and the :class:`_Spectrum` that found them."""
    import random
    spec = _Spectrum(basis, random.Random(seed))
    vector, below, none = {}, {}, frozenset()

    def one_harmonic(x) -> frozenset:
        """The distinct subexpressions of x (x too, none under a sin or cos) that are one compound harmonic.

        Memoised, so an expression shared by many entries is walked once; spectra are asked for in the
        order of a depth-first walk of each entry (the last argument first), which fixes the draws.
        """
        out = below.get(x)
        if out is not None:
            return out
        f = spec(x)
        out = none
        if f is not None and len(f) == 2 and 0 not in f:
            v = _unpacked(next(iter(f)))
            if len(v) > 1:
                vector[x] = v if v[0][1] > 0 else tuple((k, -m) for k, m in v)
                out = frozenset((x,))
        if not isinstance(x, (sp.sin, sp.cos)):
            for a in reversed(x.args):
                if not a.is_Atom:
                    sub = one_harmonic(a)
                    if sub:
                        out = out | sub
        below[x] = out
        return out

    count = {}
    for e in exprs:
        if not e.is_Atom:
            for x in one_harmonic(e):          # once per entry that contains it, as often met
                count[vector[x]] = count.get(vector[x], 0) + 1
    n = len(basis.directions)
    dense = lambda v: tuple(dict(v).get(k, 0) for k in range(n))
    return [dense(v) for v in sorted(count, key=lambda v: (-len(v), -count[v], v))], spec
