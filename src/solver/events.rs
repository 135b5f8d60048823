//! Exact steps of a piecewise-linear system: in each mode x' = A_m x + B_m u, with
//! the input linear over the step. The mode holds while all its guards, each
//! g = c·x + d·u + e, stay at or above zero; the first to cross below ends it.
//! Inside a step the current mode's exact solution is sampled at `sub_steps` points,
//! a crossing is located on that exact solution by Brent's method to
//! `time_tolerance`, the model names the next mode, and the step continues from there.
//!
//! Rules that keep it bounded and free of chattering:
//! - a guard seen between sub-points is found by its sign, and one that dips below
//!   zero and returns between two sub-points by the minimum its rate brackets;
//! - a guard that starts a segment at or just below zero (within 1e-12 of the size
//!   of its terms) counts as touched: it crosses at once if the trajectory is below
//!   zero at the first sub-point, else it is watched from there (the wheel has just
//!   left the road; a pair that just slid free accelerates from rest); one that
//!   starts clearly below zero (an input jumped across it) switches at once; a
//!   touched guard never leads back to a mode already entered at the same instant
//!   (a stuck strut's damper rate is zero in either damper state, and its sign at
//!   the first sub-point is rounding noise);
//! - at most `max_events` switches per step: past that the step fails with
//!   [`EventError::TooManyEvents`], never a hang.

#![forbid(unsafe_code)]

use super::{SolverError, StepCache, StepMatrices};
use crate::numerics::roots::brent;
use nalgebra::DMatrix;
use std::fmt;

/// g(x, u, u') = state·x + input·u + rate·u' + offset; the mode holds while g >= 0.
/// The input's slope u' is constant over a step.
#[derive(Debug, Clone, PartialEq)]
pub struct Guard {
    pub state: Vec<f64>,
    pub input: Vec<f64>,
    pub rate: Vec<f64>,
    pub offset: f64,
}

impl Guard {
    pub fn value(&self, x: &[f64], u: &[f64], slope: &[f64]) -> f64 {
        dot(&self.state, x) + dot(&self.input, u) + dot(&self.rate, slope) + self.offset
    }

    /// The size of g's terms, against which a negative g counts as rounding or not.
    pub fn scale(&self, x: &[f64], u: &[f64], slope: &[f64]) -> f64 {
        let size = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(p, q)| (p * q).abs()).sum::<f64>();
        size(&self.state, x) + size(&self.input, u) + size(&self.rate, slope) + self.offset.abs()
    }

    /// dg/dt from x' and u' (u'' = 0 within a step).
    pub fn change(&self, x_dot: &[f64], slope: &[f64]) -> f64 {
        dot(&self.state, x_dot) + dot(&self.input, slope)
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(p, q)| p * q).sum()
}

/// One mode: its linear system, its guards, and a step cache for its sub-steps.
#[derive(Debug, Clone)]
pub struct Mode {
    pub a: DMatrix<f64>,
    pub b: DMatrix<f64>,
    pub guards: Vec<Guard>,
    /// How many of the last states are weightings the plant drives.
    weightings: usize,
    cache: StepCache,
}

impl Mode {
    pub fn new(a: DMatrix<f64>, b: DMatrix<f64>, guards: Vec<Guard>) -> Self {
        Mode {
            a,
            b,
            guards,
            weightings: 0,
            cache: StepCache::default(),
        }
    }

    /// The mode of a plant whose last `weightings` states are weightings it drives
    /// ([`StepMatrices::driving`]).
    pub fn driving(self, weightings: usize) -> Self {
        Mode {
            weightings,
            cache: StepCache::driving(weightings),
            ..self
        }
    }

    fn derivative(&self, x: &[f64], u: &[f64]) -> Vec<f64> {
        (0..self.a.nrows())
            .map(|i| {
                (0..x.len()).map(|j| self.a[(i, j)] * x[j]).sum::<f64>()
                    + (0..u.len()).map(|j| self.b[(i, j)] * u[j]).sum::<f64>()
            })
            .collect()
    }
}

/// A piecewise-linear system: its modes, and its rule for what follows a crossing.
pub trait Switched {
    /// Mode `index`, realised if it was not yet.
    fn mode(&mut self, index: usize) -> Result<&mut Mode, SolverError>;

    /// The mode that holds once guard `guard` of mode `mode` has been crossed at
    /// (x, u). It may also change the state (a change of variable, a restitution).
    fn next_mode(&mut self, mode: usize, guard: usize, x: &mut [f64], u: &[f64]) -> usize;

    /// The step went `duration` in `mode` from state `x` with inputs `u` there (their
    /// slope is the step's) to state `end`: for whoever integrates along the trajectory.
    fn travelled(&mut self, mode: usize, x: &[f64], u: &[f64], duration: f64, end: &[f64]) {
        let _ = (mode, x, u, duration, end);
    }
}

/// The bounds of event location.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EventLimits {
    /// Switches allowed in one step.
    pub max_events: usize,
    /// How closely an event time is located [s].
    pub time_tolerance: f64,
    /// Points per segment at which the guards are sampled.
    pub sub_steps: usize,
}

pub const DEFAULT_LIMITS: EventLimits = EventLimits {
    max_events: 1000,
    time_tolerance: 1e-13,
    sub_steps: 4,
};

/// Why a step with events failed.
#[derive(Debug, Clone, PartialEq)]
pub enum EventError {
    /// More than `max_events` switches in one step, the last at `time` into it.
    TooManyEvents {
        events: usize,
        time: f64,
    },
    Solver(SolverError),
}

impl fmt::Display for EventError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            EventError::TooManyEvents { events, time } => write!(
                f,
                "{events} mode switches in one step (the last {time:e} s into it): \
                 the limit per step is reached; take shorter steps"
            ),
            EventError::Solver(e) => e.fmt(f),
        }
    }
}

impl From<SolverError> for EventError {
    fn from(e: SolverError) -> Self {
        EventError::Solver(e)
    }
}

/// What a step did: the switches and their times from the step's start.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct StepReport {
    pub event_times: Vec<f64>,
}

/// A stretch of a step in one mode: its start state, the inputs there, its duration
/// and its end state.
type Travelled = (Vec<f64>, Vec<f64>, f64, Vec<f64>);

/// A state, the input at its time and the input's slope, laid out as z = (x, u, u').
fn layout(x: &[f64], u: &[f64], slope: &[f64]) -> Vec<f64> {
    let mut z = Vec::with_capacity(x.len() + 2 * u.len());
    z.extend_from_slice(x);
    z.extend_from_slice(u);
    z.extend_from_slice(slope);
    z
}

fn input_at(u0: &[f64], slope: &[f64], s: f64) -> Vec<f64> {
    u0.iter().zip(slope).map(|(u, d)| u + s * d).collect()
}

/// x(s) exactly from x at the segment start, for any s > 0 (no cache: for refinement).
fn advance(mode: &Mode, x: &[f64], u: &[f64], slope: &[f64], ramped: bool, s: f64) -> Vec<f64> {
    if s <= 0.0 {
        return x.to_vec();
    }
    let mut next = vec![0.0; x.len()];
    match StepMatrices::driving(&mode.a, &mode.b, s, ramped, mode.weightings) {
        Ok(step) => step.apply(&layout(x, u, slope), &mut next),
        Err(_) => next.fill(f64::NAN),
    }
    next
}

/// The earliest crossing in the sub-interval [0, width] from `x0`: (guard, time).
#[allow(clippy::too_many_arguments)]
fn first_crossing(
    mode: &Mode,
    x0: &[f64],
    x1: &[f64],
    u0: &[f64],
    slope: &[f64],
    ramped: bool,
    width: f64,
    armed: &[bool],
    tolerance: f64,
) -> Option<(usize, f64)> {
    let u1 = input_at(u0, slope, width);
    let rate0 = mode.derivative(x0, u0);
    let rate1 = mode.derivative(x1, &u1);
    let value_at = |guard: &Guard, s: f64| {
        let x = advance(mode, x0, u0, slope, ramped, s);
        guard.value(&x, &input_at(u0, slope, s), slope)
    };
    let mut earliest: Option<(usize, f64)> = None;
    for (index, guard) in mode.guards.iter().enumerate() {
        if !armed[index] {
            continue;
        }
        let (g0, g1) = (guard.value(x0, u0, slope), guard.value(x1, &u1, slope));
        let bracket = if g1 < 0.0 {
            Some(width)
        } else {
            // Both ends at or above zero: a dip between them shows as a falling then
            // rising rate; its minimum decides.
            let (r0, r1) = (guard.change(&rate0, slope), guard.change(&rate1, slope));
            if r0 < 0.0 && r1 > 0.0 {
                let rate_at = |s: f64| {
                    let x = advance(mode, x0, u0, slope, ramped, s);
                    guard.change(&mode.derivative(&x, &input_at(u0, slope, s)), slope)
                };
                let (lowest, _) = brent(rate_at, (0.0, r0), (width, r1), tolerance, 200);
                (value_at(guard, lowest) < 0.0).then_some(lowest)
            } else {
                None
            }
        };
        let Some(end) = bracket else {
            continue;
        };
        if earliest.is_some_and(|(_, t)| t <= 0.0) {
            break;
        }
        let g_end = value_at(guard, end);
        let (time, _) = brent(
            |s| value_at(guard, s),
            (0.0, g0),
            (end, g_end),
            tolerance,
            200,
        );
        match earliest {
            Some((_, t)) if t <= time => {}
            _ => earliest = Some((index, time)),
        }
    }
    earliest
}

/// Which guards of `mode` may cross from (x, u): those above zero, and those at or
/// below zero that are falling (they cross at once: reported as `Some`).
fn arm(mode: &Mode, x: &[f64], u: &[f64], slope: &[f64]) -> (Vec<bool>, Option<usize>) {
    let mut immediate = None;
    let armed = mode
        .guards
        .iter()
        .enumerate()
        .map(|(index, guard)| {
            let g = guard.value(x, u, slope);
            if g > 0.0 {
                true
            } else if g < -1e-12 * guard.scale(x, u, slope) {
                // Clearly violated (an input jumped across it): switch now.
                immediate.get_or_insert(index);
                false
            } else {
                // Touched: the trajectory decides at the first sub-point (below zero
                // there: it was crossing; above: it is watched from then on). The
                // rate alone cannot tell where it is zero (a pair that just slid
                // free accelerates from rest).
                false
            }
        })
        .collect();
    (armed, immediate)
}

/// One exact step of length `h` from `x` in mode `*mode` with u(s) = u0 + s slope;
/// `x` and `*mode` become the state and mode at the end.
#[allow(clippy::too_many_arguments)]
pub fn step<S: Switched>(
    system: &mut S,
    mode: &mut usize,
    x: &mut [f64],
    u0: &[f64],
    slope: &[f64],
    h: f64,
    limits: &EventLimits,
) -> Result<StepReport, EventError> {
    let ramped = slope.iter().any(|&v| v != 0.0);
    let mut elapsed = 0.0;
    let sub = limits.sub_steps.max(1);
    // The events so far, and the modes entered at the current instant with the
    // touched guards of the current mode that stay put because switching would go back
    // to one of them.
    let mut events = Events::default();
    while h - elapsed > limits.time_tolerance * 0.5
        || events.report.event_times.is_empty() && elapsed == 0.0
    {
        let current = system.mode(*mode)?;
        let u_start = input_at(u0, slope, elapsed);
        let (mut armed, immediate) = arm(current, x, &u_start, slope);
        if let Some(guard) = immediate {
            events.switch(system, mode, guard, x, &u_start, elapsed, limits)?;
            continue;
        }
        let remaining = h - elapsed;
        let width = remaining / sub as f64;
        let mut found = None;
        let mut touched = false;
        let mut at = x.to_vec();
        // The sub-steps travelled (start, inputs, duration, end), reported once the mode
        // is no longer borrowed.
        let mut pieces: Vec<Travelled> = Vec::new();
        for k in 0..sub {
            let s = elapsed + k as f64 * width;
            let u_s = input_at(u0, slope, s);
            let mut next = vec![0.0; x.len()];
            let (a, b) = (&current.a, &current.b);
            current.cache.step(
                || Ok((a.clone(), b.clone())),
                &layout(&at, &u_s, slope),
                ramped,
                width,
                &mut next,
            )?;
            let crossing = first_crossing(
                current,
                &at,
                &next,
                &u_s,
                slope,
                ramped,
                width,
                &armed,
                limits.time_tolerance,
            );
            if let Some((guard, time)) = crossing {
                found = Some((guard, s, time, at.clone()));
                break;
            }
            let u_next = input_at(u0, slope, s + width);
            if k == 0 {
                // A touched guard below zero at the first sub-point was crossing.
                let falling = current
                    .guards
                    .iter()
                    .enumerate()
                    .position(|(index, guard)| {
                        !armed[index]
                            && !events.instant.staying.contains(&index)
                            && guard.value(&next, &u_next, slope) < 0.0
                    });
                if let Some(guard) = falling {
                    found = Some((guard, s, 0.0, at.clone()));
                    touched = true;
                    break;
                }
            }
            pieces.push((at.clone(), u_s.clone(), width, next.clone()));
            // Guards that were touched at the start arm once they are above zero.
            for (flag, guard) in armed.iter_mut().zip(&current.guards) {
                *flag |= guard.value(&next, &u_next, slope) > 0.0;
            }
            at = next;
        }
        let report_pieces = |system: &mut S, pieces: &mut Vec<Travelled>| {
            for (from, u, duration, end) in pieces.drain(..) {
                system.travelled(*mode, &from, &u, duration, &end);
            }
        };
        match found {
            None => {
                report_pieces(system, &mut pieces);
                x.copy_from_slice(&at);
                break;
            }
            Some((guard, _, _, _)) if touched => {
                report_pieces(system, &mut pieces);
                // Decided by the sign at the first sub-point, which for a guard that
                // stays at zero (a stuck strut's damper rate, in either damper state)
                // is rounding noise: never back to a mode already entered at this
                // instant, or the two would alternate until the bound.
                let u_start = input_at(u0, slope, elapsed);
                let mut scratch = x.to_vec();
                let next = system.next_mode(*mode, guard, &mut scratch, &u_start);
                if events.instant.entered(elapsed, *mode).contains(&next) {
                    events.instant.staying.push(guard);
                    continue;
                }
                events.switch(system, mode, guard, x, &u_start, elapsed, limits)?;
            }
            Some((guard, s, time, start)) => {
                let u_s = input_at(u0, slope, s);
                let landed = advance(current, &start, &u_s, slope, ramped, time);
                if landed.iter().any(|v| !v.is_finite()) {
                    return Err(SolverError::NonFinite.into());
                }
                if time > 0.0 {
                    pieces.push((start, u_s, time, landed.clone()));
                }
                report_pieces(system, &mut pieces);
                x.copy_from_slice(&landed);
                elapsed = s + time;
                let u_event = input_at(u0, slope, elapsed);
                events.switch(system, mode, guard, x, &u_event, elapsed, limits)?;
            }
        }
    }
    Ok(events.report)
}

/// The modes entered at one instant of a step, against chattering there.
#[derive(Default)]
struct Instant {
    time: f64,
    modes: Vec<usize>,
    /// Touched guards of the current mode left as they are (see `step`).
    staying: Vec<usize>,
}

impl Instant {
    /// The modes entered at `time`, starting afresh (with `current`) at a new time.
    fn entered(&mut self, time: f64, current: usize) -> &[usize] {
        if self.modes.is_empty() || self.time != time {
            self.time = time;
            self.modes = vec![current];
            self.staying.clear();
        }
        &self.modes
    }

    /// The switch to `mode` at `time` happened.
    fn enter(&mut self, time: f64, mode: usize) {
        self.entered(time, mode);
        self.modes.push(mode);
        self.staying.clear();
    }
}

/// The events of one step so far, and what happened at the current instant.
#[derive(Default)]
struct Events {
    report: StepReport,
    instant: Instant,
}

impl Events {
    /// Leave `mode` by `guard` at `time` (x and u: the state and inputs there),
    /// counting the event against the bound.
    #[allow(clippy::too_many_arguments)]
    fn switch(
        &mut self,
        system: &mut impl Switched,
        mode: &mut usize,
        guard: usize,
        x: &mut [f64],
        u: &[f64],
        time: f64,
        limits: &EventLimits,
    ) -> Result<(), EventError> {
        self.instant.entered(time, *mode);
        self.report.event_times.push(time);
        if self.report.event_times.len() > limits.max_events {
            return Err(EventError::TooManyEvents {
                events: self.report.event_times.len(),
                time,
            });
        }
        *mode = system.next_mode(*mode, guard, x, u);
        self.instant.enter(time, *mode);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One step of `h` of a system whose one input, gravity's unit, is held at 1.
    fn gravity_step(
        system: &mut impl Switched,
        mode: &mut usize,
        x: &mut [f64],
        h: f64,
    ) -> StepReport {
        step(system, mode, x, &[1.0], &[0.0], h, &DEFAULT_LIMITS).expect("step")
    }

    /// A mass dropped on an elastic floor: free flight y'' = -g above it, a spring
    /// y'' = -g - w^2 y below it. Mode 0 flies (guard y >= 0), mode 1 touches (-y >= 0).
    struct Floor(Vec<Mode>, bool);

    impl Switched for Floor {
        fn mode(&mut self, index: usize) -> Result<&mut Mode, SolverError> {
            self.0.get_mut(index).ok_or(SolverError::Shape)
        }

        fn next_mode(&mut self, mode: usize, _guard: usize, _x: &mut [f64], _u: &[f64]) -> usize {
            if self.1 {
                mode // a rule that never settles
            } else {
                1 - mode
            }
        }
    }

    const G: f64 = 9.81;
    const W: f64 = 40.0;

    fn floor() -> Floor {
        Floor(floor_modes(), false)
    }

    fn floor_modes() -> Vec<Mode> {
        // x = (y, v), u = (1): gravity enters as a constant input.
        let flying = Mode::new(
            DMatrix::from_row_slice(2, 2, &[0.0, 1.0, 0.0, 0.0]),
            DMatrix::from_row_slice(2, 1, &[0.0, -G]),
            vec![Guard {
                state: vec![1.0, 0.0],
                input: vec![0.0],
                rate: vec![0.0],
                offset: 0.0,
            }],
        );
        let touching = Mode::new(
            DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -W * W, 0.0]),
            DMatrix::from_row_slice(2, 1, &[0.0, -G]),
            vec![Guard {
                state: vec![-1.0, 0.0],
                input: vec![0.0],
                rate: vec![0.0],
                offset: 0.0,
            }],
        );
        vec![flying, touching]
    }

    #[test]
    fn bouncing_mass_switches_at_the_closed_form_times() {
        let height = 0.05;
        let impact = (2.0 * height / G).sqrt();
        let speed = (2.0 * G * height).sqrt();
        // In contact y = (g/w^2)(cos wt - 1) - (speed/w) sin wt returns to 0 after
        // wt = 2 (pi - atan(speed w / g)).
        let contact = 2.0 * (std::f64::consts::PI - (speed * W / G).atan()) / W;
        let mut modes = floor();
        let (mut mode, mut x) = (0, vec![height, 0.0]);
        let h = 0.013;
        let mut times = Vec::new();
        let mut t = 0.0;
        for _ in 0..40 {
            let report = gravity_step(&mut modes, &mut mode, &mut x, h);
            times.extend(report.event_times.iter().map(|s| t + s));
            t += h;
        }
        let expected = [
            impact,
            impact + contact,
            3.0 * impact + contact,
            3.0 * impact + 2.0 * contact,
        ];
        assert!(times.len() >= 4, "{times:?}");
        for (seen, want) in times.iter().zip(expected) {
            assert!((seen - want).abs() < 1e-12, "{seen} against {want}");
        }
        // Energy is conserved across the switches: back at the top, at rest.
        let apex = 4.0 * impact + 2.0 * contact;
        let mut x_apex = vec![height, 0.0];
        let mut m = 0;
        let report = gravity_step(&mut floor(), &mut m, &mut x_apex, apex);
        assert_eq!(report.event_times.len(), 4);
        assert!(
            (x_apex[0] - height).abs() < 1e-11 && x_apex[1].abs() < 1e-10,
            "{x_apex:?}"
        );
    }

    #[test]
    fn a_step_without_crossings_equals_the_sampled_linear_step() {
        let mut modes = floor();
        let (mut mode, mut x) = (0, vec![10.0, 0.0]);
        let report = gravity_step(&mut modes, &mut mode, &mut x, 0.1);
        assert!(report.event_times.is_empty());
        assert!((x[0] - (10.0 - 0.5 * G * 0.01)).abs() < 1e-13 && (x[1] + G * 0.1).abs() < 1e-13);
    }

    #[test]
    fn a_dip_between_sub_points_is_found() {
        // Flying upward past the floor would not be seen; a mass thrown down and caught
        // by a strong upward input within one sub-interval dips below y = 0 and back.
        let mut modes = floor();
        let (mut mode, mut x) = (0, vec![1e-6, -0.1]);
        // u = 1 is gravity; with u = -30 the "gravity" pushes up at 30 g.
        let limits = EventLimits {
            sub_steps: 1,
            ..DEFAULT_LIMITS
        };
        let report = step(
            &mut modes,
            &mut mode,
            &mut x,
            &[-30.0],
            &[0.0],
            0.01,
            &limits,
        )
        .expect("step");
        assert!(
            !report.event_times.is_empty(),
            "the dip below the floor was missed"
        );
        // y = 1e-6 - 0.1 t + 147.15 t^2 reaches 0 first at the smaller root.
        let (a, b, c) = (0.5 * 30.0 * G, -0.1, 1e-6);
        let first = (-b - (b * b - 4.0 * a * c).sqrt()) / (2.0 * a);
        assert!((report.event_times[0] - first).abs() < 1e-12);
    }

    #[test]
    fn chattering_ends_in_a_clear_error() {
        // A floor that flips the mode without changing anything: the mass resting on it
        // with a rule that always switches both ways at once.
        let mut modes = Floor(floor_modes(), true);
        let (mut mode, mut x) = (0, vec![-1e-3, -1.0]);
        let error = step(
            &mut modes,
            &mut mode,
            &mut x,
            &[1.0],
            &[0.0],
            0.01,
            &DEFAULT_LIMITS,
        )
        .expect_err("a switch that never settles must end");
        assert!(
            matches!(error, EventError::TooManyEvents { events, .. } if events > DEFAULT_LIMITS.max_events)
        );
        assert!(error.to_string().contains("mode switches in one step"));
    }
}
