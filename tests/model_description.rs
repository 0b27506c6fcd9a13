//! The generated modelDescription.xml read back by an independent parser (fmi-schema):
//! it agrees with the variable tables, carries the compiled-in GUID, declares every unit,
//! and SecondarySuspension has every variable the FMU promises by name.

use std::str::FromStr;

use flexiloco::fmi2::variables::{self, Base};
use flexiloco::models::{secondary_suspension, MODELS};
use fmi_schema::fmi2::{Causality, Fmi2ModelDescription};

#[test]
fn descriptions_agree_with_the_tables() {
    for ty in MODELS {
        let md = Fmi2ModelDescription::from_str(&ty.description().unwrap().xml).expect("parse");
        assert_eq!(md.guid, ty.guid());
        let table = (ty.variables)();
        assert_eq!(md.model_variables.variables.len(), table.len());
        for (x, v) in md.model_variables.variables.iter().zip(&table) {
            assert_eq!(
                (x.name.as_str(), x.value_reference),
                (v.name.as_str(), v.vr)
            );
            let want = match v.causality {
                variables::Causality::Parameter => Causality::Parameter,
                variables::Causality::Input => Causality::Input,
                variables::Causality::Output => Causality::Output,
                c => panic!("{c:?} is not used"),
            };
            assert_eq!(x.causality, want, "{}", v.name);
        }
        let n_out = table
            .iter()
            .filter(|v| v.causality == variables::Causality::Output)
            .count();
        assert_eq!(md.model_structure.outputs.unknowns.len(), n_out);
        assert_eq!(md.model_structure.initial_unknowns.unknowns.len(), n_out);
        let units: Vec<&str> = md
            .unit_definitions
            .as_ref()
            .map(|u| u.units.iter().map(|u| u.name.as_str()).collect())
            .unwrap_or_default();
        for v in &table {
            if let Some(u) = v.unit() {
                assert!(units.contains(&u), "{}: unit {u} not declared", v.name);
            }
        }
    }
}

#[test]
fn secondary_suspension_has_the_promised_names() {
    let table = (secondary_suspension::TYPE.variables)();
    let has = |name: &str, base: Base, unit: Option<&str>| {
        let v = table
            .iter()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("{name} missing"));
        assert_eq!((v.kind.base(), v.unit()), (base, unit), "{name}");
    };
    for (n, u) in [("bogie.x", "m"), ("bogie.y", "m"), ("bogie.yaw", "rad")] {
        has(n, Base::Real, Some(u));
    }
    for (n, u) in [
        ("Ep", "m"),
        ("Vp", "m"),
        ("spring.E", "Pa"),
        ("spring.G", "Pa"),
    ] {
        has(n, Base::Real, Some(u));
    }
    for (n, u) in [
        ("spring.d", "m"),
        ("spring.D", "m"),
        ("spring.H", "m"),
        ("spring.n", "1"),
    ] {
        has(n, Base::Real, Some(u));
    }
    has("pad.gamma", Base::Real, Some("N.m/rad"));
    has("pad.enabled", Base::Boolean, None);
    has("pad.table", Base::String, None);
    has("pad.model", Base::Integer, None);
    for i in 1..=4 {
        has(&format!("spring[{i}].Fz"), Base::Real, Some("N"));
        has(&format!("pad[{i}].orientation"), Base::Real, Some("rad"));
        for (q, u) in [
            ("delta", "m"),
            ("phi", "rad"),
            ("betaP", "rad"),
            ("k", "N/m"),
        ] {
            has(&format!("spring[{i}].{q}"), Base::Real, Some(u));
        }
        for q in ["F", "Fx", "Fy"] {
            has(&format!("spring[{i}].{q}"), Base::Real, Some("N"));
        }
    }
    for (n, u) in [("bogie.Fx", "N"), ("bogie.Fy", "N"), ("bogie.Mz", "N.m")] {
        has(n, Base::Real, Some(u));
    }
    has("bogie.gamma", Base::Real, Some("N.m/rad"));
    has("bogie.gammaLinear", Base::Real, Some("N.m/rad"));
}

/// What the FMUs ship speaks of the model only: every variable has a description of at most
/// 300 characters that names no work item and no document outside the FMU.
#[test]
fn variable_descriptions_are_short_and_speak_of_the_model() {
    for ty in MODELS {
        for v in (ty.variables)() {
            let d = v.description.as_str();
            let at = format!("{}: {}", ty.info.model_name, v.name);
            assert!(!d.is_empty(), "{at} has no description");
            assert!(
                d.chars().count() <= 300,
                "{at}: {} characters",
                d.chars().count()
            );
            let lower = d.to_lowercase();
            for word in ["issue", ".md", "session", "todo"] {
                assert!(!lower.contains(word), "{at} says {word:?}: {d}");
            }
        }
    }
}
