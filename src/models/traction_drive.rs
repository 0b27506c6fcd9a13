//! TractionDrive FMU: binds the variable table of `modelDescription/traction_drive.rs` to
//! [`crate::traction::Drive`]. A stepping slave with state: the adhesion control's torque
//! reductions advance over each communication step with the inputs held.

#[path = "../../modelDescription/traction_drive.rs"]
pub mod description;

use crate::fmi2::model::{Model, ModelType, Resources, StepError, Values};
use crate::traction::{adhesion, AdhesionParams, Characteristic, Drive, DriveParams, WHEELSETS};
use description::vr;

pub static TYPE: ModelType = crate::model_type!("TractionDrive", build, |_| Ok(()));

/// The drive the parameter values describe.
pub fn params(values: &Values) -> DriveParams {
    let r = |i: u32| values.real[i as usize];
    DriveParams {
        characteristic: Characteristic {
            max_effort: r(vr::MAX_EFFORT),
            power: r(vr::POWER),
            wheel_radius: r(vr::WHEEL_RADIUS),
            gear_ratio: r(vr::GEAR_RATIO),
            gear_efficiency: r(vr::GEAR_EFFICIENCY),
        },
        adhesion: AdhesionParams {
            slip_threshold: r(vr::SLIP_THRESHOLD),
            cut_time: r(vr::CUT_TIME),
            restore_time: r(vr::RESTORE_TIME),
            slip_band: r(vr::SLIP_BAND),
        },
    }
}

fn build(values: &Values, _: &Resources) -> Result<Box<dyn Model>, String> {
    let drive = Drive::new(params(values)).map_err(|e| e.to_string())?;
    Ok(Box::new(Traction(drive)))
}

struct Traction(Drive);

/// The inputs: speed \[m/s\], spin rates \[rad/s\], demand \[1\].
fn inputs(values: &Values) -> (f64, [f64; WHEELSETS], f64) {
    let r = |i: u32| values.real[i as usize];
    let omega = core::array::from_fn(|i| r(vr::OMEGA + i as u32));
    (r(vr::V), omega, r(vr::DEMAND))
}

impl Model for Traction {
    fn update(&mut self, values: &mut Values) -> Result<(), String> {
        let (v, omega, demand) = inputs(values);
        let torques = self
            .0
            .torques(demand, v, &omega)
            .map_err(|e| e.to_string())?;
        let c = *self.0.characteristic();
        let reduction = *self.0.control().reduction();
        let out = &mut values.real;
        for i in 0..WHEELSETS {
            let (tm, wm) = c.motor(torques[i], omega[i]);
            let at = |base: u32| (base as usize) + i;
            out[at(vr::TORQUE)] = torques[i];
            out[at(vr::SLIP)] = adhesion::slip(omega[i], c.wheel_radius, v);
            out[at(vr::REDUCTION)] = reduction[i];
            out[at(vr::MOTOR_TORQUE)] = tm;
            out[at(vr::MOTOR_SPEED)] = wm;
        }
        out[vr::EFFORT as usize] = torques.iter().sum::<f64>() / c.wheel_radius;
        Ok(())
    }

    fn step(&mut self, values: &mut Values, _: &[f64], _t: f64, h: f64) -> Result<(), StepError> {
        let (v, omega, _) = inputs(values);
        self.0.advance(v, &omega, h).map_err(|e| e.to_string())?;
        Ok(self.update(values)?)
    }

    fn state(&self) -> &[f64] {
        self.0.control().reduction()
    }

    fn set_state(&mut self, state: &[f64]) -> Result<(), String> {
        let r: [f64; WHEELSETS] = state.try_into().map_err(|_| {
            format!(
                "the FMU state has {} numbers, the drive {WHEELSETS}",
                state.len()
            )
        })?;
        self.0
            .control_mut()
            .set_reduction(r)
            .map_err(|e| e.to_string())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::variables::check_table;

    #[test]
    fn start_values_are_the_library_defaults() {
        let vars = description::variables();
        check_table(&vars).unwrap();
        assert_eq!(params(&Values::start(&vars)), DriveParams::default());
    }

    #[test]
    fn full_demand_at_low_speed_is_300_kn_and_a_slipping_wheelset_is_cut() {
        let vars = description::variables();
        let mut values = Values::start(&vars);
        let mut m = build(&values, &Resources(None)).unwrap();
        let v = 10.0;
        values.real[vr::V as usize] = v;
        values.real[vr::DEMAND as usize] = 1.0;
        for i in 0..4 {
            values.real[(vr::OMEGA + i) as usize] = v / 0.625;
        }
        values.real[vr::OMEGA as usize + 3] = 1.2 * v / 0.625;
        m.update(&mut values).unwrap();
        // 300 kN at the rim: 75 kN · 0.625 m = 46 875 N·m per wheelset.
        assert!((values.real[vr::EFFORT as usize] - 300e3).abs() < 1e-6);
        assert!((values.real[vr::SLIP as usize + 3] - 0.2).abs() < 1e-12);
        m.step(&mut values, &[0.0; 35], 0.0, 0.1).unwrap();
        let t = |i: usize| values.real[vr::TORQUE as usize + i];
        assert!((t(0) - 46_875.0).abs() < 1e-9);
        // Wheelset 4 slips 20 %: after 0.1 s = 2 τ_cut, e^-2 of its torque is left.
        assert!((t(3) / 46_875.0 - (-2.0f64).exp()).abs() < 1e-12);
        assert_eq!(m.state()[3], values.real[vr::REDUCTION as usize + 3]);
    }
}
