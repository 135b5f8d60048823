//! The design explorer's binding: each function takes the page's request as JSON text
//! and returns JSON text, so the JavaScript side needs no generated types and the
//! arithmetic stays the crate's own ([`lab`]). An error is `{"error": ..., "parameter":
//! ...}`, never a panic across the boundary (the wasm32 target aborts on panic, so
//! [`lab`] returns errors instead).

pub mod lab;

use wasm_bindgen::prelude::*;

/// The models the page offers, with their parameters and where the papers put them.
#[wasm_bindgen]
pub fn catalogue() -> String {
    lab::reply(Ok(lab::catalogue()))
}

/// `suspension analyze --json` for `params` (a JSON object of name: value).
#[wasm_bindgen]
pub fn analyze(model: &str, params: &str) -> String {
    lab::reply(lab::parameters(params).and_then(|p| lab::analyze(model, &p)))
}

/// `suspension analyze --road iso:CLASS --speed SPEED --json`.
#[wasm_bindgen]
pub fn random_road(model: &str, params: &str, class: &str, speed: f64) -> String {
    lab::reply(lab::parameters(params).and_then(|p| lab::random_road(model, &p, class, speed)))
}

/// Every transfer function's magnitude at `points` log-spaced frequencies.
#[wasm_bindgen]
pub fn frequency_response(
    model: &str,
    params: &str,
    fmin: f64,
    fmax: f64,
    points: usize,
) -> String {
    lab::reply(
        lab::parameters(params)
            .and_then(|p| lab::frequency_response(model, &p, fmin, fmax, points)),
    )
}

/// The bump (`kind` "bump") or step ("step") response of body, wheel, travel, tire force.
#[wasm_bindgen]
pub fn response(model: &str, params: &str, kind: &str) -> String {
    lab::reply(lab::parameters(params).and_then(|p| lab::response(model, &p, kind)))
}

/// Comfort and road holding on a grid of two parameters around the design.
#[wasm_bindgen]
pub fn carpet(model: &str, params: &str, x: &str, y: &str, class: &str, speed: f64) -> String {
    lab::reply(lab::parameters(params).and_then(|p| lab::carpet(model, &p, x, y, class, speed)))
}

/// One experiment (A..D) of paper 2's Table 1 on the rig, for its three body masses.
#[wasm_bindgen]
pub fn table1(params: &str, experiment: &str) -> String {
    lab::reply(lab::parameters(params).and_then(|p| lab::table1(&p, experiment)))
}
