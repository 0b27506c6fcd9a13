//! Sine and cosine of the bodies' rotation angles (yaw, roll of wheelsets and bogies) and of
//! the tread contacts' contact angles, which stay small: a polynomial below [`SMALL`] instead
//! of the library call.

/// Angles below this magnitude \[rad\] take the Taylor polynomials of [`sin_cos`].
pub const SMALL: f64 = 0.0625;

/// `(sin x, cos x)`. For |x| < [`SMALL`] the Taylor polynomials to x⁹ and x¹⁰, whose
/// truncation errors (below |x|¹¹/11! and x¹²/12!, 1.4e-21 and 7e-24 at the bound) are far
/// under the rounding of the result; otherwise `f64::sin_cos`.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    if x.abs() >= SMALL {
        return x.sin_cos();
    }
    let x2 = x * x;
    let s = x
        * (1.0
            + x2 * (-1.0 / 6.0
                + x2 * (1.0 / 120.0 + x2 * (-1.0 / 5040.0 + x2 * (1.0 / 362_880.0)))));
    let c = 1.0
        + x2 * (-0.5
            + x2 * (1.0 / 24.0
                + x2 * (-1.0 / 720.0 + x2 * (1.0 / 40_320.0 + x2 * (-1.0 / 3_628_800.0)))));
    (s, c)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_polynomials_agree_with_the_library_to_the_last_bits() {
        // 20 001 angles across the polynomial range and a few beyond it.
        for k in -10_000..=10_000 {
            let x = SMALL * 1.2 * f64::from(k) / 10_000.0;
            let (s, c) = sin_cos(x);
            let (ls, lc) = x.sin_cos();
            assert!(
                (s - ls).abs() <= 2.0 * f64::EPSILON * ls.abs(),
                "sin {x}: {s} {ls}"
            );
            assert!((c - lc).abs() <= 2.0 * f64::EPSILON, "cos {x}: {c} {lc}");
        }
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
    }
}
