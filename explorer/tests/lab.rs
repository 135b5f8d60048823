//! The explorer's computations natively: refusals name their parameter, the framed
//! carpet cell is the design, the responses and gains meet their closed forms, and
//! Table 1 on the rig keeps paper 2's trend.

use explorer::lab::{self, Refusal};

fn params(pairs: &[(&str, f64)]) -> Vec<(String, f64)> {
    pairs.iter().map(|(n, v)| (n.to_string(), *v)).collect()
}

#[test]
fn refusals_name_the_parameter() {
    assert_eq!(
        lab::parameters("{\"Ms\": \"heavy\"}")
            .unwrap_err()
            .parameter
            .as_deref(),
        Some("Ms")
    );
    assert!(lab::parameters("[1, 2]").unwrap_err().parameter.is_none());
    let negative = lab::analyze("QuarterCar", &params(&[("Ms", -250.0)])).unwrap_err();
    assert_eq!(negative.parameter.as_deref(), Some("Ms"), "{negative:?}");
    let zero = lab::analyze("QuarterCar", &params(&[("Ks", 0.0)])).unwrap_err();
    assert_eq!(zero.parameter.as_deref(), Some("Ks"), "{zero:?}");
    let unknown: Refusal = lab::analyze("Bicycle", &[]).unwrap_err();
    assert_eq!(unknown.parameter.as_deref(), Some("model"));
    let reply = lab::reply(Err(zero));
    assert!(
        reply.contains("\"parameter\":\"Ks\"") && reply.contains("\"error\""),
        "{reply}"
    );
}

#[test]
fn the_carpets_middle_cell_is_the_design() {
    let design = params(&[("Ms", 300.0), ("Ks", 20000.0)]);
    let carpet = lab::carpet("QuarterCar", &design, "Ks", "Bs", "C", 20.0).expect("carpet");
    let alone = lab::random_road("QuarterCar", &design, "C", 20.0).expect("road");
    assert_eq!(carpet["comfort"][2][2], alone["comfort"]["rms"]);
    assert_eq!(carpet["tire_force"][2][2], alone["rms"]["tire_force"]);
    assert_eq!(carpet["xs"][2].as_f64(), Some(20000.0));
    assert_eq!(carpet["ys"][2].as_f64(), Some(1500.0));
    // A softer spring is more comfortable on a random road.
    assert!(carpet["comfort"][2][0].as_f64() < carpet["comfort"][2][2].as_f64());
}

#[test]
fn the_responses_are_the_same_bits_with_the_running_figures_on() {
    for model in ["QuarterCar", "HalfCar"] {
        let on = params(&[("statistics", 1.0), ("comfort_filter", 1.0)]);
        let with = lab::response(model, &on, "bump").expect("with the figures");
        let without = lab::response(model, &[], "bump").expect("without them");
        assert_eq!(with, without, "{model}");
    }
}

#[test]
fn the_body_follows_the_road_at_low_frequency_and_settles_after_the_bump() {
    let gain = lab::frequency_response("QuarterCar", &[], 0.001, 50.0, 50).expect("gain");
    let zs = gain["transfer_functions"]
        .as_array()
        .and_then(|t| t.iter().find(|f| f["name"] == "zs/zr"))
        .expect("zs/zr");
    assert!((zs["magnitude"][0].as_f64().expect("number") - 1.0).abs() < 1e-6);
    let bump = lab::response("QuarterCar", &[], "bump").expect("bump");
    let body: Vec<f64> =
        serde_json::from_value(bump["series"][0]["values"].clone()).expect("values");
    assert_eq!(body.len(), 1501);
    assert!(body.iter().copied().fold(0.0, f64::max) > 0.01);
    assert!(body.last().expect("a value").abs() < 1e-3);
    let step = lab::response("QuarterCar", &[], "step").expect("step");
    let end: f64 = step["series"][0]["values"][1500].as_f64().expect("number");
    assert!(
        (end - 0.05).abs() < 1e-3,
        "the body settles on the 5 cm step: {end}"
    );
    assert!(lab::response("QuarterCar", &[], "jump").is_err());
}

#[test]
fn table_1_on_the_rig_peaks_lower_for_heavier_bodies() {
    let c = lab::table1(&[], "C").expect("C");
    let peaks: Vec<f64> = (0..3)
        .map(|i| c["runs"][i]["peak"].as_f64().expect("peak"))
        .collect();
    assert!(peaks[0] > peaks[1] && peaks[1] > peaks[2], "{peaks:?}");
    assert_eq!(
        lab::table1(&params(&[("Ms", 5.0)]), "C")
            .unwrap_err()
            .parameter
            .as_deref(),
        Some("Ms")
    );
    assert!(lab::table1(&[], "E").is_err());
    let rig = lab::response("Rig", &[], "step").expect("rig");
    assert_eq!(rig["series"][3]["name"], "z_plate");
}
