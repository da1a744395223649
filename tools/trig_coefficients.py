"""Coefficients of the polynomial arctangent and sine/cosine of
crates/beatlab/src/study/trig.rs (run: pip install mpmath; python3 this).

Each is a least-squares fit, in 50-digit arithmetic, on Chebyshev nodes of
the reduced variable z = u² (z = x²), of the function's series remainder:

    atan u = u + u·z·q(z),  z ∈ [0, tan²(π/8)],  q of degree 10
    sin x  = x + x·z·s(z),  z ∈ [0, (π/3)²],     s of degree 6
    cos x  = 1 + z·c(z),    z ∈ [0, (π/3)²],     c of degree 7

and prints the coefficients rounded to double with the approximation error
of each (relative, in exact arithmetic with the rounded coefficients).
"""
import mpmath as mp

mp.mp.dps = 50


def fit(f, b, deg, n=400):
    xs = [b / 2 + b / 2 * mp.cos(mp.pi * (k + 0.5) / n) for k in range(n)]
    a = mp.matrix(n, deg + 1)
    y = mp.matrix(n, 1)
    for i, x in enumerate(xs):
        for j in range(deg + 1):
            a[i, j] = x**j
        y[i] = f(x)
    q, r = mp.qr(a)
    c = mp.lu_solve(r[: deg + 1, : deg + 1], (q.T * y)[: deg + 1, 0])
    return [float(c[j]) for j in range(deg + 1)]


def remainder(g, lead):
    def f(z):
        if z == 0:
            return mp.mpf(lead)
        return g(z)
    return f


t8 = mp.sqrt(2) - 1
third = mp.pi / 3
atan_q = fit(remainder(lambda z: (mp.atan(mp.sqrt(z)) / mp.sqrt(z) - 1) / z, mp.mpf(-1) / 3), t8**2, 10)
sin_s = fit(remainder(lambda z: (mp.sin(mp.sqrt(z)) / mp.sqrt(z) - 1) / z, mp.mpf(-1) / 6), third**2, 6)
cos_c = fit(remainder(lambda z: (mp.cos(mp.sqrt(z)) - 1) / z, mp.mpf(-1) / 2), third**2, 7)


def worst(evaluate, exact, top):
    w = 0
    for k in range(1, 4001):
        x = top * k / 4000
        w = max(w, abs(evaluate(x) - exact(x)) / abs(exact(x)))
    return float(w)


poly = lambda c, z: sum(mp.mpf(v) * z**j for j, v in enumerate(c))
print("// atan: relative error", worst(lambda u: u + u * u * u * poly(atan_q, u * u), mp.atan, t8))
print("const ATAN_Q: [f64; 11] = [" + ", ".join(repr(v) for v in atan_q) + "];")
print("// sin: relative error", worst(lambda x: x + x**3 * poly(sin_s, x * x), mp.sin, third))
print("const SIN_S: [f64; 7] = [" + ", ".join(repr(v) for v in sin_s) + "];")
print("// cos: relative error", worst(lambda x: 1 + x * x * poly(cos_c, x * x), mp.cos, third))
print("const COS_C: [f64; 8] = [" + ", ".join(repr(v) for v in cos_c) + "];")
