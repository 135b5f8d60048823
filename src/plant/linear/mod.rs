//! Generic glue from any linear plant to the [`Model`] trait, written once: a plant
//! supplies its variable table and, for the parameters in the value array, a validated
//! [`Realisation`] (A, B, C, D, E and the initial state); this module does the rest:
//! the exact step with zero- and first-order hold and its cache, the outputs, their
//! derivatives, the FMU state and the modal calculated parameters.
//!
//! Inputs are the table's inputs in table order (the columns of B, D and E), outputs
//! its outputs in table order (the rows of C, D and E). Per step the state, the inputs
//! and their slopes are laid out once as z = (x, u, u'): the step is x(t + h) =
//! [Phi G0 G1] z and the outputs are y = [C D E] z, kept as sparse rows.

#![forbid(unsafe_code)]

mod reuse;
pub mod statistics;
pub mod structure;
pub mod switched;
pub mod time_scale;

use crate::fmu::{
    check_saved_finite, saved_flag, Capability, Causality, Directional, ModalFigure, Model,
    ModelError, ModelSpec, Role,
};
use crate::plant::mechanical::modes::{modes, Motion};
use crate::plant::mechanical::{Coordinate, FirstOrder, Mechanism, OutputRow};
use crate::solver::StepCache;
use nalgebra::DMatrix;
use statistics::Stretch;
use std::marker::PhantomData;
use std::ops::Range;

/// Realises a linear plant for the parameters in a value array (the analyses and
/// the model structure work on it).
pub type Realiser = fn(&[f64]) -> Result<Realisation, ModelError>;

/// Why a plant with switched effects does not run under Model Exchange: its mode
/// changes would need event indicators, which it does not declare.
const MODEL_EXCHANGE_REFUSAL: &str = "Model Exchange is not offered with switched effects on (tire_lift_off, two_rate_damper, end_stops or a friction force): use Co-Simulation, whose steps locate the switches exactly";

/// x' = A x + B u, y = C x + D u + E u', and where the plant starts.
#[derive(Debug, Clone)]
pub struct Realisation {
    pub state_names: Vec<String>,
    pub a: DMatrix<f64>,
    pub b: DMatrix<f64>,
    pub c: DMatrix<f64>,
    pub d: DMatrix<f64>,
    pub e: DMatrix<f64>,
    /// Constant parts of the outputs, in output order (zero for most).
    pub output_constants: Vec<f64>,
    /// x(t0) for the parameters and the inputs at the start.
    pub initial_state: Vec<f64>,
    /// With switched effects on: the plant as modes; `a` to `e` stay the plant with
    /// every element in its first state, for the analyses.
    pub switched: Option<switched::SwitchedPlant>,
    /// What a mechanical plant adds: masses, motions, which coordinates are vertical.
    pub mechanics: Option<Mechanics>,
    /// How many of the last states are weightings the plant drives (they do not act
    /// on it): the comfort filter.
    pub weighting_states: usize,
    /// Value references of the inputs this realisation was built for, held over each
    /// step: the semi-active dampers' commands, which enter A (empty for most plants).
    pub scheduling: Vec<usize>,
    /// Each damper command input with the output that reports the coefficient in
    /// force: no linear input and output of the plant (the analyses leave them out).
    pub commands: Vec<(usize, usize)>,
}

impl Realisation {
    /// The plant without its weightings and damper commands, for paper 1's analyses of
    /// the plant itself: the leading states, the outputs that do not read a weighting
    /// and do not report a command (their rows in the second value, in output order),
    /// and the inputs that are no command (their columns in the third, for `ports`).
    pub fn without_weightings(&self, ports: &Ports) -> (Realisation, Vec<usize>, Vec<usize>) {
        let n = self.a.nrows() - self.weighting_states;
        let reports = |i: usize| {
            self.commands
                .iter()
                .any(|&(_, out)| ports.outputs.get(i) == Some(&out))
        };
        let kept: Vec<usize> = (0..self.c.nrows())
            .filter(|&i| (n..self.c.ncols()).all(|j| self.c[(i, j)] == 0.0) && !reports(i))
            .collect();
        let inputs: Vec<usize> = (0..self.b.ncols())
            .filter(|&k| {
                self.commands
                    .iter()
                    .all(|&(vr, _)| ports.inputs.get(k) != Some(&vr))
            })
            .collect();
        let pick = |m: &DMatrix<f64>| {
            DMatrix::from_fn(kept.len(), inputs.len(), |i, j| m[(kept[i], inputs[j])])
        };
        let plant = Realisation {
            state_names: self.state_names[..n].to_vec(),
            a: self.a.view((0, 0), (n, n)).into_owned(),
            b: DMatrix::from_fn(n, inputs.len(), |i, j| self.b[(i, inputs[j])]),
            c: DMatrix::from_fn(kept.len(), n, |i, j| self.c[(kept[i], j)]),
            d: pick(&self.d),
            e: pick(&self.e),
            output_constants: kept.iter().map(|&i| self.output_constants[i]).collect(),
            initial_state: self.initial_state[..n].to_vec(),
            switched: None,
            mechanics: self.mechanics.clone(),
            weighting_states: 0,
            scheduling: Vec::new(),
            commands: Vec::new(),
        };
        (plant, kept, inputs)
    }
}

/// The second-order facts behind a mechanical plant's realisation.
#[derive(Debug, Clone)]
pub struct Mechanics {
    /// The mass matrix's diagonal: masses [kg] and inertias [kg.m2].
    pub masses: Vec<f64>,
    /// The named motions that name the modes.
    pub motions: Vec<Motion>,
    /// Whether gravity acts on each degree of freedom (vertical, not a rotation).
    pub vertical: Vec<bool>,
    /// M^-1 Cu: the velocity state of degree of freedom i is q'_i - (beta u)_i.
    pub beta: DMatrix<f64>,
}

/// What a linear plant supplies.
pub trait LinearPlant: Send + 'static {
    /// The variable table and the rest of the static description.
    fn spec() -> &'static ModelSpec;

    /// Check the parameters in `values` (naming the culprit) and realise the plant.
    fn realise(values: &[f64]) -> Result<Realisation, ModelError>;
}

/// The value references of a table's inputs and its linear outputs (not the running
/// statistics, [`statistics`]), in table order, and of the equilibrium switch if the
/// table has one.
#[derive(Debug, Clone)]
pub struct Ports {
    pub inputs: Vec<usize>,
    pub outputs: Vec<usize>,
    pub equilibrium: Option<usize>,
    /// The name of the equilibrium switch, for the errors it leads to.
    pub equilibrium_name: &'static str,
}

impl Ports {
    pub fn of(spec: &ModelSpec) -> Self {
        let with = |causality| {
            spec.variables
                .iter()
                .enumerate()
                .filter(|&(vr, v)| v.causality == causality && spec.statistic(vr).is_none())
                .map(|(vr, _)| vr)
                .collect()
        };
        Ports {
            inputs: with(Causality::Input),
            outputs: with(Causality::Output),
            equilibrium: spec.switch(Capability::StartInEquilibrium),
            equilibrium_name: spec
                .switch(Capability::StartInEquilibrium)
                .map_or("", |vr| spec.variables[vr].name),
        }
    }

    /// The column of input `vr` in B, D and E.
    pub fn input(&self, vr: usize) -> Result<usize, ModelError> {
        self.inputs
            .iter()
            .position(|&i| i == vr)
            .ok_or_else(|| ModelError::new(format!("value reference {vr} is not an input")))
    }

    /// The row of output `vr` in C, D and E.
    pub fn output(&self, vr: usize) -> Result<usize, ModelError> {
        self.outputs
            .iter()
            .position(|&o| o == vr)
            .ok_or_else(|| ModelError::new(format!("value reference {vr} is not an output")))
    }
}

/// A term of an output written as a physical quantity, over a coordinate held as `C`
/// (borrowed while a model defines its outputs, owned where a switched plant keeps
/// them for every mode).
#[derive(Debug, Clone, PartialEq)]
pub enum TermOf<C> {
    /// factor times the coordinate's displacement.
    Position(C, f64),
    /// factor times the coordinate's velocity.
    Velocity(C, f64),
    /// factor times the coordinate's acceleration.
    Acceleration(C, f64),
    /// factor times the input with this value reference.
    Input(usize, f64),
    /// factor times the rate of the input with this value reference.
    InputRate(usize, f64),
    /// a constant.
    Constant(f64),
    /// factor times the force of switched element `index` ([`crate::plant::piecewise`]).
    ElementForce(usize, f64),
    /// the constant factor while switched element `index` is in state `state`, else 0.
    InState(usize, usize, f64),
    /// factor times the output of the mechanism's appended weighting `index`.
    Weighted(usize, f64),
    /// factor times the state of the mechanism's lag `index` (a cylinder's pressure).
    Lagged(usize, f64),
}

/// A term as a model writes it.
pub type Term<'a> = TermOf<&'a Coordinate>;

/// A [`Term`] kept for evaluation in every mode of a switched plant.
pub type OwnedTerm = TermOf<Coordinate>;

impl OwnedTerm {
    fn of(term: &Term) -> Self {
        use TermOf::*;
        match *term {
            Position(g, f) => Position(g.clone(), f),
            Velocity(g, f) => Velocity(g.clone(), f),
            Acceleration(g, f) => Acceleration(g.clone(), f),
            Input(vr, f) => Input(vr, f),
            InputRate(vr, f) => InputRate(vr, f),
            Constant(f) => Constant(f),
            ElementForce(e, f) => ElementForce(e, f),
            InState(e, state, f) => InState(e, state, f),
            Weighted(w, f) => Weighted(w, f),
            Lagged(l, f) => Lagged(l, f),
        }
    }
}

/// Output `vr` asks for a weighting the mechanism does not have.
pub(crate) fn no_weighting(vr: usize, index: usize) -> ModelError {
    ModelError::new(format!(
        "output {vr}: the mechanism has no weighting {index}"
    ))
}

/// Output `vr` asks for a lag the mechanism does not have.
pub(crate) fn no_lag(vr: usize, index: usize) -> ModelError {
    ModelError::new(format!("output {vr}: the mechanism has no lag {index}"))
}

/// Builds the [`Realisation`] of a [`Mechanism`], output by output.
pub struct MechanicalOutputs {
    first_order: FirstOrder,
    ports: Ports,
    rows: Vec<Option<OutputRow>>,
    /// Each output's constant part (terms `Constant` in the linear plant).
    constants: Vec<f64>,
    /// Each output's terms, for the modes of a switched plant.
    definitions: Vec<Vec<OwnedTerm>>,
    /// Whether this only records terms (a switched plant's base).
    recording: bool,
    masses: Vec<f64>,
    vertical: Vec<bool>,
    dof_names: Vec<(&'static str, &'static str)>,
}

impl MechanicalOutputs {
    pub fn new(mechanism: &Mechanism, ports: Ports) -> Result<Self, ModelError> {
        Self::build(mechanism, ports, false)
    }

    /// Outputs of a switched plant's base mechanism: the terms are kept for its modes
    /// (element forces allowed), the rows here are not used.
    pub fn recording(mechanism: &Mechanism, ports: Ports) -> Result<Self, ModelError> {
        Self::build(mechanism, ports, true)
    }

    fn build(mechanism: &Mechanism, ports: Ports, recording: bool) -> Result<Self, ModelError> {
        let first_order = mechanism.realise()?;
        Ok(MechanicalOutputs {
            recording,
            rows: vec![None; ports.outputs.len()],
            constants: vec![0.0; ports.outputs.len()],
            definitions: vec![Vec::new(); ports.outputs.len()],
            first_order,
            ports,
            masses: mechanism.masses.clone(),
            vertical: mechanism.vertical.clone(),
            dof_names: mechanism.dof_names.clone(),
        })
    }

    pub fn first_order(&self) -> &FirstOrder {
        &self.first_order
    }

    /// Output `vr` is the sum of these terms. In the linear plant a switched element's
    /// force or state counts as its first state's (a tire on the ground, a free stop).
    pub fn define(&mut self, vr: usize, terms: &[Term]) -> Result<(), ModelError> {
        let fo = &self.first_order;
        let mut row = fo.row();
        let mut constant = 0.0;
        for term in terms {
            match *term {
                Term::Position(g, f) => fo.position(&mut row, g, f),
                Term::Velocity(g, f) => fo.velocity(&mut row, g, f),
                Term::Acceleration(g, f) => fo.acceleration(&mut row, g, f),
                Term::Input(input, f) => fo.input(&mut row, self.ports.input(input)?, f),
                Term::InputRate(input, f) => fo.input_rate(&mut row, self.ports.input(input)?, f),
                Term::Weighted(w, f) => {
                    if !fo.weighted(&mut row, w, f) {
                        return Err(no_weighting(vr, w));
                    }
                }
                Term::Lagged(l, f) => {
                    if !fo.lagged(&mut row, l, f) {
                        return Err(no_lag(vr, l));
                    }
                }
                Term::Constant(f) | Term::InState(_, 0, f) => constant += f,
                Term::InState(..) => {}
                Term::ElementForce(..) if self.recording => {}
                Term::ElementForce(..) => {
                    return Err(ModelError::new(format!(
                        "output {vr}: an element's force is defined only in a switched plant"
                    )))
                }
            }
        }
        let index = self.ports.output(vr)?;
        self.rows[index] = Some(row);
        self.constants[index] = constant;
        self.definitions[index] = terms.iter().map(OwnedTerm::of).collect();
        Ok(())
    }

    /// Each output's terms, in output order, for a switched plant's modes.
    pub fn definitions(&self) -> &[Vec<OwnedTerm>] {
        &self.definitions
    }

    /// The realisation, starting at the physical positions `q0` and velocities `v0`
    /// under the inputs `u0` (the values at the inputs' value references).
    pub fn finish(
        self,
        q0: &[f64],
        v0: &[f64],
        values: &[f64],
        motions: Vec<Motion>,
    ) -> Result<Realisation, ModelError> {
        let MechanicalOutputs {
            first_order,
            ports,
            rows,
            constants,
            masses,
            vertical,
            dof_names,
            ..
        } = self;
        let rows: Vec<OutputRow> = match rows.iter().position(|r| r.is_none()) {
            Some(index) => {
                return Err(ModelError::new(format!(
                    "output with value reference {} is not defined",
                    ports.outputs[index]
                )))
            }
            None => rows.into_iter().flatten().collect(),
        };
        let (p, n, m) = (rows.len(), first_order.a.nrows(), first_order.inputs());
        let c = DMatrix::from_fn(p, n, |i, j| rows[i].c[j]);
        let d = DMatrix::from_fn(p, m, |i, j| rows[i].d[j]);
        let e = DMatrix::from_fn(p, m, |i, j| rows[i].e[j]);
        let u0: Vec<f64> = ports.inputs.iter().map(|&vr| values[vr]).collect();
        let initial_state = first_order.state_from_physical(q0, v0, &u0);
        // The second state of each degree of freedom is its velocity, shifted by the
        // tire dampers' share of the inputs where there is one.
        let mut state_names: Vec<String> = dof_names
            .iter()
            .enumerate()
            .flat_map(|(i, (position, velocity))| {
                let shifted = (0..m).any(|k| first_order.beta[(i, k)] != 0.0);
                let velocity = if shifted {
                    format!("{velocity} - beta u")
                } else {
                    velocity.to_string()
                };
                [position.to_string(), velocity]
            })
            .collect();
        state_names.extend(first_order.lags.iter().map(|(_, lag)| lag.name.to_string()));
        for (_, w) in &first_order.weighted {
            state_names.extend((1..=w.filter.order()).map(|k| format!("{}{k}", w.name)));
        }
        let weighting_states = first_order.weighting_states();
        Ok(Realisation {
            state_names,
            a: first_order.a,
            b: first_order.b,
            c,
            d,
            e,
            output_constants: constants,
            initial_state,
            switched: None,
            scheduling: Vec::new(),
            commands: Vec::new(),
            weighting_states,
            mechanics: Some(Mechanics {
                masses,
                motions,
                vertical,
                beta: first_order.beta,
            }),
        })
    }
}

/// y = M z as sparse rows over z = (x, u, u').
#[derive(Debug, Clone, Default)]
struct SparseRows {
    /// (column, coefficient) of the nonzero entries, row after row.
    entries: Vec<(usize, f64)>,
    /// End of each row in `entries`.
    ends: Vec<usize>,
    /// The number of columns: a z that long is read without a check per entry.
    width: usize,
}

impl SparseRows {
    fn new(blocks: &[&DMatrix<f64>]) -> Self {
        let mut rows = SparseRows {
            width: blocks.iter().map(|b| b.ncols()).sum(),
            ..SparseRows::default()
        };
        let count = blocks.first().map_or(0, |b| b.nrows());
        for i in 0..count {
            let mut offset = 0;
            for block in blocks {
                for j in 0..block.ncols() {
                    let value = block[(i, j)];
                    if value != 0.0 {
                        rows.entries.push((offset + j, value));
                    }
                }
                offset += block.ncols();
            }
            rows.ends.push(rows.entries.len());
        }
        rows
    }

    #[inline]
    fn apply(&self, z: &[f64], write: impl FnMut(usize, f64)) {
        self.apply_rows(0..self.ends.len(), z, write);
    }

    /// The rows in `rows` alone (the outputs, or the states and derivatives), each
    /// written with its index among all rows.
    #[inline]
    fn apply_rows(&self, rows: Range<usize>, z: &[f64], mut write: impl FnMut(usize, f64)) {
        if z.len() < self.width {
            // A short z (never from the glue): its missing entries read as zero.
            let mut padded = z.to_vec();
            padded.resize(self.width, 0.0);
            return self.apply_rows(rows, &padded, write);
        }
        let z = &z[..self.width];
        let rows = rows.start.min(self.ends.len())..rows.end.min(self.ends.len());
        let mut start = match rows.start {
            0 => 0,
            first => self.ends[first - 1],
        };
        for i in rows {
            let end = self.ends[i];
            let mut sum = 0.0;
            for &(column, coefficient) in self.entries.get(start..end).unwrap_or(&[]) {
                if let Some(v) = z.get(column) {
                    sum += coefficient * v;
                }
            }
            start = end;
            write(i, sum);
        }
    }
}

/// What stepping needs once the parameters are checked.
#[derive(Debug, Clone)]
struct Prepared {
    ports: Ports,
    /// A and B, for a new step size and for output derivatives.
    a: DMatrix<f64>,
    b: DMatrix<f64>,
    states: usize,
    /// z = (x, u, u'); the state lives in its first `states` entries.
    z: Vec<f64>,
    next: Vec<f64>,
    /// The outputs, then the continuous states, then their derivatives, over z.
    rows: SparseRows,
    /// The value reference each of `rows` writes.
    targets: Vec<usize>,
    /// Outputs with a constant part: (row, constant).
    constants: Vec<(usize, f64)>,
    cache: StepCache,
    /// With switched effects on: the modes, and the mode the plant is in (boxed: a
    /// linear instance pays one pointer for it).
    switched: Option<Box<switched::Running>>,
    /// The running statistics the table declares, with the rows of their outputs over
    /// w = z (w' = M w is built from A and B when a cache needs it).
    statistics: Option<Box<Statistics>>,
    /// The inputs this realisation was built for ([`Realisation::scheduling`]) and
    /// the bits of their values then.
    scheduling: Vec<usize>,
    schedule_key: Vec<u64>,
}

/// The running statistics of a plant and what the linear plant steps them with.
#[derive(Debug, Clone)]
struct Statistics {
    running: statistics::Running,
    rows: Vec<nalgebra::DVector<f64>>,
    /// w0 and w1 of the step being added, kept so that a step allocates nothing.
    ends: (nalgebra::DVector<f64>, nalgebra::DVector<f64>),
}

impl Statistics {
    /// Set the step's ends from z = (x, u, u') at its start and the state `next` at
    /// its end, where the inputs have ramped by h u'.
    fn step_ends(&mut self, z: &[f64], next: &[f64], h: f64) {
        let (w0, w1) = &mut self.ends;
        if w0.len() != z.len() {
            *w0 = nalgebra::DVector::zeros(z.len());
            *w1 = nalgebra::DVector::zeros(z.len());
        }
        w0.copy_from_slice(z);
        w1.copy_from_slice(z);
        let states = next.len();
        w1.rows_mut(0, states).copy_from_slice(next);
        let m = (z.len() - states) / 2;
        for k in 0..m {
            w1[states + k] += h * z[states + m + k];
        }
    }

    /// The step of the linear plant set by [`Statistics::step_ends`]: `recurring` when
    /// its length comes again (Co-Simulation), else integrated at once (a Model
    /// Exchange step).
    fn add(
        &mut self,
        (a, b): (&DMatrix<f64>, &DMatrix<f64>),
        h: f64,
        recurring: bool,
    ) -> Result<(), ModelError> {
        let Statistics {
            running,
            rows,
            ends,
        } = self;
        let ends = (&ends.0, &ends.1);
        // Built only when a cache needs it: the instance does not keep it.
        let systems = &mut |_| Ok((statistics::ramp_system(a, b), rows.clone()));
        let stretch = Stretch {
            key: 0,
            ends,
            duration: h,
        };
        if recurring {
            running.add(stretch, systems)
        } else {
            running.add_piece(stretch, systems)
        }
    }
}

impl Prepared {
    fn new(
        realisation: &Realisation,
        spec: &ModelSpec,
        continuous: &[(usize, usize)],
        state: &[f64],
        values: &[f64],
    ) -> Self {
        let ports = Ports::of(spec);
        let n = realisation.a.nrows();
        let m = ports.inputs.len();
        let mut z = vec![0.0; n + 2 * m];
        z[..n].copy_from_slice(state);
        // States are x itself; derivatives are A x + B u (no u': that is what the
        // shifted velocity states are for).
        let p = realisation.c.nrows();
        let rows = p + 2 * continuous.len();
        let mut c = DMatrix::zeros(rows, n);
        let mut d = DMatrix::zeros(rows, m);
        let mut e = DMatrix::zeros(rows, m);
        c.rows_mut(0, p).copy_from(&realisation.c);
        d.rows_mut(0, p).copy_from(&realisation.d);
        e.rows_mut(0, p).copy_from(&realisation.e);
        for i in 0..continuous.len().min(n) {
            c[(p + i, i)] = 1.0;
            let k = p + continuous.len() + i;
            c.row_mut(k).copy_from(&realisation.a.row(i));
            d.row_mut(k).copy_from(&realisation.b.row(i));
        }
        let mut targets = ports.outputs.clone();
        targets.extend(continuous.iter().map(|&(state, _)| state));
        targets.extend(continuous.iter().map(|&(_, derivative)| derivative));
        let constants = realisation
            .output_constants
            .iter()
            .enumerate()
            .filter(|(_, &k)| k != 0.0)
            .map(|(i, &k)| (i, k))
            .collect();
        let switched = realisation
            .switched
            .clone()
            .map(|plant| Box::new(switched::Running::new(plant, n, m)));
        let kept = statistics::kept(spec, values);
        let statistics = statistics::Running::of(spec)
            .filter(|_| kept)
            .map(|running| {
                let rows = running
                    .source_outputs()
                    .iter()
                    .map(|&vr| {
                        let i = ports.outputs.iter().position(|&o| o == vr).unwrap_or(0);
                        nalgebra::DVector::from_iterator(
                            n + 2 * m,
                            realisation
                                .c
                                .row(i)
                                .iter()
                                .chain(realisation.d.row(i).iter())
                                .chain(realisation.e.row(i).iter())
                                .copied(),
                        )
                    })
                    .collect();
                Box::new(Statistics {
                    running,
                    rows,
                    ends: Default::default(),
                })
            });
        Prepared {
            statistics,
            schedule_key: schedule_key(&realisation.scheduling, values),
            scheduling: realisation.scheduling.clone(),
            rows: SparseRows::new(&[&c, &d, &e]),
            targets,
            constants,
            switched,
            a: realisation.a.clone(),
            b: realisation.b.clone(),
            ports,
            states: n,
            z,
            next: vec![0.0; n],
            cache: StepCache::driving(realisation.weighting_states),
        }
    }

    /// The number of continuous states the rows hold (the table's).
    fn continuous(&self) -> usize {
        (self.targets.len() - self.ports.outputs.len()) / 2
    }

    /// Put the inputs and their slopes into z; whether any slope is nonzero.
    #[inline]
    fn load_inputs(&mut self, values: &[f64], slopes: &[f64]) -> bool {
        load_inputs(&mut self.z, self.states, &self.ports, values, slopes)
    }

    fn state(&self) -> &[f64] {
        &self.z[..self.states]
    }

    /// Whether this realisation is the one for the scheduling inputs in `values`.
    #[inline]
    fn scheduled_for(&self, values: &[f64]) -> bool {
        self.scheduling
            .iter()
            .zip(&self.schedule_key)
            .all(|(&vr, &bits)| values.get(vr).map(|v| v.to_bits()) == Some(bits))
    }

    /// Take over the run of `before`, a realisation of the same plant for other
    /// scheduling inputs at the same instant: its state, its mode and its statistics.
    fn continue_from(&mut self, before: &mut Prepared) -> Result<(), ModelError> {
        let n = self.states.min(before.states);
        self.z[..n].copy_from_slice(&before.z[..n]);
        let continuous = self.continuous();
        if let (Some(now), Some(was)) = (self.switched.as_deref_mut(), before.switched.as_deref()) {
            now.mode = was.mode;
            now.prepare_current(&self.ports, continuous)?;
        }
        if let (Some(now), Some(was)) = (
            self.statistics.as_deref_mut(),
            before.statistics.as_deref_mut(),
        ) {
            std::mem::swap(&mut now.running, &mut was.running);
            // The caches hold the other realisation's integrals.
            now.running.forget_cache();
        }
        Ok(())
    }
}

/// Put the inputs and their slopes into z = (x, u, u') after its `states` entries;
/// whether any slope is nonzero.
fn load_inputs(
    z: &mut [f64],
    states: usize,
    ports: &Ports,
    values: &[f64],
    slopes: &[f64],
) -> bool {
    let m = ports.inputs.len();
    let mut ramped = false;
    for (k, &vr) in ports.inputs.iter().enumerate() {
        z[states + k] = values.get(vr).copied().unwrap_or(0.0);
        let slope = slopes.get(vr).copied().unwrap_or(0.0);
        z[states + m + k] = slope;
        ramped |= slope != 0.0;
    }
    ramped
}

/// Write row `i`'s value `y` to the variable it targets.
fn put(targets: &[usize], values: &mut [f64], i: usize, y: f64) {
    if let Some(slot) = targets.get(i).and_then(|&vr| values.get_mut(vr)) {
        *slot = y;
    }
}

/// The bits of the scheduling inputs' values: a realisation is reused only for the
/// very same numbers.
fn schedule_key(scheduling: &[usize], values: &[f64]) -> Vec<u64> {
    scheduling
        .iter()
        .map(|&vr| values.get(vr).map_or(0, |v| v.to_bits()))
        .collect()
}

/// How many realisations of a scheduled plant stay ready for held inputs that come
/// back (an on/off law toggles between two): beyond them, the oldest goes.
const SCHEDULE_VARIANTS: usize = 4;

/// Any [`LinearPlant`] as a [`Model`].
pub struct Linear<P> {
    prepared: Option<Prepared>,
    /// A scheduled plant's realisations for other held inputs, the latest first.
    variants: Vec<Prepared>,
    plant: PhantomData<fn() -> P>,
}

impl<P> Default for Linear<P> {
    fn default() -> Self {
        Linear {
            prepared: None,
            variants: Vec::new(),
            plant: PhantomData,
        }
    }
}

fn not_initialized() -> ModelError {
    ModelError::new("the model is not initialized")
}

impl<P: LinearPlant> Linear<P> {
    fn prepare(
        values: &[f64],
        state: Option<&[f64]>,
    ) -> Result<(Prepared, Realisation), ModelError> {
        let realisation = P::realise(values)?;
        time_scale::check(P::spec(), P::realise, values, &realisation)?;
        let start = state.unwrap_or(&realisation.initial_state);
        if start.len() != realisation.a.nrows() {
            return Err(ModelError::new(format!(
                "the state has {} numbers, expected {}",
                start.len(),
                realisation.a.nrows()
            )));
        }
        let continuous = P::spec().continuous_states();
        if continuous.len() != start.len() {
            return Err(ModelError::new(format!(
                "the variable table declares {} continuous states, the plant has {}",
                continuous.len(),
                start.len()
            )));
        }
        let prepared = Prepared::new(&realisation, P::spec(), &continuous, start, values);
        Ok((prepared, realisation))
    }

    /// Write the rows `rows` of [`Prepared::rows`] (outputs first, then the states and
    /// their derivatives) for the current state and inputs; NaN when the realisation
    /// for the inputs cannot be made. Whether every value written is finite.
    fn write_rows(&mut self, rows: Range<usize>, values: &mut [f64], input_slopes: &[f64]) -> bool {
        let scheduled = self.schedule(values);
        let Some(prepared) = self.prepared.as_mut() else {
            return true;
        };
        let mut finite = true;
        let Prepared {
            z,
            rows: sparse,
            targets,
            constants,
            switched,
            ports,
            states,
            ..
        } = prepared;
        let written = match (scheduled, switched.as_deref_mut()) {
            (Err(_), _) => Err(()),
            (Ok(()), Some(running)) => {
                let continuous = (targets.len() - ports.outputs.len()) / 2;
                running.load(&z[..*states], ports, values, input_slopes);
                running
                    .apply_current(ports, continuous, rows.clone(), |i, y| {
                        finite &= y.is_finite();
                        put(targets, values, i, y)
                    })
                    .map_err(|_| ())
            }
            (Ok(()), None) => {
                load_inputs(z, *states, ports, values, input_slopes);
                sparse.apply_rows(rows.clone(), z, |i, y| {
                    finite &= y.is_finite();
                    put(targets, values, i, y)
                });
                for &(i, k) in constants.iter().filter(|(i, _)| rows.contains(i)) {
                    if let Some(slot) = targets.get(i).and_then(|&vr| values.get_mut(vr)) {
                        *slot += k;
                        finite &= slot.is_finite();
                    }
                }
                Ok(())
            }
        };
        if written.is_err() {
            rows.for_each(|i| put(targets, values, i, f64::NAN));
            return false;
        }
        finite
    }

    /// Make the realisation in force the one for the scheduling inputs in `values`
    /// (a no-op for a plant without them): a command that changed brings its own step
    /// matrices, from the variants when it was held before.
    fn schedule(&mut self, values: &[f64]) -> Result<(), ModelError> {
        let Some(current) = self.prepared.as_mut() else {
            return Ok(());
        };
        if current.scheduled_for(values) {
            return Ok(());
        }
        let key = schedule_key(&current.scheduling, values);
        let mut next = match self.variants.iter().position(|v| v.schedule_key == key) {
            Some(i) => self.variants.remove(i),
            None => Self::prepare(values, Some(current.state()))?.0,
        };
        next.continue_from(current)?;
        let before = std::mem::replace(current, next);
        self.variants.insert(0, before);
        self.variants.truncate(SCHEDULE_VARIANTS);
        Ok(())
    }

    /// The modal figures into the calculated parameters.
    fn write_modes(realisation: &Realisation, values: &mut [f64]) -> Result<(), ModelError> {
        let wanted = P::spec()
            .variables
            .iter()
            .enumerate()
            .filter_map(|(vr, v)| match v.role {
                Role::Modal(motion, figure) => Some((vr, motion, figure)),
                _ => None,
            });
        let mut wanted = wanted.peekable();
        if wanted.peek().is_none() {
            return Ok(());
        }
        let Some(mechanics) = &realisation.mechanics else {
            return Err(ModelError::new("the plant has no modal description"));
        };
        let found = modes(&realisation.a, &mechanics.masses, &mechanics.motions)
            .map_err(|e| ModelError::new(format!("cannot compute the modes: {e}")))?;
        for (vr, motion, figure) in wanted {
            let mode = found
                .iter()
                .find(|m| m.name == motion)
                .ok_or_else(|| ModelError::new(format!("no mode of {motion}")))?;
            values[vr] = match figure {
                ModalFigure::Frequency => mode.natural_frequency_hz,
                ModalFigure::DampingRatio => mode.damping_ratio,
            };
        }
        Ok(())
    }
}

/// The state at rest for the inputs in `values`: A x + B u = 0.
fn equilibrium(
    realisation: &Realisation,
    ports: &Ports,
    values: &[f64],
) -> Result<nalgebra::DVector<f64>, ModelError> {
    let u = nalgebra::DVector::from_iterator(
        ports.inputs.len(),
        ports.inputs.iter().map(|&vr| values[vr]),
    );
    let rhs = -(&realisation.b * u);
    realisation
        .a
        .clone()
        .lu()
        .solve(&rhs)
        .filter(|x| x.iter().all(|v| v.is_finite()))
        .ok_or_else(|| {
            ModelError::for_variable(
                ports.equilibrium_name,
                "the plant has no unique static equilibrium (A is singular)",
            )
        })
}

/// The running statistics go on through a retune: the accumulators are the run's.
fn carry_statistics(before: &Prepared, after: &mut Prepared) {
    if let (Some(old), Some(new)) = (
        before.statistics.as_deref(),
        after.statistics.as_deref_mut(),
    ) {
        let mut running = old.running.clone();
        running.forget_cache();
        new.running = running;
    }
}

/// Marks a saved state that was taken after initialization.
const SAVED_PREPARED: f64 = 1.0;

impl<P: LinearPlant> Linear<P> {
    /// The plant prepared at its start for the values in `values` (the equilibrium,
    /// the switched mode, the modal figures written), with the time of its last
    /// completed step not yet set.
    fn started(values: &mut [f64]) -> Result<Prepared, ModelError> {
        let (mut prepared, realisation) = Self::prepare(values, None)?;
        let at_rest = prepared
            .ports
            .equilibrium
            .is_some_and(|vr| values[vr] != 0.0);
        if at_rest {
            let x = equilibrium(&realisation, &prepared.ports, values)?;
            prepared.z[..prepared.states].copy_from_slice(x.as_slice());
        }
        let continuous = prepared.continuous();
        if let Some(running) = prepared.switched.as_mut() {
            let n = prepared.states;
            running.start(&mut prepared.z[..n], &prepared.ports, values)?;
            running.prepare_current(&prepared.ports, continuous)?;
        }
        if let Some(i) = realisation
            .initial_state
            .iter()
            .position(|v| !v.is_finite())
        {
            return Err(ModelError::new(format!(
                "the initial state {} is not finite",
                realisation.state_names.get(i).map_or("?", |s| s.as_str())
            )));
        }
        Self::write_modes(&realisation, values)?;
        Ok(prepared)
    }
}

impl<P: LinearPlant> Model for Linear<P> {
    fn initialize(&mut self, values: &mut [f64], time: f64) -> Result<(), ModelError> {
        let plant = std::any::TypeId::of::<P>();
        let before = reuse::key(values);
        let mut prepared = match reuse::find(plant, &before, values) {
            Some(prepared) => prepared,
            None => {
                let prepared = Self::started(values)?;
                reuse::keep(plant, before, values, &prepared);
                prepared
            }
        };
        if let Some(s) = prepared.statistics.as_deref_mut() {
            let n = prepared.states;
            let mut w = prepared.z.clone();
            for (k, &vr) in prepared.ports.inputs.iter().enumerate() {
                w[n + k] = values[vr];
            }
            s.running.last_completed = Some((time, w));
        }
        self.prepared = Some(prepared);
        self.variants.clear();
        Ok(())
    }

    fn do_step(
        &mut self,
        values: &[f64],
        input_slopes: &[f64],
        _t: f64,
        h: f64,
    ) -> Result<(), ModelError> {
        self.schedule(values)?;
        let prepared = self.prepared.as_mut().ok_or_else(not_initialized)?;
        let continuous = prepared.continuous();
        if let Some(running) = prepared.switched.as_mut() {
            let n = prepared.states;
            let mut x = prepared.z[..n].to_vec();
            let pieces = running.step(&mut x, &prepared.ports, values, input_slopes, h)?;
            if let Some(s) = prepared.statistics.as_deref_mut() {
                // Every stretch in its mode; nothing changes unless all succeed.
                let sources = s.running.source_outputs();
                let ports = &prepared.ports;
                let systems = &mut |mode| running.statistics_system(mode, ports, &sources);
                // Every stretch of a switched plant is integrated at once by its Taylor
                // series: a switched run meets many (mode, length) pairs, and forming
                // Van Loan's integrals of each (one exponential of twice w's size per
                // statistic) costs far more than the series of its steps. The rule
                // depends on the plant alone, so a restored run takes the same path.
                let before = s.running.accumulators();
                for piece in &pieces {
                    if let Err(e) = s.running.add_piece(piece.stretch(), systems) {
                        s.running.set_accumulators(before);
                        return Err(e);
                    }
                }
            }
            prepared.z[..n].copy_from_slice(&x);
            running.prepare_current(&prepared.ports, continuous)?;
            return Ok(());
        }
        let ramped = prepared.load_inputs(values, input_slopes);
        let Prepared {
            z,
            next,
            cache,
            states,
            a,
            b,
            statistics,
            scheduling,
            ..
        } = prepared;
        let system = || Ok((a.clone(), b.clone()));
        cache
            .step(system, z, ramped, h, next)
            .map_err(|e| ModelError::new(e.to_string()))?;
        if let Some(s) = statistics.as_deref_mut() {
            s.step_ends(z, next, h);
            // A scheduled plant's steps are rarely of one realisation for long: each
            // is integrated at once.
            s.add((a, b), h, scheduling.is_empty())?;
        }
        z[..*states].copy_from_slice(next);
        Ok(())
    }

    fn update_outputs(&mut self, values: &mut [f64], input_slopes: &[f64]) -> bool {
        let outputs = self.prepared.as_ref().map_or(0, |p| p.ports.outputs.len());
        self.write_rows(0..outputs, values, input_slopes)
    }

    fn update_locals(&mut self, values: &mut [f64], input_slopes: &[f64]) -> bool {
        let (outputs, rows) = self
            .prepared
            .as_ref()
            .map_or((0, 0), |p| (p.ports.outputs.len(), p.targets.len()));
        self.write_rows(outputs..rows, values, input_slopes)
    }

    fn output_derivatives(
        &self,
        values: &[f64],
        input_slopes: &[f64],
        out: &mut [f64],
    ) -> Result<(), ModelError> {
        if let Some(prepared) = self.prepared.as_ref() {
            if let Some(running) = prepared.switched.as_ref() {
                return running.derivatives(
                    prepared.state(),
                    &prepared.ports,
                    values,
                    input_slopes,
                    |i, y| {
                        if let Some(slot) = prepared.targets.get(i).and_then(|&vr| out.get_mut(vr))
                        {
                            *slot = y;
                        }
                    },
                );
            }
        }
        let prepared = self.prepared.as_ref().ok_or_else(not_initialized)?;
        // y is linear in z = (x, u, u'): y' is the same map at (x', u', u'' = 0), with
        // x' = A x + B u.
        let (n, m) = (prepared.states, prepared.ports.inputs.len());
        let x = nalgebra::DVector::from_column_slice(prepared.state());
        let u =
            nalgebra::DVector::from_iterator(m, prepared.ports.inputs.iter().map(|&vr| values[vr]));
        let x_dot = &prepared.a * x + &prepared.b * u;
        let mut z_dot = vec![0.0; n + 2 * m];
        z_dot[..n].copy_from_slice(x_dot.as_slice());
        for (k, &vr) in prepared.ports.inputs.iter().enumerate() {
            z_dot[n + k] = input_slopes[vr];
        }
        prepared.rows.apply(&z_dot, |i, y| {
            if let Some(slot) = prepared.targets.get(i).and_then(|&vr| out.get_mut(vr)) {
                *slot = y;
            }
        });
        Ok(())
    }

    fn save_state(&self) -> Vec<f64> {
        match &self.prepared {
            Some(p) => std::iter::once(SAVED_PREPARED)
                .chain(p.state().iter().copied())
                .chain(p.switched.as_ref().map(|r| r.mode as f64))
                .chain(p.statistics.iter().flat_map(|s| s.running.save()))
                .collect(),
            None => vec![0.0],
        }
    }

    fn restore_state(&mut self, values: &[f64], saved: &[f64]) -> Result<(), ModelError> {
        let Some((&flag, x)) = saved.split_first() else {
            return Err(ModelError::new("the saved model state is empty"));
        };
        if !saved_flag(flag)? {
            if !x.is_empty() {
                return Err(ModelError::new(format!(
                    "the saved model state has {} numbers, expected 1 before initialization",
                    saved.len()
                )));
            }
            self.prepared = None;
            return Ok(());
        }
        // The state, then a switched plant's mode, then the running statistics.
        let (states, switched) = match P::realise(values) {
            Ok(r) => (r.a.nrows(), r.switched.is_some()),
            Err(_) => (x.len(), false),
        };
        let (x, rest) = x.split_at(states.min(x.len()));
        let (mode, rest) = match (switched, rest.split_first()) {
            (true, Some((&mode, rest))) => (Some(mode), rest),
            (true, None) => {
                return Err(ModelError::new(
                    "the saved model state has no mode for its switched plant",
                ))
            }
            _ => (None, rest),
        };
        let (mut prepared, realisation) = Self::prepare(values, Some(x)).map_err(|e| {
            ModelError::new(format!("the saved model state does not fit: {}", e.message))
        })?;
        let names: Vec<&str> = realisation.state_names.iter().map(|s| s.as_str()).collect();
        check_saved_finite(&names, x)?;
        let continuous = prepared.continuous();
        if let (Some(running), Some(mode)) = (prepared.switched.as_mut(), mode) {
            let count = running.plant.piecewise.mode_count();
            if !(mode.fract() == 0.0 && mode >= 0.0 && (mode as usize) < count) {
                return Err(ModelError::new(format!(
                    "the saved mode {mode} is not one of the plant's {count} modes"
                )));
            }
            running.mode = mode as usize;
            running.prepare_current(&prepared.ports, continuous)?;
        }
        self.variants.clear();
        let keys = prepared
            .switched
            .as_deref()
            .map_or(1, |r| r.plant.piecewise.mode_count());
        let used = match prepared.statistics.as_deref_mut() {
            Some(s) => s.running.restore(rest, keys)?,
            None => 0,
        };
        if used != rest.len() {
            return Err(ModelError::new(format!(
                "the saved model state has {} numbers more than it holds",
                rest.len() - used
            )));
        }
        self.prepared = Some(prepared);
        Ok(())
    }

    fn initialized(&self) -> bool {
        self.prepared.is_some()
    }

    fn continuous_states(&self) -> &[f64] {
        self.prepared.as_ref().map_or(&[], |p| p.state())
    }

    fn write_statistics(&mut self, values: &mut [f64]) -> Result<(), ModelError> {
        let Some(prepared) = self.prepared.as_mut() else {
            return Ok(());
        };
        if let Some(s) = prepared.statistics.as_deref() {
            s.running.write(values);
        }
        Ok(())
    }

    fn completed_integrator_step(&mut self, values: &[f64], time: f64) -> Result<(), ModelError> {
        self.schedule(values)?;
        let Some(prepared) = self.prepared.as_mut() else {
            return Ok(());
        };
        if prepared.statistics.is_none() {
            return Ok(());
        }
        // The inputs hold from the last completed step (Model Exchange has no slopes).
        prepared.load_inputs(values, &[]);
        let w = prepared.z.clone();
        let Some(s) = prepared.statistics.as_deref_mut() else {
            return Ok(());
        };
        if let Some((from, w0)) = s.running.last_completed.clone() {
            if time > from {
                s.ends = (
                    nalgebra::DVector::from_vec(w0),
                    nalgebra::DVector::from_column_slice(&w),
                );
                s.add((&prepared.a, &prepared.b), time - from, false)?;
            }
        }
        s.running.last_completed = Some((time, w));
        Ok(())
    }

    fn model_exchange_refusal(&self) -> Option<ModelError> {
        let switched = self.prepared.as_ref()?.switched.is_some();
        switched.then(|| ModelError::new(MODEL_EXCHANGE_REFUSAL))
    }

    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), ModelError> {
        let prepared = self.prepared.as_mut().ok_or_else(not_initialized)?;
        if prepared.switched.is_some() {
            return Err(ModelError::new(MODEL_EXCHANGE_REFUSAL));
        }
        if x.len() != prepared.states {
            return Err(ModelError::new(format!(
                "{} continuous states given, the plant has {}",
                x.len(),
                prepared.states
            )));
        }
        prepared.z[..x.len()].copy_from_slice(x);
        Ok(())
    }

    fn directional_derivative(&self, ask: Directional, out: &mut [f64]) -> Result<(), ModelError> {
        let Directional {
            unknowns,
            knowns,
            seed,
        } = ask;
        let prepared = self.prepared.as_ref().ok_or_else(not_initialized)?;
        if let Some(&known) = knowns.iter().find(|k| prepared.scheduling.contains(k)) {
            let name = P::spec().variables.get(known).map_or("?", |v| v.name);
            return Err(ModelError::for_variable(
                name,
                format!("no directional derivative with respect to {name}: a damper command scales the plant's matrices, it does not enter them linearly"),
            ));
        }
        // The unknowns are linear in z = (x, u, u'): seed the known columns of z (u'
        // is no known) and apply each unknown's row (the current mode's when switched).
        let n = prepared.states;
        let running = prepared.switched.as_deref();
        let length = running.as_ref().map_or(prepared.z.len(), |r| r.z_len());
        let mut z_seed = vec![0.0; length];
        let continuous = P::spec().continuous_states();
        for (&known, &s) in knowns.iter().zip(seed) {
            let column = match continuous.iter().position(|&(state, _)| state == known) {
                Some(i) => i,
                None => {
                    let k = prepared.ports.input(known)?;
                    running.as_ref().map_or(n + k, |r| r.input_column(k))
                }
            };
            z_seed[column] += s;
        }
        let mut by_target = vec![0.0; P::spec().variables.len()];
        let mut write = |i: usize, y: f64| {
            if let Some(slot) = prepared
                .targets
                .get(i)
                .and_then(|&vr| by_target.get_mut(vr))
            {
                *slot = y;
            }
        };
        match running {
            Some(r) => r.apply_seed(&z_seed, &mut write)?,
            None => prepared.rows.apply(&z_seed, &mut write),
        }
        for (slot, &unknown) in out.iter_mut().zip(unknowns) {
            *slot = by_target.get(unknown).copied().unwrap_or(0.0);
        }
        Ok(())
    }

    fn retune(&mut self, current: &[f64], tuned: &mut [f64]) -> Result<(), ModelError> {
        let prepared = self.prepared.as_mut().ok_or_else(not_initialized)?;
        if let Some(running) = prepared.switched.as_mut() {
            let after = P::realise(tuned)?;
            let plant = after
                .switched
                .clone()
                .ok_or_else(|| ModelError::new("a retune cannot switch the effects off"))?;
            let mut x = prepared.z[..prepared.states].to_vec();
            let next_running = running.retuned(plant, &mut x, &prepared.ports, current)?;
            let (mut next, after) = Self::prepare(tuned, Some(&x))?;
            Self::write_modes(&after, tuned)?;
            let mut next_running = Box::new(next_running);
            next_running.prepare_current(&next.ports, next.continuous())?;
            next.switched = Some(next_running);
            carry_statistics(prepared, &mut next);
            self.prepared = Some(next);
            self.variants.clear();
            return Ok(());
        }
        let prepared = self.prepared.as_ref().ok_or_else(not_initialized)?;
        let before = P::realise(current)?;
        let (mut next, after) = Self::prepare(tuned, Some(prepared.state()))?;
        Self::write_modes(&after, tuned)?;
        // Keep the physical velocities continuous: w = q' - beta u, so a change of the
        // tire dampers (beta) moves w by (beta_old - beta_new) u for the inputs in force.
        if let (Some(old), Some(new)) = (&before.mechanics, &after.mechanics) {
            let u = nalgebra::DVector::from_iterator(
                next.ports.inputs.len(),
                next.ports.inputs.iter().map(|&vr| current[vr]),
            );
            let shift = (&old.beta - &new.beta) * u;
            for (dof, delta) in shift.iter().enumerate() {
                next.z[2 * dof + 1] += delta;
            }
        }
        carry_statistics(prepared, &mut next);
        self.prepared = Some(next);
        self.variants.clear();
        Ok(())
    }
}
