//! A plant with switched elements in the linear-plant glue: the modes of a
//! [`Piecewise`] mechanism, stepped with event location, and the plant's outputs
//! evaluated in each mode from the terms they were defined with. Owns the per-mode
//! output rows (built when a mode is first entered), the mode in the FMU state, and
//! the constant input that the modes take after the table's inputs.

#![forbid(unsafe_code)]

use super::statistics::ramp_system;
use super::{OwnedTerm, Ports, SparseRows};
use crate::fmu::ModelError;
use crate::plant::mechanical::{FirstOrder, OutputRow};
use crate::plant::piecewise::{Element, Piecewise};
use crate::solver::events::{step, EventLimits, DEFAULT_LIMITS};
use crate::solver::events::{Mode, Switched};
use crate::solver::SolverError;
use nalgebra::{DMatrix, DVector};
use std::collections::BTreeMap;

/// The switched description a plant adds to its realisation.
#[derive(Debug, Clone)]
pub struct SwitchedPlant {
    pub piecewise: Piecewise,
    /// Each output's terms, in output order.
    pub definitions: Vec<Vec<OwnedTerm>>,
}

impl SwitchedPlant {
    /// A plant from its base mechanism (the constant input last) and elements.
    pub fn new(
        base: crate::plant::mechanical::Mechanism,
        elements: Vec<Element>,
        definitions: Vec<Vec<OwnedTerm>>,
    ) -> Result<Self, ModelError> {
        Ok(SwitchedPlant {
            piecewise: Piecewise::new(base, elements)?,
            definitions,
        })
    }
}

/// One output term as part of a row in a mode.
fn add_term(
    row: &mut OutputRow,
    term: &OwnedTerm,
    fo: &FirstOrder,
    ports: &Ports,
    unity: usize,
    states: &[usize],
    force: &dyn Fn(usize) -> Option<OutputRow>,
) -> Result<(), ModelError> {
    match term {
        OwnedTerm::Position(g, f) => fo.position(row, g, *f),
        OwnedTerm::Velocity(g, f) => fo.velocity(row, g, *f),
        OwnedTerm::Acceleration(g, f) => fo.acceleration(row, g, *f),
        OwnedTerm::Input(vr, f) => fo.input(row, ports.input(*vr)?, *f),
        OwnedTerm::InputRate(vr, f) => fo.input_rate(row, ports.input(*vr)?, *f),
        OwnedTerm::Constant(f) => fo.input(row, unity, *f),
        OwnedTerm::Weighted(w, f) => {
            if !fo.weighted(row, *w, *f) {
                return Err(ModelError::new(format!(
                    "the mechanism has no weighting {w}"
                )));
            }
        }
        OwnedTerm::Lagged(l, f) => {
            if !fo.lagged(row, *l, *f) {
                return Err(ModelError::new(format!("the mechanism has no lag {l}")));
            }
        }
        OwnedTerm::InState(element, state, f) => {
            if states.get(*element) == Some(state) {
                fo.input(row, unity, *f);
            }
        }
        OwnedTerm::ElementForce(element, f) => {
            let part = force(*element)
                .ok_or_else(|| ModelError::new(format!("no switched element {element}")))?;
            for (slot, v) in row.c.iter_mut().zip(&part.c) {
                *slot += f * v;
            }
            for (slot, v) in row.d.iter_mut().zip(&part.d) {
                *slot += f * v;
            }
            for (slot, v) in row.e.iter_mut().zip(&part.e) {
                *slot += f * v;
            }
        }
    }
    Ok(())
}

/// A switched plant while it runs: its mode, its rows per mode and its buffers.
#[derive(Debug, Clone)]
pub(super) struct Running {
    pub plant: SwitchedPlant,
    pub mode: usize,
    /// The rows of each mode entered so far.
    rows: BTreeMap<usize, SparseRows>,
    /// z = (x, u, 1, u', 0).
    z: Vec<f64>,
    states: usize,
    limits: EventLimits,
}

impl Running {
    pub fn new(plant: SwitchedPlant, states: usize, inputs: usize) -> Self {
        Running {
            plant,
            mode: 0,
            rows: BTreeMap::new(),
            z: vec![0.0; states + 2 * (inputs + 1)],
            states,
            limits: DEFAULT_LIMITS,
        }
    }

    /// z from the state, the table's inputs and their slopes.
    /// Put the state, the inputs and their slopes into z.
    pub fn load(&mut self, x: &[f64], ports: &Ports, values: &[f64], slopes: &[f64]) {
        let (n, m) = (self.states, ports.inputs.len());
        self.z[..n].copy_from_slice(x);
        for (k, &vr) in ports.inputs.iter().enumerate() {
            self.z[n + k] = values.get(vr).copied().unwrap_or(0.0);
            self.z[n + m + 1 + k] = slopes.get(vr).copied().unwrap_or(0.0);
        }
        self.z[n + m] = 1.0;
        self.z[n + 2 * m + 1] = 0.0;
    }

    fn inputs_of(&self, ports: &Ports) -> (Vec<f64>, Vec<f64>) {
        let (n, m) = (self.states, ports.inputs.len());
        (
            self.z[n..n + m + 1].to_vec(),
            self.z[n + m + 1..n + 2 * m + 2].to_vec(),
        )
    }

    /// The mode that holds at the start, with the state moved to its velocity variables.
    pub fn start(
        &mut self,
        x: &mut [f64],
        ports: &Ports,
        values: &[f64],
    ) -> Result<(), ModelError> {
        let zero = vec![0.0; values.len()];
        self.load(x, ports, values, &zero);
        let (u, slope) = self.inputs_of(ports);
        let linear_beta = self.plant.piecewise.first_order(0)?.beta.clone();
        self.mode = self.plant.piecewise.consistent_mode(x, &u, &slope)?;
        let beta = &self.plant.piecewise.first_order(self.mode)?.beta;
        shift_velocities(x, &linear_beta, beta, &u);
        Ok(())
    }

    /// One exact step with event location; `x` is the state before and after. Returns
    /// the stretches travelled in each mode, with w = z at the start of each.
    pub fn step(
        &mut self,
        x: &mut [f64],
        ports: &Ports,
        values: &[f64],
        slopes: &[f64],
        h: f64,
    ) -> Result<Vec<Piece>, ModelError> {
        self.load(x, ports, values, slopes);
        let (u, slope) = self.inputs_of(ports);
        let mut mode = self.mode;
        let mut recorder = Recorder {
            piecewise: &mut self.plant.piecewise,
            pieces: Vec::new(),
            switched: false,
            slope: &slope,
        };
        step(&mut recorder, &mut mode, x, &u, &slope, h, &self.limits)
            .map_err(|e| ModelError::new(e.to_string()))?;
        let pieces = recorder.pieces;
        self.mode = mode;
        Ok(pieces)
    }

    /// Realise the current mode and its rows, so that the read-only queries
    /// (derivatives, directional derivatives) find them; called whenever the mode may
    /// have changed.
    pub fn prepare_current(&mut self, ports: &Ports, continuous: usize) -> Result<(), ModelError> {
        let mode = self.mode;
        self.plant.piecewise.first_order(mode)?;
        if !self.rows.contains_key(&mode) {
            let rows = self.build_rows(mode, ports, continuous)?;
            self.rows.insert(mode, rows);
        }
        Ok(())
    }

    /// The rows of the outputs, states and derivatives in the current mode.
    fn prepared_rows(&self) -> Result<&SparseRows, ModelError> {
        self.rows
            .get(&self.mode)
            .ok_or_else(|| ModelError::new(format!("mode {} is not prepared", self.mode)))
    }

    /// Each output's row in `mode`, with the mode's first-order form.
    fn output_rows(
        &mut self,
        mode: usize,
        ports: &Ports,
    ) -> Result<(FirstOrder, Vec<OutputRow>), ModelError> {
        let piecewise = &mut self.plant.piecewise;
        let unity = piecewise.unity();
        let states = piecewise.states_of(mode);
        let forces: Vec<OutputRow> = (0..piecewise.element_count())
            .map(|e| piecewise.force(mode, e).cloned())
            .collect::<Result<_, _>>()?;
        let fo = piecewise.first_order(mode)?.clone();
        let mut rows = Vec::with_capacity(self.plant.definitions.len());
        for terms in &self.plant.definitions {
            let mut row = fo.row();
            for term in terms {
                add_term(&mut row, term, &fo, ports, unity, &states, &|k| {
                    forces.get(k).cloned()
                })?;
            }
            rows.push(row);
        }
        Ok((fo, rows))
    }

    /// For the running statistics of outputs `sources` (value references) in `mode`:
    /// w' = M w over w = z, and each source's row over z.
    pub fn statistics_system(
        &mut self,
        mode: usize,
        ports: &Ports,
        sources: &[usize],
    ) -> Result<(DMatrix<f64>, Vec<DVector<f64>>), ModelError> {
        let (fo, rows) = self.output_rows(mode, ports)?;
        let length = self.z.len();
        let picked = sources
            .iter()
            .map(|&vr| {
                let row = &rows[ports.output(vr)?];
                Ok(DVector::from_iterator(
                    length,
                    row.c.iter().chain(&row.d).chain(&row.e).copied(),
                ))
            })
            .collect::<Result<_, ModelError>>()?;
        Ok((ramp_system(&fo.a, &fo.b), picked))
    }

    fn build_rows(
        &mut self,
        mode: usize,
        ports: &Ports,
        continuous: usize,
    ) -> Result<SparseRows, ModelError> {
        let (fo, rows) = self.output_rows(mode, ports)?;
        let (n, m1) = (fo.a.nrows(), fo.inputs());
        let p = self.plant.definitions.len();
        let total = p + 2 * continuous;
        let mut c = DMatrix::zeros(total, n);
        let mut d = DMatrix::zeros(total, m1);
        let mut e = DMatrix::zeros(total, m1);
        for (i, row) in rows.iter().enumerate() {
            for j in 0..n {
                c[(i, j)] = row.c[j];
            }
            for j in 0..m1 {
                d[(i, j)] = row.d[j];
                e[(i, j)] = row.e[j];
            }
        }
        for i in 0..continuous.min(n) {
            c[(p + i, i)] = 1.0;
            let k = p + continuous + i;
            c.row_mut(k).copy_from(&fo.a.row(i));
            d.row_mut(k).copy_from(&fo.b.row(i));
        }
        Ok(SparseRows::new(&[&c, &d, &e]))
    }

    /// Apply the current mode's rows `rows` at the z last loaded ([`Running::load`]),
    /// writing each with its index.
    pub fn apply_current(
        &mut self,
        ports: &Ports,
        continuous: usize,
        rows: std::ops::Range<usize>,
        write: impl FnMut(usize, f64),
    ) -> Result<(), ModelError> {
        self.prepare_current(ports, continuous)?;
        let sparse = self
            .rows
            .get(&self.mode)
            .ok_or_else(|| ModelError::new(format!("mode {} is not prepared", self.mode)))?;
        sparse.apply_rows(rows, &self.z, write);
        Ok(())
    }

    /// The derivatives of the rows: the same map at (x', u', 0). The current mode must
    /// be prepared ([`Running::prepare_current`]).
    pub fn derivatives(
        &self,
        x: &[f64],
        ports: &Ports,
        values: &[f64],
        slopes: &[f64],
        write: impl FnMut(usize, f64),
    ) -> Result<(), ModelError> {
        let (n, m) = (self.states, ports.inputs.len());
        let mut u = vec![1.0; m + 1];
        let mut slope = vec![0.0; m + 1];
        for (k, &vr) in ports.inputs.iter().enumerate() {
            u[k] = values.get(vr).copied().unwrap_or(0.0);
            slope[k] = slopes.get(vr).copied().unwrap_or(0.0);
        }
        let fo = self
            .plant
            .piecewise
            .realised_first_order(self.mode)
            .ok_or_else(|| ModelError::new(format!("mode {} is not prepared", self.mode)))?;
        let mut z_dot = vec![0.0; self.z.len()];
        for (i, slot) in z_dot.iter_mut().enumerate().take(n) {
            *slot = (0..n).map(|j| fo.a[(i, j)] * x[j]).sum::<f64>()
                + (0..u.len()).map(|j| fo.b[(i, j)] * u[j]).sum::<f64>();
        }
        z_dot[n..n + slope.len()].copy_from_slice(&slope);
        self.prepared_rows()?.apply(&z_dot, write);
        Ok(())
    }

    /// The rows applied to a seed over z (directional derivatives); the current mode
    /// must be prepared.
    pub fn apply_seed(
        &self,
        seed: &[f64],
        write: impl FnMut(usize, f64),
    ) -> Result<(), ModelError> {
        self.prepared_rows()?.apply(seed, write);
        Ok(())
    }

    /// The column of z for the table input number `k`.
    pub fn input_column(&self, k: usize) -> usize {
        self.states + k
    }

    pub fn z_len(&self) -> usize {
        self.z.len()
    }

    /// A new parameter set's plant, in the same mode, velocities kept.
    pub fn retuned(
        &mut self,
        plant: SwitchedPlant,
        x: &mut [f64],
        ports: &Ports,
        values: &[f64],
    ) -> Result<Self, ModelError> {
        let zero = vec![0.0; values.len()];
        self.load(x, ports, values, &zero);
        let (u, _) = self.inputs_of(ports);
        let old = self.plant.piecewise.first_order(self.mode)?.beta.clone();
        let mut next = Running::new(plant, self.states, ports.inputs.len());
        next.mode = self.mode;
        let new = next.plant.piecewise.first_order(next.mode)?.beta.clone();
        shift_velocities(x, &old, &new, &u);
        Ok(next)
    }
}

/// A stretch of a step in one mode: the mode, w = (x, u, 1, u', 0) at its start and at
/// its end (before any switch), and how long it lasted.
#[derive(Debug, Clone)]
pub struct Piece {
    pub mode: usize,
    pub w: DVector<f64>,
    pub end: DVector<f64>,
    pub duration: f64,
}

impl Piece {
    /// The stretch the statistics add.
    pub fn stretch(&self) -> super::statistics::Stretch<'_> {
        super::statistics::Stretch {
            key: self.mode,
            ends: (&self.w, &self.end),
            duration: self.duration,
        }
    }
}

/// The piecewise plant, noting the stretches a step travels (consecutive sub-steps in
/// one mode joined into one).
struct Recorder<'a> {
    piecewise: &'a mut Piecewise,
    pieces: Vec<Piece>,
    /// Whether a switch was asked for since the last stretch.
    switched: bool,
    slope: &'a [f64],
}

impl Switched for Recorder<'_> {
    fn mode(&mut self, index: usize) -> Result<&mut Mode, SolverError> {
        self.piecewise.mode(index)
    }

    fn next_mode(&mut self, mode: usize, guard: usize, x: &mut [f64], u: &[f64]) -> usize {
        self.switched = true;
        self.piecewise.next_mode(mode, guard, x, u)
    }

    fn travelled(&mut self, mode: usize, x: &[f64], u: &[f64], duration: f64, end: &[f64]) {
        let layout = |x: &[f64], u: &[f64]| {
            DVector::from_iterator(
                x.len() + u.len() + self.slope.len(),
                x.iter().chain(u).chain(self.slope).copied(),
            )
        };
        let u_end: Vec<f64> = u
            .iter()
            .zip(self.slope)
            .map(|(u, s)| u + duration * s)
            .collect();
        match self.pieces.last_mut() {
            Some(last) if !self.switched && last.mode == mode => {
                last.duration += duration;
                last.end = layout(end, &u_end);
            }
            _ => self.pieces.push(Piece {
                mode,
                w: layout(x, u),
                end: layout(end, &u_end),
                duration,
            }),
        }
        self.switched = false;
    }
}

/// Keep q' = w + beta u when beta changes: w += (beta_from - beta_to) u.
fn shift_velocities(x: &mut [f64], from: &DMatrix<f64>, to: &DMatrix<f64>, u: &[f64]) {
    for dof in 0..from.nrows().min(to.nrows()) {
        let shift: f64 = (0..from.ncols().min(to.ncols()))
            .map(|j| (from[(dof, j)] - to[(dof, j)]) * u.get(j).copied().unwrap_or(0.0))
            .sum();
        if let Some(w) = x.get_mut(2 * dof + 1) {
            *w += shift;
        }
    }
}
