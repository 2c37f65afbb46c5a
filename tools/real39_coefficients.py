#!/usr/bin/env python3
"""The fixed-point words of the run-time's EXP and ALOG (fortran/float39_constants.inc
kExp*/kLog*, fortran/runtime/mathexp.s, mathlog.s), computed exactly with rational
arithmetic.

Example:  python3 tools/real39_coefficients.py
  prints  constexpr std::int64_t kExpL2e = 6051102;  // 27052436
          ...  (the same words as float39_constants.inc; octal as the DATA words)

Method: Chebyshev economization, as 1960s libraries shortened their series: start from
the Taylor series to degree 16 and remove the highest power by subtracting the matching
multiple of the Chebyshev polynomial of the interval, which moves the error into the
lower powers, spread evenly over the interval.
  EXP: exp(r), r in [-0.3468, 0.3468] (n = nearest(x log2 e) from x's high word), to
       degree 8; the core evaluates exp(r)/2.
  ALOG: S(w) = 1 + w/3 + w^2/5 + ..., ln m = 2z S(z^2), w in [0, ((sqrt2-1)/(sqrt2+1))^2],
       to degree 5 (0.015 units), its constant term then set to 1; the core uses
       T = S - 1 in W = 32w.
Words are 24-bit two's complement (printed as signed integers and octal).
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


SQRT2 = F(14142135623730950488, 10**19)
W_MAX = ((SQRT2 - 1) / (SQRT2 + 1)) ** 2 * F(1000001, 1000000)

log_c = economize([F(1, 2 * k + 1) for k in range(17)], F(0), W_MAX, 5)
# S's constant term economizes to 1 - 2.7E-14; the core takes it as 1 exactly (it adds
# zq itself: ln m = 2z(1 + T)), which keeps ALOG near 1 as accurate as the full series.
log_c[0] = F(1)


# ---------------------------------------------------------------------------------------
# The fixed-point cores (float39.h: EXP and ALOG in fixed point): the series above as
# 24-bit words for the 920's MUL. A "double" value v is a pair
# (H, L) with v = H*2^-23 + L*2^-44; H = ceil(v*2^23) so that L lies in (-2^21, 0] and
# the Horner sums of mathexp.s and mathlog.s cannot leave a word.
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

# ALOG: ln m = 2z(1 + T), T = s1 w + ... + s5 w^5 (kLogC1..5 above), evaluated in
# W = 32w < 1: t_j = s_j / 32^j; level 5 a word scaled by 2^28, level 4 by 2^23, levels
# 3..1 pairs; ln2 as a pair for e*ln2; sqrt(1/2) as the high word that picks the branch.
sqh = math.floor(F(70710678118654752440, 10**20) * 2**23)
t = [c / F(32) ** j for j, c in enumerate(log_c)]
lh, ll = double(LN2)
fixed = [("kLogSqh", word(sqh)), ("kLogLn2H", lh), ("kLogLn2L", ll), ("kLogV5", word(t[5] * 2**28 * 2**23)),
         ("kLogV4", word(t[4] * 2**23 * 2**23))]
for k in (3, 2, 1):
    h, low = double(t[k])
    fixed += [(f"kLogV{k}H", h), (f"kLogV{k}L", low)]
for name, w in fixed:
    print(f"constexpr std::int64_t {name} = {w};  // {octal(w)}")
