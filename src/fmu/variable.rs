//! The variable table: one row per FMI variable, the single source of truth from which
//! the modelDescription.xml, the get/set dispatch and the documentation are derived.
//! Declare a table with [`variable_table!`](crate::variable_table): it numbers the
//! value references, counts the rows and checks every dependency by name when it
//! compiles.

/// FMI base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
}

impl VarType {
    pub fn xml_name(self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
        }
    }

    /// The FMI 3.0 type name (Float64, Int32, Boolean).
    pub fn fmi3_name(self) -> &'static str {
        match self {
            VarType::Real => "Float64",
            VarType::Integer => "Int32",
            VarType::Boolean => "Boolean",
        }
    }
}

/// FMI 2.0 causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
}

impl Causality {
    pub fn xml_name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
        }
    }
}

/// FMI 2.0 variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

impl Variability {
    pub fn xml_name(self) -> &'static str {
        match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// FMI 2.0 `initial` attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

impl Initial {
    pub fn xml_name(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Approx => "approx",
            Initial::Calculated => "calculated",
        }
    }
}

/// One row of a model's variable table. The value reference is the row's index, so
/// get/set dispatch is an array lookup and ModelStructure indices are `vr + 1`.
#[derive(Debug, Clone, Copy)]
pub struct Variable {
    pub name: &'static str,
    pub var_type: VarType,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    /// Start value (integers and booleans are stored as exact f64 values).
    pub start: Option<f64>,
    pub unit: Option<&'static str>,
    pub description: &'static str,
    /// Value references of the inputs whose current value (or derivative) directly
    /// affects this output (FMI direct feedthrough); ModelStructure dependencies.
    pub depends_on_inputs: &'static [usize],
    /// For a state derivative: the value reference of its continuous state.
    pub derivative_of: Option<usize>,
    /// What the generic layers do with the row beyond its FMI attributes.
    pub role: Role,
}

/// The part a row plays for the generic layers, so that they never go by its name.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    /// An ordinary variable.
    Plain,
    /// A running statistic of the output with this value reference.
    Statistic(Statistic, usize),
    /// The Boolean parameter that turns a capability on or off.
    Switch(Capability),
    /// A calculated parameter that reports a figure of the mode of this motion.
    Modal(&'static str, ModalFigure),
    /// A row of the suspension corner with this index (its inputs and outputs).
    Corner(u8, CornerPart),
    /// A parameter of the corner parameter set with this index (an axle's corners
    /// share one set).
    CornerParameter(u8, CornerParameter),
}

/// What a corner's row is to the corner.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CornerPart {
    /// The road displacement under the tire (an input).
    Road,
    /// The actuator force (an input).
    Actuator,
    /// The semi-active damper's command (an input).
    DamperCommand,
    /// The damper coefficient in force (an output).
    DamperApplied,
    Zu,
    Vu,
    AccU,
    SuspDefl,
    TireDefl,
    SuspForce,
    TireForce,
    Contact,
    TireForceTotal,
    /// For a corner cut at its mount: the force on the mount.
    MountForce,
    /// For a mount on a body of the plant: the body's vertical velocity there.
    MountVelocity,
    /// ... and its vertical acceleration.
    MountAcceleration,
}

/// A corner parameter: the corner's mechanics and the parameters of its effects.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CornerParameter {
    Mu,
    Ks,
    Bs,
    Kt,
    Bt,
    BsRebound,
    BumpClearance,
    ReboundClearance,
    KStop,
    BStop,
    FStrut,
    FWheel,
}

/// What a modal calculated parameter reports about its mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModalFigure {
    /// The undamped natural frequency [Hz].
    Frequency,
    /// The damping ratio.
    DampingRatio,
}

/// What a running-statistic output reports about its source output.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Statistic {
    /// The RMS since the start of the run.
    Rms,
    /// The largest magnitude since the start of the run.
    Max,
}

/// A capability a Boolean parameter switches.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Capability {
    /// Keep the running statistics (off: they stay 0 and a step skips their work).
    Statistics,
    /// Start at rest in the static equilibrium for the inputs at the start time.
    StartInEquilibrium,
    /// Tires that push but cannot pull: wheels leave the road and land.
    TireLiftOff,
    /// Elastic bump and rebound stops beyond the clearances.
    EndStops,
    /// Dampers with one rate in compression and another in rebound.
    TwoRateDamper,
    /// Damper coefficients commanded by an input, clamped and held over each step.
    SemiActive,
    /// Step the ISO 2631-1 comfort weighting (off: its states stay 0, and so does the
    /// comfort figure, and a step skips them).
    ComfortFilter,
}

impl Capability {
    /// Every capability, in the order of the manifest.
    pub const ALL: [Capability; 7] = [
        Capability::Statistics,
        Capability::StartInEquilibrium,
        Capability::TireLiftOff,
        Capability::EndStops,
        Capability::TwoRateDamper,
        Capability::SemiActive,
        Capability::ComfortFilter,
    ];

    /// The capability's name in the manifest and the docs.
    pub const fn label(self) -> &'static str {
        match self {
            Capability::Statistics => "statistics",
            Capability::StartInEquilibrium => "start_in_equilibrium",
            Capability::TireLiftOff => "tire_lift_off",
            Capability::EndStops => "end_stops",
            Capability::TwoRateDamper => "two_rate_damper",
            Capability::SemiActive => "semi_active",
            Capability::ComfortFilter => "comfort_filter",
        }
    }
}

impl Variable {
    /// A fixed real parameter with an exact start value.
    const fn real_parameter(
        name: &'static str,
        start: f64,
        unit: Option<&'static str>,
        description: &'static str,
    ) -> Self {
        Variable {
            name,
            var_type: VarType::Real,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            start: Some(start),
            unit,
            description,
            depends_on_inputs: &[],
            derivative_of: None,
            role: Role::Plain,
        }
    }

    /// A fixed parameter with an exact start value.
    pub const fn parameter(
        name: &'static str,
        start: f64,
        unit: &'static str,
        description: &'static str,
    ) -> Self {
        Self::real_parameter(name, start, Some(unit), description)
    }

    /// A fixed integer parameter with an exact start value (documented codes).
    pub const fn integer_parameter(
        name: &'static str,
        start: i32,
        description: &'static str,
    ) -> Self {
        Variable {
            var_type: VarType::Integer,
            ..Self::real_parameter(name, start as f64, None, description)
        }
    }

    /// A fixed boolean parameter (a switch) with an exact start value.
    pub const fn boolean_parameter(
        name: &'static str,
        start: bool,
        description: &'static str,
    ) -> Self {
        Variable {
            var_type: VarType::Boolean,
            ..Self::real_parameter(name, if start { 1.0 } else { 0.0 }, None, description)
        }
    }

    /// A fixed real parameter without a unit (a ratio, a percentage).
    pub const fn plain_parameter(
        name: &'static str,
        start: f64,
        description: &'static str,
    ) -> Self {
        Self::real_parameter(name, start, None, description)
    }

    /// A continuous real input with a start value.
    pub const fn input(
        name: &'static str,
        start: f64,
        unit: &'static str,
        description: &'static str,
    ) -> Self {
        Variable {
            causality: Causality::Input,
            initial: None,
            start: Some(start),
            ..Variable::output(name, unit, description)
        }
    }

    /// A continuous real output computed by the model (no direct feedthrough until
    /// [`Variable::depends_on`] says otherwise).
    pub const fn output(name: &'static str, unit: &'static str, description: &'static str) -> Self {
        Variable {
            name,
            var_type: VarType::Real,
            causality: Causality::Output,
            variability: Variability::Continuous,
            initial: Some(Initial::Calculated),
            start: None,
            unit: Some(unit),
            description,
            depends_on_inputs: &[],
            derivative_of: None,
            role: Role::Plain,
        }
    }

    /// An output that changes only at instants (a sampled controller's held command).
    pub const fn discrete_output(
        name: &'static str,
        unit: &'static str,
        description: &'static str,
    ) -> Self {
        Variable {
            variability: Variability::Discrete,
            ..Variable::output(name, unit, description)
        }
    }

    /// A dimensionless output (a 0/1 flag such as `contact`): no unit.
    pub const fn flag_output(name: &'static str, description: &'static str) -> Self {
        Variable {
            unit: None,
            variability: Variability::Discrete,
            ..Variable::output(name, "", description)
        }
    }

    /// A continuous state for Model Exchange (x in x' = A x + B u), computed at
    /// initialization from the parameters and set by the integrator afterwards.
    pub const fn state(name: &'static str, unit: &'static str, description: &'static str) -> Self {
        Variable {
            causality: Causality::Local,
            ..Variable::output(name, unit, description)
        }
    }

    /// The time derivative of the state with value reference `state`.
    pub const fn derivative(
        name: &'static str,
        state: usize,
        unit: &'static str,
        description: &'static str,
    ) -> Self {
        Variable {
            derivative_of: Some(state),
            ..Self::state(name, unit, description)
        }
    }

    /// The same variable under another name (one that is not a Rust identifier, such
    /// as "der(x_zs)").
    pub const fn named(self, name: &'static str) -> Self {
        Variable { name, ..self }
    }

    /// The same variable without a unit (a filter state of mixed dimension).
    pub const fn without_unit(self) -> Self {
        Variable { unit: None, ..self }
    }

    /// The same parameter, tunable: settable between steps after initialization (the
    /// model checks and applies the new value at once).
    pub const fn tunable(self) -> Self {
        Variable {
            variability: Variability::Tunable,
            ..self
        }
    }

    /// The same output as the RMS of output `of` since the start of the run.
    pub const fn rms_of(self, of: usize) -> Self {
        Variable {
            role: Role::Statistic(Statistic::Rms, of),
            ..self
        }
    }

    /// The same output as the largest |output `of`| since the start of the run.
    pub const fn max_of(self, of: usize) -> Self {
        Variable {
            role: Role::Statistic(Statistic::Max, of),
            ..self
        }
    }

    /// The same row as `part` of corner `corner`.
    pub const fn corner(self, corner: u8, part: CornerPart) -> Self {
        Variable {
            role: Role::Corner(corner, part),
            ..self
        }
    }

    /// The same parameter as `parameter` of corner parameter set `set`.
    pub const fn corner_parameter(self, set: u8, parameter: CornerParameter) -> Self {
        Variable {
            role: Role::CornerParameter(set, parameter),
            ..self
        }
    }

    /// The same calculated parameter as `figure` of the mode of `motion`.
    pub const fn modal(self, motion: &'static str, figure: ModalFigure) -> Self {
        Variable {
            role: Role::Modal(motion, figure),
            ..self
        }
    }

    /// The same Boolean parameter as the switch of `capability`.
    pub const fn switches(self, capability: Capability) -> Self {
        Variable {
            role: Role::Switch(capability),
            ..self
        }
    }

    /// The same output with direct feedthrough from these inputs (value references).
    pub const fn depends_on(self, inputs: &'static [usize]) -> Self {
        Variable {
            depends_on_inputs: inputs,
            ..self
        }
    }

    /// A fixed quantity the model computes from the parameters when initialization ends.
    pub const fn calculated_parameter(
        name: &'static str,
        unit: Option<&'static str>,
        description: &'static str,
    ) -> Self {
        Variable {
            causality: Causality::CalculatedParameter,
            variability: Variability::Fixed,
            unit,
            ..Variable::output(name, "", description)
        }
    }

    /// Whether FMI allows setting this variable before initialization (states
    /// "instantiated" and "initialization mode").
    pub const fn settable_before_init(&self) -> bool {
        !matches!(self.variability, Variability::Constant)
            && (matches!(self.causality, Causality::Input)
                || matches!(self.initial, Some(Initial::Exact)))
            && !matches!(self.causality, Causality::CalculatedParameter)
    }

    /// Whether FMI allows setting this variable after initialization ("step complete").
    pub const fn settable_after_init(&self) -> bool {
        matches!(self.causality, Causality::Input)
            || (matches!(self.causality, Causality::Parameter)
                && matches!(self.variability, Variability::Tunable))
    }

    /// Whether the model computes this variable (outputs, calculated parameters).
    pub const fn computed(&self) -> bool {
        matches!(
            self.causality,
            Causality::Output | Causality::CalculatedParameter | Causality::Local
        )
    }
}

/// What the get/set dispatch checks of a variable, packed in one byte so that the hot
/// path reads a byte per value reference instead of the whole row.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Access(u8);

impl Access {
    const REAL: u8 = 1;
    const INTEGER: u8 = 2;
    const BOOLEAN: u8 = 4;
    const SET_BEFORE_INIT: u8 = 8;
    const SET_AFTER_INIT: u8 = 16;
    const COMPUTED: u8 = 32;
    const TUNABLE_PARAMETER: u8 = 64;
    const LOCAL: u8 = 128;

    pub const fn of(v: &Variable) -> Access {
        let mut bits = match v.var_type {
            VarType::Real => Self::REAL,
            VarType::Integer => Self::INTEGER,
            VarType::Boolean => Self::BOOLEAN,
        };
        if v.settable_before_init() {
            bits |= Self::SET_BEFORE_INIT;
        }
        if v.settable_after_init() {
            bits |= Self::SET_AFTER_INIT;
        }
        if v.computed() {
            bits |= Self::COMPUTED;
        }
        if matches!(v.causality, Causality::Parameter)
            && matches!(v.variability, Variability::Tunable)
        {
            bits |= Self::TUNABLE_PARAMETER;
        }
        if matches!(v.causality, Causality::Local) {
            bits |= Self::LOCAL;
        }
        Access(bits)
    }

    #[inline]
    pub fn is(self, var_type: VarType) -> bool {
        let bit = match var_type {
            VarType::Real => Self::REAL,
            VarType::Integer => Self::INTEGER,
            VarType::Boolean => Self::BOOLEAN,
        };
        self.0 & bit != 0
    }

    #[inline]
    pub fn settable(self, before_init: bool) -> bool {
        let bit = if before_init {
            Self::SET_BEFORE_INIT
        } else {
            Self::SET_AFTER_INIT
        };
        self.0 & bit != 0
    }

    #[inline]
    pub fn computed(self) -> bool {
        self.0 & Self::COMPUTED != 0
    }

    /// A computed local (a state or a derivative): written apart from the outputs.
    #[inline]
    pub fn local(self) -> bool {
        self.0 & Self::LOCAL != 0
    }

    /// A tunable parameter: setting it after initialization retunes the model.
    #[inline]
    pub fn tunable_parameter(self) -> bool {
        self.0 & Self::TUNABLE_PARAMETER != 0
    }
}

/// The row of `table` named `name`, at compile time (the kit wires a model's body by
/// the names its tables share).
pub const fn row_named(table: &[Variable], name: &str) -> Option<usize> {
    let mut i = 0;
    while i < table.len() {
        let (a, b) = (table[i].name.as_bytes(), name.as_bytes());
        let mut same = a.len() == b.len();
        let mut k = 0;
        while same && k < a.len() {
            same = a[k] == b[k];
            k += 1;
        }
        if same {
            return Some(i);
        }
        i += 1;
    }
    None
}

/// The access bytes of a whole table, at compile time.
pub const fn access_table<const N: usize>(variables: &[Variable; N]) -> [Access; N] {
    let mut out = [Access(0); N];
    let mut i = 0;
    while i < N {
        out[i] = Access::of(&variables[i]);
        i += 1;
    }
    out
}

/// A unit in UnitDefinitions, as exponents of SI base units (and of the radian, which
/// FMI counts as a base unit of its own).
#[derive(Debug, Clone, Copy)]
pub struct UnitDef {
    pub name: &'static str,
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub rad: i32,
}

/// DefaultExperiment of a model.
#[derive(Debug, Clone, Copy)]
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub step_size: f64,
}

/// Everything the FMI layer and the packager need to know about a model, apart from
/// its equations.
#[derive(Debug)]
pub struct ModelSpec {
    pub model_name: &'static str,
    pub model_identifier: &'static str,
    pub description: &'static str,
    pub variables: &'static [Variable],
    /// One [`Access`] per variable, from [`access_table`].
    pub access: &'static [Access],
    pub default_experiment: DefaultExperiment,
    /// One line on what the model is, for the README's list of FMUs.
    pub summary: &'static str,
    /// The model's page in Markdown, `{{variables}}` where its variable table goes: the
    /// source of docs/models/<Model>.md and of the FMU's documentation/index.html.
    pub documentation: &'static str,
    /// Whether the model offers Model Exchange besides Co-Simulation (a sampled
    /// controller does not: see `model::controller`).
    pub model_exchange: bool,
}

impl ModelSpec {
    /// FMI 3.0's independent variable `time`: one value reference past the table,
    /// so that it can never collide with a variable.
    pub fn time_value_reference(&self) -> u32 {
        self.variables.len() as u32
    }

    /// The variable with this value reference.
    pub fn variable(&self, vr: u32) -> Option<&'static Variable> {
        self.variables.get(vr as usize)
    }

    /// The continuous states for Model Exchange as (state, derivative) value-reference
    /// pairs, in the table order of the states.
    pub fn continuous_states(&self) -> Vec<(usize, usize)> {
        let mut pairs: Vec<(usize, usize)> = self
            .variables
            .iter()
            .enumerate()
            .filter_map(|(vr, v)| v.derivative_of.map(|state| (state, vr)))
            .collect();
        pairs.sort_unstable();
        pairs
    }

    /// The units the variables name, in the catalogue's order ([`super::units::ALL`]).
    pub fn units(&self) -> Vec<UnitDef> {
        super::units::ALL
            .into_iter()
            .filter(|u| self.variables.iter().any(|v| v.unit == Some(u.name)))
            .collect()
    }

    /// The value reference of the Boolean parameter that switches `capability`.
    pub fn switch(&self, capability: Capability) -> Option<usize> {
        self.variables.iter().position(|v| {
            v.role == Role::Switch(capability)
                && v.var_type == VarType::Boolean
                && v.causality == Causality::Parameter
        })
    }

    /// The statistic that output `vr` is by its role, and the value reference of the
    /// output it is about; `None` for an ordinary output.
    pub fn statistic(&self, vr: usize) -> Option<(Statistic, usize)> {
        let v = self.variables.get(vr)?;
        match v.role {
            Role::Statistic(kind, of) if v.causality == Causality::Output => Some((kind, of)),
            _ => None,
        }
    }

    /// Start values of all variables; variables without a start value begin at 0.
    pub fn start_values(&self) -> Vec<f64> {
        self.variables
            .iter()
            .map(|v| v.start.unwrap_or(0.0))
            .collect()
    }
}

/// Declare a model's `SPEC` (its variable table is the module's `VARIABLES`; its page
/// the folder's documentation.md):
/// ```ignore
/// model_spec! {
///     "QuarterCar", "2-DOF quarter car ... with exact steps",
///     summary: "the 2-DOF quarter car of [1, 2]",
///     stop_time: 5.0, model_exchange: true,
/// }
/// ```
#[macro_export]
macro_rules! model_spec {
    ($name:literal, $description:expr, summary: $summary:expr, stop_time: $stop:expr, model_exchange: $me:expr $(,)?) => {
        pub static SPEC: $crate::fmu::ModelSpec = $crate::fmu::ModelSpec {
            model_name: $name,
            model_identifier: $name,
            description: $description,
            variables: &VARIABLES,
            access: &ACCESS,
            default_experiment: $crate::fmu::DefaultExperiment {
                start_time: 0.0,
                stop_time: $stop,
                step_size: 1e-3,
            },
            summary: $summary,
            documentation: include_str!("documentation.md"),
            model_exchange: $me,
        };
    };
}

/// Declare a model's variable table in value-reference order:
/// ```ignore
/// variable_table! {
///     Ms: parameter(250.0, "kg", "sprung mass M_s"),
///     zr: input(0.0, "m", "road displacement Z_r"),
///     tire_defl: output("m", "tire deflection Z_u - Z_r") <- [zr],
///     comfort_filter_rows!(acc_s_wk, "acc_s", "body"),
/// }
/// ```
/// Each row is `name: constructor(arguments)` with a [`Variable`] constructor, then
/// optionally modifiers such as `.tunable()`, and for outputs optionally `<- [inputs]`
/// for their direct feedthrough. A row may also be a *fragment*, `fragment!(args)`: a
/// macro of the kit that emits several rows in its place (see
/// `model::vehicle::fragments`). The table defines, in the calling module,
/// `vr::<name>` (the value reference, numbered from 0 in order), `VARIABLE_COUNT`, the
/// const `TABLE`, `VARIABLES` and `ACCESS`. A misspelt name in a dependency or in the
/// model's code does not compile.
#[macro_export]
macro_rules! variable_table {
    // A row: normalised to (name, constructor, (arguments), (modifiers), [dependencies]).
    (@rows [$($done:tt)*]
        $name:ident : $kind:ident ( $($arg:expr),* $(,)? )
        $(. $modifier:ident ( $($modifier_arg:expr),* ))*
        $(<- [$($dep:ident),* $(,)?])?
        , $($rest:tt)*) => {
        $crate::variable_table! { @rows [$($done)*
            ($name, $kind, ($($arg),*), ($(.$modifier($($modifier_arg),*))*), [$($($dep),*)?])
        ] $($rest)* }
    };
    // A fragment: the kit's macro emits its rows and hands the rest back here.
    (@rows [$($done:tt)*] $fragment:ident ! ( $($fragment_arg:tt)* ) , $($rest:tt)*) => {
        $crate::$fragment! { ($($fragment_arg)*) [$($done)*] $($rest)* }
    };
    (@rows [$($done:tt)*] , $($rest:tt)*) => {
        $crate::variable_table! { @rows [$($done)*] $($rest)* }
    };
    // Every row read: the table itself.
    (@rows [$(($name:ident, $kind:ident, ($($arg:expr),*), ($($modifier:tt)*), [$($dep:ident),*]))*]) => {
        #[allow(non_camel_case_types, dead_code, clippy::upper_case_acronyms)]
        #[repr(usize)]
        enum Row { $($name,)* __Count }

        /// Value references: the row of each variable in the table.
        #[allow(non_upper_case_globals, dead_code)]
        pub mod vr {
            $(pub const $name: usize = super::Row::$name as usize;)*
        }

        /// Number of variables in the table.
        pub const VARIABLE_COUNT: usize = Row::__Count as usize;

        const TABLE: [$crate::fmu::Variable; VARIABLE_COUNT] = [
            $($crate::fmu::Variable::$kind(stringify!($name), $($arg),*)
                $($modifier)*
                .depends_on(&[$(vr::$dep),*])),*
        ];

        /// The variable table, in value-reference order.
        pub static VARIABLES: [$crate::fmu::Variable; VARIABLE_COUNT] = TABLE;

        static ACCESS: [$crate::fmu::Access; VARIABLE_COUNT] = $crate::fmu::access_table(&TABLE);
    };
    ($($rows:tt)*) => {
        $crate::variable_table! { @rows [] $($rows)* , }
    };
}
