//! Linear algebra of the model, below both the track (which assembles its matrices here) and
//! the solver (which factors and solves with them); it imports neither.
//!
//! ```
//! use std::sync::Arc;
//! use darts::linalg::envelope::{EnvelopeCholesky, EnvelopeStructure};
//! use darts::linalg::sparse::MassDampingStiffness;
//! // a symmetric positive definite band: 4 on the diagonal, -1 and 0.5 beside it (a stiffness
//! // matrix; the mass and damping matrices are zero)
//! let n = 8;
//! let mut entries = Vec::new();
//! for i in 0..n {
//!     entries.push((i, i, [0.0, 0.0, 4.0]));
//!     for (d, v) in [(1, -1.0), (2, 0.5)] {
//!         if i + d < n {
//!             entries.push((i, i + d, [0.0, 0.0, v]));
//!             entries.push((i + d, i, [0.0, 0.0, v]));
//!         }
//!     }
//! }
//! let matrices = MassDampingStiffness::from_entries(n, entries);
//! let k = matrices.combination([0.0, 0.0, 1.0]);
//! // analyse the pattern once (here in the numbering order), factor, solve K x = b
//! let order: Vec<usize> = (0..n).collect();
//! let structure = Arc::new(EnvelopeStructure::new(k.pattern(), &order)?);
//! assert_eq!(structure.band_width_and_full_rows(), (2, 0));
//! let factor = EnvelopeCholesky::factor(&structure, &k)?;
//! let b: Vec<f64> = (0..n).map(|i| i as f64 - 3.5).collect();
//! let mut x = b.clone();
//! let mut work = vec![0.0; factor.solve_work_len()]; // the solve allocates nothing
//! factor.solve_in_place(&mut x, &mut work);
//! let mut kx = vec![0.0; n];
//! k.mul(&x, &mut kx);
//! assert!(kx.iter().zip(&b).all(|(p, q)| (p - q).abs() < 1e-13));
//! # Ok::<(), darts::Error>(())
//! ```
//!
//! - [`sparse`]: the mass, damping and stiffness matrices on one symmetric sparse pattern, their
//!   products, and faer's general sparse Cholesky factorization (the tests' reference);
//! - [`envelope`]: the envelope (skyline) Cholesky factorization the time step solves with, as
//!   a structure (symbolic, once per pattern) and factors on it (numeric, once per matrix);
//! - [`band_chains`]: the factor's band substitutions cut into four chains on SIMD lanes, each
//!   part corrected by its response to the window before it;
//! - [`dense`]: small dense solves on preallocated memory;
//! - [`ring_product`]: the time step's product with the mass and damping matrices, by the
//!   cyclic diagonals of the ring;
//! - [`lanes`]: kernels on SIMD lanes, the instruction set chosen at run time, the same bits on
//!   every machine.

pub mod band_chains;
pub mod dense;
pub mod envelope;
pub mod lanes;
pub mod ring_product;
pub mod sparse;
