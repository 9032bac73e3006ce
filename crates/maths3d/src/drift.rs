//! The accumulated-drift experiment: compose N small rotations, as f32 and as f64 matrices
//! and quaternions, and watch them stop being rotations.
//!
//! Every step multiplies the running orientation by the same increment (a rotation of
//! `angle` about `axis`, rounded once to the working precision). Rounding errors pile up: a
//! matrix loses its orthonormality, a quaternion its unit length, and both drift away from the
//! exact orientation `n · angle`. Re-orthonormalizing every k steps keeps them in check.

use crate::conversions::matrix_to_quaternion;
use crate::matrix::{orthonormality_error, orthonormalize};
use crate::quaternion::{angle_between, from_axis_angle};
use glam::{DMat3, DQuat, DVec3, Mat3, Quat};

/// The state of the four accumulations after `step` products.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DriftSample {
    pub step: u32,
    /// `max |MᵀM − I|` of the f32 and f64 matrices.
    pub matrix_f32: f64,
    pub matrix_f64: f64,
    /// `‖q‖ − 1` (signed) of the f32 and f64 quaternions.
    pub quat_f32: f64,
    pub quat_f64: f64,
    /// Angle (radians) between each accumulated orientation (re-orthonormalized or normalized
    /// to compare) and the exact rotation by `step · angle`.
    pub matrix_f32_angle: f64,
    pub matrix_f64_angle: f64,
    pub quat_f32_angle: f64,
    pub quat_f64_angle: f64,
}

/// Parameters of the experiment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DriftSetup {
    /// Number of products N.
    pub steps: u32,
    /// Number of samples of the error curve, evenly spread over 1..=N (at least 1).
    pub samples: u32,
    /// The increment: `angle` radians about `axis` (non-zero).
    pub angle: f64,
    pub axis: DVec3,
    /// Re-orthonormalize (Gram–Schmidt) and renormalize every k steps; 0 for never.
    pub renormalize_every: u32,
}

fn rotation(unit_axis: DVec3, angle: f64) -> DQuat {
    from_axis_angle(unit_axis, angle).unwrap_or(DQuat::IDENTITY)
}

/// Orthonormality error of an accumulated matrix, and its angle to the exact orientation.
#[inline(never)]
fn matrix_state(m: DMat3, exact: DQuat) -> (f64, f64) {
    let q = matrix_to_quaternion(orthonormalize(m));
    (orthonormality_error(m), angle_between(q, exact))
}

/// `‖q‖ − 1` of an accumulated quaternion, and its angle to the exact orientation.
#[inline(never)]
fn quat_state(q: DQuat, exact: DQuat) -> (f64, f64) {
    (q.length() - 1.0, angle_between(q.normalize(), exact))
}

/// Runs the experiment and returns the error curve, `samples` points long.
///
/// Preconditions: axis non-zero; steps ≥ 1.
///
/// ```
/// use maths3d::drift::{drift, DriftSetup};
/// let curve = drift(DriftSetup {
///     steps: 10_000, samples: 4, angle: 0.01, axis: glam::DVec3::new(1.0, 2.0, 3.0),
///     renormalize_every: 0,
/// });
/// let last = curve.last().unwrap();
/// assert_eq!(last.step, 10_000);
/// // f32 drifts far more than f64
/// assert!(last.quat_f32.abs() > 1000.0 * last.quat_f64.abs());
/// ```
pub fn drift(setup: DriftSetup) -> Vec<DriftSample> {
    let axis = setup.axis.normalize();
    let inc64 = rotation(axis, setup.angle);
    // the increment rounded once to f32
    let inc32 = Quat::from_xyzw(
        inc64.x as f32,
        inc64.y as f32,
        inc64.z as f32,
        inc64.w as f32,
    );
    let minc64 = DMat3::from_quat(inc64);
    let minc32 = Mat3::from_quat(inc32);
    let (mut q64, mut q32) = (DQuat::IDENTITY, Quat::IDENTITY);
    let (mut m64, mut m32) = (DMat3::IDENTITY, Mat3::IDENTITY);
    let samples = setup.samples.clamp(1, setup.steps.max(1));
    let mut next_sample = 1;
    let sample_step = |i: u32| -> u32 { ((i as u64 * setup.steps as u64) / samples as u64) as u32 };
    let mut out = Vec::with_capacity(samples as usize);
    for n in 1..=setup.steps {
        q64 = inc64 * q64;
        q32 = inc32 * q32;
        m64 = minc64 * m64;
        m32 = minc32 * m32;
        if setup.renormalize_every > 0 && n % setup.renormalize_every == 0 {
            q64 = q64.normalize();
            q32 = q32.normalize();
            m64 = orthonormalize(m64);
            m32 = orthonormalize(m32.as_dmat3()).as_mat3(); // Gram–Schmidt in f64, stored as f32
        }
        if next_sample <= samples && n == sample_step(next_sample) {
            next_sample += 1;
            let exact = rotation(axis, setup.angle * n as f64);
            let (matrix_f32, matrix_f32_angle) = matrix_state(m32.as_dmat3(), exact);
            let (matrix_f64, matrix_f64_angle) = matrix_state(m64, exact);
            let (quat_f32, quat_f32_angle) = quat_state(q32.as_dquat(), exact);
            let (quat_f64, quat_f64_angle) = quat_state(q64, exact);
            out.push(DriftSample {
                step: n,
                matrix_f32,
                matrix_f64,
                quat_f32,
                quat_f64,
                matrix_f32_angle,
                matrix_f64_angle,
                quat_f32_angle,
                quat_f64_angle,
            });
        }
    }
    out
}
