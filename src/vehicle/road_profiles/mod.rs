//! What the road sources share: road profiles as exact functions of time, the checks
//! of their parameters, and the FMI model that reads profiles at the current time
//! (Road reads one, VehicleRoad four, the rear ones delayed by wheelbase / speed).

pub mod parameters;
pub mod profiles;
pub mod source;

pub use parameters::{read_profile, ProfileParameters};
pub use profiles::{Profile, Sample};
pub use source::{ProfileSource, RoadLayout, Tap, Tracks};
