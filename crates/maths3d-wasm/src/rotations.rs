//! Euler angles, matrices, quaternions and the conversions between them.

use crate::check::{out, Call, Code};
use glam::DQuat;
use maths3d::conversions as conv;
use maths3d::euler::{self, Euler};
use maths3d::quaternion::{self as quat, to_wxyz};
use maths3d::{matrix, three};
use wasm_bindgen::prelude::*;

/// (h, p, b) checked finite.
pub(crate) fn euler_args(c: Call, h: f64, p: f64, b: f64) -> Euler {
    Euler::new(c.num("h", h), c.num("p", p), c.num("b", b))
}

fn q_out(q: DQuat) -> Vec<f64> {
    out(to_wxyz(q))
}

/// (h, p, b) → M = B·P·H, row-major.
#[wasm_bindgen(js_name = eulerToMatrix)]
pub fn euler_to_matrix(h: f64, p: f64, b: f64) -> Vec<f64> {
    let e = euler_args(Call("eulerToMatrix"), h, p, b);
    out(matrix::to_row_major(conv::euler_to_matrix(e)))
}

/// (h, p, b) → q = h·p·b, `[w, x, y, z]`.
#[wasm_bindgen(js_name = eulerToQuaternion)]
pub fn euler_to_quaternion(h: f64, p: f64, b: f64) -> Vec<f64> {
    let e = euler_args(Call("eulerToQuaternion"), h, p, b);
    q_out(conv::euler_to_quaternion(e))
}

/// M (a rotation) → canonical [h, p, b], accurate at and near the poles.
#[wasm_bindgen(js_name = matrixToEuler)]
pub fn matrix_to_euler(m: &[f64]) -> Vec<f64> {
    let r = Call("matrixToEuler").rotation_matrix("M", m);
    out(conv::matrix_to_euler(r).to_array())
}

/// q (non-zero) → canonical [h, p, b], direct method.
#[wasm_bindgen(js_name = quaternionToEuler)]
pub fn quaternion_to_euler(q: &[f64]) -> Vec<f64> {
    let q = Call("quaternionToEuler").rotation_quat("q", q);
    out(conv::quaternion_to_euler(q).to_array())
}

/// (h, p, b) → canonical [h, p, b] of the same orientation.
#[wasm_bindgen(js_name = canonicalEuler)]
pub fn canonical_euler(h: f64, p: f64, b: f64) -> Vec<f64> {
    let e = euler_args(Call("canonicalEuler"), h, p, b);
    out(euler::canonical(e).to_array())
}

/// q (non-zero, normalized first) → M row-major.
#[wasm_bindgen(js_name = quaternionToMatrix)]
pub fn quaternion_to_matrix(q: &[f64]) -> Vec<f64> {
    let q = Call("quaternionToMatrix").rotation_quat("q", q);
    out(matrix::to_row_major(conv::quaternion_to_matrix(q)))
}

/// M (a rotation) → unit q by the largest-component method (w may be negative).
#[wasm_bindgen(js_name = matrixToQuaternion)]
pub fn matrix_to_quaternion(m: &[f64]) -> Vec<f64> {
    let r = Call("matrixToQuaternion").rotation_matrix("M", m);
    q_out(conv::matrix_to_quaternion(r))
}

/// The four candidates of matrix → quaternion: `[w², x², y², z², chosen]` followed, for each of
/// w, x, y, z, by `[valid (0|1), w, x, y, z]` of the quaternion that branch gives (25 numbers).
#[wasm_bindgen(js_name = matrixToQuaternionCandidates)]
pub fn matrix_to_quaternion_candidates(m: &[f64]) -> Vec<f64> {
    let r = Call("matrixToQuaternionCandidates").rotation_matrix("M", m);
    let c = conv::quaternion_candidates(r);
    let mut flat = [0.0; 25];
    flat[..4].copy_from_slice(&c.squares);
    flat[4] = c.chosen as f64;
    for (i, b) in c.branches.iter().enumerate() {
        if let Some(q) = b {
            flat[5 + 5 * i] = 1.0;
            flat[6 + 5 * i..10 + 5 * i].copy_from_slice(&to_wxyz(*q));
        }
    }
    out(flat)
}

/// `max |MᵀM − I|` of any 3×3 matrix.
#[wasm_bindgen(js_name = matrixOrthonormalityError)]
pub fn matrix_orthonormality_error(m: &[f64]) -> f64 {
    let r = Call("matrixOrthonormalityError").matrix("M", m);
    matrix::orthonormality_error(r)
}

/// det M of any 3×3 matrix.
#[wasm_bindgen(js_name = matrixDeterminant)]
pub fn matrix_determinant(m: &[f64]) -> f64 {
    Call("matrixDeterminant").matrix("M", m).determinant()
}

/// Mᵀ, which is M⁻¹ for a rotation.
#[wasm_bindgen(js_name = matrixTranspose)]
pub fn matrix_transpose(m: &[f64]) -> Vec<f64> {
    let r = Call("matrixTranspose").matrix("M", m);
    out(matrix::to_row_major(matrix::inverse(r)))
}

/// A·B for row vectors: the rotation "A, then B" (v·A·B).
#[wasm_bindgen(js_name = matrixMultiply)]
pub fn matrix_multiply(a: &[f64], b: &[f64]) -> Vec<f64> {
    let c = Call("matrixMultiply");
    let (a, b) = (c.matrix("A", a), c.matrix("B", b));
    out(matrix::to_row_major(matrix::concat(a, b)))
}

/// v · M for a row vector v.
#[wasm_bindgen(js_name = matrixApply)]
pub fn matrix_apply(m: &[f64], v: &[f64]) -> Vec<f64> {
    let c = Call("matrixApply");
    let (r, v) = (c.matrix("M", m), c.vec3("v", v));
    out(matrix::apply(r, v).to_array())
}

/// Gram–Schmidt re-orthonormalization of M's rows (rows 1 and 2 independent).
#[wasm_bindgen(js_name = orthonormalize)]
pub fn orthonormalize(m: &[f64]) -> Vec<f64> {
    let c = Call("orthonormalize");
    let r = c.matrix("M", m);
    if r.x_axis.cross(r.y_axis).length() < 1e-12 {
        c.fail("M", Code::ParallelRows, 0.0, 0.0, "");
    }
    out(matrix::to_row_major(matrix::orthonormalize(r)))
}

/// a·b (Hamilton).
#[wasm_bindgen(js_name = quatMultiply)]
pub fn quat_multiply(a: &[f64], b: &[f64]) -> Vec<f64> {
    let c = Call("quatMultiply");
    q_out(quat::multiply(c.quat("a", a), c.quat("b", b)))
}

/// q* = [w, −x, −y, −z].
#[wasm_bindgen(js_name = quatConjugate)]
pub fn quat_conjugate(q: &[f64]) -> Vec<f64> {
    q_out(quat::conjugate(Call("quatConjugate").quat("q", q)))
}

/// q⁻¹ = q* / ‖q‖² (q ≠ 0).
#[wasm_bindgen(js_name = quatInverse)]
pub fn quat_inverse(q: &[f64]) -> Vec<f64> {
    q_out(quat::inverse(Call("quatInverse").rotation_quat("q", q)))
}

/// ‖q‖.
#[wasm_bindgen(js_name = quatNorm)]
pub fn quat_norm(q: &[f64]) -> f64 {
    quat::norm(Call("quatNorm").quat("q", q))
}

/// q/‖q‖ (q ≠ 0).
#[wasm_bindgen(js_name = quatNormalize)]
pub fn quat_normalize(q: &[f64]) -> Vec<f64> {
    q_out(quat::normalize(Call("quatNormalize").rotation_quat("q", q)))
}

/// a · b = w₁w₂ + x₁x₂ + y₁y₂ + z₁z₂.
#[wasm_bindgen(js_name = quatDot)]
pub fn quat_dot(a: &[f64], b: &[f64]) -> f64 {
    let c = Call("quatDot");
    quat::dot(c.quat("a", a), c.quat("b", b))
}

/// −q.
#[wasm_bindgen(js_name = quatNegate)]
pub fn quat_negate(q: &[f64]) -> Vec<f64> {
    q_out(quat::negate(Call("quatNegate").quat("q", q)))
}

/// (axis n ≠ 0, θ) → [cos θ/2, sin θ/2 n̂].
#[wasm_bindgen(js_name = quatFromAxisAngle)]
pub fn quat_from_axis_angle(n: &[f64], theta: f64) -> Vec<f64> {
    let c = Call("quatFromAxisAngle");
    let axis = c.direction("n", n);
    let theta = c.num("θ", theta);
    let q = quat::from_axis_angle(axis, theta).unwrap_or_else(|e| c.math("n", e));
    q_out(q)
}

/// q (≠ 0) → [nx, ny, nz, θ], θ ∈ [0, 2π].
#[wasm_bindgen(js_name = quatToAxisAngle)]
pub fn quat_to_axis_angle(q: &[f64]) -> Vec<f64> {
    let (n, theta) = quat::to_axis_angle(Call("quatToAxisAngle").rotation_quat("q", q));
    out([n.x, n.y, n.z, theta])
}

/// log q = [ln‖q‖, α n̂] (q ≠ 0); [0, α n̂] for a unit q.
#[wasm_bindgen(js_name = quatLog)]
pub fn quat_log(q: &[f64]) -> Vec<f64> {
    q_out(quat::log(Call("quatLog").rotation_quat("q", q)))
}

/// exp of a quaternion `[w, x, y, z]` or of a pure vector `[x, y, z]`; exp(0) = [1, 0, 0, 0].
#[wasm_bindgen(js_name = quatExp)]
pub fn quat_exp(v: &[f64]) -> Vec<f64> {
    let c = Call("quatExp");
    let p = if v.len() == 3 {
        let v = c.vec3("v", v);
        DQuat::from_xyzw(v.x, v.y, v.z, 0.0)
    } else {
        quat::from_wxyz(c.array::<4>("v", v, "[w, x, y, z] (ou 3 nombres [x, y, z])"))
    };
    let e = quat::exp(p);
    if !e.is_finite() {
        c.fail("v", Code::ExpOverflow, 0.0, 0.0, "");
    }
    q_out(e)
}

/// qᵗ = exp(t log q) (q ≠ 0).
#[wasm_bindgen(js_name = quatPow)]
pub fn quat_pow(q: &[f64], t: f64) -> Vec<f64> {
    let c = Call("quatPow");
    q_out(quat::pow(c.rotation_quat("q", q), c.num("t", t)))
}

/// The angle (radians, [0, π]) of the shortest rotation from a to b (both normalized first).
#[wasm_bindgen(js_name = quatAngle)]
pub fn quat_angle(a: &[f64], b: &[f64]) -> f64 {
    let c = Call("quatAngle");
    let (a, b) = (c.rotation_quat("a", a), c.rotation_quat("b", b));
    quat::angle_between(quat::normalize(a), quat::normalize(b))
}

/// d = b·a⁻¹ (a ≠ 0), so that d·a = b.
#[wasm_bindgen(js_name = quatDifference)]
pub fn quat_difference(a: &[f64], b: &[f64]) -> Vec<f64> {
    let c = Call("quatDifference");
    q_out(quat::difference(c.rotation_quat("a", a), c.quat("b", b)))
}

/// q [0 v] q⁻¹ (q ≠ 0), equal to v · M.
#[wasm_bindgen(js_name = quatRotateVector)]
pub fn quat_rotate_vector(q: &[f64], v: &[f64]) -> Vec<f64> {
    let c = Call("quatRotateVector");
    let r = quat::rotate_vector(c.rotation_quat("q", q), c.vec3("v", v));
    out(r.to_array())
}

/// The course's q as three.js's [x, y, z, w] in three.js's frame: (−x, −y, z, w).
#[wasm_bindgen(js_name = toThreeQuaternion)]
pub fn to_three_quaternion(q: &[f64]) -> Vec<f64> {
    let q = Call("toThreeQuaternion").rotation_quat("q", q);
    out(three::to_three_quaternion(quat::normalize(q)))
}

/// The course's M as three.js `Matrix4.elements` (16, column-major) in three.js's frame.
#[wasm_bindgen(js_name = toThreeMatrix)]
pub fn to_three_matrix(m: &[f64]) -> Vec<f64> {
    let r = Call("toThreeMatrix").rotation_matrix("M", m);
    out(three::to_three_matrix(r))
}
