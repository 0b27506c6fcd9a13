//! Dense LU factorisation with partial pivoting, in place, in preallocated nalgebra storage,
//! and the iteration matrix `I − c·J` of the Rosenbrock-W method built on it
//! ([`IterationMatrix`]). The Jacobians come in as row-major slices.

use nalgebra::{DMatrix, DMatrixView};

/// An `n × n` matrix and its LU factors with the row permutation, stored transposed: column
/// `i` of `lu` is row `i` (the Jacobians come row-major, and the elimination and the
/// substitutions run along rows, contiguous so).
#[derive(Debug, Clone)]
pub struct Lu {
    /// `L` (unit diagonal, below) and `U` (on and above the diagonal), transposed.
    lu: DMatrix<f64>,
    /// Row `k` of the factors is row `perm[k]` of the matrix.
    perm: Vec<usize>,
}

/// The matrix is singular to working precision (a zero pivot in column `column`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Singular {
    /// The column without a usable pivot.
    pub column: usize,
}

impl Lu {
    /// Buffers for `n × n` (the only allocation).
    pub fn new(n: usize) -> Self {
        Self {
            lu: DMatrix::zeros(n, n),
            perm: (0..n).collect(),
        }
    }

    /// Factorises `I − scale·J` for the row-major `J` (`n²` entries).
    pub fn factor_shifted(&mut self, jacobian: &[f64], scale: f64) -> Result<(), Singular> {
        self.lu.copy_from_slice(jacobian);
        self.factor_identity_minus(scale)
    }

    /// Factorises `I − scale·A` with `Aᵀ` already in the buffer.
    fn factor_identity_minus(&mut self, scale: f64) -> Result<(), Singular> {
        self.lu *= -scale;
        for i in 0..self.lu.nrows() {
            self.lu[(i, i)] += 1.0;
        }
        self.factor_in_place()
    }

    /// Gaussian elimination with row pivoting (largest magnitude in the column). A row with a
    /// zero multiplier is left as it is (the Jacobians are sparse).
    fn factor_in_place(&mut self) -> Result<(), Singular> {
        for (k, p) in self.perm.iter_mut().enumerate() {
            *p = k;
        }
        let n = self.lu.nrows();
        for k in 0..n {
            // Column k of the matrix from row k on is row k of the storage.
            let p = k + self.lu.view_range(k, k..).iamax_full().1;
            let pivot = self.lu[(k, p)];
            if !(pivot != 0.0 && pivot.is_finite()) {
                return Err(Singular { column: k });
            }
            if p != k {
                self.lu.swap_columns(k, p);
                self.perm.swap(k, p);
            }
            let inv = 1.0 / pivot;
            let (row_k, mut below) = self.lu.columns_range_pair_mut(k, k + 1..);
            let u = row_k.rows_range(k + 1..);
            for mut row in below.column_iter_mut() {
                let l = row[k] * inv;
                row[k] = l;
                if l != 0.0 {
                    row.rows_range_mut(k + 1..).axpy(-l, &u, 1.0);
                }
            }
        }
        Ok(())
    }

    /// Solves `M·x = b` in place (`x` holds `b` on entry), `scratch` of length `n`.
    pub fn solve(&self, x: &mut [f64], scratch: &mut [f64]) {
        let n = self.lu.nrows();
        for (s, &p) in scratch.iter_mut().zip(&self.perm) {
            *s = x[p];
        }
        // Row i of the factors is column i of the storage, a[i·n..(i + 1)·n].
        let a = self.lu.as_slice();
        for i in 0..n {
            scratch[i] -= dot(&a[i * n..i * n + i], &scratch[..i]);
        }
        for i in (0..n).rev() {
            let row = &a[i * n..(i + 1) * n];
            scratch[i] = (scratch[i] - dot(&row[i + 1..], &scratch[i + 1..])) / row[i];
        }
        x.copy_from_slice(scratch);
    }
}

/// `W = I − c·J` of a system whose first `p` states are positions with `dy_i = y_{p+i}`
/// exactly (declared by [`crate::solver::OdeSystem::second_order_positions`]): with `J`'s
/// position rows `[0, I, 0]`, `W·u = r` reduces to the `dim − p` unknowns `x = (u_v, u_z)`,
/// `(I − c·J_r)·x = r_low + c·J_{low,q}·r_q` with `J_r = J_{low,(v,z)} + c·[J_{low,q}, 0]`, and
/// `u_q = r_q + c·u_v` (a Schur complement, exact). With `p = 0` it is the dense `W`.
#[derive(Debug, Clone)]
pub struct IterationMatrix {
    dim: usize,
    positions: usize,
    scale: f64,
    lu: Lu,
    /// Reduced right-hand side / solution.
    x: Vec<f64>,
}

impl IterationMatrix {
    /// Buffers for `dim` states of which the first `positions` are positions (`2·positions
    /// ≤ dim`).
    pub fn new(dim: usize, positions: usize) -> Self {
        assert!(
            2 * positions <= dim,
            "positions and velocities exceed the states"
        );
        Self {
            dim,
            positions,
            scale: 0.0,
            lu: Lu::new(dim - positions),
            x: vec![0.0; dim - positions],
        }
    }

    /// Factorises `I − scale·J` (row-major `dim × dim`).
    pub fn factor(&mut self, jacobian: &[f64], scale: f64) -> Result<(), Singular> {
        let (d, p) = (self.dim, self.positions);
        self.scale = scale;
        if p == 0 {
            return self.lu.factor_shifted(jacobian, scale);
        }
        // The row-major J read column-major is Jᵀ; J_rᵀ = J_{low,(v,z)}ᵀ + c·[J_{low,q}, 0]ᵀ.
        let (jt, nr) = (DMatrixView::from_slice(jacobian, d, d), d - p);
        let m = &mut self.lu.lu;
        m.copy_from(&jt.view((p, p), (nr, nr)));
        m.rows_mut(0, p)
            .zip_apply(&jt.view((0, p), (p, nr)), |jr, jq| *jr += scale * jq);
        self.lu.factor_identity_minus(scale)
    }

    /// Solves `W·u = r` in place (`u` holds `r` on entry); `jacobian` is the matrix factorised,
    /// `scratch` of length `dim`.
    pub fn solve(&mut self, jacobian: &[f64], u: &mut [f64], scratch: &mut [f64]) {
        let (d, p, c) = (self.dim, self.positions, self.scale);
        if p == 0 {
            return self.lu.solve(u, scratch);
        }
        let (rq, low) = u.split_at_mut(p);
        for (i, x) in self.x.iter_mut().enumerate() {
            *x = low[i] + c * dot(&jacobian[(p + i) * d..(p + i) * d + p], rq);
        }
        self.lu.solve(&mut self.x, &mut scratch[..d - p]);
        low.copy_from_slice(&self.x);
        for (q, v) in rq.iter_mut().zip(&low[..p]) {
            *q += c * v;
        }
    }
}

/// `Σ a_i·b_i` in four interleaved partial sums (lets the compiler use vector registers; the
/// order of the additions is fixed, so the result is deterministic). Used instead of
/// nalgebra's `dot`, which adds in another order: the step-size control carries a change in
/// the last bit of a solve on to differences at the tolerance level in the results.
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let mut acc = [0.0; 4];
    let (ca, cb) = (a.chunks_exact(4), b.chunks_exact(4));
    let tail: f64 = ca
        .remainder()
        .iter()
        .zip(cb.remainder())
        .map(|(x, y)| x * y)
        .sum();
    for (x, y) in ca.zip(cb) {
        for k in 0..4 {
            acc[k] += x[k] * y[k];
        }
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A hand-checked 3 × 3 system that needs pivoting (zero in the first pivot position).
    #[test]
    fn solves_a_system_that_needs_pivoting() {
        // M = I − 1·J with J chosen so that M = [[0, 2, 1], [1, 1, 0], [2, 0, 3]].
        let m = [0.0, 2.0, 1.0, 1.0, 1.0, 0.0, 2.0, 0.0, 3.0];
        let j: Vec<f64> = m
            .iter()
            .enumerate()
            .map(|(k, v)| if k % 4 == 0 { 1.0 - v } else { -v })
            .collect();
        let mut lu = Lu::new(3);
        lu.factor_shifted(&j, 1.0).unwrap();
        // x = (1, −2, 3): M·x = (−4 + 3, 1 − 2, 2 + 9) = (−1, −1, 11).
        let mut x = [-1.0, -1.0, 11.0];
        lu.solve(&mut x, &mut [0.0; 3]);
        for (a, b) in x.iter().zip([1.0, -2.0, 3.0]) {
            assert!((a - b).abs() < 1e-14, "{x:?}");
        }
    }

    /// The reduced solve of a second-order system equals the dense one (an independent
    /// factorisation of the full matrix).
    #[test]
    fn reduced_second_order_solve_matches_the_dense_solve() {
        // 2 positions, 2 velocities, 1 internal state; J's position rows are [0, I, 0].
        let d = 5;
        let mut j = vec![0.0; d * d];
        j[2] = 1.0; // dq0/dv0
        j[d + 3] = 1.0; // dq1/dv1
        let low = [
            [-40.0, 7.0, -3.0, 0.5, 2.0],
            [5.0, -90.0, 1.0, -6.0, 0.0],
            [1.0, 0.0, 3.0, -1.0, -20.0],
        ];
        for (i, row) in low.iter().enumerate() {
            j[(2 + i) * d..(3 + i) * d].copy_from_slice(row);
        }
        let r = [0.3, -1.2, 2.0, 0.7, -0.4];
        let c = 0.05;
        let mut dense = Lu::new(d);
        dense.factor_shifted(&j, c).unwrap();
        let mut expected = r;
        dense.solve(&mut expected, &mut [0.0; 5]);
        let mut w = IterationMatrix::new(d, 2);
        w.factor(&j, c).unwrap();
        let mut u = r;
        w.solve(&j, &mut u, &mut [0.0; 5]);
        for (a, b) in u.iter().zip(&expected) {
            assert!((a - b).abs() < 1e-13, "{u:?} vs {expected:?}");
        }
    }

    #[test]
    fn singular_matrix_is_reported() {
        // I − J = [[1, 1], [1, 1]].
        let j = [0.0, -1.0, -1.0, 0.0];
        let mut lu = Lu::new(2);
        assert_eq!(lu.factor_shifted(&j, 1.0), Err(Singular { column: 1 }));
    }
}
