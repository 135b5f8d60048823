//! The 2-DOF quarter car of the seed papers: sprung mass Ms on spring Ks and damper Bs
//! over unsprung mass Mu on tire spring Kt (and optional tire damper Bt), driven by the
//! road displacement zr and an actuator force Fa. Owns the variable table and the
//! stepping of the exact discrete-time model.

pub mod equations;

use super::{
    access_table, boxed, check_saved_finite, saved_flag, units, Access, DefaultExperiment, Model,
    ModelEntry, ModelError, ModelSpec, UnitDef, Variable,
};
use crate::solver::StepCache;
use equations::{Parameters, INPUTS, STATES};
use nalgebra::SVector;

/// Value references (indices into [`VARIABLES`]).
pub mod vr {
    pub const MS: usize = 0;
    pub const MU: usize = 1;
    pub const KS: usize = 2;
    pub const BS: usize = 3;
    pub const KT: usize = 4;
    pub const BT: usize = 5;
    pub const ZS0: usize = 6;
    pub const VS0: usize = 7;
    pub const ZU0: usize = 8;
    pub const VU0: usize = 9;
    pub const ZR: usize = 10;
    pub const FA: usize = 11;
    /// First output; the outputs follow in the order of `equations::OUTPUT_NAMES`.
    pub const FIRST_OUTPUT: usize = 12;
    /// First calculated parameter: body_freq_hz, wheel_freq_hz, body_damping_ratio,
    /// wheel_damping_ratio.
    pub const FIRST_CALCULATED: usize = 22;
}

const ROAD: &[&str] = &["zr"];
const ROAD_AND_FORCE: &[&str] = &["zr", "Fa"];

/// The variable table. Order is value-reference order.
pub static VARIABLES: [Variable; 26] = TABLE;

static ACCESS: [Access; 26] = access_table(&TABLE);

const TABLE: [Variable; 26] = [
    Variable::parameter("Ms", 250.0, "kg", "sprung mass M_s (body corner)"),
    Variable::parameter(
        "Mu",
        35.0,
        "kg",
        "unsprung mass M_u (wheel, tire, axle share)",
    ),
    Variable::parameter("Ks", 16000.0, "N/m", "suspension spring stiffness K_s"),
    Variable::parameter("Bs", 1500.0, "N.s/m", "suspension damping coefficient B_s"),
    Variable::parameter("Kt", 160000.0, "N/m", "tire vertical stiffness K_t"),
    Variable::parameter(
        "Bt",
        0.0,
        "N.s/m",
        "tire damping coefficient B_t (0 in the seeds)",
    ),
    Variable::parameter("zs0", 0.0, "m", "initial sprung-mass displacement Z_s(t0)"),
    Variable::parameter("vs0", 0.0, "m/s", "initial sprung-mass velocity Z_s'(t0)"),
    Variable::parameter(
        "zu0",
        0.0,
        "m",
        "initial unsprung-mass displacement Z_u(t0)",
    ),
    Variable::parameter("vu0", 0.0, "m/s", "initial unsprung-mass velocity Z_u'(t0)"),
    Variable::input("zr", 0.0, "m", "road displacement Z_r under the tire"),
    Variable::input(
        "Fa",
        0.0,
        "N",
        "actuator force F_a between the masses; + pushes the body up and the wheel down",
    ),
    Variable::output("zs", "m", "sprung-mass displacement Z_s", &[]),
    Variable::output("zu", "m", "unsprung-mass displacement Z_u", &[]),
    Variable::output("vs", "m/s", "sprung-mass velocity Z_s'", &[]),
    Variable::output("vu", "m/s", "unsprung-mass velocity Z_u'", ROAD),
    Variable::output(
        "acc_s",
        "m/s2",
        "sprung-mass acceleration Z_s'' (ride comfort, seed 1)",
        ROAD_AND_FORCE,
    ),
    Variable::output(
        "acc_u",
        "m/s2",
        "unsprung-mass acceleration Z_u''",
        ROAD_AND_FORCE,
    ),
    Variable::output(
        "susp_defl",
        "m",
        "suspension deflection Z_s - Z_u (rattle space)",
        &[],
    ),
    Variable::output(
        "tire_defl",
        "m",
        "tire deflection Z_u - Z_r (road holding)",
        ROAD,
    ),
    Variable::output(
        "susp_force",
        "N",
        "suspension force on the body K_s (Z_u - Z_s) + B_s (Z_u' - Z_s')",
        ROAD,
    ),
    Variable::output(
        "tire_force",
        "N",
        "dynamic tire force K_t (Z_r - Z_u) + B_t (Z_r' - Z_u')",
        ROAD,
    ),
    Variable::calculated_parameter(
        "body_freq_hz",
        Some("Hz"),
        "undamped natural frequency of the body-bounce mode, sqrt(l1 l2)/(2 pi)",
    ),
    Variable::calculated_parameter(
        "wheel_freq_hz",
        Some("Hz"),
        "undamped natural frequency of the wheel-hop mode, sqrt(l1 l2)/(2 pi)",
    ),
    Variable::calculated_parameter(
        "body_damping_ratio",
        None,
        "damping ratio of the body-bounce mode (above 1 when overdamped)",
    ),
    Variable::calculated_parameter(
        "wheel_damping_ratio",
        None,
        "damping ratio of the wheel-hop mode (above 1 when overdamped)",
    ),
];

static UNITS: [UnitDef; 9] = [
    units::KILOGRAM,
    units::METRE,
    units::METRE_PER_SECOND,
    units::METRE_PER_SECOND_SQUARED,
    units::NEWTON,
    units::NEWTON_PER_METRE,
    units::NEWTON_SECOND_PER_METRE,
    units::SECOND,
    units::HERTZ,
];

pub static SPEC: ModelSpec = ModelSpec {
    model_name: "QuarterCar",
    model_identifier: "QuarterCar",
    description: "2-DOF quarter-car suspension (sprung mass Ms, unsprung mass Mu, \
                  spring Ks, damper Bs, tire Kt) with exact steps",
    variables: &VARIABLES,
    access: &ACCESS,
    units: &UNITS,
    default_experiment: DefaultExperiment {
        start_time: 0.0,
        stop_time: 5.0,
        step_size: 1e-3,
    },
    documentation_html: include_str!("documentation.html"),
};

pub static ENTRY: ModelEntry = ModelEntry::new(&SPEC, boxed::<QuarterCar>);

/// The plant as the FMI layer drives it.
#[derive(Debug, Clone, Default)]
pub struct QuarterCar {
    /// Present once initialization has checked the parameters.
    prepared: Option<Prepared>,
}

/// Augmented-matrix sizes for the exact step: held inputs (4 states + 2 inputs) and
/// inputs with slopes (4 states + 2 x 2 inputs).
const HELD: usize = STATES + INPUTS;
const RAMPED: usize = STATES + 2 * INPUTS;

/// What stepping needs, kept small: parameters, state, modal figures and the step
/// cache; A and B are rebuilt from the parameters only when a new step size appears.
#[derive(Debug, Clone)]
struct Prepared {
    params: Parameters,
    /// x = (zs, vs, zu, vu - (Bt/Mu) zr).
    state: SVector<f64, STATES>,
    /// The calculated parameters, in value-reference order.
    modal: [f64; 4],
    cache: StepCache<STATES, INPUTS, HELD, RAMPED>,
}

impl Prepared {
    /// Modes and an empty cache for the (validated) parameters in `values`.
    fn new(values: &[f64], state: SVector<f64, STATES>) -> Result<Self, ModelError> {
        let params = parameters(values);
        params.validate()?;
        let modes = crate::analysis::quarter_car::modes(&params.state_space())
            .map_err(|e| ModelError::new(format!("cannot compute the modes: {e}")))?;
        Ok(Prepared {
            params,
            state,
            modal: [
                modes[0].natural_frequency_hz,
                modes[1].natural_frequency_hz,
                modes[0].damping_ratio,
                modes[1].damping_ratio,
            ],
            cache: StepCache::default(),
        })
    }
}

/// The parameters in a value array.
pub fn parameters(values: &[f64]) -> Parameters {
    Parameters {
        ms: values[vr::MS],
        mu: values[vr::MU],
        ks: values[vr::KS],
        bs: values[vr::BS],
        kt: values[vr::KT],
        bt: values[vr::BT],
    }
}

#[inline]
fn inputs(values: &[f64]) -> SVector<f64, INPUTS> {
    SVector::<f64, INPUTS>::new(values[vr::ZR], values[vr::FA])
}

/// Marks a saved state that was taken after initialization.
const SAVED_PREPARED: f64 = 1.0;

impl Model for QuarterCar {
    fn initialize(&mut self, values: &mut [f64], _time: f64) -> Result<(), ModelError> {
        parameters(values).validate()?;
        let initial = [vr::ZS0, vr::VS0, vr::ZU0, vr::VU0];
        if let Some(&bad) = initial.iter().find(|&&i| !values[i].is_finite()) {
            return Err(ModelError::for_variable(
                VARIABLES[bad].name,
                "the initial state is not finite",
            ));
        }
        let state = parameters(values).state_from_physical(
            values[vr::ZS0],
            values[vr::VS0],
            values[vr::ZU0],
            values[vr::VU0],
            values[vr::ZR],
        );
        let prepared = Prepared::new(values, state)?;
        values[vr::FIRST_CALCULATED..vr::FIRST_CALCULATED + prepared.modal.len()]
            .copy_from_slice(&prepared.modal);
        self.prepared = Some(prepared);
        Ok(())
    }

    fn do_step(
        &mut self,
        values: &[f64],
        input_slopes: &[f64],
        _t: f64,
        h: f64,
    ) -> Result<(), ModelError> {
        let prepared = self
            .prepared
            .as_mut()
            .ok_or_else(|| ModelError::new("the model is not initialized"))?;
        let params = prepared.params;
        let system = || {
            let ss = params.state_space();
            (ss.a, ss.b)
        };
        prepared.state = prepared
            .cache
            .step(
                system,
                &prepared.state,
                &inputs(values),
                &inputs(input_slopes),
                h,
            )
            .map_err(|e| ModelError::new(e.to_string()))?;
        Ok(())
    }

    fn update_outputs(&self, values: &mut [f64], input_slopes: &[f64]) {
        let Some(prepared) = &self.prepared else {
            return;
        };
        let y = prepared
            .params
            .outputs(&prepared.state, &inputs(values), &inputs(input_slopes));
        values[vr::FIRST_OUTPUT..vr::FIRST_OUTPUT + y.len()].copy_from_slice(&y);
    }

    fn output_derivatives(
        &self,
        values: &[f64],
        input_slopes: &[f64],
        out: &mut [f64],
    ) -> Result<(), ModelError> {
        let prepared = self
            .prepared
            .as_ref()
            .ok_or_else(|| ModelError::new("the model is not initialized"))?;
        // y is linear in (x, u, u'): y' is the same map at (x', u', u'' = 0), with
        // x' = A x + B u.
        let ss = prepared.params.state_space();
        let x_dot = ss.a * prepared.state + ss.b * inputs(values);
        let y_dot = prepared.params.outputs(
            &x_dot,
            &inputs(input_slopes),
            &SVector::<f64, INPUTS>::zeros(),
        );
        out[vr::FIRST_OUTPUT..vr::FIRST_OUTPUT + y_dot.len()].copy_from_slice(&y_dot);
        Ok(())
    }

    fn save_state(&self) -> Vec<f64> {
        match &self.prepared {
            Some(p) => std::iter::once(SAVED_PREPARED)
                .chain(p.state.iter().copied())
                .collect(),
            None => vec![0.0],
        }
    }

    fn restore_state(&mut self, values: &[f64], saved: &[f64]) -> Result<(), ModelError> {
        let Some((&flag, x)) = saved.split_first() else {
            return Err(ModelError::new("the saved model state is empty"));
        };
        match (saved_flag(flag)?, x.len()) {
            (false, 0) => {
                self.prepared = None;
                Ok(())
            }
            (true, STATES) => {
                check_saved_finite(&equations::STATE_NAMES, x)?;
                let state = SVector::<f64, STATES>::from_column_slice(x);
                self.prepared = Some(Prepared::new(values, state)?);
                Ok(())
            }
            _ => Err(ModelError::new(format!(
                "the saved model state has {} numbers, expected 1 or {}",
                saved.len(),
                STATES + 1
            ))),
        }
    }

    fn initialized(&self) -> bool {
        self.prepared.is_some()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn value_reference_constants_match_the_table() {
        let named = [
            (vr::MS, "Ms"),
            (vr::MU, "Mu"),
            (vr::KS, "Ks"),
            (vr::BS, "Bs"),
            (vr::KT, "Kt"),
            (vr::BT, "Bt"),
            (vr::ZS0, "zs0"),
            (vr::VS0, "vs0"),
            (vr::ZU0, "zu0"),
            (vr::VU0, "vu0"),
            (vr::ZR, "zr"),
            (vr::FA, "Fa"),
        ];
        for (index, name) in named {
            assert_eq!(VARIABLES[index].name, name);
        }
        for (i, name) in equations::OUTPUT_NAMES.iter().enumerate() {
            assert_eq!(VARIABLES[vr::FIRST_OUTPUT + i].name, *name);
        }
        assert_eq!(vr::FIRST_CALCULATED, vr::FIRST_OUTPUT + equations::OUTPUTS);
        assert_eq!(VARIABLES[vr::FIRST_CALCULATED].name, "body_freq_hz");
        assert_eq!(VARIABLES.len(), vr::FIRST_CALCULATED + 4);
    }

    #[test]
    fn defaults_in_table_match_parameters_default() {
        assert_eq!(parameters(&SPEC.start_values()), Parameters::default());
    }

    #[test]
    fn static_equilibrium_stays_at_rest_and_step_settles_to_road() {
        let mut model = QuarterCar::default();
        let mut values = SPEC.start_values();
        let slopes = vec![0.0; values.len()];
        model
            .initialize(&mut values, 0.0)
            .expect("defaults are physical");
        model.do_step(&values, &slopes, 0.0, 0.5).expect("step");
        model.update_outputs(&mut values, &slopes);
        assert!(values[vr::FIRST_OUTPUT..vr::FIRST_CALCULATED]
            .iter()
            .all(|v| *v == 0.0));
        assert!((values[vr::FIRST_CALCULATED] - 1.2417).abs() < 1e-3);
        // A 0.05 m road step: after 20 s both masses sit 0.05 m up, all forces zero.
        values[vr::ZR] = 0.05;
        for _ in 0..200 {
            model.do_step(&values, &slopes, 0.0, 0.1).expect("step");
        }
        model.update_outputs(&mut values, &slopes);
        let zs = values[vr::FIRST_OUTPUT];
        let zu = values[vr::FIRST_OUTPUT + 1];
        assert!(
            (zs - 0.05).abs() < 1e-12 && (zu - 0.05).abs() < 1e-12,
            "{zs} {zu}"
        );
    }
}
