//! The FMI model of a road source: profiles read at the current time, each output pair
//! (zr, zr_dot) a tap on one track, delayed by its own time. A source is stateless
//! beyond the time, so a step only moves the clock and every output is exact.

use std::marker::PhantomData;

use super::profiles::Profile;
use crate::fmu::{check_saved_finite, saved_flag, Directional, Model, ModelError};

/// One output pair: track `track` read `delay` seconds in the past, written at the
/// value references `zr` and `zr_dot`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tap {
    pub track: usize,
    pub delay: f64,
    pub zr: usize,
    pub zr_dot: usize,
}

/// The profiles of a source and the taps that read them.
#[derive(Debug, Clone, PartialEq)]
pub struct Tracks {
    pub profiles: Vec<Profile>,
    pub taps: Vec<Tap>,
}

/// How one road model turns its parameters into tracks and taps.
pub trait RoadLayout: 'static {
    /// The tracks for these parameter values, checked, naming the first bad one.
    fn tracks(values: &[f64]) -> Result<Tracks, ModelError>;
}

/// A road source as the FMI layer drives it: its tracks and the time they are read at.
pub struct ProfileSource<L> {
    tracks: Option<Tracks>,
    time: f64,
    layout: PhantomData<fn() -> L>,
}

impl<L> Default for ProfileSource<L> {
    fn default() -> Self {
        ProfileSource {
            tracks: None,
            time: 0.0,
            layout: PhantomData,
        }
    }
}

const NOT_INITIALIZED: &str = "the model is not initialized";

impl<L: RoadLayout> Model for ProfileSource<L> {
    fn initialize(&mut self, values: &mut [f64], time: f64) -> Result<(), ModelError> {
        self.tracks = Some(L::tracks(values)?);
        self.time = time;
        Ok(())
    }

    fn do_step(
        &mut self,
        _values: &[f64],
        _slopes: &[f64],
        t: f64,
        h: f64,
    ) -> Result<(), ModelError> {
        if self.tracks.is_none() {
            return Err(ModelError::new(NOT_INITIALIZED));
        }
        self.time = t + h;
        Ok(())
    }

    fn update_outputs(&mut self, values: &mut [f64], _slopes: &[f64]) -> bool {
        let mut finite = true;
        if let Some(tracks) = &self.tracks {
            for tap in &tracks.taps {
                let sample = tracks.profiles[tap.track].sample(self.time - tap.delay);
                values[tap.zr] = sample.zr;
                values[tap.zr_dot] = sample.zr_dot;
                finite &= sample.zr.is_finite() && sample.zr_dot.is_finite();
            }
        }
        finite
    }

    fn output_derivatives(&self, _: &[f64], _: &[f64], out: &mut [f64]) -> Result<(), ModelError> {
        let tracks = self
            .tracks
            .as_ref()
            .ok_or_else(|| ModelError::new(NOT_INITIALIZED))?;
        for tap in &tracks.taps {
            let sample = tracks.profiles[tap.track].sample(self.time - tap.delay);
            out[tap.zr] = sample.zr_dot;
            out[tap.zr_dot] = sample.zr_ddot;
        }
        Ok(())
    }

    fn save_state(&self) -> Vec<f64> {
        let prepared = if self.tracks.is_some() { 1.0 } else { 0.0 };
        vec![prepared, self.time]
    }

    fn initialized(&self) -> bool {
        self.tracks.is_some()
    }

    fn set_time(&mut self, time: f64) {
        self.time = time;
    }

    /// A road has no inputs and no states: nothing its outputs could depend on.
    fn directional_derivative(&self, _: Directional, out: &mut [f64]) -> Result<(), ModelError> {
        out.fill(0.0);
        Ok(())
    }

    fn restore_state(&mut self, values: &[f64], saved: &[f64]) -> Result<(), ModelError> {
        match saved {
            [flag, time] => {
                check_saved_finite(&["time"], &[*time])?;
                self.tracks = if saved_flag(*flag)? {
                    Some(L::tracks(values)?)
                } else {
                    None
                };
                self.time = *time;
                Ok(())
            }
            _ => Err(ModelError::new(format!(
                "the saved road state has {} numbers, expected 2",
                saved.len()
            ))),
        }
    }
}
