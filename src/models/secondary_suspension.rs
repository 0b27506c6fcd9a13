//! SecondarySuspension FMU: binds the variable table of
//! `modelDescription/secondary_suspension.rs` to [`crate::suspension::BogieSecondary`].
//! A memoryless force element: every step evaluates eqs. (6)–(12) at the current inputs.

#[path = "../../modelDescription/secondary_suspension.rs"]
pub mod description;

use std::path::Path;

use super::{bind, chosen};
use crate::fmi2::model::{self, Algebraic, Memoryless, Model, ModelType, Named, Resources, Values};
use crate::suspension::{
    BogieForces, BogiePose, BogieSecondary, CharacteristicSource, ForceModel, SecondaryParams,
};
use description::vr;

pub static TYPE: ModelType = crate::model_type!("SecondarySuspension", build, write_resources);

/// The default characteristic, shipped in `resources/` for `pad.table`.
pub const DEFAULT_TABLE: &str = "pad_characteristic.csv";

/// The parameters as the library takes them, bound by name; the error names the parameter.
pub fn params(values: &Values) -> Result<SecondaryParams, String> {
    let vars = description::variables();
    let p = Named::new(&vars, values);
    let mut s = SecondaryParams::default();
    bind(&p, &mut s)?;
    s.ep = p.real("Ep")?;
    s.vp = p.real("Vp")?;
    s.pad.enabled = p.boolean("pad.enabled")?;
    s.model = chosen(&p, "pad.model", &ForceModel::CHOICES)?;
    Ok(s)
}

struct Suspension {
    bogie: BogieSecondary,
    /// Gross shear stiffness S of the spring [N]: eq. (4) needs F_z < S.
    shear: f64,
}

fn build(values: &Values, resources: &Resources) -> Result<Box<dyn Model>, String> {
    let p = params(values)?;
    if p.ep <= 0.0 {
        return Err(format!("Ep = {}: must be > 0", p.ep));
    }
    let table = &values.string[vr::PAD_TABLE as usize];
    let source = if table.is_empty() {
        CharacteristicSource::Physics
    } else {
        let path = resources
            .resolve(table)
            .map_err(|e| format!("pad.table: {e}"))?;
        CharacteristicSource::Table(path)
    };
    let bogie = BogieSecondary::new(&p, source).map_err(|e| {
        let which = if table.is_empty() {
            "parameters"
        } else {
            "pad.table"
        };
        format!("{which}: {e}")
    })?;
    let shear = p.spring.shear_stiffness();
    Ok(Box::new(Memoryless(Suspension { bogie, shear })))
}

fn write_resources(dir: &Path) -> Result<(), String> {
    write_characteristic(&SecondaryParams::default(), dir)
}

/// Writes the k_Δ characteristic (eqs. 3–5) of the assemblies `p` as [`DEFAULT_TABLE`] into
/// `dir` (an FMU's `resources/`), in the format `pad.table` reads back.
pub fn write_characteristic(p: &SecondaryParams, dir: &Path) -> Result<(), String> {
    let bogie = BogieSecondary::new(p, CharacteristicSource::Physics)
        .map_err(|e| format!("default suspension: {e}"))?;
    bogie
        .write_table(&dir.join(DEFAULT_TABLE))
        .map_err(|e| e.to_string())
}

impl Suspension {
    /// The forces at `dt` \[s\] into a step with input derivatives `rates` (algebraic in
    /// the inputs: the outputs at the end of a step are those of the extrapolated inputs).
    fn evaluate(&self, values: &Values, rates: &[f64], dt: f64) -> Result<BogieForces, String> {
        let r = |i: u32| model::at(values, rates, i as usize, dt);
        let fz = [0, 1, 2, 3].map(|i| r(vr::SPRING_FZ + i));
        for (i, f) in fz.iter().enumerate() {
            if *f >= self.shear {
                return Err(format!(
                    "spring[{}].Fz = {f} N: must be below the spring's shear stiffness \
                     S = {} N (eq. 4)",
                    i + 1,
                    self.shear
                ));
            }
        }
        let pose = BogiePose {
            x: r(vr::BOGIE_X),
            y: r(vr::BOGIE_Y),
            yaw: r(vr::BOGIE_YAW),
        };
        self.bogie
            .evaluate(&pose, &fz)
            .map_err(|e| format!("inputs bogie.x/y/yaw, spring[1..4].Fz: {e}"))
    }
}

impl Algebraic for Suspension {
    fn outputs(&mut self, values: &mut Values, rates: &[f64], dt: f64) -> Result<(), String> {
        let f = self.evaluate(values, rates, dt)?;
        let out = &mut values.real;
        for (i, s) in f.springs.iter().enumerate() {
            let at = (vr::SPRING_OUT + 7 * i as u32) as usize;
            out[at..at + 7].copy_from_slice(&[s.delta, s.phi(), s.beta_p(), s.k, s.f, s.fx, s.fy]);
        }
        let at = vr::BOGIE_FX as usize;
        out[at..at + 5].copy_from_slice(&[f.fx, f.fy, f.mz, f.gamma, f.gamma_linear]);
        Ok(())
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
        assert_eq!(
            params(&Values::start(&vars)).unwrap(),
            SecondaryParams::default()
        );
    }

    #[test]
    fn a_broken_spring_rule_names_the_variable() {
        let vars = description::variables();
        for (vr, x, name) in [
            (vr::SPRING_E, 3e11, "spring.E"),
            (vr::SPRING_WIRE_D, 0.3, "spring.d"),
            (vr::SPRING_H, 0.2, "spring.H"),
            (vr::SPRING_WIRE_D, 0.0, "spring.d"),
        ] {
            let mut values = Values::start(&vars);
            values.real[vr as usize] = x;
            let e = build(&values, &Resources(None)).err().unwrap();
            assert!(e.contains(&format!("{name} ")), "{name}: {e}");
        }
    }
}
