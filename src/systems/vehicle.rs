//! Vehicle: the FullCar cut at its suspension mounts. VehicleRoad feeds four Corners,
//! the Corners push the Body, the Body moves the mounts. Every parameter is bound to
//! FullCar's default, so the system equals FullCar with its anti-roll bars off
//! (Karb_f = Karb_r = 0). FullCarOnRoad is that reference: the same road driving the
//! whole FullCar.

use super::{Component, Connection, System};
use crate::fmu::{DefaultExperiment, ModelSpec};
use crate::models::vehicle_road::FLAT;
use crate::models::{body, corner, full_car, vehicle_road};
use crate::vehicle::road_profiles::parameters::BUMP;

/// The corners, their FullCar suffix and axle.
pub const CORNERS: [(&str, &str); 4] = [("fl", "_f"), ("fr", "_f"), ("rl", "_r"), ("rr", "_r")];

/// The start value of FullCar's parameter `name` (0 for a name it does not have: the
/// system's check and the tests catch that).
fn full_car(name: &str) -> f64 {
    start(&full_car::SPEC, name)
}

fn start(spec: &ModelSpec, name: &str) -> f64 {
    spec.variables
        .iter()
        .find(|v| v.name == name)
        .and_then(|v| v.start)
        .unwrap_or(0.0)
}

fn connect(from: &str, output: &'static str, to: &str, input: &'static str) -> Connection {
    Connection {
        from: (from.to_string(), output),
        to: (to.to_string(), input),
    }
}

/// The instance name of the corner `suffix` (fl, fr, rl, rr).
pub fn corner_name(suffix: &str) -> String {
    format!("Corner_{suffix}")
}

/// The road both systems share: a one-sided bump under FullCar's wheelbase.
fn road() -> Component {
    Component {
        name: "Road".to_string(),
        model: &vehicle_road::SPEC,
        parameters: vec![
            ("profile", f64::from(BUMP)),
            ("right_track", f64::from(FLAT)),
            ("wheelbase", full_car("a") + full_car("b")),
        ],
    }
}

const DEFAULT_EXPERIMENT: DefaultExperiment = DefaultExperiment {
    start_time: 0.0,
    stop_time: 3.0,
    step_size: 1e-3,
};

pub fn vehicle() -> System {
    let body_parameters = [
        "Ms", "Ixx", "Iyy", "a", "b", "tw_f", "tw_r", "x_seat", "y_seat",
    ];
    let mut components = vec![road()];
    let mut connections = Vec::new();
    for (corner, axle) in CORNERS {
        let name = corner_name(corner);
        let parameters = ["Mu", "Ks", "Bs", "Kt", "Bt"]
            .into_iter()
            .map(|p| (p, full_car(&format!("{p}{axle}"))))
            .collect();
        components.push(Component {
            name: name.clone(),
            model: &corner::SPEC,
            parameters,
        });
        let [zr, z_mount, v_mount, force] = corner_variables(corner);
        connections.push(connect("Road", zr, &name, "zr"));
        connections.push(connect("Body", z_mount, &name, "z_mount"));
        connections.push(connect("Body", v_mount, &name, "v_mount"));
        connections.push(connect(&name, "F_mount", "Body", force));
    }
    components.push(Component {
        name: "Body".to_string(),
        model: &body::SPEC,
        parameters: body_parameters
            .into_iter()
            .map(|p| (p, full_car(p)))
            .collect(),
    });
    System {
        name: "Vehicle",
        description: "FullCar cut at its suspension mounts: VehicleRoad, four Corners and the Body (FullCar with Karb = 0); a one-sided bump by default",
        components,
        connections,
        default_experiment: DEFAULT_EXPERIMENT,
    }
}

/// VehicleRoad driving the whole FullCar (its defaults, anti-roll bars included).
pub fn full_car_on_road() -> System {
    let car = Component {
        name: "FullCar".to_string(),
        model: &full_car::SPEC,
        parameters: Vec::new(),
    };
    let connections = CORNERS
        .iter()
        .map(|(corner, _)| {
            let [zr, ..] = corner_variables(corner);
            connect("Road", zr, "FullCar", zr)
        })
        .collect();
    System {
        name: "FullCarOnRoad",
        description: "VehicleRoad driving FullCar: the whole vehicle the Vehicle system is cut from; a one-sided bump by default",
        components: vec![road(), car],
        connections,
        default_experiment: DEFAULT_EXPERIMENT,
    }
}

/// The road, mount and force variables of one corner (their names are static in the
/// models' tables).
fn corner_variables(corner: &str) -> [&'static str; 4] {
    let name = |prefix: &str, spec: &'static ModelSpec| {
        let wanted = format!("{prefix}{corner}");
        spec.variables
            .iter()
            .find(|v| v.name == wanted)
            .map_or("", |v| v.name)
    };
    [
        name("zr_", &vehicle_road::SPEC),
        name("z_mount_", &body::SPEC),
        name("v_mount_", &body::SPEC),
        name("F_", &body::SPEC),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_vehicle_is_consistent_and_binds_full_car_values() {
        let system = vehicle();
        assert_eq!(system.check(), Ok(()));
        assert_eq!(system.connections.len(), 16);
        let front = system.component("Corner_fl").expect("front left corner");
        assert!(front.parameters.contains(&("Ks", 18000.0)));
        let rear = system.component("Corner_rr").expect("rear right corner");
        assert!(rear.parameters.contains(&("Bs", 1400.0)));
        let road = system.component("Road").expect("road");
        assert!(road.parameters.contains(&("wheelbase", 1.2 + 1.4)));
        let whole = full_car_on_road();
        assert_eq!(whole.check(), Ok(()));
        assert_eq!(whole.connections.len(), 4);
    }

    #[test]
    fn a_broken_system_is_refused_by_name() {
        let mut system = vehicle();
        system.connections[0].to.1 = "zu";
        assert!(system
            .check()
            .expect_err("refused")
            .contains("Corner_fl.zu"));
        let mut system = vehicle();
        let duplicate = system.connections[0].clone();
        system.connections.push(duplicate);
        assert!(system.check().expect_err("refused").contains("fed twice"));
        let mut system = vehicle();
        system.components[1].parameters.push(("zu", 1.0));
        assert!(system
            .check()
            .expect_err("refused")
            .contains("Corner_fl.zu"));
    }
}
