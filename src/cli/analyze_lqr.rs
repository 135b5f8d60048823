//! `suspension analyze --lqr [--q-travel Q] [--q-tire Q] [--r-force R] [--param ...]
//! [--json]`: the LQR gains of the active quarter car ([`crate::analysis::lqr`]), ready
//! for Controller.fmu's law 7, with the closed loop's eigenvalues.

use super::analyze::number;
use super::CliError;
use crate::analysis::lqr::{regulator, Regulator, Weights, STATE};
use crate::models::quarter_car::equations::Parameters;
use nalgebra::DMatrix;
use serde_json::{json, Value};
use std::fmt::Write as _;

/// The weight options and their slots in [`Weights`].
const WEIGHTS: [&str; 3] = ["--q-travel", "--q-tire", "--r-force"];

/// The options [`take_lqr`] takes.
pub(super) const OPTIONS: [&str; 4] = ["--lqr", "--q-travel", "--q-tire", "--r-force"];

/// Take `--lqr` and the weights out of the arguments: `None` when `--lqr` is absent
/// (a weight without it is refused).
pub(super) fn take_lqr(args: &[String]) -> Result<(Option<Weights>, Vec<String>), CliError> {
    let mut rest = Vec::new();
    let mut lqr = false;
    let mut weights = Weights::default();
    let mut given: Vec<&str> = Vec::new();
    let mut iter = args.iter();
    while let Some(arg) = iter.next() {
        if arg == "--lqr" {
            if lqr {
                return Err(CliError::usage("--lqr given twice"));
            }
            lqr = true;
            continue;
        }
        let Some(&option) = WEIGHTS.iter().find(|&&w| w == arg) else {
            rest.push(arg.clone());
            continue;
        };
        if given.contains(&option) {
            return Err(CliError::usage(format!("{option} given twice")));
        }
        given.push(option);
        let text = iter
            .next()
            .ok_or_else(|| CliError::usage(format!("{option} needs a value")))?;
        let value = number(option, text)?;
        if value < 0.0 {
            return Err(CliError::usage(format!("{option}: {value} must be >= 0")));
        }
        match option {
            "--q-travel" => weights.travel = value,
            "--q-tire" => weights.tire = value,
            _ => weights.force = value,
        }
    }
    match (lqr, given.first()) {
        (false, Some(option)) => Err(CliError::usage(format!("{option} needs --lqr"))),
        (false, None) => Ok((None, rest)),
        (true, _) => Ok((Some(weights), rest)),
    }
}

fn matrix(m: &DMatrix<f64>) -> Value {
    json!((0..m.nrows())
        .map(|i| m.row(i).iter().copied().collect::<Vec<f64>>())
        .collect::<Vec<_>>())
}

fn to_json(p: &Parameters, w: &Weights, reg: &Regulator) -> Value {
    json!({
        "model": "QuarterCar",
        "parameters": {"Ms": p.ms, "Mu": p.mu, "Ks": p.ks, "Bs": p.bs, "Kt": p.kt, "Bt": p.bt},
        "weights": {"q_travel": w.travel, "q_tire": w.tire, "r_force": w.force},
        "state": STATE,
        "A": matrix(&reg.a),
        "B": reg.b.iter().copied().collect::<Vec<f64>>(),
        "G": reg.g.iter().copied().collect::<Vec<f64>>(),
        "Q": matrix(&reg.q),
        "N": reg.n.iter().copied().collect::<Vec<f64>>(),
        "R": reg.r,
        "P": matrix(&reg.p),
        "gains": {
            "K_susp_defl": reg.gains[0], "K_vs": reg.gains[1],
            "K_tire_defl": reg.gains[2], "K_vu": reg.gains[3],
        },
        "closed_loop_eigenvalues": reg.closed_loop.iter().map(|l| [l.re, l.im]).collect::<Vec<_>>(),
        "iterations": reg.iterations,
        "riccati_residual": reg.residual,
    })
}

fn report(p: &Parameters, w: &Weights, reg: &Regulator) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "LQR of the active QuarterCar (Ms {} kg, Mu {} kg, Ks {} N/m, Bs {} N.s/m, Kt {} N/m, Bt {} N.s/m)",
        p.ms, p.mu, p.ks, p.bs, p.kt, p.bt
    );
    let _ = writeln!(
        out,
        "minimising the integral of acc_s^2 + {} susp_defl^2 + {} tire_defl^2 + {} Fa^2\n",
        w.travel, w.tire, w.force
    );
    let _ = writeln!(out, "Fa = -K x, x = (susp_defl, vs, tire_defl, vu):");
    for (name, k) in ["K_susp_defl", "K_vs", "K_tire_defl", "K_vu"]
        .iter()
        .zip(reg.gains)
    {
        let _ = writeln!(out, "  {name:<12} {k:.9e}");
    }
    let _ = writeln!(out, "\nclosed-loop eigenvalues of A - B K:");
    for l in &reg.closed_loop {
        let _ = writeln!(out, "  {:.6e} {:+.6e}i", l.re, l.im);
    }
    let _ = writeln!(
        out,
        "\nNewton-Kleinman: {} iterations, Riccati residual {:.1e} of its terms",
        reg.iterations, reg.residual
    );
    let _ = writeln!(
        out,
        "\nController.fmu: law=7 K_susp_defl={:e} K_vs={:e} K_tire_defl={:e} K_vu={:e}",
        reg.gains[0], reg.gains[1], reg.gains[2], reg.gains[3]
    );
    out
}

/// The regulator's report (or JSON) for these parameters and weights.
pub(super) fn analyze(p: &Parameters, w: &Weights, json: bool) -> Result<String, CliError> {
    let reg = regulator(p, w).map_err(|e| CliError::usage(format!("--lqr: {e}")))?;
    if json {
        let mut text = serde_json::to_string_pretty(&to_json(p, w, &reg))
            .map_err(|e| CliError::usage(format!("cannot write JSON: {e}")))?;
        text.push('\n');
        return Ok(text);
    }
    Ok(report(p, w, &reg))
}
