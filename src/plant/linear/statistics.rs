//! Running statistics of a linear plant's outputs since the start of the run, declared
//! by role in the variable table: an output with [`Role::Statistic`] `Rms` of `<name>`
//! is its RMS (the square root of the integral of its square over the elapsed time),
//! one with `Max` the largest |<name>|. Each step adds its exact share ([`crate::solver::quadratic`]),
//! so the figures do not depend on the step size. Owns the reading of the roles, the
//! accumulators (they travel in the FMU state), their caches per step size, and the
//! laziness that makes unread statistics almost free.

#![forbid(unsafe_code)]

use crate::fmu::{Capability, ModelError, ModelSpec, Statistic};
use crate::solver::quadratic::{stretch_integrals, MaximaRows, Propagator, StepIntegrals};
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

/// How many (mode, step size) pairs keep their integrals, and how many stretches of
/// distinct (mode, duration) wait to be integrated.
const CACHE_SLOTS: usize = 4;
const PENDING_SLOTS: usize = 8;

/// w' = M w and the rows of the sources over w, for a mode.
pub type System = (DMatrix<f64>, Vec<DVector<f64>>);

/// Builds the [`System`] of a mode (the key) when a cache needs it.
pub type Systems<'a> = &'a mut dyn FnMut(usize) -> Result<System, ModelError>;

/// Stretches of one (mode, duration) not yet integrated: the sum of w0 w0' over them
/// (each one's integral of y^2 is w0' Q w0, so their total is trace(Q sum)). A slot
/// stays after its sum is integrated, empty (0 x 0), to mark a length that recurs.
#[derive(Debug, Clone)]
struct Pending {
    key: usize,
    duration: f64,
    outer: DMatrix<f64>,
}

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
}

/// The integrals, peaks and elapsed time of a [`Running`], without its caches.
#[derive(Debug, Clone)]
pub struct Accumulators {
    integral: Vec<f64>,
    peak: Vec<f64>,
    elapsed: f64,
}

/// The accumulators and their caches. The integrals are taken lazily: each step adds
/// its start state's outer product to a pending sum, and Van Loan's integrals are
/// computed only when the statistics are read (or too many step sizes wait), so that
/// a run that never reads them never pays for them.
#[derive(Debug, Clone)]
pub struct Running {
    sources: Vec<Source>,
    /// Whether each source has a maximum asked for.
    wanted: Vec<bool>,
    /// The integral of each source's square so far, less what is pending.
    integral: Vec<f64>,
    /// The largest magnitude of each source so far (0 before the first step).
    peak: Vec<f64>,
    elapsed: f64,
    pending: Vec<Pending>,
    forms: Vec<(usize, u64, StepIntegrals)>,
    modes: Vec<ModeRows>,
    /// Work space of a step, kept so that a step allocates nothing: the stretch's ends
    /// balanced, and the peaks found.
    scaled: (DVector<f64>, DVector<f64>),
    found: Vec<f64>,
    found_integrals: Vec<f64>,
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
            pending: Vec::new(),
            forms: Vec::new(),
            modes: Vec::new(),
            scaled: (DVector::zeros(0), DVector::zeros(0)),
            found: Vec::new(),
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
        self.modes.push(ModeRows {
            key,
            maxima: MaximaRows::new(&system, rows, &self.wanted),
            system,
            scale,
        });
        Ok(self.modes.len() - 1)
    }

    /// The running peaks raised by a stretch from w0 to w1 in mode `key`, into
    /// `self.found`; the peaks themselves stay as they were.
    fn peaks(&mut self, stretch: Stretch, systems: Systems) -> Result<(), ModelError> {
        let Stretch {
            key,
            ends,
            duration,
        } = stretch;
        self.found.clone_from(&self.peak);
        if !self.wanted.iter().any(|&w| w) {
            return Ok(());
        }
        let slot = self.mode_rows(key, systems)?;
        let r = &self.modes[slot];
        let (start, end) = &mut self.scaled;
        for (scaled, w) in [(&mut *start, ends.0), (&mut *end, ends.1)] {
            if scaled.len() != w.len() {
                *scaled = DVector::zeros(w.len());
            }
            let (scaled, w, scale) = (scaled.as_mut_slice(), w.as_slice(), r.scale.as_slice());
            for ((s, v), d) in scaled.iter_mut().zip(w).zip(scale) {
                *s = v / d;
            }
        }
        r.maxima
            .raise(&r.system, (start, end), duration, &mut self.found);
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
    /// lengths may recur (Co-Simulation): a length whose Van Loan integrals are formed
    /// adds its share at once through their factors; a length seen before (a slot has
    /// it) waits in its pending sum until the statistics are read, one Van Loan per
    /// length; a new length is integrated at once by its Taylor series and remembered,
    /// so a run that changes its step every step never forms Van Loan's integrals.
    /// Nothing changes on error.
    pub fn add(&mut self, stretch: Stretch, systems: Systems) -> Result<(), ModelError> {
        let Some(stretch) = stretch.lasting() else {
            return Ok(());
        };
        let (key, ends, duration) = (stretch.key, stretch.ends, stretch.duration);
        let bits = duration.to_bits();
        if let Some(slot) = self.form_slot(key, bits) {
            // Its integrals are at hand: add the step's share now, through the forms'
            // factors, so that reading the statistics every step folds nothing.
            self.peaks(stretch, systems)?;
            let (integrals, w0) = (&self.forms[slot].2, ends.0.as_slice());
            for (k, found) in self.found_integrals.iter_mut().enumerate() {
                *found = integrals.integral_factored(k, w0);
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
            return Ok(());
        }
        let matches = |p: &Pending| p.key == key && p.duration.to_bits() == bits;
        let Some(slot) = self.pending.iter().position(matches) else {
            self.remember(key, duration, systems)?;
            return self.add_piece(stretch, systems);
        };
        self.peaks(stretch, systems)?;
        let w0 = ends.0;
        let outer = &mut self.pending[slot].outer;
        if outer.nrows() != w0.len() {
            *outer = DMatrix::zeros(w0.len(), w0.len());
        }
        add_outer(outer, w0.as_slice());
        self.take_peaks(duration);
        Ok(())
    }

    /// Keep a slot for a new step length; the oldest goes when all are taken, what
    /// they hold integrated first.
    fn remember(&mut self, key: usize, duration: f64, systems: Systems) -> Result<(), ModelError> {
        if self.pending.len() == PENDING_SLOTS {
            if self.pending[0].outer.nrows() > 0 {
                self.fold(systems)?;
            }
            self.pending.remove(0);
        }
        self.pending.push(Pending {
            key,
            duration,
            outer: DMatrix::zeros(0, 0),
        });
        Ok(())
    }

    /// A stretch whose length is not seen again (an event's, an integrator's step):
    /// integrated at once, by one exponential for all sources. Nothing changes on error.
    pub fn add_piece(&mut self, stretch: Stretch, systems: Systems) -> Result<(), ModelError> {
        let Some(stretch) = stretch.lasting() else {
            return Ok(());
        };
        let (key, ends, duration) = (stretch.key, stretch.ends, stretch.duration);
        self.peaks(stretch, systems)?;
        let slot = self.mode_rows(key, systems)?;
        let r = &self.modes[slot];
        let start = ends.0.component_div(&r.scale);
        let shares = stretch_integrals(
            (&r.system.dense, r.system.norm),
            &r.maxima.rows,
            &start,
            duration,
        )
        .map_err(failed)?;
        if shares.iter().any(|v| !v.is_finite()) {
            return Err(ModelError::new(
                "the running statistics over the step are not finite",
            ));
        }
        for (total, share) in self.integral.iter_mut().zip(&shares) {
            *total += share;
        }
        self.take_peaks(duration);
        Ok(())
    }

    /// The slot of the cached integrals of mode `key` over a step of length `bits`.
    fn form_slot(&self, key: usize, bits: u64) -> Option<usize> {
        self.forms
            .iter()
            .position(|(k, b, _)| *k == key && *b == bits)
    }

    /// Integrate everything pending (Van Loan's integrals per (mode, duration), cached).
    pub fn fold(&mut self, systems: Systems) -> Result<(), ModelError> {
        if self.pending.iter().all(|p| p.outer.nrows() == 0) {
            return Ok(());
        }
        let mut totals = self.integral.clone();
        for p in self.pending.iter().filter(|p| p.outer.nrows() > 0) {
            let bits = p.duration.to_bits();
            let slot = match self.form_slot(p.key, bits) {
                Some(slot) => slot,
                None => {
                    let (system, rows) = systems(p.key)?;
                    let integrals =
                        StepIntegrals::new(&system, &rows, p.duration).map_err(failed)?;
                    if self.forms.len() == CACHE_SLOTS {
                        self.forms.remove(0);
                    }
                    self.forms.push((p.key, bits, integrals));
                    self.forms.len() - 1
                }
            };
            let forms = &self.forms[slot].2;
            for (k, total) in totals.iter_mut().enumerate() {
                *total += forms.trace_with(k, &p.outer);
            }
        }
        if totals.iter().any(|v| !v.is_finite()) {
            return Err(ModelError::new(
                "the running statistics over the steps are not finite",
            ));
        }
        self.integral = totals;
        for p in &mut self.pending {
            p.outer = DMatrix::zeros(0, 0);
        }
        Ok(())
    }

    /// Write the statistics into `values` (after [`Running::fold`]): 0 before any time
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

    /// Put back what [`Running::accumulators`] took (add_piece leaves nothing pending).
    pub fn set_accumulators(&mut self, saved: Accumulators) {
        self.integral = saved.integral;
        self.peak = saved.peak;
        self.elapsed = saved.elapsed;
    }

    /// Drop the cached integrals and transitions (the plant's matrices changed); what
    /// is pending must be folded first.
    pub fn forget_cache(&mut self) {
        self.forms.clear();
        self.modes.clear();
    }

    /// The accumulators for the FMU state: elapsed time, integrals, peaks, then each
    /// pending slot as (key, duration, whether it holds a sum, the sum's entries if so).
    pub fn save(&self) -> Vec<f64> {
        let mut saved = vec![self.elapsed];
        saved.extend(&self.integral);
        saved.extend(&self.peak);
        saved.push(self.pending.len() as f64);
        for p in &self.pending {
            saved.push(p.key as f64);
            saved.push(p.duration);
            saved.push(if p.outer.nrows() > 0 { 1.0 } else { 0.0 });
            saved.extend(p.outer.iter());
        }
        saved
    }

    /// Take back accumulators from [`Running::save`] for a plant whose w has `length`
    /// entries and whose keys are below `keys`, refusing numbers no run makes; returns
    /// how many numbers it took.
    pub fn restore(
        &mut self,
        saved: &[f64],
        length: usize,
        keys: usize,
    ) -> Result<usize, ModelError> {
        let bad = |why: String| ModelError::new(format!("the saved running statistics {why}"));
        let n = self.sources.len();
        let head = 2 + 2 * n;
        if saved.len() < head {
            return Err(bad(format!(
                "have {} numbers, at least {head} expected",
                saved.len()
            )));
        }
        if let Some(v) = saved[..1 + 2 * n]
            .iter()
            .find(|v| !(v.is_finite() && **v >= 0.0))
        {
            return Err(bad(format!("hold {v}, not a finite number >= 0")));
        }
        let count = saved[head - 1];
        if !(count.fract() == 0.0 && (0.0..=PENDING_SLOTS as f64).contains(&count)) {
            return Err(bad(format!(
                "have {count} pending sums, not 0 to {PENDING_SLOTS}"
            )));
        }
        let mut pending = Vec::new();
        let mut at = head;
        for _ in 0..count as usize {
            let Some(&[key, duration, filled]) = saved.get(at..at + 3) else {
                return Err(bad(format!(
                    "have {} numbers, more expected for pending sum {}",
                    saved.len(),
                    pending.len() + 1
                )));
            };
            let size = match filled {
                0.0 => 0,
                1.0 => length,
                _ => return Err(bad("hold a pending sum no run makes".to_string())),
            };
            let entries = saved.get(at + 3..at + 3 + size * size).ok_or_else(|| {
                bad(format!(
                    "have {} numbers, {} expected",
                    saved.len(),
                    at + 3 + size * size
                ))
            })?;
            let fits = key.fract() == 0.0
                && key >= 0.0
                && key < keys as f64
                && duration.is_finite()
                && duration > 0.0;
            if !fits || entries.iter().any(|v| !v.is_finite()) {
                return Err(bad("hold a pending sum no run makes".to_string()));
            }
            pending.push(Pending {
                key: key as usize,
                duration,
                outer: DMatrix::from_column_slice(size, size, entries),
            });
            at += 3 + size * size;
        }
        let total = at;
        self.elapsed = saved[0];
        self.integral.copy_from_slice(&saved[1..1 + n]);
        self.peak.copy_from_slice(&saved[1 + n..1 + 2 * n]);
        self.pending = pending;
        self.last_completed = None;
        Ok(total)
    }
}

/// outer += w w' (both triangles: the sum is read as a whole), by columns, skipping
/// the entries of w that are zero (the slopes of held inputs).
fn add_outer(outer: &mut DMatrix<f64>, w: &[f64]) {
    let n = w.len();
    for (column, &wj) in outer.as_mut_slice().chunks_exact_mut(n).zip(w) {
        if wj != 0.0 {
            for (o, wi) in column.iter_mut().zip(w) {
                *o += wi * wj;
            }
        }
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
