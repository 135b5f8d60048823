//! The FMI 3.0 state machines of Co-Simulation without event mode and of Model
//! Exchange (sections 4.2 and 3.2): per exported function, the mask of states it may
//! be called in. The runtime's step-complete state is FMI 3.0's step mode.

use crate::runtime::state::{mask, InstanceState, InstanceState::*, StateMask};

pub const SET_DEBUG_LOGGING: StateMask = StateMask::LIVE;
pub const RESET: StateMask = StateMask::LIVE;
pub const ENTER_INITIALIZATION_MODE: StateMask = mask(&[Instantiated]);
pub const EXIT_INITIALIZATION_MODE: StateMask = mask(&[InitializationMode]);
pub const TERMINATE: StateMask = mask(&[StepComplete, EventMode, ContinuousTimeMode]);
pub const GET_VALUES: StateMask = StateMask::LIVE.without(&[Instantiated, StepFailed]);
pub const SET_VALUES: StateMask = StateMask::SET_VALUES;
pub const FMU_STATE: StateMask = StateMask::LIVE;
pub const DERIVATIVES_OF_UNKNOWNS: StateMask = GET_VALUES;
pub const GET_OUTPUT_DERIVATIVES: StateMask = mask(&[StepComplete, Terminated, Error]);
pub const DO_STEP: StateMask = mask(&[StepComplete]);
/// fmi3GetNumberOfContinuousStates and fmi3GetNumberOfEventIndicators: Model Exchange
/// functions whose answers do not depend on the state.
pub const INQUIRY: StateMask = StateMask::LIVE.without(&[StepComplete, StepFailed]);
/// Functions this FMU exports but does not offer: the guard lets them through in every
/// live state so that the refusal names the reason, not the state.
pub const NEVER_OFFERED: StateMask = StateMask::LIVE;
// Model Exchange.
pub const ENTER_EVENT_MODE: StateMask = mask(&[ContinuousTimeMode]);
pub const UPDATE_DISCRETE_STATES: StateMask = mask(&[EventMode]);
pub const ENTER_CONTINUOUS_TIME_MODE: StateMask = mask(&[EventMode]);
pub const COMPLETED_INTEGRATOR_STEP: StateMask = mask(&[ContinuousTimeMode]);
pub const SET_TIME: StateMask = mask(&[EventMode, ContinuousTimeMode]);
pub const SET_CONTINUOUS_STATES: StateMask = mask(&[ContinuousTimeMode]);
/// fmi3GetContinuousStates and fmi3GetEventIndicators.
pub const GET_STATES: StateMask = StateMask::GET_STATES;
pub const GET_DERIVATIVES: StateMask = mask(&[EventMode, ContinuousTimeMode, Terminated, Error]);
pub const GET_NOMINALS: StateMask = StateMask::GET_NOMINALS;

/// Every state, for fmi3FreeInstance.
pub const FREE_INSTANCE: StateMask = mask(&InstanceState::ALL);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn step_mode_and_model_exchange_follow_the_standard() {
        for state in InstanceState::ALL {
            assert_eq!(DO_STEP.allows(state), state == StepComplete);
        }
        assert!(!GET_VALUES.allows(Instantiated));
        assert!(ENTER_EVENT_MODE.model_exchange_only());
        assert!(INQUIRY.model_exchange_only());
        assert!(GET_OUTPUT_DERIVATIVES.co_simulation_only());
        assert!(!SET_CONTINUOUS_STATES.allows(EventMode));
        assert!(UPDATE_DISCRETE_STATES.allows(EventMode));
    }
}
