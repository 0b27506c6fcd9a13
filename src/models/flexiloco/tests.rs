use super::*;
use crate::catalogue::Catalogue;
use crate::fmi2::variables::{check_table, Start, Variable};
use crate::suspension::SecondaryParams;

/// The value reference of the variable `name`.
fn at(vars: &[Variable], name: &str) -> usize {
    vars.iter().find(|v| v.name == name).unwrap().vr as usize
}

#[test]
fn start_values_are_the_library_defaults() {
    let vars = description::variables();
    check_table(&vars).unwrap();
    let cfg = config(&Values::start(&vars)).unwrap();
    let default = VehicleConfig::default();
    assert_eq!(cfg.params, default.params);
    assert_eq!(
        cfg.secondary,
        SecondaryParams {
            ep: default.params.geometry.secondary_lateral_half_spacing,
            vp: default.params.geometry.secondary_longitudinal_half_spacing,
            ..SecondaryParams::default()
        }
    );
    assert_eq!(cfg, default);
}

#[test]
fn every_parameter_and_rule_is_named_in_the_error() {
    let vars = description::variables();
    let mut values = Values::start(&vars);
    values.integer[vr::TRACK_DIRECTION as usize] = 0;
    assert!(config(&values).unwrap_err().contains("track.direction"));
    let mut values = Values::start(&vars);
    values.real[at(&vars, "body.mass")] = -1.0;
    let e = config(&values).unwrap_err();
    assert!(e.contains("body.mass") && e.contains("> 0"), "{e}");
}

#[test]
fn a_broken_spring_rule_names_the_variable() {
    let vars = description::variables();
    // E above 3·G (Poisson ratio above 0.5), inside the declared range.
    let mut values = Values::start(&vars);
    values.real[at(&vars, "spring.E")] = 3e11;
    let e = build(&values, &Resources(None)).err().unwrap();
    assert!(
        e.contains("spring.E (Young's modulus E [Pa]) = 300000000000"),
        "{e}"
    );
}

#[test]
fn every_catalogued_parameter_is_a_table_row_bound_by_its_name() {
    let vars = description::variables();
    let d = VehicleConfig::default();
    let mut entries = d.params.entries();
    entries.extend(d.secondary.entries());
    for (info, value) in entries {
        let v = vars.iter().find(|v| v.name == info.name).unwrap();
        assert_eq!(v.unit(), Some(info.unit), "{}", info.name);
        assert_eq!((v.min, v.max), (Some(info.min), Some(info.max)), "{}", info.name);
        assert_eq!(v.start, Some(Start::Real(value)), "{}", info.name);
        assert_eq!(v.description, info.doc, "{}", info.name);
        // A value of its own, inside the range, reaches the configuration under this name.
        let x = if value == 0.0 { 0.5 } else { value * 0.75 };
        let mut values = Values::start(&vars);
        values.real[v.vr as usize] = x;
        let cfg = config(&values).unwrap();
        let got = cfg.params.get(info.name).or_else(|_| cfg.secondary.get(info.name));
        assert_eq!(got, Ok(x), "{}", info.name);
    }
}

#[test]
fn an_enumeration_value_that_is_no_item_is_refused_by_name() {
    let vars = description::variables();
    for (name, bad) in [("pad.model", 3), ("contact.creepLaw", 0), ("solver.method", 5)] {
        let mut values = Values::start(&vars);
        values.integer[at(&vars, name)] = bad;
        let e = config(&values).unwrap_err();
        assert!(e.starts_with(&format!("{name} = {bad}: must be one of 1 = ")), "{e}");
    }
}
