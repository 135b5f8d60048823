//! The states an instance can be in and masks of them, shared by both ABIs. Each ABI
//! layer declares, per exported function, the mask of states it may be called in
//! (`fmi2::state`, `fmi3::state`). A Co-Simulation instance never enters the Model
//! Exchange modes and the other way round, so one mask per function serves both.

use super::Abi;

/// The states an instance can be in. stepInProgress and stepCanceled never occur:
/// fmi2DoStep always completes before it returns.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InstanceState {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
    Fatal,
    /// Model Exchange: event mode (after initialization and fmi2EnterEventMode).
    EventMode,
    /// Model Exchange: continuous-time mode, where the integrator sets states and time.
    ContinuousTimeMode,
}

impl InstanceState {
    pub const ALL: [InstanceState; 9] = [
        InstanceState::Instantiated,
        InstanceState::InitializationMode,
        InstanceState::StepComplete,
        InstanceState::StepFailed,
        InstanceState::Terminated,
        InstanceState::Error,
        InstanceState::Fatal,
        InstanceState::EventMode,
        InstanceState::ContinuousTimeMode,
    ];

    const fn bit(self) -> u16 {
        1 << self as u16
    }

    pub fn name(self) -> &'static str {
        match self {
            InstanceState::Instantiated => "instantiated",
            InstanceState::InitializationMode => "initialization mode",
            InstanceState::StepComplete => "step complete",
            InstanceState::StepFailed => "step failed",
            InstanceState::Terminated => "terminated",
            InstanceState::Error => "error",
            InstanceState::Fatal => "fatal",
            InstanceState::EventMode => "event mode",
            InstanceState::ContinuousTimeMode => "continuous-time mode",
        }
    }

    /// The name the given standard uses: FMI 3.0 calls step complete "step mode".
    pub fn name_in(self, abi: Abi) -> &'static str {
        match (self, abi) {
            (InstanceState::StepComplete, Abi::Fmi3) => "step mode",
            _ => self.name(),
        }
    }
}

/// A set of states, as in a column of the FMI call-sequence table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StateMask(u16);

pub const fn mask(states: &[InstanceState]) -> StateMask {
    let mut bits = 0;
    let mut i = 0;
    while i < states.len() {
        bits |= states[i].bit();
        i += 1;
    }
    StateMask(bits)
}

use InstanceState::*;

impl StateMask {
    /// Every state but fatal.
    pub const LIVE: StateMask = mask(&InstanceState::ALL).without(&[Fatal]);
    /// Setting values: FMI 2.0 and 3.0 allow it in the same states (which variables
    /// may be set in each is the variable's business).
    pub const SET_VALUES: StateMask = mask(&[
        Instantiated,
        InitializationMode,
        StepComplete,
        EventMode,
        ContinuousTimeMode,
    ]);
    /// Model Exchange, alike in both standards: get the continuous states and the
    /// event indicators.
    pub const GET_STATES: StateMask = Self::LIVE.without(&[Instantiated, StepComplete, StepFailed]);
    /// Model Exchange, alike in both standards: get the nominal values of the states.
    pub const GET_NOMINALS: StateMask =
        Self::LIVE.without(&[InitializationMode, StepComplete, StepFailed]);

    /// The same set without these states.
    pub const fn without(self, states: &[InstanceState]) -> StateMask {
        StateMask(self.0 & !mask(states).0)
    }

    /// Whether the mask belongs to a function of one interface only: it allows one of
    /// that interface's own modes and none of the other's.
    #[inline(always)]
    pub fn model_exchange_only(self) -> bool {
        (self.allows(EventMode) || self.allows(ContinuousTimeMode))
            && !(self.allows(StepComplete) || self.allows(StepFailed))
    }

    #[inline(always)]
    pub fn co_simulation_only(self) -> bool {
        (self.allows(StepComplete) || self.allows(StepFailed))
            && !(self.allows(EventMode) || self.allows(ContinuousTimeMode))
    }

    pub fn allows(self, state: InstanceState) -> bool {
        self.0 & state.bit() != 0
    }
}
