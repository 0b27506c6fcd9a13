//! The Jacobian `∂f/∂y` of an [`OdeSystem`] about a state: central differences, and for
//! chosen states the harmonic (describing-function) linearisation at an amplitude along a
//! cycle on which fast states settle quasi-statically.

use nalgebra::{DMatrix, DVector};

use crate::solver::{OdeSystem, RhsError};

/// A state whose column is linearised harmonically, with the states that take part in its
/// cycle.
///
/// The cycle is `y(θ) = y0 + A·sin θ·e_j` with the `followers` settled at every `θ`: a
/// follower that is a position settles where its acceleration vanishes (row
/// `p + k` of `f` for the `p` [`OdeSystem::second_order_positions`]), a velocity where its
/// own rate vanishes (row `k`), found by Newton's method from the previous point of the
/// cycle. In the coordinates that measure the followers from their settled values the
/// column of `j` is the first harmonic of `f` along the cycle,
/// `H = 1/(π·A) · ∫₀^{2π} f(y(θ))·sin θ dθ`, and the columns of the followers and of the
/// `averaged` states are their tangents averaged over the cycle,
/// `J̄_k = 1/(2π) · ∫₀^{2π} ∂f/∂y_k (y(θ)) dθ`. Back in the original coordinates (the
/// linear map with the followers' first-harmonic gains `g_k = 1/(π·A)·∫ (y_k(θ) − y0_k)·sin θ dθ`,
/// a similarity, so the eigenvalues are kept) the column of `j` is `H − Σ g_k·J̄_k`.
///
/// For a linear `f` every column is the tangent. For a non-linear one the column of `j` is
/// the equivalent gain of a harmonic motion of amplitude `A` in which the followers stay
/// in their quasi-static balance, and the averaged columns are the tangents the motion
/// sees on average rather than at `y0` alone.
#[derive(Debug, Clone, PartialEq)]
pub struct Harmonic {
    /// Index of the state.
    pub state: usize,
    /// Amplitude `A` in the state's unit, > 0.
    pub amplitude: f64,
    /// States that settle along the cycle (their columns are averaged over it).
    pub followers: Vec<usize>,
    /// Further states whose columns are averaged over the cycle.
    pub averaged: Vec<usize>,
}

/// Why a Jacobian could not be formed.
#[derive(Debug, Clone, PartialEq)]
pub enum LineariseError<F> {
    /// The system failed at a perturbed state.
    Rhs(RhsError<F>),
    /// The followers of the harmonic state did not settle at a point of its cycle (Newton's
    /// method singular or not converged in [`SETTLE_ITERATIONS`]).
    Unsettled {
        /// Index of the harmonic state.
        state: usize,
        /// Its value at that point.
        value: f64,
    },
}

impl<F> From<RhsError<F>> for LineariseError<F> {
    fn from(e: RhsError<F>) -> Self {
        Self::Rhs(e)
    }
}

/// Most Newton iterations for the followers at one point of a cycle.
pub const SETTLE_ITERATIONS: usize = 50;

/// `sin θ_k` at the quadrature points `θ_k = 2πk/N`, `k = 0…N−1`.
pub fn quadrature_sines() -> impl Iterator<Item = (usize, f64)> {
    (0..HARMONIC_POINTS).map(|k| {
        (
            k,
            (2.0 * std::f64::consts::PI * k as f64 / HARMONIC_POINTS as f64).sin(),
        )
    })
}

/// Quadrature points on the circle for a harmonic column (the trapezoidal rule, exact for
/// the trigonometric polynomials of degree < 32 that a smooth response is close to).
pub const HARMONIC_POINTS: usize = 32;

/// Perturbation of the central difference of state `j` with the typical size `scale`:
/// `ε^(1/3)·max(|y_j|, scale)` with the machine epsilon ε, which balances the truncation
/// error (∝ h²) against the round-off (∝ ε/h).
pub fn step(y: f64, scale: f64) -> f64 {
    f64::EPSILON.cbrt() * y.abs().max(scale)
}

/// `∂f/∂y` at `(t, y)`: column `j` by central differences with the perturbation
/// `steps[j]`, or as [`Harmonic`] describes when `j` is one of `harmonic` or takes part in
/// its cycle (the states of different entries must not overlap). Allocates the matrix and
/// work vectors. `sys` is evaluated `2·n` times for the plain columns; per harmonic entry
/// [`HARMONIC_POINTS`] times `2·(m + a) + 1` for its `m` followers and `a` averaged
/// states, plus `m + 1` per Newton iteration.
pub fn jacobian<S: OdeSystem>(
    sys: &mut S,
    t: f64,
    y: &[f64],
    steps: &[f64],
    harmonic: &[Harmonic],
) -> Result<DMatrix<f64>, LineariseError<S::Failure>> {
    let n = y.len();
    let mut w = Work::new(n);
    let mut jac = DMatrix::zeros(n, n);
    let in_cycle = |j: usize| {
        harmonic
            .iter()
            .any(|h| h.state == j || h.followers.contains(&j) || h.averaged.contains(&j))
    };
    for j in (0..n).filter(|&j| !in_cycle(j)) {
        w.tangent(sys, t, y, j, steps[j])?;
        jac.column_mut(j).copy_from_slice(&w.col);
    }
    for h in harmonic {
        cycle(sys, t, y, steps, h, &mut w, &mut jac)?;
    }
    Ok(jac)
}

/// Work vectors of [`jacobian`].
struct Work {
    fp: Vec<f64>,
    fm: Vec<f64>,
    yp: Vec<f64>,
    col: Vec<f64>,
}

impl Work {
    fn new(n: usize) -> Self {
        Self {
            fp: vec![0.0; n],
            fm: vec![0.0; n],
            yp: vec![0.0; n],
            col: vec![0.0; n],
        }
    }

    /// The central difference of column `j` at `y` into `col`.
    fn tangent<S: OdeSystem>(
        &mut self,
        sys: &mut S,
        t: f64,
        y: &[f64],
        j: usize,
        d: f64,
    ) -> Result<(), RhsError<S::Failure>> {
        self.yp.copy_from_slice(y);
        self.yp[j] = y[j] + d;
        sys.rhs(t, &self.yp, &mut self.fp)?;
        self.yp[j] = y[j] - d;
        sys.rhs(t, &self.yp, &mut self.fm)?;
        for ((c, a), b) in self.col.iter_mut().zip(&self.fp).zip(&self.fm) {
            *c = (a - b) / (2.0 * d);
        }
        Ok(())
    }
}

/// The columns of one harmonic entry into `jac` (see [`Harmonic`]).
fn cycle<S: OdeSystem>(
    sys: &mut S,
    t: f64,
    y: &[f64],
    steps: &[f64],
    h: &Harmonic,
    w: &mut Work,
    jac: &mut DMatrix<f64>,
) -> Result<(), LineariseError<S::Failure>> {
    let columns: Vec<usize> = h.followers.iter().chain(&h.averaged).copied().collect();
    for &k in &columns {
        jac.column_mut(k).fill(0.0);
    }
    let mut first = vec![0.0; y.len()];
    let mut gains = vec![0.0; h.followers.len()];
    let mut point = y.to_vec();
    // Trapezoidal rule on θ_k: first harmonic = 2/(N·A)·Σ f(y(θ_k))·sin θ_k (the terms with
    // sin θ_k = 0 drop out), mean = 1/N·Σ.
    let weight = 2.0 / (HARMONIC_POINTS as f64 * h.amplitude);
    let mean = 1.0 / HARMONIC_POINTS as f64;
    for (_, s) in quadrature_sines() {
        point[h.state] = y[h.state] + h.amplitude * s;
        settle(sys, t, &mut point, steps, h, w)?;
        for &k in &columns {
            w.tangent(sys, t, &point, k, steps[k])?;
            for (c, v) in jac.column_mut(k).iter_mut().zip(&w.col) {
                *c += mean * v;
            }
        }
        if s.abs() > 1e-12 {
            sys.rhs(t, &point, &mut w.fp)?;
            for (a, f) in first.iter_mut().zip(&w.fp) {
                *a += weight * s * f;
            }
            for (g, &k) in gains.iter_mut().zip(&h.followers) {
                *g += weight * s * (point[k] - y[k]);
            }
        }
    }
    for (g, &k) in gains.iter().zip(&h.followers) {
        for (a, c) in first.iter_mut().zip(jac.column(k).iter()) {
            *a -= g * c;
        }
    }
    jac.column_mut(h.state).copy_from_slice(&first);
    Ok(())
}

/// Settles the followers of `h` at `point` as at a point of its cycle ([`Harmonic`]), from
/// the values in `point`: the start of a time-domain run on the states the linearisation
/// assumes. Allocates work vectors.
pub fn settle_followers<S: OdeSystem>(
    sys: &mut S,
    t: f64,
    point: &mut [f64],
    steps: &[f64],
    h: &Harmonic,
) -> Result<(), LineariseError<S::Failure>> {
    settle(sys, t, point, steps, h, &mut Work::new(point.len()))
}

/// Newton's method for the followers of `h` at `point` (their residual rows as
/// [`Harmonic`] says, the matrix by forward differences with `steps`), from the values in
/// `point`; converged when every correction is below a thousandth of its state's step.
fn settle<S: OdeSystem>(
    sys: &mut S,
    t: f64,
    point: &mut [f64],
    steps: &[f64],
    h: &Harmonic,
    w: &mut Work,
) -> Result<(), LineariseError<S::Failure>> {
    let p = sys.second_order_positions();
    let rows: Vec<usize> = h
        .followers
        .iter()
        .map(|&k| if k < p { p + k } else { k })
        .collect();
    let m = rows.len();
    let mut jm = DMatrix::zeros(m, m);
    for _ in 0..SETTLE_ITERATIONS {
        if m == 0 {
            return Ok(());
        }
        sys.rhs(t, point, &mut w.fm)?;
        let r = DVector::from_iterator(m, rows.iter().map(|&i| w.fm[i]));
        for (c, &k) in h.followers.iter().enumerate() {
            let old = point[k];
            point[k] = old + steps[k];
            sys.rhs(t, point, &mut w.fp)?;
            point[k] = old;
            for (i, &row) in rows.iter().enumerate() {
                jm[(i, c)] = (w.fp[row] - w.fm[row]) / steps[k];
            }
        }
        let Some(dx) = jm.clone().lu().solve(&r) else {
            break;
        };
        let mut done = true;
        for (c, &k) in h.followers.iter().enumerate() {
            point[k] -= dx[c];
            done &= dx[c].abs() <= 1e-3 * steps[k];
        }
        if done {
            return Ok(());
        }
    }
    Err(LineariseError::Unsettled {
        state: h.state,
        value: point[h.state],
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `ẏ0 = y1, ẏ1 = −y0 − y0³ − |y0|·y0 + 2·y1`: smooth apart from the |y0|·y0 term.
    struct Cubic;

    impl OdeSystem for Cubic {
        type Failure = String;
        fn dim(&self) -> usize {
            2
        }
        fn rhs(&mut self, _: f64, y: &[f64], dy: &mut [f64]) -> Result<(), RhsError<String>> {
            dy[0] = y[1];
            dy[1] = -y[0] - y[0].powi(3) - y[0].abs() * y[0] + 2.0 * y[1];
            Ok(())
        }
    }

    /// Two positions and their velocities, `ẍ, z̈` = the function of the state.
    struct TwoMasses(fn(&[f64]) -> [f64; 2]);

    impl OdeSystem for TwoMasses {
        type Failure = String;
        fn dim(&self) -> usize {
            4
        }
        fn second_order_positions(&self) -> usize {
            2
        }
        fn rhs(&mut self, _: f64, y: &[f64], dy: &mut [f64]) -> Result<(), RhsError<String>> {
            dy[0] = y[2];
            dy[1] = y[3];
            [dy[2], dy[3]] = (self.0)(y);
            Ok(())
        }
    }

    const K: f64 = 1e6;

    /// Positions `x, z`, velocities `u, w`: `ẍ = −x − z³`, `z̈ = −K·(z − x) − C·ż` with a stiff
    /// `K`, so that `z` settles at `x`.
    fn follower() -> TwoMasses {
        TwoMasses(|y| [-y[0] - y[1].powi(3), -K * (y[1] - y[0]) - 2e3 * y[3]])
    }

    fn harmonic(state: usize, amplitude: f64) -> Harmonic {
        Harmonic {
            state,
            amplitude,
            followers: Vec::new(),
            averaged: Vec::new(),
        }
    }

    #[test]
    fn central_differences_give_the_tangent() {
        let y = [0.5, 0.1];
        let steps = [step(y[0], 1e-3), step(y[1], 1e-3)];
        let j = jacobian(&mut Cubic, 0.0, &y, &steps, &[]).unwrap();
        // d/dy0 of −y0 − y0³ − y0|y0| at 0.5: −1 − 0.75 − 1.0.
        assert!((j[(1, 0)] + 2.75).abs() < 1e-8, "{j}");
        // Round-off of the differences: about ε·|f|/h ≈ 1e-10.
        assert!((j[(1, 1)] - 2.0).abs() < 1e-8 && (j[(0, 1)] - 1.0).abs() < 1e-9);
    }

    #[test]
    fn harmonic_column_is_the_describing_function() {
        // Describing functions about 0 (hand integrals of the first harmonic): y³ → 3A²/4,
        // |y|·y → 8A/(3π); the linear terms are kept exactly.
        let a = 0.4;
        let h = [harmonic(0, a)];
        let j = jacobian(&mut Cubic, 0.0, &[0.0, 0.0], &[1e-6, 1e-6], &h).unwrap();
        let expected = -1.0 - 0.75 * a * a - 8.0 * a / (3.0 * std::f64::consts::PI);
        // |y|·y is not a trigonometric polynomial: the 32-point rule is close, not exact.
        assert!(
            (j[(1, 0)] - expected).abs() < 1e-4,
            "{} vs {expected}",
            j[(1, 0)]
        );
        assert!(j[(0, 0)].abs() < 1e-15 && (j[(1, 1)] - 2.0).abs() < 1e-9);
    }

    #[test]
    fn a_settled_follower_gives_the_describing_function_of_the_condensed_system() {
        // z settles at x (to 1/K): the condensed system is ẍ = −x − x³, whose describing
        // function at amplitude A is −1 − 3A²/4. The column of z is the tangent −3z²
        // averaged over the cycle, −3A²/2; the follower's gain is 1.
        let a = 0.5;
        let h = [Harmonic {
            followers: vec![1],
            averaged: vec![2, 3],
            ..harmonic(0, a)
        }];
        let steps = [1e-6; 4];
        let j = jacobian(&mut follower(), 0.0, &[0.0; 4], &steps, &h).unwrap();
        let condensed = -1.0 - 0.75 * a * a;
        assert!((j[(2, 1)] + 1.5 * a * a).abs() < 1e-5, "{j}");
        assert!((j[(2, 0)] + j[(2, 1)] - condensed).abs() < 1e-5, "{j}");
        // The stiff row keeps its tangent: K along x, −K along z.
        assert!((j[(3, 0)] / K - 1.0).abs() < 1e-6 && (j[(3, 1)] / K + 1.0).abs() < 1e-6);
        // The slow eigenvalue is the condensed oscillator's, ω² = 1 + 3A²/4, to the lag of
        // the follower's damping (C/K = 2e-3 relative).
        let slow = nalgebra::Complex::new(0.0, condensed.abs().sqrt());
        let l = j.complex_eigenvalues();
        assert!(l.iter().any(|l| (l - slow).norm() < 1e-3), "{l}");
    }

    #[test]
    fn a_linear_system_keeps_its_tangent_whatever_follows() {
        // With linear forces the cycle's columns are the tangent, the follower or not.
        let linear = || {
            TwoMasses(|y| {
                [
                    -3.0 * y[0] + 2.0 * y[1] - 0.5 * y[3],
                    40.0 * y[0] - 100.0 * y[1] - y[2],
                ]
            })
        };
        let y = [0.0; 4];
        let steps = [1e-6; 4];
        let plain = jacobian(&mut linear(), 0.0, &y, &steps, &[]).unwrap();
        let h = [Harmonic {
            followers: vec![1],
            averaged: vec![2, 3],
            ..harmonic(0, 0.1)
        }];
        let j = jacobian(&mut linear(), 0.0, &y, &steps, &h).unwrap();
        assert!((&j - &plain).amax() < 1e-7, "{j} vs {plain}");
    }
}
