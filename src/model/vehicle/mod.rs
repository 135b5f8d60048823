//! What the vehicle models share, so that the quarter car, the half car and the full
//! car are one set of equations: the suspension corner (unsprung mass Mu on tire
//! spring Kt and damper Bt, under the body through spring Ks, damper Bs and actuator
//! force Fa), its outputs, and the checks of physical parameters.

#![forbid(unsafe_code)]

use super::lti::{MechanicalOutputs, Ports, Term};
use super::mechanical::{Coordinate, Mechanism};
use super::ModelError;

/// Check that a parameter is finite and satisfies `ok`, naming it and the rule.
pub fn require(name: &'static str, value: f64, ok: bool, rule: &str) -> Result<(), ModelError> {
    if !value.is_finite() {
        return Err(ModelError::for_variable(
            name,
            format!("{name} = {value} is not finite"),
        ));
    }
    if !ok {
        return Err(ModelError::for_variable(
            name,
            format!("{name} = {value} is not physical: {rule}"),
        ));
    }
    Ok(())
}

/// A suspension corner, in the seeds' symbols.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Corner {
    /// Unsprung mass Mu [kg].
    pub mu: f64,
    /// Suspension spring stiffness Ks [N/m].
    pub ks: f64,
    /// Suspension damping coefficient Bs [N.s/m].
    pub bs: f64,
    /// Tire vertical stiffness Kt [N/m].
    pub kt: f64,
    /// Tire damping coefficient Bt [N.s/m].
    pub bt: f64,
}

/// The names of a corner's parameters in a model's table (for messages).
pub type CornerNames = [&'static str; 5];

impl Corner {
    /// The corner whose parameters are at these value references (Mu, Ks, Bs, Kt, Bt).
    pub fn read(values: &[f64], vrs: [usize; 5]) -> Self {
        Corner {
            mu: values[vrs[0]],
            ks: values[vrs[1]],
            bs: values[vrs[2]],
            kt: values[vrs[3]],
            bt: values[vrs[4]],
        }
    }

    /// Refuse parameters without physical meaning, naming the parameter.
    pub fn validate(&self, names: CornerNames) -> Result<(), ModelError> {
        let [mu, ks, bs, kt, bt] = names;
        require(
            mu,
            self.mu,
            self.mu > 0.0,
            "the unsprung mass must be > 0 kg",
        )?;
        require(
            ks,
            self.ks,
            self.ks > 0.0,
            "the suspension stiffness must be > 0 N/m",
        )?;
        require(
            bs,
            self.bs,
            self.bs >= 0.0,
            "the suspension damping must be >= 0 N.s/m",
        )?;
        require(
            kt,
            self.kt,
            self.kt > 0.0,
            "the tire stiffness must be > 0 N/m",
        )?;
        require(
            bt,
            self.bt,
            self.bt >= 0.0,
            "the tire damping must be >= 0 N.s/m",
        )
    }
}

/// Where a corner sits in a plant and what it is called there.
pub struct Placement {
    /// The wheel's degree of freedom (its displacement Z_u).
    pub wheel: usize,
    /// The body's vertical displacement at the suspension mount.
    pub mount: Coordinate,
    /// Value reference of the road displacement under the tire.
    pub road: usize,
    /// Value reference of the actuator force (+ pushes the body up, the wheel down).
    pub force: usize,
    /// Value references of the corner's outputs.
    pub outputs: CornerOutputs,
}

/// Value references of the outputs every corner has.
#[derive(Debug, Clone, Copy)]
pub struct CornerOutputs {
    pub zu: usize,
    pub vu: usize,
    pub acc_u: usize,
    /// Body at the mount minus wheel.
    pub susp_defl: usize,
    /// Wheel minus road.
    pub tire_defl: usize,
    /// Ks (Z_u - Z_mount) + Bs (Z_u' - Z_mount'): the force of the suspension on the body.
    pub susp_force: usize,
    /// Kt (Z_r - Z_u) + Bt (Z_r' - Z_u'): the dynamic tire force.
    pub tire_force: usize,
}

impl Corner {
    /// Add the corner's spring, damper, tire and actuator to the mechanism.
    pub fn attach(
        &self,
        mechanism: &mut Mechanism,
        ports: &Ports,
        at: &Placement,
    ) -> Result<(), ModelError> {
        let wheel = Coordinate::dof(at.wheel);
        let travel = at.mount.minus(&wheel);
        let road = ports.input(at.road)?;
        mechanism.spring(&travel, self.ks);
        mechanism.damper(&travel, self.bs);
        mechanism.spring_to_input(&wheel, road, self.kt);
        mechanism.damper_to_input(&wheel, road, self.bt);
        mechanism.force(&travel, ports.input(at.force)?);
        Ok(())
    }

    /// Define the corner's outputs.
    pub fn define_outputs(
        &self,
        out: &mut MechanicalOutputs,
        at: &Placement,
    ) -> Result<(), ModelError> {
        use Term::*;
        let wheel = Coordinate::dof(at.wheel);
        let travel = at.mount.minus(&wheel);
        let compression = wheel.minus(&at.mount);
        let o = &at.outputs;
        out.define(o.zu, &[Position(&wheel, 1.0)])?;
        out.define(o.vu, &[Velocity(&wheel, 1.0)])?;
        out.define(o.acc_u, &[Acceleration(&wheel, 1.0)])?;
        out.define(o.susp_defl, &[Position(&travel, 1.0)])?;
        out.define(o.tire_defl, &[Position(&wheel, 1.0), Input(at.road, -1.0)])?;
        out.define(
            o.susp_force,
            &[
                Position(&compression, self.ks),
                Velocity(&compression, self.bs),
            ],
        )?;
        out.define(
            o.tire_force,
            &[
                Input(at.road, self.kt),
                Position(&wheel, -self.kt),
                InputRate(at.road, self.bt),
                Velocity(&wheel, -self.bt),
            ],
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const NAMES: CornerNames = ["Mu_x", "Ks_x", "Bs_x", "Kt_x", "Bt_x"];

    fn corner() -> Corner {
        Corner {
            mu: 35.0,
            ks: 16000.0,
            bs: 1500.0,
            kt: 160000.0,
            bt: 0.0,
        }
    }

    /// Each rule at its boundary: masses and stiffnesses must be > 0, dampings >= 0,
    /// and every value finite; the refusal names the parameter.
    #[test]
    fn validation_refuses_at_each_boundary_and_names_the_parameter() {
        assert!(corner().validate(NAMES).is_ok());
        let zero_damping = Corner {
            bs: 0.0,
            bt: 0.0,
            ..corner()
        };
        assert!(zero_damping.validate(NAMES).is_ok());
        type Edit = fn(&mut Corner, f64);
        let cases: [(&str, Edit, f64); 7] = [
            ("Mu_x", |c, v| c.mu = v, 0.0),
            ("Ks_x", |c, v| c.ks = v, 0.0),
            ("Kt_x", |c, v| c.kt = v, 0.0),
            ("Bs_x", |c, v| c.bs = v, -1e-9),
            ("Bt_x", |c, v| c.bt = v, -1e-9),
            ("Ks_x", |c, v| c.ks = v, f64::NAN),
            ("Bt_x", |c, v| c.bt = v, f64::INFINITY),
        ];
        for (name, edit, value) in cases {
            let mut c = corner();
            edit(&mut c, value);
            let error = c.validate(NAMES).expect_err("must be refused");
            assert_eq!(error.variable, Some(name), "{name} = {value}");
        }
    }
}
