//! The coupled solver: static initial state, then HHT-alpha steps with a Newton iteration on the
//! contact forces in every step (docs/model.md#time-integration).
//!
//! Per step the track costs one solve with one factorization of its effective matrix (made once
//! per time-step size, [`crate::linalg::envelope::EnvelopeCholesky`]), for the response to the
//! new contact forces, and one product with its mass and damping. Its free response under the
//! wheels, and the rail compliance between the wheel points, come from the columns of the inverse
//! in [`periodic::PeriodicCompliance`]; the contact iteration works on the wheels alone, with the
//! vehicle's compliance from its small effective matrix.

pub mod hht;
pub mod periodic;
pub mod simulation;
pub mod statics;

pub use simulation::{InputRamps, Interrupted, Simulation, StepPlan, TooManySteps};
pub mod inputs;
