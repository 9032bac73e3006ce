//! # maths3d: the math of the course *Coordonnées polaires, rotations et orientation en 3D*
//!
//! Pure Rust on [`glam`] (f64 types). The conventions are stated once, in the project's
//! `CONVENTIONS.md`, and carried by names here:
//!
//! - every angle is in **radians**;
//! - the frame is Dunn & Parberry's: left-handed, x right, y up, z forward, **row vectors**;
//! - a rotation matrix in this crate is always glam's [`glam::DMat3`] **R acting on column
//!   vectors**. The course's matrix is its transpose, `M = Rᵀ`, so that `v · M = R v`; the
//!   course's M written row-major is exactly `R.to_cols_array()`, and the course's entry
//!   `m_ij` is `R.col(i − 1)[j − 1]` (see [`matrix::course_rows`]);
//! - a quaternion is glam's [`glam::DQuat`]; the course writes it `[w (x y z)]` and so does the
//!   wasm layer's array layout;
//! - Euler angles are heading (about y), pitch (about x), bank (about z), applied upright →
//!   object in the order h, p, b: `M = B·P·H`, `q = h·p·b` ([`euler::Euler`]).
//!
//! One module per concept. Functions are total on finite input and state their preconditions;
//! the wasm layer checks those preconditions and turns violations into French errors
//! (see [`error::MathError`]).

pub mod angles;
pub mod batch;
pub mod conversions;
pub mod cylindrical;
pub mod drift;
pub mod error;
pub mod euler;
pub mod input;
pub mod interpolation;
pub mod matrix;
pub mod orders;
pub mod polar;
pub mod quaternion;
pub mod scaled;
pub mod spherical;
pub mod steps;
pub mod three;
pub mod trig;

pub use euler::Euler;
pub use glam::{DMat3, DQuat, DVec2, DVec3};
