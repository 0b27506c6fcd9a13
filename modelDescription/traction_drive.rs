//! TractionDrive: the traction motors of a Bo'Bo' electric locomotive with their gear and
//! an adhesion (slip) control, as torques on the four wheelsets. Inputs and outputs are
//! named as FlexiLoco's (connect name to name): `v` and `wheelset[i].omega` in,
//! `wheelset[i].torque` out. Values and sources: `src/traction/`.

use crate::fmi2::variables::{ModelInfo, Start, Variability, Variable};
use crate::models::catalogued;
use crate::vehicle::params::VehicleParams;

pub const INFO: ModelInfo = ModelInfo {
    model_name: "TractionDrive",
    model_identifier: "TractionDrive",
    description: "Traction drive of a 90 t Bo'Bo' electric locomotive: 300 kN / 6.4 MW \
                  characteristic, gear, adhesion control cutting the torque of a slipping \
                  wheelset",
    default_experiment: (0.0, 20.0, 0.01),
    can_interpolate_inputs: false,
    held_inputs: &[],
};

pub const WHEELSETS: u32 = 4;

/// Value references (all Real); `+ i` for wheelset i + 1.
pub mod vr {
    pub const OMEGA: u32 = 0;
    pub const V: u32 = 4;
    pub const DEMAND: u32 = 5;
    pub const TORQUE: u32 = 6;
    pub const SLIP: u32 = 10;
    pub const REDUCTION: u32 = 14;
    pub const MOTOR_TORQUE: u32 = 18;
    pub const MOTOR_SPEED: u32 = 22;
    pub const EFFORT: u32 = 26;
    pub const MAX_EFFORT: u32 = 27;
    pub const POWER: u32 = 28;
    pub const WHEEL_RADIUS: u32 = 29;
    pub const GEAR_RATIO: u32 = 30;
    pub const GEAR_EFFICIENCY: u32 = 31;
    pub const SLIP_THRESHOLD: u32 = 32;
    pub const CUT_TIME: u32 = 33;
    pub const RESTORE_TIME: u32 = 34;
    pub const SLIP_BAND: u32 = 35;
}

/// The start speed, FlexiLoco's (60 km/h) \[m/s\].
const V0: f64 = 60.0 / 3.6;

#[rustfmt::skip]
pub fn variables() -> Vec<Variable> {
    let (radius, r) = catalogued(&VehicleParams::default(), "geometry.wheelRadius");
    let mut v = Vec::new();
    let omega: Vec<String> = (1..=WHEELSETS).map(|i| format!("wheelset[{i}].omega")).collect();
    for (i, name) in omega.iter().enumerate() {
        v.push(Variable::real(name.clone(), vr::OMEGA + i as u32, "rad/s").input(Start::Real(V0 / r))
            .describe("absolute spin rate of the wheelset (positive rolling forward)"));
    }
    v.push(Variable::real("v", vr::V, "m/s").input(Start::Real(V0)).range(Some(0.5), None)
        .describe("speed of the locomotive along the track (>= 0.5 m/s: slip is relative to it)"));
    v.push(Variable::real("demand", vr::DEMAND, "1").input(Start::Real(0.0)).range(Some(0.0), Some(1.0))
        .describe("traction demand: fraction 0 ... 1 of the available tractive effort"));
    let per = [
        (vr::TORQUE, "wheelset", "torque", "N.m", "traction torque on the wheelset (positive drives forward)"),
        (vr::SLIP, "wheelset", "slip", "1", "longitudinal slip (omega r - v) / v"),
        (vr::REDUCTION, "wheelset", "reduction", "1", "torque reduction of the adhesion control (0 none, 1 all)"),
        (vr::MOTOR_TORQUE, "motor", "torque", "N.m", "shaft torque of the wheelset's motor"),
        (vr::MOTOR_SPEED, "motor", "speed", "rad/s", "shaft speed of the wheelset's motor"),
    ];
    for (base, body, q, unit, text) in per {
        for i in 0..WHEELSETS {
            let om = omega[i as usize].as_str();
            let deps: &[&str] = match q {
                "torque" => &["demand", om],
                "slip" => &["v", om],
                "speed" => &[om],
                _ => &[],
            };
            let name = format!("{body}[{}].{q}", i + 1);
            v.push(Variable::real(name, base + i, unit).output(deps).describe(text));
        }
    }
    let all: Vec<&str> = omega.iter().map(String::as_str).chain(["demand"]).collect();
    v.push(Variable::real("tractiveEffort", vr::EFFORT, "N").output(&all)
        .describe("sum of the wheelset torques over the wheel radius"));
    let param = |name: &str, vr, unit, start, max: f64, text: &str| {
        Variable::real(name, vr, unit).parameter(Variability::Fixed, Start::Real(start))
            .range(Some(0.0), Some(max)).describe(text)
    };
    // Plausible ceilings: the adhesion limit μ = 0.5 of a 160 t four-axle locomotive
    // (785 kN), twice the power of the strongest single-unit locomotives (about 10 MW), a
    // gear ratio above any traction gear's (2 … 7), the efficiency as a fraction, time
    // constants of 100 s, slower than any adhesion control (0.01 … 1 s). Slip (ωr − v)/v has
    // no physical ceiling (a spinning wheel); 100, a wheel turning 101 times faster than it
    // rolls, switches the control off as a threshold no slip reaches.
    let slip = 100.0;
    v.extend([
        param("traction.maxEffort", vr::MAX_EFFORT, "N", 300e3, 8e5,
              "starting tractive effort of the locomotive at the wheel rim (Siemens Vectron AC: 300 kN)"),
        param("traction.power", vr::POWER, "W", 6.4e6, 2e7,
              "power of the locomotive at the wheel rim above the base speed (Vectron AC: 6.4 MW)"),
        param("wheelRadius", vr::WHEEL_RADIUS, "m", r, radius.max,
              "wheel radius (the default vehicle's)"),
        param("gear.ratio", vr::GEAR_RATIO, "1", 4.7, 20.0,
              "motor speed / wheelset speed (4000 1/min at 200 km/h on 1250 mm wheels)"),
        param("gear.efficiency", vr::GEAR_EFFICIENCY, "1", 0.975, 1.0,
              "gear efficiency: wheelset torque = efficiency * ratio * motor torque"),
        param("adhesion.slipThreshold", vr::SLIP_THRESHOLD, "1", 0.03, slip,
              "longitudinal slip at and above which the wheelset's torque is cut entirely"),
        param("adhesion.cutTime", vr::CUT_TIME, "s", 0.05, 100.0, "time constant of the torque cut"),
        param("adhesion.restoreTime", vr::RESTORE_TIME, "s", 0.5, 100.0,
              "time constant of the torque restoration below the threshold"),
        param("adhesion.slipBand", vr::SLIP_BAND, "1", 0.01, slip,
              "width of the slip band below the threshold over which the cut grows from none to all (0: all or nothing at the threshold)"),
    ]);
    v
}
