//! Throughput of `suspension sweep`: the default QuarterCar's exact random-road figures
//! (the Lyapunov equation of the plant with its Wk weighting, 12 states) for a grid of
//! about 10^5 designs of Ks and Bs, on one thread and on all of them.
//!
//! `cargo bench --bench sweep` prints designs per second and the ratio. Nothing is
//! asserted.

use std::time::Instant;
use suspension_fmu::analysis::random_road::velocity_intensity;
use suspension_fmu::analysis::sweep::{designs, figures, linspace, run, Axis};
use suspension_fmu::models::find;

fn main() {
    let Some(entry) = find("QuarterCar") else {
        eprintln!("sweep bench: no QuarterCar");
        return;
    };
    let Some(realise) = entry.realise else {
        eprintln!("sweep bench: QuarterCar is not linear");
        return;
    };
    let spec = entry.spec;
    let vr = |name: &str| spec.variables.iter().position(|v| v.name == name);
    let (Some(ks), Some(bs)) = (vr("Ks"), vr("Bs")) else {
        eprintln!("sweep bench: no Ks or Bs");
        return;
    };
    let axes = [
        Axis {
            vr: ks,
            values: linspace(10000.0, 40000.0, 316),
        },
        Axis {
            vr: bs,
            values: linspace(500.0, 5000.0, 317),
        },
    ];
    let rows: Vec<usize> = figures(spec).into_iter().map(|(_, r)| r).collect();
    let base = spec.start_values();
    let q = velocity_intensity(256e-6, 20.0);
    let count = designs(&axes);
    let mut rates = Vec::new();
    for threads in [1, 0] {
        let pool = match rayon::ThreadPoolBuilder::new().num_threads(threads).build() {
            Ok(pool) => pool,
            Err(e) => {
                eprintln!("sweep bench: {e}");
                return;
            }
        };
        let started = Instant::now();
        let result = pool.install(|| run(spec, realise, &base, &axes, &rows, q, 20.0));
        let seconds = started.elapsed().as_secs_f64();
        if let Err((index, e)) = result {
            eprintln!("sweep bench: design {index}: {e}");
            return;
        }
        let rate = count as f64 / seconds;
        println!(
            "QuarterCar sweep, {count} designs on {} thread(s): {seconds:.2} s, {rate:.0} designs/s, {:.1} us per design",
            pool.current_num_threads(),
            1e6 / rate * pool.current_num_threads() as f64
        );
        rates.push(rate);
    }
    if let [one, all] = rates[..] {
        println!("speed-up on all threads: {:.2}x", all / one);
    }
}
