//! Cost of the FMU's communication cycle and lifecycle, measured through the exported
//! C functions of the built library (loaded with dlopen, as an importer does), beside
//! two references: the arithmetic floor of one step and classic RK4 at equal accuracy.
//!
//! `cargo bench --bench fmi_cycle` prints every figure (median ns with the
//! interquartile range over 15 samples) and the ratios. Nothing is asserted.

use std::ffi::{c_char, c_int, c_uint, c_void, CString};
use std::hint::black_box;
use std::time::Instant;
use suspension_fmu::fmu::{Capability, Causality};
use suspension_fmu::models::quarter_car::equations::Parameters;
use suspension_fmu::models::quarter_car::ENTRY;
use suspension_fmu::models::{find, ModelEntry};

type Component = *mut c_void;
type Instantiate = unsafe extern "C" fn(
    *const c_char,
    c_int,
    *const c_char,
    *const c_char,
    *const c_void,
    c_int,
    c_int,
) -> Component;
type Setup = unsafe extern "C" fn(Component, c_int, f64, f64, c_int, f64) -> c_int;
type Unary = unsafe extern "C" fn(Component) -> c_int;
type Free = unsafe extern "C" fn(Component);
type GetSetReal = unsafe extern "C" fn(Component, *const c_uint, usize, *mut f64) -> c_int;
type DoStep = unsafe extern "C" fn(Component, f64, f64, c_int) -> c_int;
type SetInteger = unsafe extern "C" fn(Component, *const c_uint, usize, *const c_int) -> c_int;
type InputDerivatives =
    unsafe extern "C" fn(Component, *const c_uint, usize, *const c_int, *const f64) -> c_int;

struct Fmu {
    instantiate: Instantiate,
    setup: Setup,
    enter_init: Unary,
    exit_init: Unary,
    free: Free,
    get_real: GetSetReal,
    set_real: GetSetReal,
    do_step: DoStep,
    input_derivatives: InputDerivatives,
    set_boolean: SetInteger,
    guid: CString,
}

fn library_path() -> std::path::PathBuf {
    // target/release/deps/fmi_cycle-* -> target/release/libsuspension_fmu.so
    let exe = std::env::current_exe().expect("bench executable");
    let release = exe
        .parent()
        .and_then(|d| d.parent())
        .expect("target/release");
    release.join(format!("libsuspension_fmu{}", std::env::consts::DLL_SUFFIX))
}

fn load() -> Fmu {
    let guid = CString::new(ENTRY.guid()).expect("guid");
    load_from(&library_path(), guid)
}

/// The FMI 2.0 functions the benchmark calls, from the library at `path`.
fn load_from(path: &std::path::Path, guid: CString) -> Fmu {
    let c_path = CString::new(path.to_string_lossy().into_owned()).expect("path");
    // SAFETY: loading a library and resolving functions with their header types.
    unsafe {
        let handle = libc::dlopen(c_path.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL);
        assert!(!handle.is_null(), "cannot dlopen {path:?}");
        let sym = |name: &str| {
            let name = CString::new(name).expect("name");
            let p = libc::dlsym(handle, name.as_ptr());
            assert!(!p.is_null(), "missing {name:?}");
            p
        };
        Fmu {
            instantiate: std::mem::transmute::<*mut c_void, Instantiate>(sym("fmi2Instantiate")),
            setup: std::mem::transmute::<*mut c_void, Setup>(sym("fmi2SetupExperiment")),
            enter_init: std::mem::transmute::<*mut c_void, Unary>(sym(
                "fmi2EnterInitializationMode",
            )),
            exit_init: std::mem::transmute::<*mut c_void, Unary>(sym("fmi2ExitInitializationMode")),
            free: std::mem::transmute::<*mut c_void, Free>(sym("fmi2FreeInstance")),
            get_real: std::mem::transmute::<*mut c_void, GetSetReal>(sym("fmi2GetReal")),
            set_real: std::mem::transmute::<*mut c_void, GetSetReal>(sym("fmi2SetReal")),
            do_step: std::mem::transmute::<*mut c_void, DoStep>(sym("fmi2DoStep")),
            input_derivatives: std::mem::transmute::<*mut c_void, InputDerivatives>(sym(
                "fmi2SetRealInputDerivatives",
            )),
            set_boolean: std::mem::transmute::<*mut c_void, SetInteger>(sym("fmi2SetBoolean")),
            guid,
        }
    }
}

/// The forward-Euler C FMU of `benches/euler_fmu.c`, compiled now with the system's C
/// compiler (`CC`, else `cc`) next to our library; `None` (with the reason printed)
/// when there is no compiler.
fn euler_fmu() -> Option<Fmu> {
    let source = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("benches/euler_fmu.c");
    let out = library_path().with_file_name(format!(
        "libbench_euler_fmu{}",
        std::env::consts::DLL_SUFFIX
    ));
    let compiler = std::env::var("CC").unwrap_or_else(|_| "cc".to_string());
    let built = std::process::Command::new(&compiler)
        .args(["-O2", "-shared", "-fPIC", "-o"])
        .arg(&out)
        .arg(&source)
        .status();
    match built {
        Ok(status) if status.success() => Some(load_from(&out, CString::default())),
        Ok(status) => {
            println!("C forward-Euler FMU: not built ({compiler} exited with {status})");
            None
        }
        Err(e) => {
            println!("C forward-Euler FMU: not built ({compiler}: {e})");
            None
        }
    }
}

const INPUTS: [c_uint; 2] = [10, 11];
const OUTPUTS: [c_uint; 10] = [12, 13, 14, 15, 16, 17, 18, 19, 20, 21];

impl Fmu {
    fn ready(&self) -> Component {
        self.ready_model(&self.guid)
    }

    /// A fresh initialized instance of the model with this GUID.
    fn ready_model(&self, guid: &CString) -> Component {
        // SAFETY: valid arguments for a fresh instance; NULL callbacks are tolerated.
        unsafe {
            let c = (self.instantiate)(
                c"bench".as_ptr(),
                1,
                guid.as_ptr(),
                std::ptr::null(),
                std::ptr::null(),
                0,
                0,
            );
            assert!(!c.is_null());
            (self.setup)(c, 0, 0.0, 0.0, 0, 0.0);
            (self.enter_init)(c);
            (self.exit_init)(c);
            c
        }
    }

    /// A fresh initialized QuarterCar with the Boolean parameters `flags` set to
    /// `values` in initialization mode.
    fn ready_with(&self, flags: &[c_uint], values: &[c_int]) -> Component {
        self.ready_model_with(&self.guid, flags, values)
    }

    /// A fresh initialized instance of the model with this GUID, with the Boolean
    /// parameters `flags` set to `values` in initialization mode.
    fn ready_model_with(&self, guid: &CString, flags: &[c_uint], values: &[c_int]) -> Component {
        // SAFETY: a fresh instance; the arrays match their lengths.
        unsafe {
            let c = (self.instantiate)(
                c"bench".as_ptr(),
                1,
                guid.as_ptr(),
                std::ptr::null(),
                std::ptr::null(),
                0,
                0,
            );
            assert!(!c.is_null());
            (self.setup)(c, 0, 0.0, 0.0, 0, 0.0);
            (self.enter_init)(c);
            (self.set_boolean)(c, flags.as_ptr(), flags.len(), values.as_ptr());
            (self.exit_init)(c);
            c
        }
    }

    /// The median cost of `cycle` on the live instance `c`, which is freed after.
    fn cycle_cost(&self, c: Component, h: f64, label: &str) -> f64 {
        let mut out = [0.0; 10];
        let mut t = 0.0;
        let cost = report(
            label,
            measure(200_000, |n| {
                for k in 0..n {
                    self.cycle(c, t, h, 0.01 * (k % 7) as f64, &mut out);
                    t += h;
                }
                black_box(&out);
            }),
        );
        // SAFETY: c is live and not used afterwards.
        unsafe { (self.free)(c) };
        cost
    }

    /// One communication cycle: set zr and Fa, step, read all ten outputs.
    #[inline(always)]
    fn cycle(&self, c: Component, t: f64, h: f64, zr: f64, out: &mut [f64; 10]) {
        let u = [zr, 0.0];
        // SAFETY: c is a live, initialized instance; arrays match their lengths.
        unsafe {
            (self.set_real)(c, INPUTS.as_ptr(), 2, u.as_ptr() as *mut f64);
            (self.do_step)(c, t, h, 1);
            (self.get_real)(c, OUTPUTS.as_ptr(), 10, out.as_mut_ptr());
        }
    }
}

/// Median and interquartile range of `samples` runs of `inner` operations, in ns/op.
fn measure(inner: usize, mut run: impl FnMut(usize)) -> (f64, f64, f64) {
    run(inner); // warm-up
    let mut per_op: Vec<f64> = (0..15)
        .map(|_| {
            let start = Instant::now();
            run(inner);
            start.elapsed().as_nanos() as f64 / inner as f64
        })
        .collect();
    per_op.sort_by(f64::total_cmp);
    (per_op[7], per_op[3], per_op[11])
}

fn report(name: &str, (median, q1, q3): (f64, f64, f64)) -> f64 {
    println!("{name:<58} {median:>10.1} ns   (IQR {q1:.1} .. {q3:.1})");
    median
}

#[inline(never)]
extern "C" fn empty_call(state: *mut c_void) -> c_int {
    black_box(state);
    0
}

/// The plainest code a cycle of a linear plant needs: one empty extern "C" call per FMI
/// call of the cycle (SetReal, DoStep, GetReal), x = [Phi G0] (x, u) and y = [C D] (x, u)
/// as dense products of the plant's sizes, and with `outer` > 0 the rank-one update of
/// an outer x outer sum: the least a step of the running statistics adds.
struct Floor {
    states: usize,
    width: usize,
    step_rows: Vec<f64>,
    output_rows: Vec<f64>,
    z: Vec<f64>,
    next: Vec<f64>,
    y: Vec<f64>,
    sum: Vec<f64>,
    outer: usize,
}

impl Floor {
    fn new(states: usize, inputs: usize, outputs: usize, outer: usize) -> Self {
        let width = states + inputs;
        Floor {
            states,
            width,
            step_rows: vec![0.001; states * width],
            output_rows: vec![0.001; outputs * width],
            z: vec![0.0; width.max(outer)],
            next: vec![0.0; states],
            y: vec![0.0; outputs],
            sum: vec![0.0; outer * outer],
            outer,
        }
    }

    fn cycle(&mut self, input: f64) {
        let call = black_box(empty_call as extern "C" fn(*mut c_void) -> c_int);
        let width = self.width.max(1);
        call(self.z.as_mut_ptr().cast());
        if let Some(first) = self.z.get_mut(self.states) {
            *first = input;
        }
        call(self.next.as_mut_ptr().cast());
        if self.outer > 0 {
            let w = &self.z[..self.outer];
            for (column, wj) in self.sum.chunks_exact_mut(self.outer).zip(w) {
                for (o, wi) in column.iter_mut().zip(w) {
                    *o += wi * wj;
                }
            }
        }
        for (out, row) in self.next.iter_mut().zip(self.step_rows.chunks_exact(width)) {
            *out = row.iter().zip(&self.z).map(|(a, b)| a * b).sum();
        }
        self.z[..self.states].copy_from_slice(&self.next);
        for (out, row) in self.y.iter_mut().zip(self.output_rows.chunks_exact(width)) {
            *out = row.iter().zip(&self.z).map(|(a, b)| a * b).sum();
        }
        call(self.y.as_mut_ptr().cast());
    }

    fn measure(&mut self) -> (f64, f64, f64) {
        let result = measure(200_000, |count| {
            for k in 0..count {
                self.cycle(0.01 * (k % 7) as f64);
            }
        });
        black_box(&self.y);
        result
    }
}

/// Classic RK4 of the quarter car in physical states (zs, zu, vs, vu), zero-order hold.
#[allow(clippy::needless_range_loop)]
fn rk4_step(p: &Parameters, x: &mut [f64; 4], zr: f64, fa: f64, h: f64, substeps: usize) {
    let f = |x: &[f64; 4]| {
        let susp = p.ks * (x[1] - x[0]) + p.bs * (x[3] - x[2]);
        let tire = p.kt * (zr - x[1]) - p.bt * x[3];
        [x[2], x[3], (susp + fa) / p.ms, (tire - susp - fa) / p.mu]
    };
    let dt = h / substeps as f64;
    for _ in 0..substeps {
        let add = |a: &[f64; 4], k: &[f64; 4], s: f64| {
            [
                a[0] + s * k[0],
                a[1] + s * k[1],
                a[2] + s * k[2],
                a[3] + s * k[3],
            ]
        };
        let k1 = f(x);
        let k2 = f(&add(x, &k1, dt / 2.0));
        let k3 = f(&add(x, &k2, dt / 2.0));
        let k4 = f(&add(x, &k3, dt));
        for i in 0..4 {
            x[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
    }
}

/// The road-step scenario: 5 cm at 0.5 s, 5 s at h = 1 ms.
fn road(k: usize, h: f64) -> f64 {
    if k as f64 * h >= 0.5 - 1e-12 {
        0.05
    } else {
        0.0
    }
}

fn rk4_error(p: &Parameters, exact: &[[f64; 4]], h: f64, substeps: usize) -> f64 {
    let mut x = [0.0; 4];
    let mut worst = [0.0f64; 4];
    let mut peak = [0.0f64; 4];
    for (k, reference) in exact.iter().enumerate() {
        rk4_step(p, &mut x, road(k, h), 0.0, h, substeps);
        for i in 0..4 {
            worst[i] = worst[i].max((x[i] - reference[i]).abs());
            peak[i] = peak[i].max(reference[i].abs());
        }
    }
    (0..4).map(|i| worst[i] / peak[i]).fold(0.0, f64::max)
}

/// The bytes malloc has handed out and not taken back (glibc's mallinfo2): what
/// instances hold, whatever the heap kept from earlier frees.
fn heap_bytes() -> f64 {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    {
        // SAFETY: mallinfo2 only reads the allocator's counters.
        unsafe { libc::mallinfo2().uordblks as f64 }
    }
    #[cfg(not(all(target_os = "linux", target_env = "gnu")))]
    {
        rss_kib() * 1024.0
    }
}

fn rss_kib() -> f64 {
    let status = std::fs::read_to_string("/proc/self/statm").unwrap_or_default();
    let pages: f64 = status
        .split_whitespace()
        .nth(1)
        .and_then(|v| v.parse().ok())
        .unwrap_or(0.0);
    pages * 4.0
}

fn main() {
    let fmu = load();
    let h = 1e-3;
    println!(
        "suspension-fmu benchmark: {} (nproc {})",
        cpu_model(),
        std::thread::available_parallelism().map_or(0, |n| n.get())
    );
    println!();

    if let Ok(id) = std::env::var("BENCH_PROFILE_MODEL") {
        // For a profiler: nothing but this model's cycle, BENCH_PROFILE_CYCLE times.
        let count = std::env::var("BENCH_PROFILE_CYCLE")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(100_000);
        profile_model(&fmu, &id, h, count);
        return;
    }
    if let Ok(only) = std::env::var("BENCH_MODELS") {
        // A quick look while working: only these models' rows (comma-separated ids).
        for id in only.split(',') {
            match find(id) {
                Some(entry) => drop(model_row(&fmu, entry, h)),
                None => eprintln!("BENCH_MODELS: no model {id:?}"),
            }
        }
        return;
    }
    // Fixed-step cycle.
    let c = fmu.ready();
    let mut out = [0.0; 10];
    let mut t = 0.0;
    if std::env::var_os("BENCH_PROFILE_CYCLE").is_some() {
        // For a profiler: nothing but the fixed-step cycle, for a few seconds.
        let count: u64 = std::env::var("BENCH_PROFILE_CYCLE")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(30_000_000);
        for k in 0..count {
            fmu.cycle(c, t, h, 0.01 * (k % 7) as f64, &mut out);
            t += h;
        }
        return;
    }
    if let Some(count) = std::env::var("BENCH_PROFILE_VARIABLE")
        .ok()
        .and_then(|v| v.parse::<u64>().ok())
    {
        for k in 0..count {
            let step = 1e-3 * (1.0 + ((k as f64) * 0.618_033_988_749_895).fract());
            fmu.cycle(c, t, step, 0.01, &mut out);
            t += step;
        }
        return;
    }
    let cycle = report(
        "cycle: SetReal(zr, Fa) + DoStep + GetReal(10 outputs)",
        measure(200_000, |n| {
            for k in 0..n {
                fmu.cycle(c, t, h, 0.01 * (k % 7) as f64, &mut out);
                t += h;
            }
            black_box(&out);
        }),
    );
    // First-order hold.
    let slope_vr: [c_uint; 1] = [10];
    let order = [1 as c_int];
    let foh = report(
        "cycle with fmi2SetRealInputDerivatives (first-order hold)",
        measure(200_000, |n| {
            for k in 0..n {
                let slope = [0.001 * (k % 5) as f64];
                // SAFETY: live instance, arrays of length 1.
                unsafe {
                    (fmu.input_derivatives)(c, slope_vr.as_ptr(), 1, order.as_ptr(), slope.as_ptr())
                };
                fmu.cycle(c, t, h, 0.01 * (k % 7) as f64, &mut out);
                t += h;
            }
            black_box(&out);
        }),
    );
    // The same cycle with the running statistics switched off.
    let quiet = {
        use suspension_fmu::models::quarter_car::vr;
        let c = fmu.ready_with(&[vr::statistics as c_uint], &[0]);
        fmu.cycle_cost(c, h, "the same cycle with statistics = false")
    };
    // A new step size every step: the matrix-exponential path, inputs held again.
    let zero = [0.0];
    // SAFETY: live instance, arrays of length 1.
    unsafe { (fmu.input_derivatives)(c, slope_vr.as_ptr(), 1, order.as_ptr(), zero.as_ptr()) };
    let mut k_total = 0u64;
    let variable = report(
        "cycle with a new step size every step (exp path)",
        measure(2_000, |n| {
            for _ in 0..n {
                k_total += 1;
                let step = 1e-3 * (1.0 + ((k_total as f64) * 0.618_033_988_749_895).fract());
                fmu.cycle(c, t, step, 0.01, &mut out);
                t += step;
            }
            black_box(&out);
        }),
    );
    // SAFETY: c is live and not used afterwards.
    unsafe { (fmu.free)(c) };

    let lifecycle = report(
        "instantiate + setup + initialization + free",
        measure(5_000, |n| {
            for _ in 0..n {
                let c = fmu.ready();
                // SAFETY: fresh instance, freed once.
                unsafe { (fmu.free)(c) };
            }
        }),
    );

    // Round robin over N instances.
    println!();
    let mut per_instance = Vec::new();
    for n_instances in [1usize, 100, 10_000, 100_000] {
        let rss_before = rss_kib();
        let instances: Vec<Component> = (0..n_instances).map(|_| fmu.ready()).collect();
        let rss_after = rss_kib();
        let sweeps = (1_000_000 / n_instances).max(3);
        let mut t = 0.0;
        let cost = measure(sweeps, |sweeps| {
            for _ in 0..sweeps {
                for &c in &instances {
                    fmu.cycle(c, t, h, 0.02, &mut out);
                }
                t += h;
            }
        });
        let per = (
            cost.0 / n_instances as f64,
            cost.1 / n_instances as f64,
            cost.2 / n_instances as f64,
        );
        let label = format!("round robin, N = {n_instances}: per instance-step");
        per_instance.push(report(&label, per));
        if n_instances == 100_000 {
            let bytes = (rss_after - rss_before) * 1024.0 / n_instances as f64;
            println!(
                "{:<58} {bytes:>10.0} bytes (RSS growth over {n_instances} instances)",
                "memory per live instance"
            );
        }
        for c in instances {
            // SAFETY: each instance is freed once.
            unsafe { (fmu.free)(c) };
        }
    }

    // References.
    println!();
    let p = Parameters::default();
    let ss = p.state_space();
    let dynamic = |m: &dyn Fn(usize, usize) -> f64, r, c| nalgebra::DMatrix::from_fn(r, c, m);
    let (a, b) = (
        dynamic(&|i, j| ss.a[(i, j)], 4, 4),
        dynamic(&|i, j| ss.b[(i, j)], 4, 2),
    );
    let (plant_states, plant_inputs) = sizes(&ENTRY);
    let floor4 = report(
        "floor, 4 states: 3 empty calls + [Phi G0] z (4x6) + [C D] z (10x6)",
        Floor::new(4, 2, 10, 0).measure(),
    );
    let width = plant_states + plant_inputs;
    let floor = report(
        &format!(
            "floor, the plant's {plant_states} states: the same with {plant_states}x{width} and 10x{width}"
        ),
        Floor::new(plant_states, plant_inputs, 10, 0).measure(),
    );
    let outer = plant_states + 2 * plant_inputs;
    let floor_statistics = report(
        &format!("  and the statistics' least: a {outer}x{outer} rank-one update"),
        Floor::new(plant_states, plant_inputs, 10, outer).measure(),
    );
    let euler = euler_fmu().map(|euler| {
        let c = euler.ready();
        euler.cycle_cost(
            c,
            h,
            "C forward-Euler FMU on 2 states (benches/euler_fmu.c): the same cycle",
        )
    });

    // RK4 at the accuracy of the exact step on the road-step scenario.
    let n_steps = (5.0 / h) as usize;
    let mut exact = Vec::with_capacity(n_steps);
    let mut stepper = suspension_fmu::solver::ExactStepper::new(a, b);
    let mut x = vec![0.0; 4];
    for k in 0..n_steps {
        x = stepper
            .step(&x, &[road(k, h), 0.0], &[0.0, 0.0], h)
            .expect("step");
        exact.push([x[0], x[2], x[1], x[3]]);
    }
    let mut substeps = 1;
    while rk4_error(&p, &exact, h, substeps) > 1e-10 && substeps < 4096 {
        substeps *= 2;
    }
    let (mut lo, mut hi) = (substeps / 2, substeps);
    while hi - lo > 1 {
        let mid = (lo + hi) / 2;
        if rk4_error(&p, &exact, h, mid) <= 1e-10 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let substeps = hi.max(1);
    println!(
        "{:<58} {substeps:>10} substeps per 1 ms step (error {:.1e})",
        "RK4 needs for 1e-10 relative accuracy",
        rk4_error(&p, &exact, h, substeps)
    );
    let mut xr = [0.0; 4];
    let rk4 = report(
        "RK4 step at that accuracy (arithmetic only, no FMI calls)",
        measure(20_000, |n| {
            for k in 0..n {
                rk4_step(&p, &mut xr, 0.01 * (k % 7) as f64, 0.0, h, substeps);
            }
            black_box(&xr);
        }),
    );

    let (smooth, events, switches) = effects_figures(&fmu, h);

    println!();
    let rows: Vec<ModelRow> = suspension_fmu::models::MODELS
        .iter()
        .map(|entry| model_row(&fmu, entry, h))
        .collect();

    println!();
    println!("ratios (issue 16's targets in brackets; issue 28's are at the end):");
    println!(
        "  QuarterCar cycle / floor of 4 states          {:>8.2}",
        cycle / floor4
    );
    println!(
        "  QuarterCar cycle / floor of its {plant_states} states         {:>8.2}   [<= 1.5]",
        cycle / floor
    );
    println!(
        "  QuarterCar cycle / that floor with statistics {:>8.2}",
        cycle / floor_statistics
    );
    println!(
        "  the cycle with statistics off / its floor     {:>8.2}",
        quiet / floor
    );
    match euler {
        Some(euler) => println!(
            "  QuarterCar cycle / C forward-Euler FMU        {:>8.2}   [<= 1.0, stretch 0.7]",
            cycle / euler
        ),
        None => println!("  QuarterCar cycle / C forward-Euler FMU        (no C compiler)"),
    }
    println!(
        "  first-order-hold cycle / floor of its states  {:>8.2}",
        foh / floor
    );
    println!(
        "  RK4 / cycle                                   {:>8.2}",
        rk4 / cycle
    );
    println!(
        "  QuarterCar step-size change                   {:>8.2} us [<= 1 us]",
        variable / 1000.0
    );
    println!(
        "  instantiate + init + free                     {:>8.2} us",
        lifecycle / 1000.0
    );
    println!(
        "  N = 100,000 / N = 1 per instance-step         {:>8.2}",
        per_instance[3] / per_instance[0]
    );
    println!(
        "  effects on, no switch / linear cycle          {:>8.2};  a step with switches / one without {:.2} ({switches:.1} switches per such step)",
        smooth / cycle,
        events / smooth
    );
    println!();
    println!(
        "every model (cycle: SetReal of every input + DoStep + GetReal of every output, 1 ms):"
    );
    println!();
    println!("| model | states | inputs | outputs | cycle | floor | cycle / floor | 8 step sizes in turn | new step size every step | instantiate + init + free | memory per instance |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|");
    for row in &rows {
        println!(
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {:.1} µs | {:.0} bytes |",
            row.id,
            row.states,
            row.inputs,
            row.outputs,
            nanoseconds(row.cycle),
            nanoseconds(row.floor),
            if row.states > 0 {
                format!("{:.2}", row.cycle / row.floor)
            } else {
                "".to_string()
            },
            nanoseconds(row.cycling),
            nanoseconds(row.change),
            row.lifecycle / 1000.0,
            row.bytes
        );
    }
    println!();
    println!("with the comfort filter and the statistics off (floor: the states that still move):");
    println!();
    println!("| model | cycle | floor | cycle / floor | new step size every step | the same, filter off alone | memory per instance |");
    println!("|---|---|---|---|---|---|---|");
    for row in &rows {
        if let Some(lean) = &row.lean {
            println!(
                "| {} | {} | {} | {:.2} | {} | {} | {:.0} bytes |",
                row.id,
                nanoseconds(lean.cycle),
                nanoseconds(lean.floor),
                lean.cycle / lean.floor,
                nanoseconds(lean.change),
                lean.filter_off.map_or("".to_string(), nanoseconds),
                lean.bytes
            );
        }
    }
    println!();
    println!("against issue 28's targets:");
    let row = |id: &str| rows.iter().find(|r| r.id == id);
    if let Some(qc) = row("QuarterCar") {
        if let Some(lean) = &qc.lean {
            println!(
                "  QuarterCar, filter and statistics off / floor of its 4 states {:>6.2}   [<= 1.5]",
                lean.cycle / lean.floor
            );
            println!(
                "  QuarterCar memory, filter and statistics off                 {:>8.0} bytes [<= 4096]",
                lean.bytes
            );
            if let Some(filter_off) = lean.filter_off {
                println!(
                    "  QuarterCar new step size, filter off (statistics on)         {:>8.2} us [<= 3]",
                    filter_off / 1000.0
                );
            }
            println!(
                "  QuarterCar new step size, filter and statistics off          {:>8.2} us",
                lean.change / 1000.0
            );
        }
        println!(
            "  QuarterCar defaults / floor of its {plant_states} states with the statistics' least {:>8.2}   [<= 2]",
            qc.cycle / floor_statistics
        );
        println!(
            "  QuarterCar memory, defaults                                  {:>8.0} bytes [<= 10240]",
            qc.bytes
        );
        println!(
            "  QuarterCar instantiate + init + free                         {:>8.2} us [<= 5]",
            qc.lifecycle / 1000.0
        );
        println!(
            "  QuarterCar new step size every step                          {:>8.2} us [<= 10]",
            qc.change / 1000.0
        );
        println!(
            "  QuarterCar 8 step sizes in turn / one step size              {:>8.2}   [no exponential: ~1]",
            qc.cycling / qc.cycle
        );
    }
    for id in ["HalfCar", "FullCar"] {
        if let Some(r) = row(id) {
            let lean = r.lean.as_ref().map_or(f64::NAN, |l| l.cycle / l.floor);
            println!(
                "  {id:<8} defaults / floor {:>6.2}, everything off / its floor {:>6.2}   [<= 2, <= 2]",
                r.cycle / r.floor,
                lean
            );
        }
    }
    if let Some(r) = row("FullCar") {
        println!(
            "  FullCar new step size every step                             {:>8.2} us [<= 60]",
            r.change / 1000.0
        );
    }
}

/// A time in ns, written in ns or µs.
fn nanoseconds(value: f64) -> String {
    if value >= 10_000.0 {
        format!("{:.1} µs", value / 1000.0)
    } else {
        format!("{value:.0} ns")
    }
}

/// The value references of a model's inputs and outputs.
/// The quarter car with tire lift-off, a two-rate damper and end stops: a cycle that
/// switches nothing (the road at rest), and one over a road that throws the wheel
/// off and hits the stops (switches in a third of the steps). Returns (ns per
/// cycle without switches, ns per step that switches, switches per such step).
fn effects_figures(fmu: &Fmu, h: f64) -> (f64, f64, f64) {
    use suspension_fmu::models::quarter_car::vr;
    let flags: [c_uint; 3] = [
        vr::tire_lift_off as c_uint,
        vr::two_rate_damper as c_uint,
        vr::end_stops as c_uint,
    ];
    let ready = || fmu.ready_with(&flags, &[1, 1, 1]);
    println!();
    let c = ready();
    let mut out = [0.0; 10];
    let mut t = 0.0;
    let smooth = report(
        "QuarterCar with lift-off, two-rate damper, stops: no switch",
        measure(2_000, |n| {
            for _ in 0..n {
                fmu.cycle(c, t, h, 0.0, &mut out);
                t += h;
            }
            black_box(&out);
        }),
    );
    // SAFETY: c is live.
    unsafe { (fmu.free)(c) };
    // A road of 6 cm steps every 40 ms: lift-off, landing, the stops, the damper turning.
    let c = ready();
    let contact = [vr::contact as c_uint];
    let mut t = 0.0;
    let mut switching_steps = 0usize;
    let mut total = 0.0;
    let mut count = 0usize;
    let mut last = 1.0;
    for k in 0..4_000 {
        let zr = if (k / 40) % 2 == 0 { 0.06 } else { 0.0 };
        let start = Instant::now();
        fmu.cycle(c, t, h, zr, &mut out);
        let spent = start.elapsed().as_nanos() as f64;
        t += h;
        let mut now = [0.0];
        // SAFETY: c is live; one output.
        unsafe { (fmu.get_real)(c, contact.as_ptr(), 1, now.as_mut_ptr()) };
        if now[0] != last {
            switching_steps += 1;
            total += spent;
            count += 1;
        }
        last = now[0];
    }
    // SAFETY: c is live.
    unsafe { (fmu.free)(c) };
    let per_switching_step = if count > 0 {
        total / count as f64
    } else {
        f64::NAN
    };
    println!(
        "{:<58} {per_switching_step:>10.1} ns   ({switching_steps} steps where contact changed, of 4000)",
        "  a step in which the wheel lifts off or lands"
    );
    (smooth, per_switching_step, 1.0)
}

fn ports(entry: &ModelEntry) -> (Vec<c_uint>, Vec<c_uint>) {
    let with = |causality| {
        (0..entry.spec.variables.len() as c_uint)
            .filter(|&i| entry.spec.variables[i as usize].causality == causality)
            .collect()
    };
    (with(Causality::Input), with(Causality::Output))
}

/// A model's continuous states (its "der(...)" variables) and inputs.
fn sizes(entry: &ModelEntry) -> (usize, usize) {
    let states = entry
        .spec
        .variables
        .iter()
        .filter(|v| v.name.starts_with("der("))
        .count();
    (states, ports(entry).0.len())
}

/// One row of the table of every model.
/// A model's figures with the comfort filter and the statistics off.
struct Lean {
    cycle: f64,
    /// The floor of the states that still move.
    floor: f64,
    bytes: f64,
    /// A new step size every step; and so with the filter off alone.
    change: f64,
    filter_off: Option<f64>,
}

struct ModelRow {
    id: String,
    states: usize,
    inputs: usize,
    outputs: usize,
    cycle: f64,
    floor: f64,
    /// With the comfort filter and the statistics off, where the model has them.
    lean: Option<Lean>,
    change: f64,
    /// A master cycling through eight step sizes, after the first pass.
    cycling: f64,
    lifecycle: f64,
    bytes: f64,
}

/// The Boolean switches that take the comfort filter and the statistics out of a
/// model's step, and the states that then still move (the filter's 8 stay at rest).
fn lean_switches(entry: &ModelEntry) -> (Vec<c_uint>, usize) {
    let switches: Vec<c_uint> = [Capability::ComfortFilter, Capability::Statistics]
        .iter()
        .filter_map(|&c| entry.spec.switch(c))
        .map(|vr| vr as c_uint)
        .collect();
    let held = if entry.spec.switch(Capability::ComfortFilter).is_some() {
        8
    } else {
        0
    };
    (switches, sizes(entry).0 - held)
}

/// A model's fixed-step cycle (SetReal of every input, DoStep, GetReal of every
/// output), its arithmetic floor ([`Floor`] of its sizes, reading every output), a
/// step-size change, its lifecycle and its memory per instance (heap bytes held, over 2,000 instances that took a step).
fn model_row(fmu: &Fmu, entry: &'static ModelEntry, h: f64) -> ModelRow {
    let id = entry.spec.model_identifier;
    let guid = CString::new(entry.guid()).expect("guid");
    let (inputs, outputs) = ports(entry);
    let (m, p) = (inputs.len(), outputs.len());
    let (n, _) = sizes(entry);
    let c = fmu.ready_model(&guid);
    let mut u = vec![0.0; m];
    // Start from the inputs' start values, so that commands and switches hold theirs.
    // SAFETY: c is live; the arrays match their lengths.
    unsafe { (fmu.get_real)(c, inputs.as_ptr(), m, u.as_mut_ptr()) };
    let start = u.first().copied().unwrap_or(0.0);
    let mut y = vec![0.0; p];
    let mut t = 0.0;
    let step = |c: Component, t: f64, h: f64, u: &mut [f64], y: &mut [f64], k: usize| {
        if let Some(first) = u.first_mut() {
            *first = start + 0.01 * (k % 7) as f64;
        }
        // SAFETY: c is live and initialized; the arrays match their lengths.
        unsafe {
            (fmu.set_real)(c, inputs.as_ptr(), m, u.as_mut_ptr());
            (fmu.do_step)(c, t, h, 1);
            (fmu.get_real)(c, outputs.as_ptr(), p, y.as_mut_ptr());
        }
    };
    let cycle = report(
        &format!("{id}: cycle, SetReal({m}) + DoStep + GetReal({p})"),
        measure(20_000, |count| {
            for k in 0..count {
                step(c, t, h, &mut u, &mut y, k);
                t += h;
            }
            black_box(&y);
        }),
    );
    // Eight step sizes in turn, each seen before: no exponential after the first pass.
    let sizes_in_turn: [f64; 8] = std::array::from_fn(|i| 1e-3 * (1.0 + 0.1 * i as f64));
    for (k, &size) in sizes_in_turn.iter().enumerate() {
        step(c, t, size, &mut u, &mut y, k);
        t += size;
    }
    let mut turn = 0usize;
    let cycling = report(
        &format!("{id}: cycle through 8 step sizes in turn"),
        measure(20_000, |count| {
            for k in 0..count {
                let size = sizes_in_turn[turn % 8];
                turn += 1;
                step(c, t, size, &mut u, &mut y, k);
                t += size;
            }
            black_box(&y);
        }),
    );
    // A new step size every step (the golden ratio's multiples never repeat a size).
    // `t` is the instance's time: a step from any other is refused.
    let new_sizes = |c: Component, t: &mut f64, label: &str, u: &mut [f64], y: &mut [f64]| {
        let mut k_total = 0u64;
        report(
            &format!("{id}: {label}"),
            measure(200, |count| {
                for k in 0..count {
                    k_total += 1;
                    let size = 1e-3 * (1.0 + ((k_total as f64) * 0.618_033_988_749_895).fract());
                    step(c, *t, size, u, y, k);
                    *t += size;
                }
                black_box(&y);
            }),
        )
    };
    let change = new_sizes(
        c,
        &mut t,
        "cycle with a new step size every step",
        &mut u,
        &mut y,
    );
    // SAFETY: c is live and not used afterwards.
    unsafe { (fmu.free)(c) };
    let floor = report(
        &format!(
            "{id}: floor, 3 empty calls + [Phi G0] z ({n}x{}) + [C D] z ({p}x{})",
            n + m,
            n + m
        ),
        Floor::new(n, m, p, 0).measure(),
    );
    let lifecycle = report(
        &format!("{id}: instantiate + setup + initialization + free"),
        measure(500, |count| {
            for _ in 0..count {
                let c = fmu.ready_model(&guid);
                // SAFETY: fresh instance, freed once.
                unsafe { (fmu.free)(c) };
            }
        }),
    );
    let count = 2_000;
    let mut instances: Vec<Component> = Vec::with_capacity(count);
    let before = heap_bytes();
    instances.extend((0..count).map(|_| fmu.ready_model(&guid)));
    // One step each, so that what a stepping instance keeps is counted.
    for &c in &instances {
        step(c, 0.0, h, &mut u, &mut y, 0);
    }
    let bytes = (heap_bytes() - before) / count as f64;
    println!(
        "{:<58} {bytes:>10.0} bytes",
        format!("{id}: heap per instance after one step")
    );
    for c in instances {
        // SAFETY: each instance is freed once.
        unsafe { (fmu.free)(c) };
    }
    let (switches, moving) = lean_switches(entry);
    let lean = (!switches.is_empty()).then(|| {
        let off = vec![0 as c_int; switches.len()];
        let c = fmu.ready_model_with(&guid, &switches, &off);
        let mut t = 0.0;
        let cycle = report(
            &format!("{id}: the same cycle, comfort filter and statistics off"),
            measure(20_000, |count| {
                for k in 0..count {
                    step(c, t, h, &mut u, &mut y, k);
                    t += h;
                }
                black_box(&y);
            }),
        );
        let change = new_sizes(
            c,
            &mut t,
            "the same, a new step size every step",
            &mut u,
            &mut y,
        );
        // SAFETY: c is live and not used afterwards.
        unsafe { (fmu.free)(c) };
        let filter_off = entry.spec.switch(Capability::ComfortFilter).map(|vr| {
            let c = fmu.ready_model_with(&guid, &[vr as c_uint], &[0]);
            let cost = new_sizes(
                c,
                &mut 0.0,
                "filter off, statistics on: a new step size every step",
                &mut u,
                &mut y,
            );
            // SAFETY: c is live and not used afterwards.
            unsafe { (fmu.free)(c) };
            cost
        });
        let floor = report(
            &format!("{id}: floor of its {moving} moving states"),
            Floor::new(moving, m, p, 0).measure(),
        );
        let before = heap_bytes();
        let instances: Vec<Component> = (0..count)
            .map(|_| fmu.ready_model_with(&guid, &switches, &off))
            .collect();
        for &c in &instances {
            step(c, 0.0, h, &mut u, &mut y, 0);
        }
        let bytes = (heap_bytes() - before) / count as f64;
        println!(
            "{:<58} {bytes:>10.0} bytes",
            format!("{id}: the same, comfort filter and statistics off")
        );
        for c in instances {
            // SAFETY: each instance is freed once.
            unsafe { (fmu.free)(c) };
        }
        Lean {
            cycle,
            floor,
            bytes,
            change,
            filter_off,
        }
    });
    println!();
    ModelRow {
        id: id.to_string(),
        states: n,
        inputs: m,
        outputs: p,
        cycle,
        floor,
        lean,
        change,
        cycling,
        lifecycle,
        bytes,
    }
}

fn profile_model(fmu: &Fmu, id: &str, h: f64, count: usize) {
    let Some(entry) = find(id) else {
        eprintln!("BENCH_PROFILE_MODEL: no model {id:?}");
        std::process::exit(2);
    };
    let guid = CString::new(entry.guid()).expect("guid");
    let (inputs, outputs) = ports(entry);
    let lifecycles: usize = std::env::var("BENCH_PROFILE_LIFECYCLE")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(0);
    for _ in 0..lifecycles {
        let c = fmu.ready_model(&guid);
        // SAFETY: a fresh instance, freed once.
        unsafe { (fmu.free)(c) };
    }
    // BENCH_PROFILE_LEAN=1: with the comfort filter and the statistics off.
    let c = if std::env::var_os("BENCH_PROFILE_LEAN").is_some() {
        let (switches, _) = lean_switches(entry);
        fmu.ready_model_with(&guid, &switches, &vec![0; switches.len()])
    } else {
        fmu.ready_model(&guid)
    };
    let mut u = vec![0.0; inputs.len()];
    let mut y = vec![0.0; outputs.len()];
    // BENCH_PROFILE_NEW_SIZES=1: a new step size every step.
    let new_sizes = std::env::var_os("BENCH_PROFILE_NEW_SIZES").is_some();
    let mut t = 0.0;
    for k in 0..count {
        u[0] = 0.01 * (k % 7) as f64;
        let step = if new_sizes {
            h * (1.0 + ((k as f64) * 0.618_033_988_749_895).fract())
        } else {
            h
        };
        // SAFETY: c is live and initialized; the arrays match their lengths.
        unsafe {
            (fmu.set_real)(c, inputs.as_ptr(), u.len(), u.as_mut_ptr());
            (fmu.do_step)(c, t, step, 1);
            (fmu.get_real)(c, outputs.as_ptr(), y.len(), y.as_mut_ptr());
        }
        t += step;
    }
    black_box(&y);
}

fn cpu_model() -> String {
    std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .map(|l| l.split(':').nth(1).unwrap_or("").trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".to_string())
}
