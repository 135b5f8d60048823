//! What the vehicle models share, so that the quarter car, the half car and the full
//! car are one set of equations: the suspension corner (unsprung mass Mu on tire
//! spring Kt and damper Bt, under the body through spring Ks, damper Bs and actuator
//! force Fa) and its outputs, its mount (a body point, or a point outside the plant for
//! the corner cut at its mount), the rigid body (Ms, Iyy, Ixx, a, b, track widths,
//! seat) and its outputs, and the checks of physical parameters. The corner's switched
//! effects are in [`effects`], the assembly of a whole vehicle in [`assembly`].

#![forbid(unsafe_code)]

pub mod assembly;
pub mod effects;
pub mod road_profiles;
pub mod rows;
pub mod semi_active;
pub mod wiring;

use crate::fmu::{Capability, ModelError, ModelSpec, Variable};
use crate::plant::linear::{MechanicalOutputs, Ports, Term};
use crate::plant::mechanical::modes::Motion;
use crate::plant::mechanical::{body_point, Coordinate, Mechanism, Weighted};
use crate::plant::piecewise::Travel;
use crate::plant::weighting::WK;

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

/// A suspension corner, in the papers' symbols.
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

    /// The corner of parameter set `set` of `table`, checked.
    pub fn read_set(values: &[f64], table: &[Variable], set: u8) -> Result<Self, ModelError> {
        let vrs = wiring::corner_parameters(table, set);
        let corner = Corner::read(values, vrs);
        corner.validate(vrs.map(|vr| table[vr].name))?;
        Ok(corner)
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

/// The body side of a corner's suspension.
#[derive(Debug, Clone, PartialEq)]
pub enum Mount {
    /// A point of a body in the plant: its vertical displacement.
    Body(Coordinate),
    /// A point outside the plant (the user's body model, for the corner cut at its
    /// mount): the value references of the inputs that carry its displacement and
    /// velocity.
    Outside { position: usize, velocity: usize },
}

/// Where a corner sits in a plant and what it is called there.
pub struct Placement {
    /// The wheel's degree of freedom (its displacement Z_u).
    pub wheel: usize,
    /// The body at the suspension mount.
    pub mount: Mount,
    /// Value reference of the road displacement under the tire.
    pub road: usize,
    /// Value reference of the actuator force (+ pushes the body up, the wheel down).
    pub force: usize,
    /// Value references of the corner's outputs.
    pub outputs: CornerOutputs,
    /// The tire's static load [N]: the corner's share of the body's weight and the
    /// wheel's own weight.
    pub static_load: f64,
    /// The damper's command input and the output of the coefficient in force
    /// ([`semi_active`]).
    pub damper_command: Option<semi_active::DamperCommand>,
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
    /// 1 on the ground, 0 in the air.
    pub contact: usize,
    /// The static load plus the dynamic tire force.
    pub tire_force_total: usize,
    /// For a mount outside the plant: the force on it, the suspension's and F_a.
    pub mount_force: Option<usize>,
    /// For a mount on a body of the plant: the outputs of that point's vertical
    /// velocity and acceleration (what a corner's controller measures).
    pub mount_motion: Option<(usize, usize)>,
}

impl Placement {
    /// The corner whose rows are `rows` at the wheel degree of freedom `wheel`.
    pub fn at(rows: &wiring::CornerRows, wheel: usize, mount: Mount, static_load: f64) -> Self {
        Placement {
            wheel,
            mount,
            road: rows.road,
            force: rows.force,
            outputs: rows.outputs,
            static_load,
            damper_command: rows.damper_command,
        }
    }

    /// The suspension's compression, the wheel minus the mount, as a [`Travel`] over
    /// the mechanism's degrees of freedom and input columns.
    pub fn compression(&self, ports: &Ports) -> Result<Travel, ModelError> {
        let wheel = Coordinate::dof(self.wheel);
        Ok(match &self.mount {
            Mount::Body(point) => Travel::within(wheel.minus(point)),
            Mount::Outside { position, velocity } => Travel {
                coordinate: wheel,
                less: Some((ports.input(*position)?, ports.input(*velocity)?)),
            },
        })
    }

    /// The output terms of `factor` times the compression's displacement (`rate`:
    /// its velocity); `coordinate` is the compression's part over the degrees of
    /// freedom, `compression(..).coordinate`.
    pub fn compression_terms<'a>(
        &self,
        coordinate: &'a Coordinate,
        factor: f64,
        rate: bool,
    ) -> Vec<Term<'a>> {
        let mut terms = vec![if rate {
            Term::Velocity(coordinate, factor)
        } else {
            Term::Position(coordinate, factor)
        }];
        if let Mount::Outside { position, velocity } = self.mount {
            terms.push(Term::Input(if rate { velocity } else { position }, -factor));
        }
        terms
    }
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
        let compression = at.compression(ports)?;
        let road = ports.input(at.road)?;
        compression.spring(mechanism, self.ks);
        compression.damper(mechanism, self.bs);
        mechanism.spring_to_input(&wheel, road, self.kt);
        mechanism.damper_to_input(&wheel, road, self.bt);
        // F_a pushes the mount up and the wheel down: along minus the compression.
        let push = compression.coordinate.scaled(-1.0);
        mechanism.force(&push, ports.input(at.force)?);
        Ok(())
    }

    /// Define the corner's outputs in the linear plant: its parts are all linear.
    pub fn define_outputs(
        &self,
        out: &mut MechanicalOutputs,
        at: &Placement,
    ) -> Result<(), ModelError> {
        self.define_switched_outputs(out, at, &effects::CornerElements::default())
    }
}

/// The body's degrees of freedom, first in every vehicle model: heave, pitch, and for
/// a model with roll, roll; the wheels follow.
pub const HEAVE: usize = 0;
pub const PITCH: usize = 1;
pub const ROLL: usize = 2;

/// Where a model keeps its body's parameters (value references); `roll` for the
/// models with roll and four corners.
pub struct BodyParameters {
    pub ms: usize,
    pub iyy: usize,
    pub a: usize,
    pub b: usize,
    pub x_seat: usize,
    pub roll: Option<RollParameters>,
}

/// The roll-plane parameters: roll inertia, track widths, the seat's side offset.
pub struct RollParameters {
    pub ixx: usize,
    pub tw_f: usize,
    pub tw_r: usize,
    pub y_seat: usize,
}

/// Value references of the body's outputs: (displacement, velocity, acceleration) per
/// motion, and the seat's vertical acceleration.
pub struct BodyOutputs {
    pub heave: [usize; 3],
    pub pitch: [usize; 3],
    pub roll: Option<[usize; 3]>,
    pub acc_seat: usize,
    /// acc_seat weighted by Wk: the vehicle's weighting [`COMFORT`].
    pub acc_seat_wk: usize,
}

/// The index of the comfort weighting in a vehicle's mechanism (its only one).
pub const COMFORT: usize = 0;

/// ISO 2631-1's Wk on the vertical acceleration of `point`, for [`Mechanism::weigh`]:
/// the comfort figure of paper 1's body acceleration. With the table's switch
/// `comfort_filter` off, a filter of Wk's order at rest: the states stay in the
/// interface at 0, and the step skips them.
pub fn comfort_weighting(
    spec: &ModelSpec,
    values: &[f64],
    point: Coordinate,
) -> Result<Weighted, ModelError> {
    let filter = WK
        .filter()
        .balanced()
        .velocity_fed()
        .ok_or_else(|| ModelError::new("the Wk weighting has a relative degree below 2"))?;
    let switch = spec.switch(Capability::ComfortFilter).ok_or_else(|| {
        ModelError::new("a table with the comfort weighting needs its switch comfort_filter")
    })?;
    let on = values.get(switch).is_some_and(|&v| v != 0.0);
    Ok(Weighted {
        name: "wk",
        coordinate: point,
        filter: if on { filter } else { filter.at_rest() },
    })
}

/// A vehicle's rigid body, checked: sprung mass Ms, pitch inertia Iyy, axles at x = a
/// and x = -b, and for a model with roll the roll inertia Ixx and the track widths
/// (left wheels at y = +tw/2).
#[derive(Debug, Clone, Copy)]
pub struct RigidBody {
    pub ms: f64,
    pub iyy: f64,
    pub a: f64,
    pub b: f64,
    /// (Ixx, tw_f, tw_r) for a model with roll.
    pub roll: Option<(f64, f64, f64)>,
    /// (x, y) of the seat.
    pub seat: (f64, f64),
}

impl RigidBody {
    /// The body whose parameters are at these value references, refused naming the
    /// parameter when one has no physical meaning.
    pub fn read(values: &[f64], at: &BodyParameters) -> Result<Self, ModelError> {
        let v = |vr: usize| values[vr];
        let (ms, iyy, a, b) = (v(at.ms), v(at.iyy), v(at.a), v(at.b));
        require("Ms", ms, ms > 0.0, "the sprung mass must be > 0 kg")?;
        let roll = match &at.roll {
            Some(r) => {
                let ixx = v(r.ixx);
                require("Ixx", ixx, ixx > 0.0, "the roll inertia must be > 0 kg.m2")?;
                Some((ixx, v(r.tw_f), v(r.tw_r)))
            }
            None => None,
        };
        require("Iyy", iyy, iyy > 0.0, "the pitch inertia must be > 0 kg.m2")?;
        require(
            "a",
            a,
            a > 0.0,
            "the front axle must be ahead of the centre of gravity (a > 0 m)",
        )?;
        require(
            "b",
            b,
            b > 0.0,
            "the rear axle must be behind the centre of gravity (b > 0 m)",
        )?;
        if let Some((_, tw_f, tw_r)) = roll {
            require(
                "tw_f",
                tw_f,
                tw_f > 0.0,
                "the front track width must be > 0 m",
            )?;
            require(
                "tw_r",
                tw_r,
                tw_r > 0.0,
                "the rear track width must be > 0 m",
            )?;
        }
        let x_seat = v(at.x_seat);
        require("x_seat", x_seat, true, "")?;
        let y_seat = match &at.roll {
            Some(r) => v(r.y_seat),
            None => 0.0,
        };
        require("y_seat", y_seat, true, "")?;
        Ok(RigidBody {
            ms,
            iyy,
            a,
            b,
            roll,
            seat: (x_seat, y_seat),
        })
    }

    /// The body's degrees of freedom for [`Mechanism::new`]: heave, pitch (and roll).
    pub fn dofs(&self) -> Vec<(&'static str, &'static str, f64)> {
        let mut dofs = vec![("zs", "vs", self.ms), ("pitch", "pitch_rate", self.iyy)];
        if let Some((ixx, _, _)) = self.roll {
            dofs.push(("roll", "roll_rate", ixx));
        }
        dofs
    }

    /// The body's motions for the modal figures: heave, pitch (and roll).
    pub fn motions(&self) -> Vec<Motion> {
        let mut motions = vec![
            Motion {
                name: "heave",
                coordinate: Coordinate::dof(HEAVE),
            },
            Motion {
                name: "pitch",
                coordinate: Coordinate::dof(PITCH),
            },
        ];
        if self.roll.is_some() {
            motions.push(Motion {
                name: "roll",
                coordinate: Coordinate::dof(ROLL),
            });
        }
        motions
    }

    /// The rotations among [`RigidBody::dofs`].
    pub fn rotations(&self) -> &'static [usize] {
        if self.roll.is_some() {
            &[PITCH, ROLL]
        } else {
            &[PITCH]
        }
    }

    /// The body point at (x, y): z - x pitch (+ y roll).
    pub fn point(&self, x: f64, y: f64) -> Coordinate {
        let roll = self.roll.map(|_| ROLL);
        body_point(HEAVE, Some(PITCH), roll, x, y)
    }

    /// The body at the front and the rear axle (the half car's mounts).
    pub fn axle_mounts(&self) -> [Coordinate; 2] {
        [self.point(self.a, 0.0), self.point(-self.b, 0.0)]
    }

    /// The body's weight carried by the front and by the rear axle (the lever rule:
    /// the centre of gravity is b from the rear axle and a from the front).
    pub fn axle_weights(&self, g: f64) -> [f64; 2] {
        let weight = self.ms * g;
        let wheelbase = self.a + self.b;
        [weight * self.b / wheelbase, weight * self.a / wheelbase]
    }

    /// The front and rear track widths (0 without roll).
    pub fn tracks(&self) -> (f64, f64) {
        self.roll.map_or((0.0, 0.0), |(_, f, r)| (f, r))
    }

    /// The body at the four corners fl, fr, rl, rr (left at y = +tw/2).
    pub fn corner_mounts(&self) -> [Coordinate; 4] {
        let (tw_f, tw_r) = self.tracks();
        [
            self.point(self.a, tw_f / 2.0),
            self.point(self.a, -tw_f / 2.0),
            self.point(-self.b, tw_r / 2.0),
            self.point(-self.b, -tw_r / 2.0),
        ]
    }

    /// Define the body's motion outputs and the seat acceleration.
    pub fn define_outputs(
        &self,
        out: &mut MechanicalOutputs,
        vrs: &BodyOutputs,
    ) -> Result<(), ModelError> {
        use crate::plant::linear::TermOf::*;
        let mut motions = vec![(HEAVE, vrs.heave), (PITCH, vrs.pitch)];
        if let Some(roll) = vrs.roll {
            motions.push((ROLL, roll));
        }
        for (dof, [position, velocity, acceleration]) in motions {
            let g = Coordinate::dof(dof);
            out.define(position, &[Position(&g, 1.0)])?;
            out.define(velocity, &[Velocity(&g, 1.0)])?;
            out.define(acceleration, &[Acceleration(&g, 1.0)])?;
        }
        out.define(vrs.acc_seat, &[Acceleration(&self.seat_point(), 1.0)])?;
        out.define(vrs.acc_seat_wk, &[Weighted(COMFORT, 1.0)])
    }

    /// The seat's vertical displacement.
    pub fn seat_point(&self) -> Coordinate {
        self.point(self.seat.0, self.seat.1)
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
