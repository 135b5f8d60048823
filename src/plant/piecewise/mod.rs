//! Piecewise-linear elements of a mechanical plant (docs/architecture.md, "Piecewise-linear
//! physics"): a tire that can lift off, a damper with one rate in compression and
//! another in rebound, end stops. Each element has a few states; one state per element
//! makes a mode, and each mode is a linear mechanism stepped exactly by
//! [`crate::solver::events`], which locates the switches. Owns:
//! - the constant input: every mode's mechanism has one input more than the table,
//!   fixed at 1, through which constant forces (a static load, a stop's preload) enter;
//! - the guards of each element state, as physical quantities turned into rows over
//!   (x, u, u');
//! - the switching rule, and the state's change of variable at a switch: the velocity
//!   state is w = q' - beta u, and beta changes when a tire damper leaves the road, so
//!   a switch keeps q' and recomputes w.
//!
//! Modes are built when first entered, so an element that never switches costs
//! nothing beyond its guard.

#![forbid(unsafe_code)]

use crate::fmu::ModelError;
use crate::plant::mechanical::{Coordinate, FirstOrder, Mechanism, OutputRow};
use crate::solver::events::{Guard, Mode, Switched};
use crate::solver::SolverError;
use nalgebra::DMatrix;
use std::collections::BTreeMap;

/// A relative coordinate over the degrees of freedom, less a point outside the plant
/// whose position and velocity are inputs (a mount moved by the user's body model):
/// g = coordinate q - u_position, g' = coordinate q' - u_velocity.
#[derive(Debug, Clone, PartialEq)]
pub struct Travel {
    pub coordinate: Coordinate,
    /// The input columns (position, velocity) of the outside point, if any.
    pub less: Option<(usize, usize)>,
}

impl Travel {
    /// A coordinate of the plant's own degrees of freedom.
    pub fn within(coordinate: Coordinate) -> Self {
        Travel {
            coordinate,
            less: None,
        }
    }

    pub fn position(&self, fo: &FirstOrder, row: &mut OutputRow, factor: f64) {
        fo.position(row, &self.coordinate, factor);
        if let Some((position, _)) = self.less {
            fo.input(row, position, -factor);
        }
    }

    pub fn velocity(&self, fo: &FirstOrder, row: &mut OutputRow, factor: f64) {
        fo.velocity(row, &self.coordinate, factor);
        if let Some((_, velocity)) = self.less {
            fo.input(row, velocity, -factor);
        }
    }

    /// A spring of stiffness `k` on g.
    pub fn spring(&self, mechanism: &mut Mechanism, k: f64) {
        match self.less {
            None => mechanism.spring(&self.coordinate, k),
            Some((position, _)) => mechanism.spring_to_input(&self.coordinate, position, k),
        }
    }

    /// A damper of coefficient `c` on g.
    pub fn damper(&self, mechanism: &mut Mechanism, c: f64) {
        match self.less {
            None => mechanism.damper(&self.coordinate, c),
            Some((_, velocity)) => {
                mechanism.damper_to_velocity_input(&self.coordinate, velocity, c)
            }
        }
    }
}

/// A switched element of a mechanism. Coordinates are displacements from the static
/// equilibrium of the plant with every element in its first state.
#[derive(Debug, Clone, PartialEq)]
pub enum Element {
    /// A tire on `wheel` (its contact point) over the road input `road` (`None`: the
    /// fixed frame, as a rig's plate on its seat), stiffness `k` and damping `c`,
    /// carrying `load` at rest. States: on the ground (the tire as a
    /// linear spring and damper) and in the air (no tire; the static load it carried
    /// is missing). It lifts off when its total force `load + dynamic force` would pull,
    /// and lands when the wheel comes back down to where that force is zero.
    Contact {
        wheel: Coordinate,
        road: Option<usize>,
        k: f64,
        c: f64,
        load: f64,
    },
    /// A damper on `compression` (positive when the suspension compresses) with rate
    /// `compression_rate` while compressing and `rebound_rate` while extending.
    TwoRateDamper {
        compression: Travel,
        compression_rate: f64,
        rebound_rate: f64,
    },
    /// Elastic end stops on `compression`: free while -`rebound` <= g <= `bump`; beyond
    /// either clearance a spring `k` and damper `c` push back.
    Stops {
        compression: Travel,
        bump: f64,
        rebound: f64,
        k: f64,
        c: f64,
    },
    /// Dry (Coulomb) friction of magnitude `force` on the coordinate `sliding` (between
    /// two masses, or a mass against the fixed frame). States: stuck (g' = 0; the
    /// friction holds whatever force keeps g'' = 0, while that stays within `force`),
    /// sliding up (g' > 0, friction -`force`) and sliding down (g' < 0, +`force`).
    /// The rule: a sliding pair whose g' reaches zero sticks if the force needed to
    /// hold it is within `force`, else slides the other way; a stuck pair slides when
    /// the holding force would pass `force`, in the direction the other forces push.
    Friction { sliding: Coordinate, force: f64 },
}

impl Element {
    /// How many states the element has.
    pub fn states(&self) -> usize {
        match self {
            Element::Contact { .. } | Element::TwoRateDamper { .. } => 2,
            Element::Stops { .. } | Element::Friction { .. } => 3,
        }
    }

    /// Add the element, in `state`, to the mechanism; `unity` is the constant input.
    fn attach(&self, state: usize, mechanism: &mut Mechanism, unity: usize) {
        match self {
            Element::Contact {
                wheel,
                road,
                k,
                c,
                load,
            } => {
                if state == GROUND {
                    match road {
                        Some(road) => {
                            mechanism.spring_to_input(wheel, *road, *k);
                            mechanism.damper_to_input(wheel, *road, *c);
                        }
                        None => {
                            mechanism.spring(wheel, *k);
                            mechanism.damper(wheel, *c);
                        }
                    }
                } else {
                    // In the air the static load the tire carried is missing.
                    mechanism.force(&wheel.scaled(-load), unity);
                }
            }
            Element::TwoRateDamper {
                compression,
                compression_rate,
                rebound_rate,
            } => {
                let rate = if state == COMPRESSING {
                    compression_rate
                } else {
                    rebound_rate
                };
                compression.damper(mechanism, *rate);
            }
            Element::Stops {
                compression,
                bump,
                rebound,
                k,
                c,
            } => {
                // Engaged: a spring on the travel beyond the clearance, k (g - bump) or
                // k (g + rebound), pushing back, and a damper.
                let preload = match state {
                    BUMP => k * bump,
                    REBOUND => -k * rebound,
                    _ => return,
                };
                compression.spring(mechanism, *k);
                compression.damper(mechanism, *c);
                mechanism.force(&compression.coordinate.scaled(preload), unity);
            }
            Element::Friction { sliding, force } => match state {
                SLIDING_UP => mechanism.force(&sliding.scaled(-force), unity),
                SLIDING_DOWN => mechanism.force(&sliding.scaled(*force), unity),
                _ => {} // stuck: a constraint on the first-order form (`hold`)
            },
        }
    }

    /// The guards of `state`, in the mode's first-order form: the mode holds while each
    /// is at or above zero. The unity input's column carries the constants.
    fn guards(
        &self,
        state: usize,
        first_order: &FirstOrder,
        unity: usize,
        holding: Option<&Guard>,
    ) -> Vec<Guard> {
        let row = |terms: &dyn Fn(&mut OutputRow)| {
            let mut r = first_order.row();
            terms(&mut r);
            guard_of(r)
        };
        match self {
            Element::Contact {
                wheel,
                road,
                k,
                c,
                load,
            } => {
                if state == GROUND {
                    // load + k (u - g q) + c (u' - g q') >= 0
                    vec![row(&|r| {
                        first_order.input(r, unity, *load);
                        if let Some(road) = *road {
                            first_order.input(r, road, *k);
                            first_order.input_rate(r, road, *c);
                        }
                        first_order.position(r, wheel, -k);
                        first_order.velocity(r, wheel, -c);
                    })]
                } else if *c != 0.0 {
                    // Flying while a touching tire would pull: -(load + k (u - g q) +
                    // c (u' - g q')) >= 0. A damped tire leaves before its spring is
                    // unloaded and lands as its damper starts to push, so its force is
                    // continuous at both switches (a rule by position alone would land
                    // at once after every lift-off).
                    vec![row(&|r| {
                        first_order.input(r, unity, -load);
                        if let Some(road) = *road {
                            first_order.input(r, road, -k);
                            first_order.input_rate(r, road, -c);
                        }
                        first_order.position(r, wheel, *k);
                        first_order.velocity(r, wheel, *c);
                    })]
                } else {
                    // Flying while g q - u - load / k >= 0: above where the tire touches.
                    vec![row(&|r| {
                        first_order.position(r, wheel, 1.0);
                        if let Some(road) = *road {
                            first_order.input(r, road, -1.0);
                        }
                        first_order.input(r, unity, -load / k);
                    })]
                }
            }
            Element::TwoRateDamper { compression, .. } => {
                let sign = if state == COMPRESSING { 1.0 } else { -1.0 };
                vec![row(&|r| compression.velocity(first_order, r, sign))]
            }
            Element::Stops {
                compression,
                bump,
                rebound,
                ..
            } => match state {
                BUMP => vec![row(&|r| {
                    compression.position(first_order, r, 1.0);
                    first_order.input(r, unity, -bump);
                })],
                REBOUND => vec![row(&|r| {
                    compression.position(first_order, r, -1.0);
                    first_order.input(r, unity, -rebound);
                })],
                _ => vec![
                    row(&|r| {
                        compression.position(first_order, r, -1.0);
                        first_order.input(r, unity, *bump);
                    }),
                    row(&|r| {
                        compression.position(first_order, r, 1.0);
                        first_order.input(r, unity, *rebound);
                    }),
                ],
            },
            Element::Friction { sliding, force } => match (state, holding) {
                (SLIDING_UP, _) => vec![row(&|r| first_order.velocity(r, sliding, 1.0))],
                (SLIDING_DOWN, _) => vec![row(&|r| first_order.velocity(r, sliding, -1.0))],
                // Stuck while -force <= lambda <= force.
                (_, Some(lambda)) => vec![
                    shifted(&scaled(lambda, -1.0), *force),
                    shifted(lambda, *force),
                ],
                (_, None) => Vec::new(),
            },
        }
    }

    /// The state after guard `guard` of `state` was crossed. A sliding pair that comes
    /// to rest is tried stuck first ([`Piecewise::next_mode`] checks the holding force).
    fn next(&self, state: usize, guard: usize) -> usize {
        match self {
            Element::Contact { .. } | Element::TwoRateDamper { .. } => 1 - state,
            Element::Stops { .. } => match (state, guard) {
                (FREE, 0) => BUMP,
                (FREE, _) => REBOUND,
                _ => FREE,
            },
            Element::Friction { .. } => match (state, guard) {
                // lambda would pass +force: the other forces push g down.
                (STUCK, 0) => SLIDING_DOWN,
                (STUCK, _) => SLIDING_UP,
                _ => STUCK,
            },
        }
    }

    /// The element's force in `state` as a row over (x, u, u'), the unity input carrying
    /// constants; `holding` is a stuck friction pair's lambda. What it means per element:
    /// - Contact: the dynamic tire force k (u - g q) + c (u' - g q'); -load in the air;
    /// - TwoRateDamper: rate g' (the damper's push on the mount while compressing);
    /// - Stops: k (g - bump) + c g' or k (g + rebound) + c g' when engaged, else 0;
    /// - Friction: the force resisting sliding along +g: +force sliding up, -force
    ///   sliding down, and when stuck -lambda.
    fn force(
        &self,
        state: usize,
        fo: &FirstOrder,
        unity: usize,
        holding: Option<&Guard>,
    ) -> OutputRow {
        let mut r = fo.row();
        match self {
            Element::Contact {
                wheel,
                road,
                k,
                c,
                load,
            } => {
                if state == GROUND {
                    if let Some(road) = *road {
                        fo.input(&mut r, road, *k);
                        fo.input_rate(&mut r, road, *c);
                    }
                    fo.position(&mut r, wheel, -k);
                    fo.velocity(&mut r, wheel, -c);
                } else {
                    fo.input(&mut r, unity, -load);
                }
            }
            Element::TwoRateDamper {
                compression,
                compression_rate,
                rebound_rate,
            } => {
                let rate = if state == COMPRESSING {
                    compression_rate
                } else {
                    rebound_rate
                };
                compression.velocity(fo, &mut r, *rate);
            }
            Element::Stops {
                compression,
                bump,
                rebound,
                k,
                c,
            } => {
                let clearance = match state {
                    BUMP => -bump,
                    REBOUND => *rebound,
                    _ => return r,
                };
                compression.position(fo, &mut r, *k);
                compression.velocity(fo, &mut r, *c);
                fo.input(&mut r, unity, k * clearance);
            }
            Element::Friction { force, .. } => match (state, holding) {
                (SLIDING_UP, _) => fo.input(&mut r, unity, *force),
                (SLIDING_DOWN, _) => fo.input(&mut r, unity, -force),
                (_, Some(lambda)) => {
                    for (slot, v) in r.c.iter_mut().zip(&lambda.state) {
                        *slot = -v;
                    }
                    for (slot, v) in r.d.iter_mut().zip(&lambda.input) {
                        *slot = -v;
                    }
                }
                (_, None) => {}
            },
        }
        r
    }

    /// The opposite sliding state, for a pair at rest that cannot stick.
    fn reverse(&self, state: usize) -> usize {
        match state {
            SLIDING_UP => SLIDING_DOWN,
            _ => SLIDING_UP,
        }
    }
}

fn scaled(guard: &Guard, factor: f64) -> Guard {
    let times = |v: &[f64]| v.iter().map(|x| x * factor).collect();
    Guard {
        state: times(&guard.state),
        input: times(&guard.input),
        rate: times(&guard.rate),
        offset: guard.offset * factor,
    }
}

fn shifted(guard: &Guard, by: f64) -> Guard {
    Guard {
        offset: guard.offset + by,
        ..guard.clone()
    }
}

/// Remove the velocities along the constrained coordinates: w -= M^-1 G^T W^+ G w.
fn project_velocities(x: &mut [f64], masses: &[f64], constraints: &[Vec<f64>]) {
    let (n, k) = (masses.len(), constraints.len());
    let g = DMatrix::from_fn(k, n, |r, i| constraints[r][i]);
    let m_inv = DMatrix::from_fn(n, n, |i, j| if i == j { 1.0 / masses[i] } else { 0.0 });
    let weight = &g * &m_inv * g.transpose();
    let scale = weight.norm().max(f64::MIN_POSITIVE);
    let Ok(inverse) = weight.pseudo_inverse(1e-12 * scale) else {
        return;
    };
    let w = nalgebra::DVector::from_fn(n, |i, _| x[2 * i + 1]);
    let correction = &m_inv * g.transpose() * (&inverse * (&g * &w));
    for i in 0..n {
        x[2 * i + 1] -= correction[i];
    }
}

/// Impose g'' = 0 for every stuck pair's coordinate g (the rows of `constraints`) on
/// the first-order form: q'' = q''_free + M^-1 G^T lambda with
/// lambda = -(G M^-1 G^T)^+ G q''_free. Returns each constraint's lambda as a row over
/// (x, u). Refused where a tire damper's road-rate feedthrough reaches a stuck pair.
fn constrain(
    first_order: &mut FirstOrder,
    masses: &[f64],
    constraints: &[Vec<f64>],
) -> Result<Vec<Guard>, ModelError> {
    let (n, k) = (masses.len(), constraints.len());
    let inputs = first_order.inputs();
    for g in constraints {
        for input in 0..inputs {
            let feedthrough: f64 = (0..n).map(|i| g[i] * first_order.beta[(i, input)]).sum();
            if feedthrough != 0.0 {
                return Err(ModelError::new(
                    "dry friction cannot stick where the tire damper Bt feeds the road's rate through (set Bt = 0)",
                ));
            }
        }
    }
    let columns = first_order.a.ncols() + inputs;
    // The free accelerations as rows over z = (x, u): q''_i = w'_i (no road rate here).
    let free = DMatrix::from_fn(n, columns, |i, j| {
        if j < first_order.a.ncols() {
            first_order.a[(2 * i + 1, j)]
        } else {
            first_order.b[(2 * i + 1, j - first_order.a.ncols())]
        }
    });
    let g = DMatrix::from_fn(k, n, |r, i| constraints[r][i]);
    let m_inv = DMatrix::from_fn(n, n, |i, j| if i == j { 1.0 / masses[i] } else { 0.0 });
    let weight = &g * &m_inv * g.transpose();
    let scale = weight.norm().max(f64::MIN_POSITIVE);
    let inverse = weight
        .pseudo_inverse(1e-12 * scale)
        .map_err(|e| ModelError::new(format!("cannot hold the stuck pairs: {e}")))?;
    let lambda = -(&inverse * (&g * &free));
    let held = &free + &m_inv * g.transpose() * &lambda;
    for i in 0..n {
        for j in 0..columns {
            if j < first_order.a.ncols() {
                first_order.a[(2 * i + 1, j)] = held[(i, j)];
            } else {
                first_order.b[(2 * i + 1, j - first_order.a.ncols())] = held[(i, j)];
            }
        }
    }
    let nx = first_order.a.ncols();
    Ok((0..k)
        .map(|r| Guard {
            state: (0..nx).map(|j| lambda[(r, j)]).collect(),
            input: (0..inputs).map(|j| lambda[(r, nx + j)]).collect(),
            rate: vec![0.0; inputs],
            offset: 0.0,
        })
        .collect())
}

/// Element states: Contact.
pub const GROUND: usize = 0;
pub const AIR: usize = 1;
/// Element states: TwoRateDamper.
pub const COMPRESSING: usize = 0;
pub const REBOUNDING: usize = 1;
/// Element states: Stops.
pub const FREE: usize = 0;
pub const BUMP: usize = 1;
pub const REBOUND: usize = 2;
/// Element states: Friction.
pub const STUCK: usize = 0;
pub const SLIDING_UP: usize = 1;
pub const SLIDING_DOWN: usize = 2;

fn guard_of(row: OutputRow) -> Guard {
    Guard {
        state: row.c,
        input: row.d,
        rate: row.e,
        offset: 0.0,
    }
}

/// A mechanism with switched elements: the fixed part, built by `base`, and the
/// elements; each mode is realised when first entered.
#[derive(Debug, Clone)]
pub struct Piecewise {
    base: Mechanism,
    elements: Vec<Element>,
    /// The constant input's column: the last one.
    unity: usize,
    /// The modes realised so far, by number (a full car has millions of modes; a run
    /// enters a few).
    modes: BTreeMap<usize, Built>,
    /// How many modes there are: the product of the elements' state counts.
    count: usize,
}

/// A realised mode: its system and guards, and the first-order form behind them.
#[derive(Debug, Clone)]
struct Built {
    mode: Mode,
    first_order: FirstOrder,
    /// For each guard, which element it belongs to and its index there.
    owners: Vec<(usize, usize)>,
    /// The coordinates held at g' = 0 (stuck friction pairs).
    constraints: Vec<Vec<f64>>,
    /// Each element's force in this mode ([`Element::force`]).
    forces: Vec<OutputRow>,
}

impl Piecewise {
    /// `base` must have the constant input as its last input.
    pub fn new(base: Mechanism, elements: Vec<Element>) -> Result<Self, ModelError> {
        let unity = base
            .inputs()
            .checked_sub(1)
            .ok_or_else(|| ModelError::new("the mechanism has no constant input"))?;
        let count = elements.iter().map(Element::states).product();
        Ok(Piecewise {
            base,
            elements,
            unity,
            modes: BTreeMap::new(),
            count,
        })
    }

    /// The element states of a mode number (mixed radix, first element fastest).
    pub fn states_of(&self, mut mode: usize) -> Vec<usize> {
        self.elements
            .iter()
            .map(|e| {
                let state = mode % e.states();
                mode /= e.states();
                state
            })
            .collect()
    }

    pub fn mode_of(&self, states: &[usize]) -> usize {
        let mut mode = 0;
        for (element, &state) in self.elements.iter().zip(states).rev() {
            mode = mode * element.states() + state;
        }
        mode
    }

    fn build(&mut self, mode: usize) -> Result<(), ModelError> {
        if mode >= self.count {
            return Err(ModelError::new(format!(
                "no mode {mode} (the plant has {})",
                self.count
            )));
        }
        if self.modes.contains_key(&mode) {
            return Ok(());
        }
        let states = self.states_of(mode);
        let mut mechanism = self.base.clone();
        for (element, &state) in self.elements.iter().zip(&states) {
            element.attach(state, &mut mechanism, self.unity);
        }
        let mut first_order = mechanism.realise()?;
        let stuck: Vec<(usize, Vec<f64>)> = self
            .elements
            .iter()
            .zip(&states)
            .enumerate()
            .filter_map(|(index, (element, &state))| match element {
                Element::Friction { sliding, .. } if state == STUCK => {
                    Some((index, sliding.dense(self.base.dofs())))
                }
                _ => None,
            })
            .collect();
        let holding = if stuck.is_empty() {
            Vec::new()
        } else {
            let rows: Vec<Vec<f64>> = stuck.iter().map(|(_, g)| g.clone()).collect();
            constrain(&mut first_order, &self.base.masses, &rows)?
        };
        let constraints: Vec<Vec<f64>> = stuck.iter().map(|(_, g)| g.clone()).collect();
        let mut guards = Vec::new();
        let mut owners = Vec::new();
        for (index, (element, &state)) in self.elements.iter().zip(&states).enumerate() {
            let lambda = stuck
                .iter()
                .position(|(owner, _)| *owner == index)
                .and_then(|k| holding.get(k));
            for (k, guard) in element
                .guards(state, &first_order, self.unity, lambda)
                .into_iter()
                .enumerate()
            {
                guards.push(guard);
                owners.push((index, k));
            }
        }
        let forces = self
            .elements
            .iter()
            .zip(&states)
            .enumerate()
            .map(|(index, (element, &state))| {
                let lambda = stuck
                    .iter()
                    .position(|(owner, _)| *owner == index)
                    .and_then(|k| holding.get(k));
                element.force(state, &first_order, self.unity, lambda)
            })
            .collect();
        let built = Built {
            mode: Mode::new(first_order.a.clone(), first_order.b.clone(), guards)
                .driving(first_order.weighting_states()),
            first_order,
            owners,
            constraints,
            forces,
        };
        self.modes.insert(mode, built);
        Ok(())
    }

    /// Whether element `element`'s guards hold in realised mode `mode` at (x, u).
    fn holds(&self, mode: usize, element: usize, x: &[f64], u: &[f64]) -> bool {
        self.modes.get(&mode).is_some_and(|built| {
            let slope = vec![0.0; u.len()];
            built
                .owners
                .iter()
                .zip(&built.mode.guards)
                .filter(|((owner, _), _)| *owner == element)
                .all(|(_, guard)| guard.value(x, u, &slope) >= 0.0)
        })
    }

    /// The first-order form of a mode, realised if it was not yet.
    pub fn first_order(&mut self, mode: usize) -> Result<&FirstOrder, ModelError> {
        self.build(mode)?;
        self.modes
            .get(&mode)
            .map(|b| &b.first_order)
            .ok_or_else(|| ModelError::new(format!("no mode {mode}")))
    }

    /// The first-order form of a mode already realised.
    pub fn realised_first_order(&self, mode: usize) -> Option<&FirstOrder> {
        self.modes.get(&mode).map(|b| &b.first_order)
    }

    /// Element `element`'s force in a mode, realised if it was not yet.
    pub fn force(&mut self, mode: usize, element: usize) -> Result<&OutputRow, ModelError> {
        self.build(mode)?;
        self.modes
            .get(&mode)
            .and_then(|b| b.forces.get(element))
            .ok_or_else(|| ModelError::new(format!("no element {element} in mode {mode}")))
    }

    /// How many modes there are.
    pub fn mode_count(&self) -> usize {
        self.count
    }

    /// How many elements there are.
    pub fn element_count(&self) -> usize {
        self.elements.len()
    }

    /// The constant input's column.
    pub fn unity(&self) -> usize {
        self.unity
    }

    /// The mode whose element states hold at (x, u, u'): each element's first state
    /// whose guards are all at or above zero there (its last state otherwise).
    pub fn consistent_mode(
        &mut self,
        x: &[f64],
        u: &[f64],
        slope: &[f64],
    ) -> Result<usize, ModelError> {
        let mut states = vec![0; self.elements.len()];
        for index in 0..self.elements.len() {
            if let Element::Friction { sliding, .. } = self.elements[index].clone() {
                // By the sliding velocity; at rest stuck if the friction holds.
                states[index] = STUCK;
                let mode = self.mode_of(&states);
                self.build(mode)?;
                let velocity = self.modes.get(&mode).map_or(0.0, |built| {
                    let mut row = built.first_order.row();
                    built.first_order.velocity(&mut row, &sliding, 1.0);
                    guard_of(row).value(x, u, slope)
                });
                states[index] = if velocity > 0.0 {
                    SLIDING_UP
                } else if velocity < 0.0 || !self.holds(mode, index, x, u) {
                    // At rest and not held: slide where lambda says (guard 0: down).
                    let built = self.modes.get(&mode);
                    let pushed_down = built.is_some_and(|b| {
                        b.owners
                            .iter()
                            .zip(&b.mode.guards)
                            .find(|((owner, k), _)| *owner == index && *k == 0)
                            .is_some_and(|(_, g)| g.value(x, u, slope) < 0.0)
                    });
                    if velocity < 0.0 || pushed_down {
                        SLIDING_DOWN
                    } else {
                        SLIDING_UP
                    }
                } else {
                    STUCK
                };
                continue;
            }
            let last = self.elements[index].states() - 1;
            for state in 0..=last {
                states[index] = state;
                let mode = self.mode_of(&states);
                self.build(mode)?;
                let holds = self.modes.get(&mode).is_some_and(|built| {
                    built
                        .owners
                        .iter()
                        .zip(&built.mode.guards)
                        .filter(|((owner, _), _)| *owner == index)
                        .all(|(_, guard)| guard.value(x, u, slope) >= 0.0)
                });
                if holds {
                    break;
                }
            }
        }
        Ok(self.mode_of(&states))
    }
}

impl Switched for Piecewise {
    fn mode(&mut self, index: usize) -> Result<&mut Mode, SolverError> {
        self.build(index)
            .map_err(|e| SolverError::System(e.to_string()))?;
        self.modes
            .get_mut(&index)
            .map(|built| &mut built.mode)
            .ok_or(SolverError::Shape)
    }

    fn next_mode(&mut self, mode: usize, guard: usize, x: &mut [f64], u: &[f64]) -> usize {
        let Some(&(element, k)) = self
            .modes
            .get(&mode)
            .and_then(|built| built.owners.get(guard))
        else {
            return mode;
        };
        let mut states = self.states_of(mode);
        let before = states[element];
        states[element] = self.elements[element].next(before, k);
        let mut next = self.mode_of(&states);
        if self.build(next).is_err() {
            return mode;
        }
        if states[element] == STUCK && !self.holds(next, element, x, u) {
            // At rest but the friction cannot hold it: it slides back the other way.
            states[element] = self.elements[element].reverse(before);
            next = self.mode_of(&states);
            if self.build(next).is_err() {
                return mode;
            }
        }
        if let (Some(from), Some(to)) = (self.modes.get(&mode), self.modes.get(&next)) {
            // Keep q' = w + beta u across the switch.
            let (from_beta, to_beta) = (&from.first_order.beta, &to.first_order.beta);
            for dof in 0..from_beta.nrows() {
                let shift: f64 = (0..from_beta.ncols())
                    .map(|j| {
                        (from_beta[(dof, j)] - to_beta[(dof, j)]) * u.get(j).copied().unwrap_or(0.0)
                    })
                    .sum();
                x[2 * dof + 1] += shift;
            }
            // Stuck pairs move together from here: take out their relative velocity,
            // conserving momentum (w = q' on them: no tire-damper share).
            if !to.constraints.is_empty() {
                project_velocities(x, &self.base.masses, &to.constraints);
            }
        }
        next
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solver::events::{step, StepReport, DEFAULT_LIMITS};

    /// One step of `h` with the inputs `u` held, under the default limits.
    fn held_step(
        plant: &mut Piecewise,
        mode: &mut usize,
        x: &mut [f64],
        u: &[f64],
        h: f64,
    ) -> StepReport {
        let slope = vec![0.0; u.len()];
        step(plant, mode, x, u, &slope, h, &DEFAULT_LIMITS).expect("step")
    }

    const MS: f64 = 250.0;
    const MU: f64 = 35.0;
    const KS: f64 = 16000.0;
    const BS: f64 = 1500.0;
    const KT: f64 = 160000.0;
    const G: f64 = 9.81;

    /// The quarter car with inputs (zr, Fa, 1) and a tire that can lift off.
    fn lifting_quarter_car(elements: Vec<Element>) -> Piecewise {
        let mut base = Mechanism::new(&[("zs", "vs", MS), ("zu", "vu", MU)], 3);
        let (body, wheel) = (Coordinate::dof(0), Coordinate::dof(1));
        let travel = body.minus(&wheel);
        base.spring(&travel, KS);
        base.force(&travel, 1);
        let mut all = vec![Element::Contact {
            wheel,
            road: Some(0),
            k: KT,
            c: 0.0,
            load: (MS + MU) * G,
        }];
        all.extend(elements);
        Piecewise::new(base, all).expect("valid masses")
    }

    /// The same plant written as one nonlinear ODE, tire force max(0, load + Kt (zr - zu))
    /// and the damper's rate by the sign of the compression rate, integrated by RK4.
    fn reference(
        zr: f64,
        rebound_rate: f64,
        stops: Option<(f64, f64, f64, f64)>,
        t_end: f64,
        dt: f64,
    ) -> Vec<[f64; 4]> {
        let load = (MS + MU) * G;
        let f = |s: [f64; 4]| {
            let [zs, vs, zu, vu] = s;
            let tire = (load + KT * (zr - zu)).max(0.0) - load;
            let compression_rate = vu - vs;
            let rate = if compression_rate >= 0.0 {
                BS
            } else {
                rebound_rate
            };
            let compression = zu - zs;
            let stop = match stops {
                Some((bump, _, k, c)) if compression > bump => {
                    k * (compression - bump) + c * compression_rate
                }
                Some((_, rebound, k, c)) if compression < -rebound => {
                    k * (compression + rebound) + c * compression_rate
                }
                _ => 0.0,
            };
            let suspension = KS * compression + rate * compression_rate + stop;
            [vs, suspension / MS, vu, (tire - suspension) / MU]
        };
        let mut s = [0.0; 4];
        let mut out = vec![s];
        let steps = (t_end / dt).round() as usize;
        for _ in 0..steps {
            let add = |a: [f64; 4], b: [f64; 4], k: f64| std::array::from_fn(|i| a[i] + k * b[i]);
            let k1 = f(s);
            let k2 = f(add(s, k1, dt / 2.0));
            let k3 = f(add(s, k2, dt / 2.0));
            let k4 = f(add(s, k3, dt));
            s = std::array::from_fn(|i| {
                s[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
            });
            out.push(s);
        }
        out
    }

    #[test]
    fn a_road_that_drops_away_lifts_the_wheel_and_it_lands_again() {
        let travel = Travel::within(Coordinate::dof(1).minus(&Coordinate::dof(0)));
        let mut plant = lifting_quarter_car(vec![Element::TwoRateDamper {
            compression: travel,
            compression_rate: BS,
            rebound_rate: 3.0 * BS,
        }]);
        let zr = -0.05;
        let u = [zr, 0.0, 1.0];
        let mut x = vec![0.0; 4];
        let mut mode = plant.consistent_mode(&x, &u, &[0.0; 3]).expect("modes");
        assert_eq!(
            plant.states_of(mode)[0],
            AIR,
            "the tire would pull: the wheel flies"
        );
        let (h, steps) = (1e-3, 400);
        let dt = 1e-6;
        let expected = reference(zr, 3.0 * BS, None, h * steps as f64, dt);
        let mut events = 0;
        let mut landed = false;
        let mut worst: f64 = 0.0;
        for k in 1..=steps {
            let report = held_step(&mut plant, &mut mode, &mut x, &u, h);
            events += report.event_times.len();
            landed |= plant.states_of(mode)[0] == GROUND;
            let want = expected[k * (h / dt).round() as usize];
            // x = (zs, w_s, zu, w_u) with w = q' (Bt = 0).
            for (got, want) in x.iter().zip(want) {
                worst = worst.max((got - want).abs());
            }
        }
        assert!(landed && events >= 2, "{events} events, landed {landed}");
        let peak = expected.iter().map(|s| s[2].abs()).fold(0.0, f64::max);
        assert!(peak > 0.04);
        // RK4 at 1 us gives 1e-11 here: the switches fall on the located times.
        assert!(worst <= 1e-9, "worst {worst:e} against peak {peak}");
    }

    /// A mass on a damped seat (the fixed frame), pushed up past its weight and let go:
    /// it lifts off where the seat's force max(0, W - k z - c z') reaches zero, flies and
    /// lands again, each switch once (a landing rule by position alone would land at
    /// once after the lift-off, the seat's damper still pulling, and chatter).
    #[test]
    fn a_damped_seat_releases_and_lands_where_its_force_is_zero() {
        let (m, k, c, weight) = (2.0, 2.0e5, 800.0, 2.0 * G);
        let mut base = Mechanism::new(&[("z", "v", m)], 2);
        base.force(&Coordinate::dof(0), 0);
        let seat = Element::Contact {
            wheel: Coordinate::dof(0),
            road: None,
            k,
            c,
            load: weight,
        };
        let mut plant = Piecewise::new(base, vec![seat]).expect("valid mass");
        // Pushed for the first 50 steps of 1 ms.
        let push = |step: usize| if step < 50 { 1.5 * weight } else { 0.0 };
        let mut x = vec![0.0; 2];
        let mut mode = plant
            .consistent_mode(&x, &[0.0, 1.0], &[0.0; 2])
            .expect("modes");
        assert_eq!(plant.states_of(mode)[0], GROUND);
        // RK4 of m z'' = max(0, W - k z - c z') - W + F(t), finely.
        let dt = 1e-6;
        let rate = |force: f64, s: [f64; 2]| {
            let seat = (weight - k * s[0] - c * s[1]).max(0.0);
            [s[1], (seat - weight + force) / m]
        };
        let (h, steps) = (1e-3, 200);
        let mut expected = vec![[0.0, 0.0]];
        let mut s = [0.0, 0.0];
        for i in 0..(steps * 1000) {
            let f = push(i / 1000);
            let k1 = rate(f, s);
            let k2 = rate(f, [s[0] + dt / 2.0 * k1[0], s[1] + dt / 2.0 * k1[1]]);
            let k3 = rate(f, [s[0] + dt / 2.0 * k2[0], s[1] + dt / 2.0 * k2[1]]);
            let k4 = rate(f, [s[0] + dt * k3[0], s[1] + dt * k3[1]]);
            for j in 0..2 {
                s[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
            }
            if (i + 1) % 1000 == 0 {
                expected.push(s);
            }
        }
        let (mut switches, mut worst, mut flew) = (0, 0.0f64, false);
        for (step, want) in expected.iter().enumerate().skip(1) {
            let u = [push(step - 1), 1.0];
            let report = held_step(&mut plant, &mut mode, &mut x, &u, h);
            switches += report.event_times.len();
            flew |= plant.states_of(mode)[0] == AIR;
            worst = worst.max((x[0] - want[0]).abs());
        }
        let peak = expected.iter().map(|s| s[0]).fold(0.0, f64::max);
        assert!(flew && peak > 1e-3, "peak {peak}");
        assert!(switches <= 12, "{switches} switches: it chatters");
        assert!(
            worst <= 1e-9 * peak.max(1e-3) * 1e3,
            "worst {worst:e} against peak {peak}"
        );
    }

    #[test]
    fn a_road_step_up_hits_the_bump_stop_and_the_rebound_stop() {
        let compression = Travel::within(Coordinate::dof(1).minus(&Coordinate::dof(0)));
        // Undamped stops: a damped one engages with a force jump, which a fixed-step RK4
        // reference smears over its step (the FMU tests compare those with scipy's events).
        let stops = (0.02, 0.01, 2e5, 0.0);
        let mut plant = lifting_quarter_car(vec![
            Element::TwoRateDamper {
                compression: compression.clone(),
                compression_rate: BS,
                rebound_rate: BS,
            },
            Element::Stops {
                compression,
                bump: stops.0,
                rebound: stops.1,
                k: stops.2,
                c: stops.3,
            },
        ]);
        let zr = 0.06;
        let u = [zr, 0.0, 1.0];
        let mut x = vec![0.0; 4];
        let mut mode = plant.consistent_mode(&x, &u, &[0.0; 3]).expect("modes");
        let (h, steps, dt) = (2e-3, 400, 1e-6);
        let expected = reference(zr, BS, Some(stops), h * steps as f64, dt);
        let mut seen = [false; 3];
        let mut worst: f64 = 0.0;
        for k in 1..=steps {
            held_step(&mut plant, &mut mode, &mut x, &u, h);
            seen[plant.states_of(mode)[2]] = true;
            let want = expected[k * (h / dt).round() as usize];
            for (got, want) in x.iter().zip(want) {
                worst = worst.max((got - want).abs());
            }
        }
        assert_eq!(
            seen,
            [true, true, true],
            "free, bump and rebound all reached"
        );
        assert!(worst <= 1e-9, "worst {worst:e}");
    }

    /// A mass on a spring with dry friction against the frame (paper 2's rig): each
    /// half cycle is a cosine about +-F/k, the turning points fall by 2F/k, and it
    /// sticks at the first turning point within F/k of the spring's rest.
    #[test]
    fn coulomb_oscillator_turns_and_sticks_where_the_closed_form_says() {
        let (m, k, f, start): (f64, f64, f64, f64) = (1.0, 100.0, 7.0, 0.5);
        let omega = (k / m).sqrt();
        let mut base = Mechanism::new(&[("z", "v", m)], 1);
        base.spring(&Coordinate::dof(0), k);
        let mut plant = Piecewise::new(
            base,
            vec![Element::Friction {
                sliding: Coordinate::dof(0),
                force: f,
            }],
        )
        .expect("valid mass");
        let mut x = vec![start, 0.0];
        let u = [1.0];
        let mut mode = plant.consistent_mode(&x, &u, &[0.0]).expect("modes");
        assert_eq!(plant.states_of(mode), vec![SLIDING_DOWN]);
        let (h, steps) = (0.01, 200);
        let mut times = Vec::new();
        for n in 0..steps {
            let report = held_step(&mut plant, &mut mode, &mut x, &u, h);
            times.extend(report.event_times.iter().map(|s| n as f64 * h + s));
        }
        // Turning points 0.5, -0.36, 0.22, -0.08, -0.06: it sticks at the fourth.
        let half = std::f64::consts::PI / omega;
        assert_eq!(times.len(), 4, "{times:?}");
        for (i, t) in times.iter().enumerate() {
            assert!(
                (t - (i + 1) as f64 * half).abs() < 1e-11,
                "{t} against {}",
                (i + 1) as f64 * half
            );
        }
        assert_eq!(plant.states_of(mode), vec![STUCK]);
        assert!((x[0] + 0.06).abs() < 1e-12 && x[1] == 0.0, "{x:?}");
    }

    /// Strut friction too large to slip: the body and the wheel move as one mass on
    /// the tire, (Ms + Mu) z'' = Kt (zr - z).
    #[test]
    fn a_strut_that_never_slips_is_one_rigid_mass_on_the_tire() {
        let mut base = Mechanism::new(&[("zs", "vs", MS), ("zu", "vu", MU)], 3);
        let (body, wheel) = (Coordinate::dof(0), Coordinate::dof(1));
        let travel = body.minus(&wheel);
        base.spring(&travel, KS);
        base.damper(&travel, BS);
        base.spring_to_input(&wheel, 0, KT);
        let mut plant = Piecewise::new(
            base,
            vec![Element::Friction {
                sliding: travel,
                force: 1e7,
            }],
        )
        .expect("valid masses");
        let a = 0.03;
        let u = [a, 0.0, 1.0];
        let mut x = vec![0.0; 4];
        let mut mode = plant.consistent_mode(&x, &u, &[0.0; 3]).expect("modes");
        assert_eq!(plant.states_of(mode), vec![STUCK]);
        let omega = (KT / (MS + MU)).sqrt();
        let h = 1e-3;
        for n in 1..=500 {
            let report = held_step(&mut plant, &mut mode, &mut x, &u, h);
            assert!(report.event_times.is_empty());
            let t = n as f64 * h;
            let z = a * (1.0 - (omega * t).cos());
            assert!(
                (x[0] - z).abs() < 1e-12 && (x[2] - z).abs() < 1e-12,
                "t {t}: {x:?} against {z}"
            );
        }
    }
}
