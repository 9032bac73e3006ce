//! Euler angles, matrices, quaternions and the conversions between them.

use crate::check::{Arr, Call, Code, Floats, Num, Res};
use glam::DQuat;
use maths3d::conversions as conv;
use maths3d::euler::{self, Euler};
use maths3d::orders::{self, Frame, Order};
use maths3d::quaternion::{self as quat, to_wxyz};
use maths3d::{matrix, scaled, three};
use wasm_bindgen::prelude::*;

/// (h, p, b) checked finite.
pub(crate) fn euler_args(c: Call, h: &Num, p: &Num, b: &Num) -> Euler {
    Euler::new(c.num("h", h), c.num("p", p), c.num("b", b))
}

/// A quaternion result `[w, x, y, z]`, checked finite.
fn q_out(c: Call, q: DQuat) -> Res<Floats> {
    c.out(to_wxyz(q))
}

/// A matrix result, row-major, checked finite.
fn m_out(c: Call, m: glam::DMat3) -> Res<Floats> {
    c.out(matrix::to_row_major(m))
}

/// (h, p, b) → M = B·P·H, row-major.
#[wasm_bindgen(js_name = eulerToMatrix)]
pub fn euler_to_matrix(h: &Num, p: &Num, b: &Num) -> Res<Floats> {
    let c = Call("eulerToMatrix");
    m_out(c, conv::euler_to_matrix(euler_args(c, h, p, b)))
}

/// (h, p, b) → q = h·p·b, `[w, x, y, z]`.
#[wasm_bindgen(js_name = eulerToQuaternion)]
pub fn euler_to_quaternion(h: &Num, p: &Num, b: &Num) -> Res<Floats> {
    let c = Call("eulerToQuaternion");
    q_out(c, conv::euler_to_quaternion(euler_args(c, h, p, b)))
}

/// M (a rotation) → canonical [h, p, b], accurate at and near the poles.
#[wasm_bindgen(js_name = matrixToEuler)]
pub fn matrix_to_euler(m: &Arr) -> Res<Floats> {
    let c = Call("matrixToEuler");
    c.out(conv::matrix_to_euler(c.rotation_matrix("M", m)).to_array())
}

/// q (non-zero) → canonical [h, p, b], direct method.
#[wasm_bindgen(js_name = quaternionToEuler)]
pub fn quaternion_to_euler(q: &Arr) -> Res<Floats> {
    let c = Call("quaternionToEuler");
    c.out(conv::quaternion_to_euler(c.rotation_quat("q", q)).to_array())
}

/// (h, p, b) → canonical [h, p, b] of the same orientation.
#[wasm_bindgen(js_name = canonicalEuler)]
pub fn canonical_euler(h: &Num, p: &Num, b: &Num) -> Res<Floats> {
    let c = Call("canonicalEuler");
    c.out(euler::canonical(euler_args(c, h, p, b)).to_array())
}

/// q (non-zero, normalized first) → M row-major.
#[wasm_bindgen(js_name = quaternionToMatrix)]
pub fn quaternion_to_matrix(q: &Arr) -> Res<Floats> {
    let c = Call("quaternionToMatrix");
    m_out(c, conv::quaternion_to_matrix(c.rotation_quat("q", q)))
}

/// M (a rotation) → unit q by the largest-component method (w may be negative).
#[wasm_bindgen(js_name = matrixToQuaternion)]
pub fn matrix_to_quaternion(m: &Arr) -> Res<Floats> {
    let c = Call("matrixToQuaternion");
    q_out(c, conv::matrix_to_quaternion(c.rotation_matrix("M", m)))
}

/// The four candidates of matrix → quaternion: `[w², x², y², z², chosen]` followed, for each of
/// w, x, y, z, by `[valid (0|1), w, x, y, z]` of the quaternion that branch gives (25 numbers).
#[wasm_bindgen(js_name = matrixToQuaternionCandidates)]
pub fn matrix_to_quaternion_candidates(m: &Arr) -> Res<Floats> {
    let c = Call("matrixToQuaternionCandidates");
    let cand = conv::quaternion_candidates(c.rotation_matrix("M", m));
    let mut flat = [0.0; 25];
    flat[..4].copy_from_slice(&cand.squares);
    flat[4] = cand.chosen as f64;
    for (b, o) in cand.branches.iter().zip(flat[5..].chunks_exact_mut(5)) {
        if let Some(q) = b {
            o[0] = 1.0;
            o[1..].copy_from_slice(&to_wxyz(*q));
        }
    }
    c.out(flat)
}

/// `max |MᵀM − I|` of any 3×3 matrix.
#[wasm_bindgen(js_name = matrixOrthonormalityError)]
pub fn matrix_orthonormality_error(m: &Arr) -> Res<f64> {
    let c = Call("matrixOrthonormalityError");
    c.scalar(matrix::orthonormality_error(c.matrix("M", m)))
}

/// det M of any 3×3 matrix.
#[wasm_bindgen(js_name = matrixDeterminant)]
pub fn matrix_determinant(m: &Arr) -> Res<f64> {
    let c = Call("matrixDeterminant");
    c.scalar(matrix::determinant(c.matrix("M", m)))
}

/// Mᵀ, which is M⁻¹ for a rotation.
#[wasm_bindgen(js_name = matrixTranspose)]
pub fn matrix_transpose(m: &Arr) -> Res<Floats> {
    let c = Call("matrixTranspose");
    m_out(c, matrix::inverse(c.matrix("M", m)))
}

/// A·B for row vectors: the rotation "A, then B" (v·A·B).
#[wasm_bindgen(js_name = matrixMultiply)]
pub fn matrix_multiply(a: &Arr, b: &Arr) -> Res<Floats> {
    let c = Call("matrixMultiply");
    m_out(c, matrix::concat(c.matrix("A", a), c.matrix("B", b)))
}

/// v · M for a row vector v.
#[wasm_bindgen(js_name = matrixApply)]
pub fn matrix_apply(m: &Arr, v: &Arr) -> Res<Floats> {
    let c = Call("matrixApply");
    let (r, v) = (c.matrix("M", m), c.vec3("v", v));
    c.out(matrix::apply(r, v).to_array())
}

/// Gram–Schmidt re-orthonormalization of M's rows (rows 1 and 2 independent).
#[wasm_bindgen(js_name = orthonormalize)]
pub fn orthonormalize(m: &Arr) -> Res<Floats> {
    let c = Call("orthonormalize");
    let r = c.matrix("M", m);
    // parallel or zero rows, judged on their directions (so that tiny or huge rows are fine)
    let independent = match (scaled::unit(r.x_axis), scaled::unit(r.y_axis)) {
        (Some(a), Some(b)) => a.cross(b).length() >= 1e-12,
        _ => false,
    };
    if !independent {
        return Err(c.fail("M", Code::ParallelRows, 0.0, 0.0, ""));
    }
    m_out(c, matrix::orthonormalize(r))
}

/// a·b (Hamilton).
#[wasm_bindgen(js_name = quatMultiply)]
pub fn quat_multiply(a: &Arr, b: &Arr) -> Res<Floats> {
    let c = Call("quatMultiply");
    q_out(c, quat::multiply(c.quat("a", a), c.quat("b", b)))
}

/// q* = [w, −x, −y, −z].
#[wasm_bindgen(js_name = quatConjugate)]
pub fn quat_conjugate(q: &Arr) -> Res<Floats> {
    let c = Call("quatConjugate");
    q_out(c, quat::conjugate(c.quat("q", q)))
}

/// q⁻¹ = q* / ‖q‖² (q ≠ 0).
#[wasm_bindgen(js_name = quatInverse)]
pub fn quat_inverse(q: &Arr) -> Res<Floats> {
    let c = Call("quatInverse");
    q_out(c, quat::inverse(c.rotation_quat("q", q)))
}

/// ‖q‖.
#[wasm_bindgen(js_name = quatNorm)]
pub fn quat_norm(q: &Arr) -> Res<f64> {
    let c = Call("quatNorm");
    c.scalar(quat::norm(c.quat("q", q)))
}

/// q/‖q‖ (q ≠ 0).
#[wasm_bindgen(js_name = quatNormalize)]
pub fn quat_normalize(q: &Arr) -> Res<Floats> {
    let c = Call("quatNormalize");
    q_out(c, quat::normalize(c.rotation_quat("q", q)))
}

/// a · b = w₁w₂ + x₁x₂ + y₁y₂ + z₁z₂.
#[wasm_bindgen(js_name = quatDot)]
pub fn quat_dot(a: &Arr, b: &Arr) -> Res<f64> {
    let c = Call("quatDot");
    c.scalar(quat::dot(c.quat("a", a), c.quat("b", b)))
}

/// −q.
#[wasm_bindgen(js_name = quatNegate)]
pub fn quat_negate(q: &Arr) -> Res<Floats> {
    let c = Call("quatNegate");
    q_out(c, quat::negate(c.quat("q", q)))
}

/// (axis n ≠ 0, θ) → [cos θ/2, sin θ/2 n̂].
#[wasm_bindgen(js_name = quatFromAxisAngle)]
pub fn quat_from_axis_angle(n: &Arr, theta: &Num) -> Res<Floats> {
    let c = Call("quatFromAxisAngle");
    let axis = c.direction("n", n);
    let theta = c.num("θ", theta);
    let q = quat::from_axis_angle(axis, theta).map_err(|e| c.math("n", e))?;
    q_out(c, q)
}

/// q (≠ 0) → [nx, ny, nz, θ], θ ∈ [0, 2π].
#[wasm_bindgen(js_name = quatToAxisAngle)]
pub fn quat_to_axis_angle(q: &Arr) -> Res<Floats> {
    let c = Call("quatToAxisAngle");
    let (n, theta) = quat::to_axis_angle(c.rotation_quat("q", q));
    c.out([n.x, n.y, n.z, theta])
}

/// log q = [ln‖q‖, α n̂] (q ≠ 0); [0, α n̂] for a unit q.
#[wasm_bindgen(js_name = quatLog)]
pub fn quat_log(q: &Arr) -> Res<Floats> {
    let c = Call("quatLog");
    q_out(c, quat::log(c.rotation_quat("q", q)))
}

/// exp of a quaternion `[w, x, y, z]` or of a pure vector `[x, y, z]`; exp(0) = [1, 0, 0, 0].
#[wasm_bindgen(js_name = quatExp)]
pub fn quat_exp(v: &Arr) -> Res<Floats> {
    let c = Call("quatExp");
    let p = c.vec_or_quat("v", v, "[w, x, y, z] (ou 3 nombres [x, y, z])");
    let e = quat::exp(p);
    if !e.is_finite() {
        return Err(c.fail("v", Code::ExpOverflow, 0.0, 0.0, ""));
    }
    q_out(c, e)
}

/// qᵗ = exp(t log q) (q ≠ 0).
#[wasm_bindgen(js_name = quatPow)]
pub fn quat_pow(q: &Arr, t: &Num) -> Res<Floats> {
    let c = Call("quatPow");
    q_out(c, quat::pow(c.rotation_quat("q", q), c.num("t", t)))
}

/// The angle (radians, [0, π]) of the shortest rotation from a to b (both normalized first).
#[wasm_bindgen(js_name = quatAngle)]
pub fn quat_angle(a: &Arr, b: &Arr) -> Res<f64> {
    let c = Call("quatAngle");
    let (a, b) = (c.rotation_quat("a", a), c.rotation_quat("b", b));
    c.scalar(quat::angle_between(quat::normalize(a), quat::normalize(b)))
}

/// d = b·a⁻¹ (a ≠ 0), so that d·a = b.
#[wasm_bindgen(js_name = quatDifference)]
pub fn quat_difference(a: &Arr, b: &Arr) -> Res<Floats> {
    let c = Call("quatDifference");
    q_out(c, quat::difference(c.rotation_quat("a", a), c.quat("b", b)))
}

/// q [0 v] q⁻¹ (q ≠ 0), equal to v · M.
#[wasm_bindgen(js_name = quatRotateVector)]
pub fn quat_rotate_vector(q: &Arr, v: &Arr) -> Res<Floats> {
    let c = Call("quatRotateVector");
    let r = quat::rotate_vector(c.rotation_quat("q", q), c.vec3("v", v));
    c.out(r.to_array())
}

/// The course's q as three.js's [x, y, z, w] in three.js's frame: (−x, −y, z, w).
#[wasm_bindgen(js_name = toThreeQuaternion)]
pub fn to_three_quaternion(q: &Arr) -> Res<Floats> {
    let c = Call("toThreeQuaternion");
    let q = c.rotation_quat("q", q);
    c.out(three::to_three_quaternion(quat::normalize(q)))
}

/// The course's M as three.js `Matrix4.elements` (16, column-major) in three.js's frame.
#[wasm_bindgen(js_name = toThreeMatrix)]
pub fn to_three_matrix(m: &Arr) -> Res<Floats> {
    let c = Call("toThreeMatrix");
    c.out(three::to_three_matrix(c.rotation_matrix("M", m)))
}

/// M (a rotation, the course's matrix) → the three angles, radians, of the same rotation in a
/// Tait–Bryan `order` read in a library's `frame` (see `maths3d::orders`). `order` 0 to 5:
/// intrinsic XYZ, XZY, YXZ, YZX, ZXY, ZYX (about the moving axes, as three.js's order strings
/// and glam's `EulerRot::XYZ`…); 6 to 11: the same letters extrinsic (about the fixed axes, as
/// glam's `…Ex`, Blender's modes). `frame` 0: the course's (and Unity's), 1: right-handed y up
/// (three.js, Bevy), course (x, y, z) at (x, y, −z); 2: right-handed z up (Blender), at
/// (x, z, y). The i-th angle is about the i-th letter's axis.
#[wasm_bindgen(js_name = matrixToEulerOrder)]
pub fn matrix_to_euler_order(m: &Arr, order: &Num, frame: &Num) -> Res<Floats> {
    let c = Call("matrixToEulerOrder");
    let q = conv::matrix_to_quaternion(c.rotation_matrix("M", m));
    let n = c.count("order", order, 0, 11) as usize;
    const AXES: [[usize; 3]; 6] = [
        [0, 1, 2],
        [0, 2, 1],
        [1, 0, 2],
        [1, 2, 0],
        [2, 0, 1],
        [2, 1, 0],
    ];
    let frame = match c.count("frame", frame, 0, 2) {
        0 => Frame::Course,
        1 => Frame::YUpRight,
        _ => Frame::ZUpRight,
    };
    let order = Order {
        axes: AXES[n % 6],
        extrinsic: n >= 6,
    };
    c.out(orders::quaternion_to_euler_order(q, frame, order))
}
