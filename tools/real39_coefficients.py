#!/usr/bin/env python3
"""The EXP and ALOG polynomial coefficients of the run-time (fortran/float39_constants.inc,
fortran/runtime/mathexp.s, mathlog.s), computed exactly with rational arithmetic.

Example:  python3 tools/real39_coefficients.py
  prints  constexpr Real39 kExpC0 = Real39::from_words(000000001, 020000000);  // 1.000000000000014
          ...  (the same words as float39_constants.inc)

Method: Chebyshev economization, as 1960s libraries shortened their series: start from
the Taylor series to degree 16 and remove the highest power by subtracting the matching
multiple of the Chebyshev polynomial of the interval, which moves the error into the
lower powers, spread evenly over the interval.
  EXP: exp(r), r in [-ln2/2, ln2/2] (after n = nearest(x log2 e)), to degree 8
       (economization error 0.43 units of bit 39).
  ALOG: S(w) = 1 + w/3 + w^2/5 + ..., ln m = 2z S(z^2), w in [0, ((sqrt2-1)/(sqrt2+1))^2],
       to degree 5 (0.015 units), its constant term then set to 1.
Words: a 39-bit fraction truncated towards zero, 9-bit exponent (fortran2.md 4.2); the
low word (fraction bits 24-38, exponent) first.
"""
from fractions import Fraction as F
import math


def chebyshev(k):
    """T_k in the power basis."""
    t = [[1], [0, 1]]
    for n in range(2, k + 1):
        a = [0] + [2 * c for c in t[n - 1]]
        b = t[n - 2] + [0] * (len(a) - len(t[n - 2]))
        t.append([x - y for x, y in zip(a, b)])
    return t[k]


def shifted(k, lo, hi):
    """T_k((2w - lo - hi)/(hi - lo)) in powers of w."""
    a, b = F(2) / (hi - lo), -(lo + hi) / (hi - lo)
    poly = [F(0)] * (k + 1)
    for j, tj in enumerate(chebyshev(k)):
        for i in range(j + 1):
            poly[i] += tj * math.comb(j, i) * a**i * b ** (j - i)
    return poly


def economize(c, lo, hi, degree):
    c = list(c)
    while len(c) - 1 > degree:
        k = len(c) - 1
        t = shifted(k, lo, hi)
        scale = c[k] / t[k]
        c = [ci - scale * ti for ci, ti in zip(c, t)]
        assert c[k] == 0
        c.pop()
    return c


def words(v):
    """(low, high) words of v, fraction truncated towards zero."""
    neg, a, e = v < 0, abs(F(v)), 0
    while a >= 1:
        a, e = a / 2, e + 1
    while a < F(1, 2):
        a, e = a * 2, e - 1
    f = math.floor(a * 2**38)
    if neg:
        f = -f
        if f == -(2**38):
            f, e = -(2**37), e + 1
    f &= (1 << 39) - 1
    return ((f & 0x7FFF) << 9) | (e & 0o777), f >> 15


SQRT2 = F(14142135623730950488, 10**19)
LN2_HALF = F(34657359027997265471, 10**20) + F(1, 10**8)  # a margin for r's rounding
W_MAX = ((SQRT2 - 1) / (SQRT2 + 1)) ** 2 * F(1000001, 1000000)

exp_c = economize([F(1, math.factorial(k)) for k in range(17)], -LN2_HALF, LN2_HALF, 8)
log_c = economize([F(1, 2 * k + 1) for k in range(17)], F(0), W_MAX, 5)
# S's constant term economizes to 1 - 2.7E-14, which would truncate a whole unit low;
# 1 exactly keeps ALOG near 1 as accurate as the full series.
log_c[0] = F(1)
for name, cs in (("kExpC", exp_c), ("kLogC", log_c)):
    for k, c in enumerate(cs):
        lo, hi = words(c)
        print(f"constexpr Real39 {name}{k} = Real39::from_words({lo:09o}, {hi:09o});  // {float(c):.16g}")


# ---------------------------------------------------------------------------------------
# The fixed-point cores (float39.h: EXP and ALOG in fixed point): the same kind of
# economized series, as 24-bit words for the 920's MUL. A "double" value v is a pair
# (H, L) with v = H*2^-23 + L*2^-44; H = ceil(v*2^23) so that L lies in (-2^21, 0] and
# the Horner sums of fortran/runtime/mathexp.s cannot leave a word.
def word(v):
    w = round(v)
    assert -(2**23) <= w < 2**23, v
    return w


def double(v):
    h = math.ceil(v * 2**23)
    return word(h), word(round(v * 2**44) - h * 2**21)


def octal(w):
    return f"{w & 0o77777777:08o}"


LN2 = F(6931471805599453094172321214581765680755, 10**40)
# |r| <= ln2 * (1/2 + 2^-13) + the rounding of log2(e)/2 in a word: 0.3468.
R_MAX = F(3468, 10000)
expf_c = economize([F(1, math.factorial(k)) for k in range(17)], -R_MAX, R_MAX, 8)
q = [c / 2 for c in expf_c]  # the core evaluates exp(r)/2 < 1
g = LN2 * 2**47
g2 = round(g / 2**24)
gw = round((g - g2 * 2**24) / 2)
g0 = g - g2 * 2**24 - 2 * gw
fixed = [("kExpL2e", word(2**23 / (2 * LN2))), ("kExpG2", word(g2)), ("kExpGW", word(gw)),
         ("kExpG0", word(g0 * 2**23)), ("kExpQ8", word(q[8] * 2**16 * 2**23)),
         ("kExpQ7", word(q[7] * 2**13 * 2**23))]
for k in range(6, -1, -1):
    h, low = double(q[k])
    if k == 0:
        low += 16  # 2^-40: the result is rounded (half a unit of bit 39 below 1, a quarter above)
    fixed += [(f"kExpQ{k}H", h), (f"kExpQ{k}L", low)]
for name, w in fixed:
    print(f"constexpr std::int64_t {name} = {w};  // {octal(w)}")
