//! Table fragments of the vehicle kit: the rows a part brings to a model's variable
//! table, written once. A model names a fragment as one row of its
//! [`variable_table!`](crate::variable_table), `comfort_filter_rows!(acc_s_wk, "acc_s",
//! "body")`, and the fragment puts its rows in that place (identifiers are passed in,
//! as a declarative macro cannot make them). Owns the names, units, descriptions and
//! roles of the comfort filter, the running statistics, the switches, a corner's
//! outputs and the semi-active damper's rows.

/// The comfort figure `$name` (the Wk-weighted `$source`, at the `$point`) and the 8
/// states of its filter with their derivatives.
#[macro_export]
macro_rules! comfort_filter_rows {
    (($name:ident, $source:literal, $point:literal) [$($done:tt)*] $($rest:tt)*) => {
        $crate::variable_table! { @rows [$($done)*]
            $name: output("m/s2", concat!("ride comfort at the ", $point, ": ", $source, " weighted by ISO 2631-1 Wk (the standard's analog filter, its 8 states x_wk1 to x_wk8 stepped exactly with the plant and starting at rest)")),
            x_wk1: state("", concat!("state 1 of the Wk weighting of ", $source, ", driven by the position of the ", $point)).without_unit(),
            x_wk2: state("", concat!("state 2 of the Wk weighting of ", $source, ", driven by the position of the ", $point)).without_unit(),
            x_wk3: state("", concat!("state 3 of the Wk weighting of ", $source, ", driven by the position of the ", $point)).without_unit(),
            x_wk4: state("", concat!("state 4 of the Wk weighting of ", $source, ", driven by the position of the ", $point)).without_unit(),
            x_wk5: state("", concat!("state 5 of the Wk weighting of ", $source, ", driven by the position of the ", $point)).without_unit(),
            x_wk6: state("", concat!("state 6 of the Wk weighting of ", $source, ", driven by the position of the ", $point)).without_unit(),
            x_wk7: state("", concat!("state 7 of the Wk weighting of ", $source, ", driven by the position of the ", $point)).without_unit(),
            x_wk8: state("", concat!("state 8 of the Wk weighting of ", $source, ", driven by the position of the ", $point)).without_unit(),
            der_x_wk1: derivative(vr::x_wk1, "", "time derivative of x_wk1").named("der(x_wk1)").without_unit(),
            der_x_wk2: derivative(vr::x_wk2, "", "time derivative of x_wk2").named("der(x_wk2)").without_unit(),
            der_x_wk3: derivative(vr::x_wk3, "", "time derivative of x_wk3").named("der(x_wk3)").without_unit(),
            der_x_wk4: derivative(vr::x_wk4, "", "time derivative of x_wk4").named("der(x_wk4)").without_unit(),
            der_x_wk5: derivative(vr::x_wk5, "", "time derivative of x_wk5").named("der(x_wk5)").without_unit(),
            der_x_wk6: derivative(vr::x_wk6, "", "time derivative of x_wk6").named("der(x_wk6)").without_unit(),
            der_x_wk7: derivative(vr::x_wk7, "", "time derivative of x_wk7").named("der(x_wk7)").without_unit(),
            der_x_wk8: derivative(vr::x_wk8, "", "time derivative of x_wk8").named("der(x_wk8)").without_unit(),
            $($rest)*
        }
    };
}

/// A plant's continuous states, then their time derivatives `der(x)`: each entry is
/// the state's row, its derivative's row, the two units and the state's description.
#[macro_export]
macro_rules! state_rows {
    (($($state:ident, $der:ident, $unit:literal, $der_unit:literal, $description:literal);* $(;)?) [$($done:tt)*] $($rest:tt)*) => {
        $crate::variable_table! { @rows [$($done)*]
            $($state: state($unit, $description),)*
            $($der: derivative(vr::$state, $der_unit, concat!("time derivative of ", stringify!($state))).named(concat!("der(", stringify!($state), ")")),)*
            $($rest)*
        }
    };
}

/// The modal figures of the motions `$motion`: each entry is the motion's name, the
/// rows of its frequency and damping ratio, and what the descriptions call its mode.
#[macro_export]
macro_rules! modal_rows {
    (($($motion:literal, $frequency:ident, $damping_ratio:ident, $mode:literal);* $(;)?) [$($done:tt)*] $($rest:tt)*) => {
        $crate::variable_table! { @rows [$($done)*]
            $(
                $frequency: calculated_parameter(Some("Hz"), concat!("undamped natural frequency of ", $mode)).modal($motion, $crate::fmu::ModalFigure::Frequency),
                $damping_ratio: calculated_parameter(None, concat!("damping ratio of ", $mode)).modal($motion, $crate::fmu::ModalFigure::DampingRatio),
            )*
            $($rest)*
        }
    };
}

/// The RMS `$rms` and the peak `$max` of the comfort figure `$of`.
#[macro_export]
macro_rules! comfort_statistics_rows {
    (($rms:ident, $max:ident, $of:ident) [$($done:tt)*] $($rest:tt)*) => {
        $crate::variable_table! { @rows [$($done)*]
            $rms: output("m/s2", concat!("RMS of ", stringify!($of), " since the start of the run (ride comfort): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step")).rms_of(vr::$of),
            $max: output("m/s2", concat!("largest |", stringify!($of), "| since the start of the run (ride comfort), located exactly within each step; 0 before the first step")).max_of(vr::$of),
            $($rest)*
        }
    };
}

/// A corner's road-holding and travel statistics: the RMS `$rms_tire` of its tire force
/// `$tire`, the RMS `$rms_travel` and peak `$max_travel` of its deflection `$travel`.
#[macro_export]
macro_rules! corner_statistics_rows {
    (($rms_tire:ident, $tire:ident, $rms_travel:ident, $max_travel:ident, $travel:ident) [$($done:tt)*] $($rest:tt)*) => {
        $crate::variable_table! { @rows [$($done)*]
            $rms_tire: output("N", concat!("RMS of ", stringify!($tire), " since the start of the run (road holding): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step")).rms_of(vr::$tire),
            $rms_travel: output("m", concat!("RMS of ", stringify!($travel), " since the start of the run (suspension travel): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step")).rms_of(vr::$travel),
            $max_travel: output("m", concat!("largest |", stringify!($travel), "| since the start of the run (rattle space), located exactly within each step; 0 before the first step")).max_of(vr::$travel),
            $($rest)*
        }
    };
}

/// The switch of the running statistics (on by default).
#[macro_export]
macro_rules! statistics_switch_row {
    (() [$($done:tt)*] $($rest:tt)*) => {
        $crate::variable_table! { @rows [$($done)*]
            statistics: boolean_parameter(true, "keep the running statistics rms_* and max_* (each step adds its exact share); off, they stay 0 and a step skips their work").switches($crate::fmu::Capability::Statistics),
            $($rest)*
        }
    };
}

/// The switch of the comfort weighting (on by default); a table with
/// `comfort_filter_rows!` needs it: [`crate::vehicle::comfort_weighting`] refuses to
/// realise a plant without it.
#[macro_export]
macro_rules! comfort_switch_row {
    (() [$($done:tt)*] $($rest:tt)*) => {
        $crate::variable_table! { @rows [$($done)*]
            comfort_filter: boolean_parameter(true, "step the ISO 2631-1 Wk comfort weighting and its 8 states; off, they and the comfort figure stay 0 and a step skips them").switches($crate::fmu::Capability::ComfortFilter),
            $($rest)*
        }
    };
}

/// The switch that starts a plant at rest in its static equilibrium; `$otherwise` says
/// where it starts without.
#[macro_export]
macro_rules! equilibrium_switch_row {
    (($otherwise:literal) [$($done:tt)*] $($rest:tt)*) => {
        $crate::variable_table! { @rows [$($done)*]
            start_in_equilibrium: boolean_parameter(false, concat!("start at rest in the static equilibrium for the inputs at the start time (A x + B u = 0) instead of ", $otherwise)).switches($crate::fmu::Capability::StartInEquilibrium),
            $($rest)*
        }
    };
}

/// The outputs of a corner of a body model, `$place` ("front left") in the
/// descriptions: wheel motion, deflections and forces, with the feedthrough of its road
/// `$zr`, actuator `$fa` and damper command `$cmd`.
#[macro_export]
macro_rules! corner_output_rows {
    (($corner:literal; $zu:ident, $vu:ident, $acc_u:ident, $susp_defl:ident, $tire_defl:ident, $susp_force:ident, $tire_force:ident; $place:literal, $zr:ident, $fa:ident, $cmd:ident) [$($done:tt)*] $($rest:tt)*) => {
        $crate::variable_table! { @rows [$($done)*]
            $zu: output("m", concat!($place, " unsprung-mass displacement")).corner($corner, $crate::fmu::CornerPart::Zu),
            $vu: output("m/s", concat!($place, " unsprung-mass velocity")).corner($corner, $crate::fmu::CornerPart::Vu) <- [$zr],
            $acc_u: output("m/s2", concat!($place, " unsprung-mass acceleration")).corner($corner, $crate::fmu::CornerPart::AccU) <- [$zr, $fa, $cmd],
            $susp_defl: output("m", concat!($place, " suspension deflection: the body at the mount minus ", stringify!($zu))).corner($corner, $crate::fmu::CornerPart::SuspDefl),
            $tire_defl: output("m", concat!($place, " tire deflection ", stringify!($zu), " - ", stringify!($zr))).corner($corner, $crate::fmu::CornerPart::TireDefl) <- [$zr],
            $susp_force: output("N", concat!($place, " suspension force on the body")).corner($corner, $crate::fmu::CornerPart::SuspForce) <- [$zr, $cmd],
            $tire_force: output("N", concat!($place, " dynamic tire force")).corner($corner, $crate::fmu::CornerPart::TireForce) <- [$zr],
            $($rest)*
        }
    };
}

/// A corner's contact flag and total tire force (its static load plus `$tire_force`).
#[macro_export]
macro_rules! corner_contact_rows {
    (($corner:literal; $contact:ident, $total:ident; $place:literal, $tire_force:ident, $zr:ident) [$($done:tt)*] $($rest:tt)*) => {
        $crate::variable_table! { @rows [$($done)*]
            $contact: flag_output(concat!("1 while the ", $place, " tire touches the road, 0 while the wheel flies (always 1 without tire_lift_off)")).corner($corner, $crate::fmu::CornerPart::Contact),
            $total: output("N", concat!("total ", $place, " tire force, its static load plus ", stringify!($tire_force), "; with tire_lift_off never below zero")).corner($corner, $crate::fmu::CornerPart::TireForceTotal) <- [$zr],
            $($rest)*
        }
    };
}

/// A corner's semi-active damping command `$cmd` (start `$start`) and the coefficient
/// in force `$applied`.
#[macro_export]
macro_rules! damper_command_rows {
    (($corner:literal; $cmd:ident, $applied:ident; $place:literal, $start:literal) [$($done:tt)*] $($rest:tt)*) => {
        $crate::variable_table! { @rows [$($done)*]
            $cmd: input($start, "N.s/m", concat!($place, " damping command, with semi_active: below Bs_min gives Bs_min, above Bs_max gives Bs_max")).corner($corner, $crate::fmu::CornerPart::DamperCommand),
            $applied: output("N.s/m", concat!($place, " damping coefficient in force: the parameter, or with semi_active the clamped ", stringify!($cmd))).corner($corner, $crate::fmu::CornerPart::DamperApplied) <- [$cmd],
            $($rest)*
        }
    };
}

/// The rigid body's motions at its centre of gravity (zs, pitch and, with roll, roll;
/// then their rates and accelerations), the accelerations fed through by every input
/// `$input`. [`crate::vehicle::BodyOutputs::of`] finds them by these names.
#[macro_export]
macro_rules! body_motion_rows {
    ((pitch; $($input:ident),*) [$($done:tt)*] $($rest:tt)*) => {
        $crate::variable_table! { @rows [$($done)*]
            zs: output("m", "body heave at the centre of gravity"),
            pitch: output("rad", "body pitch angle, positive nose down"),
            vs: output("m/s", "body heave velocity"),
            pitch_rate: output("rad/s", "body pitch rate"),
            acc_s: output("m/s2", "body heave acceleration at the centre of gravity") <- [$($input),*],
            pitch_acc: output("rad/s2", "body pitch acceleration") <- [$($input),*],
            $($rest)*
        }
    };
    ((pitch, roll; $($input:ident),*) [$($done:tt)*] $($rest:tt)*) => {
        $crate::variable_table! { @rows [$($done)*]
            zs: output("m", "body heave at the centre of gravity"),
            pitch: output("rad", "body pitch angle, positive nose down"),
            roll: output("rad", "body roll angle, positive right side down"),
            vs: output("m/s", "body heave velocity"),
            pitch_rate: output("rad/s", "body pitch rate"),
            roll_rate: output("rad/s", "body roll rate"),
            acc_s: output("m/s2", "body heave acceleration at the centre of gravity") <- [$($input),*],
            pitch_acc: output("rad/s2", "body pitch acceleration") <- [$($input),*],
            roll_acc: output("rad/s2", "body roll acceleration") <- [$($input),*],
            $($rest)*
        }
    };
}

/// The body's vertical velocity `$vs` and acceleration `$acc` at a corner's mount (what a
/// corner controller measures), with the feedthrough of every input `$input`.
#[macro_export]
macro_rules! mount_motion_rows {
    (($corner:literal; $vs:ident, $acc:ident; $place:literal; $($input:ident),*) [$($done:tt)*] $($rest:tt)*) => {
        $crate::variable_table! { @rows [$($done)*]
            $vs: output("m/s", concat!("body vertical velocity at the ", $place, " suspension mount (a corner controller's vs)")).corner($corner, $crate::fmu::CornerPart::MountVelocity),
            $acc: output("m/s2", concat!("body vertical acceleration at the ", $place, " suspension mount (a corner controller's acc_s)")).corner($corner, $crate::fmu::CornerPart::MountAcceleration) <- [$($input),*],
            $($rest)*
        }
    };
}

/// A single damper's two-rate and end-stop rows, the compression measured as
/// `$compression` and the extension as `$extension` in the descriptions.
#[macro_export]
macro_rules! damper_effect_rows {
    (($compression:literal, $extension:literal) [$($done:tt)*] $($rest:tt)*) => {
        $crate::variable_table! { @rows [$($done)*]
            two_rate_damper: boolean_parameter(false, "the damper has rate Bs in compression and Bs_rebound in rebound (extension)").switches($crate::fmu::Capability::TwoRateDamper),
            Bs_rebound: parameter(3000.0, "N.s/m", "damping coefficient in rebound, with two_rate_damper").corner_parameter(0, $crate::fmu::CornerParameter::BsRebound),
            end_stops: boolean_parameter(false, "elastic bump and rebound stops beyond the clearances").switches($crate::fmu::Capability::EndStops),
            bump_clearance: parameter(0.05, "m", concat!("compression ", $compression, " from static equilibrium to the bump stop, with end_stops")).corner_parameter(0, $crate::fmu::CornerParameter::BumpClearance),
            rebound_clearance: parameter(0.05, "m", concat!("extension ", $extension, " from static equilibrium to the rebound stop, with end_stops")).corner_parameter(0, $crate::fmu::CornerParameter::ReboundClearance),
            K_stop: parameter(200000.0, "N/m", "stiffness of each stop, with end_stops").corner_parameter(0, $crate::fmu::CornerParameter::KStop),
            B_stop: parameter(500.0, "N.s/m", "damping of each stop while it is engaged, with end_stops").corner_parameter(0, $crate::fmu::CornerParameter::BStop),
            $($rest)*
        }
    };
}

/// A single semi-active damper's switch and bounds (its command is
/// `damper_command_rows!`).
#[macro_export]
macro_rules! semi_active_rows {
    (() [$($done:tt)*] $($rest:tt)*) => {
        $crate::variable_table! { @rows [$($done)*]
            semi_active: boolean_parameter(false, "semi-active damper: its coefficient is the input Bs_cmd clamped to Bs_min..Bs_max and held over each step, instead of Bs (two_rate_damper off)").switches($crate::fmu::Capability::SemiActive),
            Bs_min: parameter(300.0, "N.s/m", "least coefficient of the semi-active damper (>= 0: it can only dissipate)").tunable(),
            Bs_max: parameter(4000.0, "N.s/m", "largest coefficient of the semi-active damper").tunable(),
            $($rest)*
        }
    };
}
