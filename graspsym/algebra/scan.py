"""The first pass of a conversion: what the expressions hold, and the ring that holds them.

:class:`Scan` walks the expressions (each a fraction, :func:`as_fraction`) once and collects their
symbols, the arguments of their sines and cosines, the radicands of their square roots and their
other algebraic atoms; whatever the ring cannot decide exactly (floats, ``I``, ``e``, roots of
symbols, symbols whose assumptions it cannot honour) raises :class:`Refused` with the reason.
:func:`ring_context` then chooses the ring: the angle basis (:mod:`.angles`, with a chain's sums of
angles from :mod:`.compound` when asked), the cyclotomic field of the rational multiples of π and of
the nested radicals recognised as cosines, the radicals over one set of radicands and the other
algebraic constants with their minimal polynomials (:mod:`.constants`), each adjoined only when the
relations stay complete (normal forms unique).

>>> import sympy as sp
>>> q = sp.Symbol('q', real=True)
>>> scan = Scan()
>>> scan.walk(sp.sqrt(3) * sp.sin(q / 2) + sp.cos(q))
>>> sorted(scan.args, key=sp.default_sort_key), scan.radicands
([q/2, q], {3})
>>> ctx, basis, tables = ring_context(scan)
>>> ctx.angles, [str(r) for r, _, _ in ctx.radicals]
([q/2], ['sqrt(3)'])
"""
from __future__ import annotations

from functools import lru_cache
from math import gcd

import sympy as sp

from .angles import AngleBasis
from .compound import compound_rebase
from .constants import Radicands, algebraic_by_form, cos_table, degree_bound, minimal_poly
from .entries import INVERSE_TRIG, float_in, shown_float, survey
from .recognize import recognize_cos
from .trig import TrigContext

__all__ = ["Scan", "Refused", "as_fraction", "ring_context"]


def _inverse_trig_expanded(e):
    """sin/cos of angles built from inverse trigonometric functions, expanded into algebraic numbers.

    ``sin(2 atan 3)`` is ``2·(3/√10)(1/√10) = 3/5``: the angle addition formulas meet
    ``sin(atan c) = c/√(1 + c²)`` and ``cos(atan c) = 1/√(1 + c²)``, which SymPy evaluates.
    """
    if not e.has(*INVERSE_TRIG):
        return e
    return e.replace(lambda x: isinstance(x, (sp.sin, sp.cos)) and x.args[0].has(*INVERSE_TRIG),
                     lambda x: sp.expand_trig(x))


def as_fraction(e):
    """``(num, den)``: one fraction when ``e`` has negative powers, else ``(e, 1)``."""
    if "inverse trig" in survey(e):
        e = _inverse_trig_expanded(e)
    if "negative power" in survey(e):
        return sp.fraction(sp.together(e))
    return e, sp.Integer(1)


class Scan:
    """What the expressions contain: symbols, trig arguments, radicands, other algebraic atoms, polynomial π."""

    def __init__(self):
        self.symbols, self.args, self.radicands, self.atoms = set(), set(), set(), set()
        self.pi = False
        self._seen = set()

    def walk(self, e):
        stack = [e]
        while stack:
            e = stack.pop()
            if e in self._seen:
                continue
            self._seen.add(e)
            if e.is_Symbol:
                _honoured(e)
                self.symbols.add(e)
            elif e.is_Rational:
                pass
            elif e is sp.pi:
                self.pi = True
            elif e.is_Add or e.is_Mul:
                stack.extend(e.args)
            elif e.is_Pow:
                self._power(e, stack)
            elif isinstance(e, (sp.sin, sp.cos)):
                _honoured_in_angle(e)
                self.args.add(e.args[0])
            elif isinstance(e, sp.CRootOf):
                self.atoms.add(e)
            else:
                raise Refused(_why(e))

    def _power(self, e, stack):
        b, x = e.args
        if x.is_Integer and x >= 0:
            stack.append(b)
        elif b.is_Integer and b > 0 and x.is_Rational and x.q == 2:
            self.radicands.add(int(b))
        elif b.is_number and x.is_Rational and not x.is_Integer and algebraic_by_form(b) and not b.is_negative:
            self.atoms.add(sp.Pow(b, sp.Rational(1, x.q)))
        else:
            raise Refused(_why(e))


def _honoured(x) -> None:
    """Refuse a symbol whose assumptions the ring cannot honour (it treats symbols as commuting variables
    that range over a set with an accumulation point: see :func:`_honoured_in_angle` for angles)."""
    if x.is_commutative is False:
        raise Refused(f"the symbol {x} is non-commutative; the ring's variables commute (A·B = B·A), "
                       "so products of non-commutative symbols cannot be decided here")
    if x.is_zero:
        raise Refused(f"the symbol {x} is declared zero; the ring would treat it as a variable: write 0")
    if x.is_finite is False:
        raise Refused(f"the symbol {x} is declared infinite; the ring's variables are finite numbers")


def _honoured_in_angle(e) -> None:
    """Refuse a sin/cos whose argument holds an integer-valued symbol (declared ``integer``, ``even``,
    ``odd``, ``prime``…): sin(πn/2)·cos(πn/2) is 0 at every integer n, which a ring that treats n as a real
    variable would never find.  (Outside an angle an integer symbol is harmless: a polynomial that is not
    zero does not vanish at every integer point.)"""
    for x in e.args[0].free_symbols:
        if x.is_integer:
            raise Refused(f"the symbol {x} is declared integer-valued and enters the angle of {e}: identities "
                           "that hold only at integers (sin(πn) = 0) are outside the ring, which treats symbols "
                           "as real variables; use a symbol without the integer assumption, or a number")
        _honoured(x)


class Refused(Exception):
    def __init__(self, reason):
        self.reason = reason


def _why(e) -> str:
    f = float_in(e)
    if f is not None:
        return (f"{shown_float(f)} is a floating-point number, and the exact engine decides only exact ones: write "
                f"it exactly (sympy.Rational('{shown_float(f)}'), sympy.nsimplify), or use graspsym.numeric for "
                "measured data")
    if e.has(sp.I):
        return f"{e} is complex; graspsym works with real quantities"
    if e.is_Pow and e.base.is_number and not algebraic_by_form(e.base):
        return (f"{e} is the root of a number that is not algebraic by its form (it holds π, e, or a sine of an "
                "angle that is no rational multiple of π): graspsym decides roots of algebraic numbers only")
    if e.is_Pow:
        return (f"{e} is not a polynomial: only integer powers of expressions, and roots of positive numbers, "
                "are decided exactly")
    return (f"{e} is outside what graspsym decides exactly (polynomials in symbols, sin/cos, π and algebraic "
            "numbers)")


@lru_cache(maxsize=1024)
def _denested(a) -> sp.Expr:
    """``sqrtdenest(a)``, remembered per atom (a pure function of an immutable expression): building a
    20-finger grasp converts its two radicals 32 times, 106 ms of denesting, and its analysis twice more."""
    return sp.sqrtdenest(a)


def _classify_atoms(atoms, radicands) -> tuple:
    """Denest, recognise cyclotomic numbers: ``(denested {atom: expr}, cos {atom: r}, general atoms)``;
    the radicands of the denested forms join ``radicands``."""
    denested, cosines, general = {}, {}, []
    for a in sorted(atoms, key=sp.default_sort_key):
        if isinstance(a, sp.Pow) and a.base.is_Integer:
            general.append(a)
            continue
        d = _denested(a)
        if d != a and all(p.base.is_Integer for p in d.atoms(sp.Pow) if not p.exp.is_Integer):
            denested[a] = d
            for p in d.atoms(sp.Pow):
                if p.base.is_Integer and p.exp.is_Rational and p.exp.q == 2:
                    radicands.add(int(p.base))
            continue
        r = recognize_cos(a) if degree_bound(a) <= 32 else None
        if r is not None:
            cosines[a] = r
        else:
            general.append(a)
    return denested, cosines, general


def ring_context(scan: Scan, exprs=()) -> tuple:
    """The ring's TrigContext from a scan, and the conversion tables: ``(ctx, basis, tables)``.

    The angle basis takes the compound angles of ``exprs`` (:func:`.compound.compound_angles`) when they
    shorten them (:func:`.compound.compound_rebase`).
    """
    basis = AngleBasis(sorted(scan.args, key=sp.default_sort_key))
    if len(basis.directions) > 1 and exprs and not compound_rebase(exprs, basis):
        basis = AngleBasis(sorted(scan.args, key=sp.default_sort_key))     # the sums would lengthen the entries
    if scan.pi and basis.has_numeric:
        raise Refused("π enters polynomially beside numeric angles such as sin(1/3): their algebraic independence "
                       "is not a theorem; use symbols for the lengths or the angles")
    denested, cosines, general = _classify_atoms(scan.atoms, scan.radicands)
    fractions_of_pi = list(basis.pi_parts) + list(cosines.values())
    M = 0
    if fractions_of_pi:
        M = 4
        for r in fractions_of_pi:
            M = M * (2 * r.q) // gcd(M, 2 * r.q)
    cyc = cos_table(M) if M else None            # its degree checked first (MAX_CYCLOTOMIC_DEGREE)
    u = sp.Dummy("u") if cyc is not None and cyc.D > 1 else None
    roots = Radicands(scan.radicands)
    radicands = {b for n in scan.radicands for b in roots.split(n)[1]}
    # the radicands inside Q(ζ_M) are small primes (trial division found them: every prime of M is small)
    inside = {p for p in radicands if u is not None and ((p % 2 and M % p == 0) or (p == 2 and M % 8 == 0))}
    kept = sorted(radicands - inside)
    if u is not None:                            # what the input names, for showing the field's elements
        cyc.angles, cyc.cosines, cyc.roots = tuple(basis.pi_parts), tuple(cosines.values()), tuple(sorted(inside))
    radicals = [(sp.sqrt(p), sp.Dummy(f"r_{p}"), sp.Integer(p)) for p in kept]
    degree = (cyc.D if u is not None else 1) * 2 ** len(kept)
    algebraics, rational_atoms = [], {}
    for a in general:
        f = minimal_poly(a)                       # (a ConstantError, a budget's too, is named by from_exprs)
        if len(f) == 2:
            rational_atoms[a] = -f[0]
        elif gcd(len(f) - 1, degree) == 1 or (not algebraics and _prime_not_normal(f)):
            algebraics.append((a, sp.Dummy("b"), f))
            degree *= len(f) - 1
        else:
            raise Refused(f"the algebraic number {a} has degree {len(f) - 1}, not coprime to the degree {degree} "
                           "of the other constants' field: graspsym cannot prove the relations between them "
                           "complete; use a symbol or rational geometry for it")
    others = sorted(scan.symbols, key=sp.default_sort_key) + ([sp.pi] if scan.pi else [])
    # generators named by the angle's index (printing 60 compound angles into names cost 10 ms)
    angles = basis.angles                        # (built on each read: 60 sums at 20 fingers)
    ctx = TrigContext(angles, [(sp.Dummy(f"s{k}"), sp.Dummy(f"c{k}")) for k in range(len(angles))],
                      others, radicals, cyc if u is not None else None, u, algebraics)
    tables = {"M": M, "cyc": cyc, "inside": inside, "denested": denested, "cosines": cosines,
              "rational": rational_atoms, "roots": roots}
    return ctx, basis, tables


def _prime_not_normal(f) -> bool:
    """Is f of prime degree with a non-real root?  Then it stays irreducible over any abelian field.

    The cyclotomic numbers and square roots generate an abelian extension K of QQ, whose every
    subfield is normal over QQ.  Q(β) for a root β of f has prime degree, so Q(β) ∩ K is QQ or
    Q(β); and Q(β) ⊂ R is not normal (f has a non-real root), so it is QQ and [K(β) : K] = deg f.
    """
    d = len(f) - 1
    poly = sp.Poly(list(reversed(f)), sp.Dummy("x"))
    return sp.isprime(d) and poly.count_roots() < d
