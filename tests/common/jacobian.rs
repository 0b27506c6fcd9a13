//! The vehicle's Jacobian by forward differences, for measurements outside the integrator
//! (benches and ignored measurement tests).

use flexiloco::solver::OdeSystem;
use flexiloco::vehicle::Model;

/// `∂f/∂y` at `(t, y)`, row-major `n × n`, column `j` from a perturbation
/// `1e-8·max(|y_j|, 1e-2)`.
pub fn jacobian(model: &mut Model, t: f64, y: &[f64]) -> Vec<f64> {
    let n = y.len();
    let (mut f0, mut f1) = (vec![0.0; n], vec![0.0; n]);
    model.rhs(t, y, &mut f0).unwrap();
    let mut jac = vec![0.0; n * n];
    let mut yp = y.to_vec();
    for j in 0..n {
        let d = 1e-8 * y[j].abs().max(1e-2);
        yp[j] = y[j] + d;
        model.rhs(t, &yp, &mut f1).unwrap();
        yp[j] = y[j];
        for i in 0..n {
            jac[i * n + j] = (f1[i] - f0[i]) / d;
        }
    }
    jac
}
