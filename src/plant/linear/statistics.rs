//! Running statistics of a linear plant's outputs since the start of the run, declared
//! by role in the variable table: an output with [`Role::Statistic`] `Rms` of `<name>`
//! is its RMS (the square root of the integral of its square over the elapsed time),
//! one with `Max` the largest |<name>|. Each step adds its exact share ([`crate::solver::quadratic`]),
//! so the figures do not depend on the step size. Owns the reading of the roles, the
//! accumulators (they travel in the FMU state) and their caches per step size. Each
//! stretch's share depends on the stretch alone, never on what the caches hold, so a
//! run restored from its FMU state continues bit for bit.

#![forbid(unsafe_code)]

use crate::fmu::{Capability, ModelError, ModelSpec, Statistic};
use crate::solver::quadratic::{
    stretch_integrals, stretch_series, MaximaRows, Propagator, StepIntegrals, SubIntervals,
};
use crate::solver::SolverError;
use nalgebra::{DMatrix, DVector};

/// What a statistic output reports.
pub type Kind = Statistic;

/// Whether the table's switch of [`Capability::Statistics`], where it has one, keeps
/// the statistics on: off, they are not kept and their outputs stay 0, and a step
/// skips their work.
pub fn kept(spec: &ModelSpec, values: &[f64]) -> bool {
    spec.switch(Capability::Statistics)
        .and_then(|vr| values.get(vr))
        .is_none_or(|&on| on != 0.0)
}

/// A stretch of the run on the system of `key`: the augmented states w0 and w1 at
/// its ends, and its length.
#[derive(Debug, Clone, Copy)]
pub struct Stretch<'a> {
    pub key: usize,
    pub ends: (&'a DVector<f64>, &'a DVector<f64>),
    pub duration: f64,
}

impl Stretch<'_> {
    /// The stretch, if it lasts (a length that is not finite and positive adds
    /// nothing).
    fn lasting(self) -> Option<Self> {
        (self.duration.is_finite() && self.duration > 0.0).then_some(self)
    }
}

/// One output the statistics are about.
#[derive(Debug, Clone)]
struct Source {
    /// Its value reference.
    vr: usize,
    rms: Option<usize>,
    max: Option<usize>,
}

/// How many (mode, step length) pairs the run remembers: a master that cycles through
/// up to eight step sizes forms each one's integrals once.
const CACHE_SLOTS: usize = 8;

/// Steps of one length taken by the Taylor series before its Van Loan integrals are
/// formed: those cost an exponential of twice w's size per statistic (tens of
/// milliseconds for FullCar), which a short run, or an instance among thousands, must
/// not pay; a long run pays it once.
const STEPS_BEFORE_FORMS: u32 = 256;

/// A step length the run has met on a mode, how often, and its integrals once formed
/// (they are a function of the mode and the length alone, so when they are formed
/// changes no bit).
#[derive(Debug, Clone)]
struct Length {
    key: usize,
    duration: f64,
    met: u32,
    integrals: Option<StepIntegrals>,
}

/// w' = M w and the rows of the sources over w, for a mode.
pub type System = (DMatrix<f64>, Vec<DVector<f64>>);

/// Builds the [`System`] of a mode (the key) when a cache needs it.
pub type Systems<'a> = &'a mut dyn FnMut(usize) -> Result<System, ModelError>;

/// A mode's system and its sources' rows for the maxima, balanced (w = D w~, M~ =
/// D^-1 M D, c~ = c D): the Taylor series of the stretches converge over intervals as
/// long as the plant's time scales allow, not as short as its largest entry would.
#[derive(Debug, Clone)]
struct ModeRows {
    key: usize,
    /// M~ with |M~| (infinity norm), for the sub-intervals of the maxima and the series.
    system: Propagator,
    maxima: MaximaRows,
    /// D's diagonal.
    scale: DVector<f64>,
    /// The maxima's sub-intervals over the mode's long steps.
    across: SubIntervals,
}

/// The integrals, peaks and elapsed time of a [`Running`], without its caches.
#[derive(Debug, Clone)]
pub struct Accumulators {
    integral: Vec<f64>,
    peak: Vec<f64>,
    elapsed: f64,
}

/// The accumulators and their caches: a step of a length that recurs adds its share
/// through the Van Loan integrals of its (mode, length), formed once and cached; a
/// stretch whose length does not recur (an event's, an integrator's) is integrated by
/// its Taylor series. The caches change the cost of a step, never its result.
#[derive(Debug, Clone)]
pub struct Running {
    sources: Vec<Source>,
    /// Whether each source has a maximum asked for.
    wanted: Vec<bool>,
    /// The integral of each source's square so far.
    integral: Vec<f64>,
    /// The largest magnitude of each source so far (0 before the first step).
    peak: Vec<f64>,
    elapsed: f64,
    /// The lengths met, oldest first: what decides a step's path, so it travels in the
    /// FMU state (their integrals do not: they are formed again when needed).
    lengths: Vec<Length>,
    modes: Vec<ModeRows>,
    /// Work space of a step, kept so that a step allocates nothing: the stretch's ends
    /// balanced, and the peaks found.
    scaled: (DVector<f64>, DVector<f64>),
    found: Vec<f64>,
    found_integrals: Vec<f64>,
    /// F w0 of a step ([`StepIntegrals::integrals`]).
    projection: Vec<f64>,
    /// Model Exchange: the time and the w = (x, u, u') of the last completed step.
    pub last_completed: Option<(f64, Vec<f64>)>,
}

impl Running {
    /// The statistics `spec` declares; `None` when there are none.
    pub fn of(spec: &ModelSpec) -> Option<Running> {
        let mut sources: Vec<Source> = Vec::new();
        for vr in 0..spec.variables.len() {
            let Some((kind, of)) = spec.statistic(vr) else {
                continue;
            };
            let index = match sources.iter().position(|s| s.vr == of) {
                Some(index) => index,
                None => {
                    sources.push(Source {
                        vr: of,
                        rms: None,
                        max: None,
                    });
                    sources.len() - 1
                }
            };
            match kind {
                Kind::Rms => sources[index].rms = Some(vr),
                Kind::Max => sources[index].max = Some(vr),
            }
        }
        (!sources.is_empty()).then(|| Running {
            wanted: sources.iter().map(|s| s.max.is_some()).collect(),
            integral: vec![0.0; sources.len()],
            found_integrals: vec![0.0; sources.len()],
            peak: vec![0.0; sources.len()],
            sources,
            elapsed: 0.0,
            lengths: Vec::new(),
            modes: Vec::new(),
            scaled: (DVector::zeros(0), DVector::zeros(0)),
            found: Vec::new(),
            projection: Vec::new(),
            last_completed: None,
        })
    }

    /// The value references of the outputs the statistics are about, in their order
    /// (the rows a [`System`] holds follow it).
    pub fn source_outputs(&self) -> Vec<usize> {
        self.sources.iter().map(|s| s.vr).collect()
    }

    /// The rows of mode `key`, from the cache or built.
    fn mode_rows(&mut self, key: usize, systems: Systems) -> Result<usize, ModelError> {
        if let Some(slot) = self.modes.iter().position(|r| r.key == key) {
            return Ok(slot);
        }
        // Every mode entered keeps its rows, as the switched plant keeps its modes: a
        // run enters a few of them, again and again.
        let (system, rows) = systems(key)?;
        let (system, scale) = crate::numerics::linear::balance(&system);
        let rows: Vec<DVector<f64>> = rows.iter().map(|c| c.component_mul(&scale)).collect();
        let system = Propagator::new(system);
        self.modes.reserve_exact(1);
        self.modes.push(ModeRows {
            key,
            maxima: MaximaRows::new(&system, rows, &self.wanted),
            system,
            scale,
            across: SubIntervals::default(),
        });
        Ok(self.modes.len() - 1)
    }

    /// The stretch's ends over mode `slot`'s balanced w, into `self.scaled`.
    fn scale_ends(&mut self, slot: usize, ends: (&DVector<f64>, &DVector<f64>)) {
        let scale = self.modes[slot].scale.as_slice();
        let (start, end) = &mut self.scaled;
        for (scaled, w) in [(&mut *start, ends.0), (&mut *end, ends.1)] {
            if scaled.len() != w.len() {
                *scaled = DVector::zeros(w.len());
            }
            for ((s, v), d) in scaled.iter_mut().zip(w.as_slice()).zip(scale) {
                *s = v / d;
            }
        }
    }

    /// The running peaks raised by a stretch from w0 to w1 in mode `key`, into
    /// `self.found`; the peaks themselves stay as they were.
    fn peaks(&mut self, stretch: Stretch, systems: Systems) -> Result<(), ModelError> {
        self.found.clone_from(&self.peak);
        if !self.wanted.iter().any(|&w| w) {
            return Ok(());
        }
        let slot = self.mode_rows(stretch.key, systems)?;
        self.scale_ends(slot, stretch.ends);
        let r = &mut self.modes[slot];
        let (start, end) = &self.scaled;
        r.maxima
            .raise(
                &r.system,
                (start, end),
                stretch.duration,
                &mut self.found,
                &mut r.across,
            )
            .map_err(failed)?;
        self.found_finite()
    }

    fn found_finite(&self) -> Result<(), ModelError> {
        if self.found.iter().all(|v| v.is_finite()) {
            Ok(())
        } else {
            Err(ModelError::new(
                "the running maxima over the step are not finite",
            ))
        }
    }

    /// Take the peaks [`Running::peaks`] found, and the stretch's time.
    fn take_peaks(&mut self, duration: f64) {
        for (peak, found) in self.peak.iter_mut().zip(&self.found) {
            *peak = peak.max(*found);
        }
        self.elapsed += duration;
    }

    /// A step of `duration` from w0 to w1 on the system of `key` in a run whose step
    /// lengths may recur (Co-Simulation). The first [`STEPS_BEFORE_FORMS`] steps of a
    /// length are integrated by its Taylor series ([`Running::add_piece`]); later ones add
    /// their share through the factors of its Van Loan integrals. The path depends on the
    /// lengths the run has met and how often, which the FMU state holds, so a restored run
    /// takes the same one. Nothing changes on error.
    pub fn add(&mut self, stretch: Stretch, systems: Systems) -> Result<(), ModelError> {
        let Some(stretch) = stretch.lasting() else {
            return Ok(());
        };
        let (key, duration) = (stretch.key, stretch.duration);
        let bits = duration.to_bits();
        let Some(slot) = self
            .lengths
            .iter()
            .position(|l| l.key == key && l.duration.to_bits() == bits)
        else {
            // A length met for the first time: remembered once its step succeeded.
            self.add_piece(stretch, systems)?;
            if self.lengths.len() == CACHE_SLOTS {
                self.lengths.remove(0);
            }
            self.lengths.push(Length {
                key,
                duration,
                met: 1,
                integrals: None,
            });
            return Ok(());
        };
        if self.lengths[slot].met < STEPS_BEFORE_FORMS {
            self.add_piece(stretch, systems)?;
            self.lengths[slot].met += 1;
            return Ok(());
        }
        if self.lengths[slot].integrals.is_none() {
            let (system, rows) = systems(key)?;
            let integrals = StepIntegrals::new(&system, &rows, duration).map_err(failed)?;
            self.lengths[slot].integrals = Some(integrals);
        }
        self.peaks(stretch, systems)?;
        let w0 = stretch.ends.0.as_slice();
        if let Some(integrals) = &self.lengths[slot].integrals {
            integrals.integrals(w0, &mut self.projection, &mut self.found_integrals);
        }
        if self.found_integrals.iter().any(|v| !v.is_finite()) {
            return Err(ModelError::new(
                "the running statistics over the step are not finite",
            ));
        }
        for (total, share) in self.integral.iter_mut().zip(&self.found_integrals) {
            *total += share;
        }
        self.take_peaks(duration);
        Ok(())
    }

    /// A stretch whose length is not seen again (an event's, an integrator's step), or
    /// one of a length's first steps: integrated at once, with its peaks, on the Taylor
    /// series of its sub-intervals (Van Loan's forms for one too long for them).
    /// Nothing changes on error.
    pub fn add_piece(&mut self, stretch: Stretch, systems: Systems) -> Result<(), ModelError> {
        let Some(stretch) = stretch.lasting() else {
            return Ok(());
        };
        let slot = self.mode_rows(stretch.key, systems)?;
        self.found.clone_from(&self.peak);
        self.scale_ends(slot, stretch.ends);
        let r = &self.modes[slot];
        let (start, end) = &self.scaled;
        let together = stretch_series(
            &r.system,
            &r.maxima,
            (start, end),
            stretch.duration,
            &mut self.found,
        )
        .map_err(failed)?;
        let shares = match together {
            Some(shares) => shares,
            None => {
                self.peaks(stretch, systems)?;
                let r = &self.modes[slot];
                let system = (&r.system.dense, r.system.norm);
                stretch_integrals(system, &r.maxima.rows, &self.scaled.0, stretch.duration)
                    .map_err(failed)?
            }
        };
        self.found_finite()?;
        if shares.iter().any(|v| !v.is_finite()) {
            return Err(ModelError::new(
                "the running statistics over the step are not finite",
            ));
        }
        for (total, share) in self.integral.iter_mut().zip(&shares) {
            *total += share;
        }
        self.take_peaks(stretch.duration);
        Ok(())
    }

    /// Write the statistics into `values`: 0 before any time
    /// has passed. They depend on the run so far only (the last step's end with the
    /// inputs it held), never on an input set since: no direct feedthrough.
    pub fn write(&self, values: &mut [f64]) {
        for (k, source) in self.sources.iter().enumerate() {
            let (rms, max) = if self.elapsed > 0.0 {
                ((self.integral[k] / self.elapsed).sqrt(), self.peak[k])
            } else {
                (0.0, 0.0)
            };
            for (target, value) in [(source.rms, rms), (source.max, max)] {
                if let Some(slot) = target.and_then(|vr| values.get_mut(vr)) {
                    *slot = value;
                }
            }
        }
    }

    /// The accumulators alone (not the caches), to put back after a failed step.
    pub fn accumulators(&self) -> Accumulators {
        Accumulators {
            integral: self.integral.clone(),
            peak: self.peak.clone(),
            elapsed: self.elapsed,
        }
    }

    /// Put back what [`Running::accumulators`] took.
    pub fn set_accumulators(&mut self, saved: Accumulators) {
        self.integral = saved.integral;
        self.peak = saved.peak;
        self.elapsed = saved.elapsed;
    }

    /// Drop the cached integrals and transitions (the plant's matrices changed); the
    /// lengths met stay, and their integrals are formed again for the new plant.
    pub fn forget_cache(&mut self) {
        for length in &mut self.lengths {
            length.integrals = None;
        }
        self.modes.clear();
    }

    /// The accumulators for the FMU state: elapsed time, integrals, peaks, then the
    /// lengths met (their count, then each one's mode, length and steps taken).
    pub fn save(&self) -> Vec<f64> {
        let mut saved = vec![self.elapsed];
        saved.extend(&self.integral);
        saved.extend(&self.peak);
        saved.push(self.lengths.len() as f64);
        for length in &self.lengths {
            saved.extend([length.key as f64, length.duration, f64::from(length.met)]);
        }
        saved
    }

    /// Take back accumulators from [`Running::save`] for a plant of `keys` modes,
    /// refusing numbers no run makes; returns how many numbers it took.
    pub fn restore(&mut self, saved: &[f64], keys: usize) -> Result<usize, ModelError> {
        let bad = |why: String| ModelError::new(format!("the saved running statistics {why}"));
        let n = self.sources.len();
        let head = 2 + 2 * n;
        if saved.len() < head {
            return Err(bad(format!(
                "have {} numbers, at least {head} expected",
                saved.len()
            )));
        }
        if let Some(v) = saved[..head - 1]
            .iter()
            .find(|v| !(v.is_finite() && **v >= 0.0))
        {
            return Err(bad(format!("hold {v}, not a finite number >= 0")));
        }
        let count = saved[head - 1];
        if !(count.fract() == 0.0 && (0.0..=CACHE_SLOTS as f64).contains(&count)) {
            return Err(bad(format!(
                "remember {count} step lengths, not 0 to {CACHE_SLOTS}"
            )));
        }
        let end = head + 3 * count as usize;
        let Some(entries) = saved.get(head..end) else {
            return Err(bad(format!("have {} numbers, {end} expected", saved.len())));
        };
        let mut lengths = Vec::with_capacity(CACHE_SLOTS);
        for entry in entries.chunks_exact(3) {
            let (key, duration, met) = (entry[0], entry[1], entry[2]);
            let fits = key.fract() == 0.0
                && key >= 0.0
                && key < keys as f64
                && duration.is_finite()
                && duration > 0.0
                && met.fract() == 0.0
                && (0.0..=f64::from(STEPS_BEFORE_FORMS)).contains(&met);
            if !fits {
                return Err(bad(format!(
                    "remember {met} steps of {duration} s in mode {key}, which no run makes"
                )));
            }
            lengths.push(Length {
                key: key as usize,
                duration,
                met: met as u32,
                integrals: None,
            });
        }
        self.elapsed = saved[0];
        self.integral.copy_from_slice(&saved[1..1 + n]);
        self.peak.copy_from_slice(&saved[1 + n..1 + 2 * n]);
        self.lengths = lengths;
        self.last_completed = None;
        Ok(end)
    }
}

fn failed(e: SolverError) -> ModelError {
    ModelError::new(format!("the running statistics over a step: {e}"))
}

/// w' = M w for w = (x, u, u') with x' = A x + B u and the inputs ramping at u'.
pub fn ramp_system(a: &DMatrix<f64>, b: &DMatrix<f64>) -> DMatrix<f64> {
    let (n, m) = (a.nrows(), b.ncols());
    let mut big = DMatrix::zeros(n + 2 * m, n + 2 * m);
    big.view_mut((0, 0), (n, n)).copy_from(a);
    big.view_mut((0, n), (n, m)).copy_from(b);
    for k in 0..m {
        big[(n + k, n + m + k)] = 1.0;
    }
    big
}
