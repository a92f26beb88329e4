#pragma once
/// @file NormalQuantile: the inverse of the standard normal distribution function.
///
/// Theory: x = Phi^-1(p), Phi(x) = (1/2) erfc(-x/sqrt 2), for 0 < p < 1, by Wichura's algorithm
/// AS 241 (PPND16; M. J. Wichura, "The percentage points of the normal distribution", Applied
/// Statistics 37(3), 477-484, 1988), relative error about 1e-16:
///   q = p - 1/2; if |q| <= 0.425: r = 0.180625 - q^2, x = q A(r) / B(r);
///   else r = sqrt(-ln min(p, 1-p)); if r <= 5: r -= 1.6, x = C(r)/D(r), else r -= 5, x = E(r)/F(r);
///   x takes the sign of q.
/// A..F are the paper's degree-7 polynomials, evaluated by Horner's rule. Only +, *, /, sqrt and
/// log are used, so the result does not depend on a library's random distributions (sweeps draw
/// normal samples through it: docs/sweeps.md).

namespace hsm {

/// Phi^-1(p); -inf for p <= 0, +inf for p >= 1, NaN for NaN.
double normalQuantile(double p);

}  // namespace hsm
