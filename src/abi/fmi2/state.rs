//! The FMI 2.0 state machines of Co-Simulation (section 4.2.4) and Model Exchange
//! (section 3.2.3): per exported function, the mask of states it may be called in.

use crate::runtime::state::{mask, InstanceState, InstanceState::*, StateMask};

impl StateMask {
    pub const SET_DEBUG_LOGGING: StateMask = StateMask::LIVE;
    /// fmi2FreeInstance; also after a fatal error, so that memory is not lost.
    pub const FREE_INSTANCE: StateMask = mask(&InstanceState::ALL);
    pub const RESET: StateMask = Self::SET_DEBUG_LOGGING;
    pub const SETUP_EXPERIMENT: StateMask = mask(&[Instantiated]);
    pub const ENTER_INITIALIZATION_MODE: StateMask = mask(&[Instantiated]);
    pub const EXIT_INITIALIZATION_MODE: StateMask = mask(&[InitializationMode]);
    pub const TERMINATE: StateMask =
        mask(&[StepComplete, StepFailed, EventMode, ContinuousTimeMode]);
    pub const GET_VALUES: StateMask = StateMask::LIVE.without(&[Instantiated]);
    pub const FMU_STATE: StateMask = Self::SET_DEBUG_LOGGING;
    pub const GET_DIRECTIONAL_DERIVATIVE: StateMask = Self::GET_VALUES;
    pub const SET_REAL_INPUT_DERIVATIVES: StateMask =
        mask(&[Instantiated, InitializationMode, StepComplete]);
    pub const GET_REAL_OUTPUT_DERIVATIVES: StateMask =
        mask(&[StepComplete, StepFailed, Terminated, Error]);
    pub const DO_STEP: StateMask = mask(&[StepComplete]);
    /// fmi2CancelStep, which is for stepInProgress, a state a synchronous FMU never
    /// enters: the guard lets it through in every live state so that the refusal
    /// names the reason, not the state.
    pub const NEVER_OFFERED: StateMask = StateMask::LIVE;
    pub const GET_STATUS: StateMask = mask(&[StepComplete, StepFailed, Terminated]);
    // Model Exchange.
    pub const ENTER_EVENT_MODE: StateMask = mask(&[EventMode, ContinuousTimeMode]);
    pub const NEW_DISCRETE_STATES: StateMask = mask(&[EventMode]);
    pub const ENTER_CONTINUOUS_TIME_MODE: StateMask = mask(&[EventMode]);
    pub const COMPLETED_INTEGRATOR_STEP: StateMask = mask(&[ContinuousTimeMode]);
    pub const SET_TIME: StateMask = mask(&[EventMode, ContinuousTimeMode]);
    pub const SET_CONTINUOUS_STATES: StateMask = mask(&[ContinuousTimeMode]);
    pub const GET_DERIVATIVES: StateMask =
        mask(&[EventMode, ContinuousTimeMode, Terminated, Error]);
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

    #[test]
    fn model_exchange_modes_follow_the_standard() {
        assert!(StateMask::SET_CONTINUOUS_STATES.allows(ContinuousTimeMode));
        assert!(!StateMask::SET_CONTINUOUS_STATES.allows(EventMode));
        assert!(StateMask::NEW_DISCRETE_STATES.allows(EventMode));
        assert!(!StateMask::DO_STEP.allows(ContinuousTimeMode));
        assert!(!StateMask::GET_REAL_OUTPUT_DERIVATIVES.allows(EventMode));
        assert!(StateMask::TERMINATE.allows(EventMode));
    }
}
