//! The FMI 2.0 Co-Simulation state machine (FMI 2.0 section 4.2.4): the states an
//! instance can be in and, per exported function, the mask of states it may be called in.

/// The states an instance of this synchronous FMU can be in. stepInProgress and
/// stepCanceled never occur: fmi2DoStep always completes before it returns.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InstanceState {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
    Fatal,
}

impl InstanceState {
    pub const ALL: [InstanceState; 7] = [
        InstanceState::Instantiated,
        InstanceState::InitializationMode,
        InstanceState::StepComplete,
        InstanceState::StepFailed,
        InstanceState::Terminated,
        InstanceState::Error,
        InstanceState::Fatal,
    ];

    const fn bit(self) -> u8 {
        1 << self as u8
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
        }
    }
}

/// A set of states, as in a column of the FMI call-sequence table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StateMask(u8);

const fn mask(states: &[InstanceState]) -> StateMask {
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
    const LIVE: StateMask = mask(&[
        Instantiated,
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
    ]);
    pub const SET_DEBUG_LOGGING: StateMask = Self::LIVE;
    /// fmi2FreeInstance; also after a fatal error, so that memory is not lost.
    pub const FREE_INSTANCE: StateMask = mask(&InstanceState::ALL);
    pub const RESET: StateMask = Self::SET_DEBUG_LOGGING;
    pub const SETUP_EXPERIMENT: StateMask = mask(&[Instantiated]);
    pub const ENTER_INITIALIZATION_MODE: StateMask = mask(&[Instantiated]);
    pub const EXIT_INITIALIZATION_MODE: StateMask = mask(&[InitializationMode]);
    pub const TERMINATE: StateMask = mask(&[StepComplete, StepFailed]);
    pub const GET_VALUES: StateMask = mask(&[
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
    ]);
    pub const SET_VALUES: StateMask = mask(&[Instantiated, InitializationMode, StepComplete]);
    pub const FMU_STATE: StateMask = Self::SET_DEBUG_LOGGING;
    pub const GET_DIRECTIONAL_DERIVATIVE: StateMask = Self::GET_VALUES;
    pub const SET_REAL_INPUT_DERIVATIVES: StateMask = Self::SET_VALUES;
    pub const GET_REAL_OUTPUT_DERIVATIVES: StateMask =
        mask(&[StepComplete, StepFailed, Terminated, Error]);
    pub const DO_STEP: StateMask = mask(&[StepComplete]);
    /// Functions this FMU never offers (fmi2CancelStep, which is for stepInProgress, a
    /// state a synchronous FMU never enters; Model Exchange): the guard lets them through
    /// in every live state so that the refusal names the reason, not the state.
    pub const NEVER_OFFERED: StateMask = Self::LIVE;
    pub const GET_STATUS: StateMask = mask(&[StepComplete, StepFailed, Terminated]);

    pub fn allows(self, state: InstanceState) -> bool {
        self.0 & state.bit() != 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn do_step_only_after_initialization() {
        for state in InstanceState::ALL {
            assert_eq!(StateMask::DO_STEP.allows(state), state == StepComplete);
        }
        assert!(StateMask::FREE_INSTANCE.allows(Fatal));
        assert!(!StateMask::GET_VALUES.allows(Instantiated));
        assert!(StateMask::SET_VALUES.allows(StepComplete));
        assert!(!StateMask::SET_VALUES.allows(Terminated));
    }
}
