//! Properties every registered model must have, checked through the `Model` trait alone
//! (no model is named here): declared direct feedthrough covers the real one for random
//! parameter sets, and the biggest step-size change runs on a small thread stack.

use suspension_fmu::fmu::{Causality, Model, VarType};
use suspension_fmu::models::{ModelEntry, MODELS};

/// A small deterministic generator (splitmix64), uniform in [0, 1).
struct Uniform(u64);

impl Uniform {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Start values with every positive real parameter scaled by 0.5 .. 2 and every damping
/// that starts at 0 (tire dampers) set to 0 .. 500, so that feedthrough through the tire
/// dampers shows up.
fn random_parameters(entry: &ModelEntry, rng: &mut Uniform) -> Vec<f64> {
    let mut values = entry.spec.start_values();
    for (value, v) in values.iter_mut().zip(entry.spec.variables) {
        if v.causality != Causality::Parameter || v.var_type != VarType::Real {
            continue;
        }
        if *value > 0.0 {
            *value *= 0.5 + 1.5 * rng.next();
        } else if v.name.starts_with("Bt") {
            *value = 500.0 * rng.next();
        }
    }
    values
}

fn indices(entry: &ModelEntry, causality: Causality) -> Vec<usize> {
    (0..entry.spec.variables.len())
        .filter(|&i| entry.spec.variables[i].causality == causality)
        .collect()
}

#[test]
fn declared_dependencies_cover_the_real_feedthrough() {
    let mut rng = Uniform(2026);
    for entry in MODELS {
        let spec = entry.spec;
        let (inputs, outputs) = (
            indices(entry, Causality::Input),
            indices(entry, Causality::Output),
        );
        let mut seen = vec![vec![false; spec.variables.len()]; spec.variables.len()];
        let switches: Vec<usize> = (0..spec.variables.len())
            .filter(|&i| {
                let v = &spec.variables[i];
                v.causality == Causality::Parameter && v.var_type == VarType::Boolean
            })
            .collect();
        for round in 0..20 {
            let mut values = random_parameters(entry, &mut rng);
            // The second half with one switch on at a time (what a switch brings, the
            // damper commands of semi_active, must be declared too).
            if round >= 10 && !switches.is_empty() {
                values[switches[round % switches.len()]] = 1.0;
            }
            for &i in &inputs {
                values[i] = match spec.variables[i].unit {
                    // A damper command inside the semi-active bounds, where it acts.
                    Some("N.s/m") => 1000.0 + 1000.0 * rng.next(),
                    _ => 0.02 * (rng.next() - 0.5),
                };
            }
            let mut slopes = vec![0.0; values.len()];
            let mut model = (entry.create)();
            model
                .initialize(&mut values, 0.0)
                .unwrap_or_else(|e| panic!("{}: random parameters refused: {e}", spec.model_name));
            model.do_step(&values, &slopes, 0.0, 0.013).expect("step");
            model.update_outputs(&mut values, &slopes);
            let base = values.clone();
            for &input in &inputs {
                for through_slope in [false, true] {
                    let mut probe = base.clone();
                    if through_slope {
                        slopes[input] = 0.7;
                    } else {
                        probe[input] += 0.37;
                    }
                    model.update_outputs(&mut probe, &slopes);
                    slopes[input] = 0.0;
                    for &output in &outputs {
                        if probe[output] != base[output] {
                            seen[output][input] = true;
                            let declared = spec.variables[output].depends_on_inputs;
                            assert!(
                                declared.contains(&input),
                                "{}: {} moves with {}{} at once, but does not declare it",
                                spec.model_name,
                                spec.variables[output].name,
                                spec.variables[input].name,
                                if through_slope { "'" } else { "" }
                            );
                        }
                    }
                }
            }
        }
        // And nothing is declared that never acts: the declarations tell the truth.
        for &output in &outputs {
            for &input in spec.variables[output].depends_on_inputs {
                assert!(
                    seen[output][input],
                    "{}: {} declares {} but never depends on it directly",
                    spec.model_name, spec.variables[output].name, spec.variables[input].name
                );
            }
        }
    }
}

/// Every model through initialization and steps of five new step sizes with input
/// slopes (the largest Van Loan exponential each) on a thread with this stack.
fn exercise_on_a_small_stack(stack: usize) {
    let worker = std::thread::Builder::new()
        .stack_size(stack)
        .spawn(|| {
            for entry in MODELS {
                let mut values = entry.spec.start_values();
                let mut slopes = vec![0.0; values.len()];
                for i in indices(entry, Causality::Input) {
                    slopes[i] = 0.1;
                }
                let mut model: Box<dyn Model> = (entry.create)();
                model.initialize(&mut values, 0.0).expect("defaults");
                let mut t = 0.0;
                for h in [1e-3, 2e-3, 5e-3, 1e-2, 3e-2] {
                    model.do_step(&values, &slopes, t, h).expect("step");
                    model.update_outputs(&mut values, &slopes);
                    t += h;
                }
                let mut derivatives = vec![0.0; values.len()];
                model
                    .output_derivatives(&values, &slopes, &mut derivatives)
                    .expect("derivatives");
                let state = model.save_state();
                model.restore_state(&values, &state).expect("restore");
            }
        })
        .expect("spawn");
    assert!(worker.join().is_ok());
}

#[test]
fn the_biggest_step_size_change_runs_on_a_64_kib_stack() {
    exercise_on_a_small_stack(64 * 1024);
}
