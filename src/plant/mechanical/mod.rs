//! Second-order mechanical plants, M q'' + C q' + K q = Ku u + Cu u', built from
//! springs, dampers, tires and force pairs acting on coordinates of the bodies, and
//! turned into the first-order realisation that the solver steps. Owns:
//! - the body kinematics of the vehicle axes (ISO 8855: x forward, y left, z up;
//!   pitch positive nose down, roll positive right side down): a body point at
//!   (x, y) moves by `z - x pitch + y roll` ([`body_point`]), written here only;
//! - the tire-damper change of variable, for any number of wheels: the state holds
//!   w = q' - M^-1 Cu u instead of q', so that x' = A x + B u needs no input
//!   derivative, and a jump of a road input moves q' by M^-1 Cu times the jump (the
//!   impulse a tire damper passes);
//! - outputs written as physical quantities (positions, velocities, accelerations of
//!   coordinates, inputs and their rates), turned into rows of C, D and E.
//!
//! - weightings appended after the degrees of freedom (ISO 2631-1's Wk on a seat's
//!   acceleration), each driven by a coordinate's velocity
//!   ([`crate::plant::weighting::VelocityFed`]), so that every mode of a switched
//!   plant carries them unchanged.
//!
//! The mass matrix is diagonal: masses and inertias about the principal axes through
//! the centre of gravity, as the vehicle models use them. The state is ordered per
//! degree of freedom, (q_1, w_1, q_2, w_2, ...).

#![forbid(unsafe_code)]

pub mod modes;

use crate::fmu::ModelError;
use crate::plant::weighting::VelocityFed;
use nalgebra::DMatrix;

/// A linear combination of degrees of freedom: a point's vertical displacement, a
/// relative coordinate such as a suspension deflection, or an angle.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Coordinate(pub Vec<(usize, f64)>);

impl Coordinate {
    /// The degree of freedom `dof` itself.
    pub fn dof(dof: usize) -> Self {
        Coordinate(vec![(dof, 1.0)])
    }

    /// This coordinate minus `other` (a relative displacement).
    pub fn minus(&self, other: &Coordinate) -> Self {
        let mut terms = self.0.clone();
        terms.extend(other.0.iter().map(|&(dof, c)| (dof, -c)));
        Coordinate(terms)
    }

    /// This coordinate times `factor`.
    pub fn scaled(&self, factor: f64) -> Self {
        Coordinate(self.0.iter().map(|&(dof, c)| (dof, c * factor)).collect())
    }

    /// The coefficients as a dense vector over `n` degrees of freedom.
    pub fn dense(&self, n: usize) -> Vec<f64> {
        let mut out = vec![0.0; n];
        for &(dof, c) in &self.0 {
            if dof < n {
                out[dof] += c;
            }
        }
        out
    }
}

/// The vertical displacement of the body point at (x, y) from the heave, pitch and roll
/// degrees of freedom (`None` for a model without that motion): z - x pitch + y roll.
pub fn body_point(
    heave: usize,
    pitch: Option<usize>,
    roll: Option<usize>,
    x: f64,
    y: f64,
) -> Coordinate {
    let mut terms = vec![(heave, 1.0)];
    if let Some(pitch) = pitch {
        terms.push((pitch, -x));
    }
    if let Some(roll) = roll {
        terms.push((roll, y));
    }
    Coordinate(terms)
}

/// M q'' + C q' + K q = Ku u + Cu u' with a diagonal M, assembled element by element.
#[derive(Debug, Clone)]
pub struct Mechanism {
    /// Name of each degree of freedom's displacement and of its velocity.
    pub dof_names: Vec<(&'static str, &'static str)>,
    /// The diagonal of M: masses [kg] and inertias [kg.m2].
    pub masses: Vec<f64>,
    pub stiffness: DMatrix<f64>,
    pub damping: DMatrix<f64>,
    /// Ku: generalised force per unit of each input.
    pub input_stiffness: DMatrix<f64>,
    /// Cu: generalised force per unit rate of each input.
    pub input_damping: DMatrix<f64>,
    /// Whether each degree of freedom is a vertical displacement (gravity acts on it)
    /// rather than a rotation.
    pub vertical: Vec<bool>,
    /// First-order lags driven by inputs that push on coordinates (a pneumatic
    /// cylinder's pressure), their states after the degrees of freedom's.
    pub lags: Vec<Lag>,
    /// Weightings driven by coordinates, their states after the lags'.
    pub weighted: Vec<Weighted>,
}

/// A first-order lag s' = (gain u - s) / time_constant of input `input`, whose state
/// pushes along `coordinate` with `force_per_unit` times s: a cylinder's chamber
/// pressure filling through its valve (s in Pa, force_per_unit the piston area). It
/// starts at 0: the chamber vented.
#[derive(Debug, Clone, PartialEq)]
pub struct Lag {
    /// The name of its state.
    pub name: &'static str,
    pub input: usize,
    pub gain: f64,
    /// [s], > 0.
    pub time_constant: f64,
    pub coordinate: Coordinate,
    pub force_per_unit: f64,
}

/// A weighting of a coordinate's acceleration, appended to a mechanism.
#[derive(Debug, Clone, PartialEq)]
pub struct Weighted {
    /// The prefix of its state names.
    pub name: &'static str,
    pub coordinate: Coordinate,
    pub filter: VelocityFed,
}

impl Mechanism {
    /// A mechanism with these degrees of freedom (name, name of its velocity, mass or
    /// inertia) and `inputs` inputs, without elements yet.
    pub fn new(dofs: &[(&'static str, &'static str, f64)], inputs: usize) -> Self {
        let n = dofs.len();
        Mechanism {
            dof_names: dofs.iter().map(|d| (d.0, d.1)).collect(),
            masses: dofs.iter().map(|d| d.2).collect(),
            stiffness: DMatrix::zeros(n, n),
            damping: DMatrix::zeros(n, n),
            input_stiffness: DMatrix::zeros(n, inputs),
            input_damping: DMatrix::zeros(n, inputs),
            vertical: vec![true; n],
            lags: Vec::new(),
            weighted: Vec::new(),
        }
    }

    /// Append a weighting of the coordinate's acceleration; its output is
    /// [`FirstOrder::weighted`] with the index this returns.
    pub fn weigh(
        &mut self,
        name: &'static str,
        coordinate: Coordinate,
        filter: VelocityFed,
    ) -> usize {
        self.weighted.push(Weighted {
            name,
            coordinate,
            filter,
        });
        self.weighted.len() - 1
    }

    /// Append a lag; its state is [`FirstOrder::lagged`] with the index this returns.
    pub fn lag(&mut self, lag: Lag) -> usize {
        self.lags.push(lag);
        self.lags.len() - 1
    }

    /// Mark these degrees of freedom as rotations (pitch, roll): gravity does not act
    /// on them directly.
    pub fn with_rotations(mut self, dofs: &[usize]) -> Self {
        for &dof in dofs {
            if let Some(v) = self.vertical.get_mut(dof) {
                *v = false;
            }
        }
        self
    }

    pub fn dofs(&self) -> usize {
        self.masses.len()
    }

    pub fn inputs(&self) -> usize {
        self.input_stiffness.ncols()
    }

    fn add_outer(matrix: &mut DMatrix<f64>, g: &[f64], k: f64) {
        for (i, gi) in g.iter().enumerate() {
            for (j, gj) in g.iter().enumerate() {
                if *gi != 0.0 && *gj != 0.0 {
                    matrix[(i, j)] += k * gi * gj;
                }
            }
        }
    }

    /// A spring of stiffness `k` on the coordinate g (energy k (g q)^2 / 2): between two
    /// points it is `spring(&a.minus(&b), k)`.
    pub fn spring(&mut self, g: &Coordinate, k: f64) {
        let g = g.dense(self.dofs());
        Self::add_outer(&mut self.stiffness, &g, k);
    }

    /// A damper of coefficient `c` on the coordinate g.
    pub fn damper(&mut self, g: &Coordinate, c: f64) {
        let g = g.dense(self.dofs());
        Self::add_outer(&mut self.damping, &g, c);
    }

    /// A spring between the coordinate g and input `input` (a tire on its road):
    /// energy k (g q - u)^2 / 2.
    pub fn spring_to_input(&mut self, g: &Coordinate, input: usize, k: f64) {
        let g = g.dense(self.dofs());
        Self::add_outer(&mut self.stiffness, &g, k);
        for (i, gi) in g.iter().enumerate() {
            if *gi != 0.0 {
                self.input_stiffness[(i, input)] += k * gi;
            }
        }
    }

    /// A damper between the coordinate g and input `input` (a tire damper on the road's
    /// velocity).
    pub fn damper_to_input(&mut self, g: &Coordinate, input: usize, c: f64) {
        let g = g.dense(self.dofs());
        Self::add_outer(&mut self.damping, &g, c);
        for (i, gi) in g.iter().enumerate() {
            if *gi != 0.0 {
                self.input_damping[(i, input)] += c * gi;
            }
        }
    }

    /// A damper between the coordinate g and a point whose velocity is input `input`
    /// (a suspension damper under a body given from outside): force c (v - g q').
    pub fn damper_to_velocity_input(&mut self, g: &Coordinate, input: usize, c: f64) {
        let g = g.dense(self.dofs());
        Self::add_outer(&mut self.damping, &g, c);
        for (i, gi) in g.iter().enumerate() {
            if *gi != 0.0 {
                self.input_stiffness[(i, input)] += c * gi;
            }
        }
    }

    /// Input `input` is a force acting along the coordinate g: for an actuator pushing
    /// point a up and point b down, g = a - b.
    pub fn force(&mut self, g: &Coordinate, input: usize) {
        let g = g.dense(self.dofs());
        for (i, gi) in g.iter().enumerate() {
            if *gi != 0.0 {
                self.input_stiffness[(i, input)] += gi;
            }
        }
    }

    /// The first-order realisation x' = A x + B u with x = (q_1, w_1, q_2, w_2, ...,
    /// the lags' states, the weightings' states), w = q' - beta u and beta = M^-1 Cu.
    pub fn realise(&self) -> Result<FirstOrder, ModelError> {
        let (n, m) = (self.dofs(), self.inputs());
        if let Some(i) = self
            .masses
            .iter()
            .position(|&mass| !(mass > 0.0 && mass.is_finite()))
        {
            return Err(ModelError::new(format!(
                "the mass or inertia of {} is {}, not a positive finite number",
                self.dof_names[i].0, self.masses[i]
            )));
        }
        let beta = DMatrix::from_fn(n, m, |i, k| self.input_damping[(i, k)] / self.masses[i]);
        if let Some(lag) = self
            .lags
            .iter()
            .find(|lag| !(lag.time_constant > 0.0 && lag.time_constant.is_finite()))
        {
            return Err(ModelError::new(format!(
                "the time constant of {} is {}, not a positive finite number",
                lag.name, lag.time_constant
            )));
        }
        let total = 2 * n
            + self.lags.len()
            + self
                .weighted
                .iter()
                .map(|w| w.filter.order())
                .sum::<usize>();
        let mut a = DMatrix::zeros(total, total);
        let mut b = DMatrix::zeros(total, m);
        for i in 0..n {
            let (q, w) = (2 * i, 2 * i + 1);
            a[(q, w)] = 1.0;
            for k in 0..m {
                b[(q, k)] = beta[(i, k)];
            }
            let mass = self.masses[i];
            for j in 0..n {
                a[(w, 2 * j)] = -self.stiffness[(i, j)] / mass;
                a[(w, 2 * j + 1)] = -self.damping[(i, j)] / mass;
            }
            for k in 0..m {
                let mut damper_share = 0.0;
                for j in 0..n {
                    damper_share += self.damping[(i, j)] * beta[(j, k)];
                }
                b[(w, k)] = (self.input_stiffness[(i, k)] - damper_share) / mass;
            }
        }
        let mut lags = Vec::with_capacity(self.lags.len());
        for (j, lag) in self.lags.iter().enumerate() {
            let state = 2 * n + j;
            a[(state, state)] = -1.0 / lag.time_constant;
            b[(state, lag.input)] = lag.gain / lag.time_constant;
            for &(dof, c) in &lag.coordinate.0 {
                a[(2 * dof + 1, state)] += c * lag.force_per_unit / self.masses[dof];
            }
            lags.push((state, lag.clone()));
        }
        let mut offset = 2 * n + self.lags.len();
        let mut weighted = Vec::with_capacity(self.weighted.len());
        for w in &self.weighted {
            let order = w.filter.order();
            a.view_mut((offset, offset), (order, order))
                .copy_from(&w.filter.a);
            // The coordinate's velocity g q' = g (w + beta u).
            for &(dof, c) in &w.coordinate.0 {
                for i in 0..order {
                    a[(offset + i, 2 * dof + 1)] += c * w.filter.input[i];
                    for k in 0..m {
                        b[(offset + i, k)] += c * beta[(dof, k)] * w.filter.input[i];
                    }
                }
            }
            weighted.push((offset, w.clone()));
            offset += order;
        }
        Ok(FirstOrder {
            a,
            b,
            beta,
            lags,
            weighted,
        })
    }
}

/// The first-order form of a [`Mechanism`] and the map from physical quantities to
/// output rows.
#[derive(Debug, Clone)]
pub struct FirstOrder {
    pub a: DMatrix<f64>,
    pub b: DMatrix<f64>,
    /// M^-1 Cu: how much q' jumps per unit jump of each input.
    pub beta: DMatrix<f64>,
    /// Each lag and the index of its state.
    pub lags: Vec<(usize, Lag)>,
    /// Each appended weighting and the index of its first state.
    pub weighted: Vec<(usize, Weighted)>,
}

impl FirstOrder {
    /// How many of the last states are the appended weightings'.
    pub fn weighting_states(&self) -> usize {
        self.weighted.iter().map(|(_, w)| w.filter.order()).sum()
    }
}

/// One output as a row of C, D and E: y = c x + d u + e u'.
#[derive(Debug, Clone, PartialEq)]
pub struct OutputRow {
    pub c: Vec<f64>,
    pub d: Vec<f64>,
    pub e: Vec<f64>,
}

impl FirstOrder {
    pub fn dofs(&self) -> usize {
        self.beta.nrows()
    }

    pub fn inputs(&self) -> usize {
        self.b.ncols()
    }

    /// A zero output row, to add terms to.
    pub fn row(&self) -> OutputRow {
        OutputRow {
            c: vec![0.0; self.a.nrows()],
            d: vec![0.0; self.inputs()],
            e: vec![0.0; self.inputs()],
        }
    }

    /// Add `factor` times the coordinate's displacement g q.
    pub fn position(&self, row: &mut OutputRow, g: &Coordinate, factor: f64) {
        for &(dof, c) in &g.0 {
            row.c[2 * dof] += factor * c;
        }
    }

    /// Add `factor` times the coordinate's velocity g q' = g (w + beta u).
    pub fn velocity(&self, row: &mut OutputRow, g: &Coordinate, factor: f64) {
        for &(dof, c) in &g.0 {
            row.c[2 * dof + 1] += factor * c;
            for k in 0..self.inputs() {
                row.d[k] += factor * c * self.beta[(dof, k)];
            }
        }
    }

    /// Add `factor` times the coordinate's acceleration g q'' = g (w' + beta u').
    pub fn acceleration(&self, row: &mut OutputRow, g: &Coordinate, factor: f64) {
        for &(dof, c) in &g.0 {
            let w = 2 * dof + 1;
            for j in 0..self.a.ncols() {
                row.c[j] += factor * c * self.a[(w, j)];
            }
            for k in 0..self.inputs() {
                row.d[k] += factor * c * self.b[(w, k)];
                row.e[k] += factor * c * self.beta[(dof, k)];
            }
        }
    }

    /// Add `factor` times the output of appended weighting `index` (C xi); false if
    /// there is no such weighting.
    pub fn weighted(&self, row: &mut OutputRow, index: usize, factor: f64) -> bool {
        let Some((offset, w)) = self.weighted.get(index) else {
            return false;
        };
        for (i, c) in w.filter.c.iter().enumerate() {
            row.c[offset + i] += factor * c;
        }
        true
    }

    /// Add `factor` times the state of lag `index`; false if there is no such lag.
    pub fn lagged(&self, row: &mut OutputRow, index: usize, factor: f64) -> bool {
        let Some((state, _)) = self.lags.get(index) else {
            return false;
        };
        row.c[*state] += factor;
        true
    }

    /// Add `factor` times input `input`.
    pub fn input(&self, row: &mut OutputRow, input: usize, factor: f64) {
        row.d[input] += factor;
    }

    /// Add `factor` times the rate of input `input`.
    pub fn input_rate(&self, row: &mut OutputRow, input: usize, factor: f64) {
        row.e[input] += factor;
    }

    /// The state for physical positions q and velocities q' with inputs u:
    /// (q_i, q'_i - beta_i u), and each weighting at rest.
    pub fn state_from_physical(&self, q: &[f64], v: &[f64], u: &[f64]) -> Vec<f64> {
        let mut x = vec![0.0; self.a.nrows()];
        for i in 0..self.dofs() {
            x[2 * i] = q.get(i).copied().unwrap_or(0.0);
            let mut shift = 0.0;
            for (k, uk) in u.iter().enumerate().take(self.inputs()) {
                shift += self.beta[(i, k)] * uk;
            }
            x[2 * i + 1] = v.get(i).copied().unwrap_or(0.0) - shift;
        }
        for (offset, w) in &self.weighted {
            let along = |values: &[f64]| -> f64 {
                w.coordinate
                    .0
                    .iter()
                    .map(|&(dof, c)| c * values.get(dof).copied().unwrap_or(0.0))
                    .sum()
            };
            let start = w.filter.start(along(v));
            x[*offset..*offset + start.len()].copy_from_slice(start.as_slice());
        }
        x
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A cylinder on a mass: m z'' = -k z + A p, p' = (gain u - p) / tau; the lag's state
    /// sits after the degrees of freedom and before the weightings.
    #[test]
    fn a_lagged_force_realises_its_equations() {
        let (m, k, area, gain, tau) = (2.0, 50.0, 3e-4, 4e5, 0.1);
        let mut mech = Mechanism::new(&[("z", "v", m)], 1);
        mech.spring(&Coordinate::dof(0), k);
        let index = mech.lag(Lag {
            name: "p",
            input: 0,
            gain,
            time_constant: tau,
            coordinate: Coordinate::dof(0),
            force_per_unit: area,
        });
        let fo = mech.realise().expect("valid");
        assert_eq!((fo.a.nrows(), index, fo.lags[0].0), (3, 0, 2));
        assert_eq!(fo.a[(1, 0)], -k / m);
        assert_eq!(fo.a[(1, 2)], area / m);
        assert_eq!(fo.a[(2, 2)], -1.0 / tau);
        assert_eq!(fo.b[(2, 0)], gain / tau);
        assert_eq!(fo.b[(1, 0)], 0.0);
        let mut row = fo.row();
        assert!(fo.lagged(&mut row, 0, area) && !fo.lagged(&mut row, 1, 1.0));
        assert_eq!(row.c, vec![0.0, 0.0, area]);
        mech.lags[0].time_constant = 0.0;
        assert!(mech.realise().is_err(), "a zero time constant is refused");
    }

    /// A mass on a spring and damper to ground through a "tire" on input 0, and a force
    /// on input 1: m z'' = k (u0 - z) + c (u0' - z') + u1.
    #[test]
    fn one_mass_on_a_tire_realises_its_equation() {
        let (m, k, c) = (2.0, 50.0, 3.0);
        let mut mech = Mechanism::new(&[("z", "v", m)], 2);
        let z = Coordinate::dof(0);
        mech.spring_to_input(&z, 0, k);
        mech.damper_to_input(&z, 0, c);
        mech.force(&z, 1);
        let fo = mech.realise().expect("positive mass");
        // w = z' - (c/m) u0; w' = z'' - (c/m) u0' = (-k z - c z' + k u0 + u1)/m
        //   = (-k z - c w + (k - c^2/m) u0 + u1)/m.
        let beta = c / m;
        assert_eq!(fo.beta[(0, 0)], beta);
        assert_eq!(
            fo.a,
            DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -k / m, -c / m])
        );
        assert_eq!(
            fo.b,
            DMatrix::from_row_slice(2, 2, &[beta, 0.0, (k - c * beta) / m, 1.0 / m])
        );
        // The acceleration output: z'' = w' + beta u0'.
        let mut row = fo.row();
        fo.acceleration(&mut row, &z, 1.0);
        let (zv, vv, u0, u1, u0_rate) = (0.1, -0.4, 0.02, 7.0, 0.9);
        let x = fo.state_from_physical(&[zv], &[vv], &[u0, u1]);
        let y: f64 = row.c.iter().zip(&x).map(|(a, b)| a * b).sum::<f64>()
            + row.d[0] * u0
            + row.d[1] * u1
            + row.e[0] * u0_rate;
        let direct = (k * (u0 - zv) + c * (u0_rate - vv) + u1) / m;
        assert!((y - direct).abs() < 1e-12, "{y} vs {direct}");
    }

    #[test]
    fn body_point_follows_the_axes() {
        // Nose down pitch lowers a point ahead of the CG; right side down roll raises
        // a left point.
        let p = body_point(0, Some(1), Some(2), 1.2, 0.8);
        assert_eq!(p.dense(3), vec![1.0, -1.2, 0.8]);
    }

    #[test]
    fn non_positive_mass_is_named() {
        let mech = Mechanism::new(&[("body", "vb", 1.0), ("wheel", "vw", 0.0)], 1);
        let err = mech.realise().expect_err("zero mass");
        assert!(err.message.contains("wheel"), "{err}");
    }
}
