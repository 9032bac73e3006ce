//! Interpolation of numbers, points, angles and orientations, one at a time and in batches.

use crate::check::{Arr, Call, Code, Flag, Floats, Num, Res};
use maths3d::euler::Euler;
use maths3d::interpolation as interp;
use maths3d::quaternion::to_wxyz;

use wasm_bindgen::prelude::*;

/// a + t (b − a).
#[wasm_bindgen(js_name = lerp)]
pub fn lerp(a: &Num, b: &Num, t: &Num) -> Res<f64> {
    let c = Call("lerp");
    c.scalar(interp::lerp(c.num("a", a), c.num("b", b), c.num("t", t)))
}

/// (1 − t) a + t b for points [x, y, z].
#[wasm_bindgen(js_name = lerpPoint)]
pub fn lerp_point(a: &Arr, b: &Arr, t: &Num) -> Res<Floats> {
    let c = Call("lerpPoint");
    let p = interp::lerp_point(c.vec3("a", a), c.vec3("b", b), c.num("t", t));
    c.out(p.to_array())
}

/// `frames` positions from a to b, at t = i / frames for i = 1..=frames (the start is not
/// repeated): 60 frames for 2 s at 30 FPS. Returns 3·frames numbers.
#[wasm_bindgen(js_name = lerpFrames)]
pub fn lerp_frames(a: &Arr, b: &Arr, frames: &Num) -> Res<Floats> {
    let c = Call("lerpFrames");
    let (a, b) = (c.vec3("a", a), c.vec3("b", b));
    let n = c.count("frames", frames, 1, 100_000);
    let mut out = c.zeros(3 * n as usize)?;
    for (i, o) in (1..=n).zip(out.chunks_exact_mut(3)) {
        o.copy_from_slice(&interp::lerp_point(a, b, i as f64 / n as f64).to_array());
    }
    c.checked(out)
}

/// θ₀ + t (θ₁ − θ₀), or with `wrapped` θ₀ + t · wrapPi(θ₁ − θ₀).
#[wasm_bindgen(js_name = lerpAngle)]
pub fn lerp_angle(a0: &Num, a1: &Num, t: &Num, wrapped: &Flag) -> Res<f64> {
    let c = Call("lerpAngle");
    let (a0, a1, t) = (c.num("θ0", a0), c.num("θ1", a1), c.num("t", t));
    c.scalar(if c.flag("wrapped", wrapped) {
        interp::lerp_angle_wrapped(a0, a1, t)
    } else {
        interp::lerp_angle_naive(a0, a1, t)
    })
}

/// Euler triples interpolated angle by angle, naive or wrapped.
#[wasm_bindgen(js_name = lerpEuler)]
pub fn lerp_euler(e0: &Arr, e1: &Arr, t: &Num, wrapped: &Flag) -> Res<Floats> {
    let c = Call("lerpEuler");
    let [h0, p0, b0] = c.array::<3>("e0", e0, "[h, p, b]", [0.0; 3]);
    let [h1, p1, b1] = c.array::<3>("e1", e1, "[h, p, b]", [0.0; 3]);
    let (a, b) = (Euler::new(h0, p0, b0), Euler::new(h1, p1, b1));
    let t = c.num("t", t);
    let e = if c.flag("wrapped", wrapped) {
        interp::lerp_euler_wrapped(a, b, t)
    } else {
        interp::lerp_euler_naive(a, b, t)
    };
    c.out(e.to_array())
}

/// The slerp weights [k₀, k₁] for an arc of angle ω (0 ≤ ω < π) at t; at ω = 0 their limit,
/// lerp's weights (1 − t, t).
#[wasm_bindgen(js_name = slerpWeights)]
pub fn slerp_weights(omega: &Num, t: &Num) -> Res<Floats> {
    let c = Call("slerpWeights");
    let omega = c.num("ω", omega);
    if !(0.0..core::f64::consts::PI).contains(&omega) {
        return Err(c.fail("ω", Code::HalfOpenRange, 0.0, core::f64::consts::PI, ""));
    }
    let (k0, k1) = interp::slerp_weights(omega, c.num("t", t));
    c.out([k0, k1])
}

/// Slerp, the short way (unit result; slerp(q, −q, t) = q; t outside [0, 1] extrapolates).
#[wasm_bindgen(js_name = slerp)]
pub fn slerp(q0: &Arr, q1: &Arr, t: &Num) -> Res<Floats> {
    let c = Call("slerp");
    let (a, b) = (c.rotation_quat("q0", q0), c.rotation_quat("q1", q1));
    c.out(to_wxyz(interp::slerp(a, b, c.num("t", t))))
}

/// Slerp the long way round.
#[wasm_bindgen(js_name = slerpLong)]
pub fn slerp_long(q0: &Arr, q1: &Arr, t: &Num) -> Res<Floats> {
    let c = Call("slerpLong");
    let (a, b) = (c.rotation_quat("q0", q0), c.rotation_quat("q1", q1));
    c.out(to_wxyz(interp::slerp_long(a, b, c.num("t", t))))
}

/// Normalized lerp, the short way.
#[wasm_bindgen(js_name = nlerp)]
pub fn nlerp(q0: &Arr, q1: &Arr, t: &Num) -> Res<Floats> {
    let c = Call("nlerp");
    let (a, b) = (c.rotation_quat("q0", q0), c.rotation_quat("q1", q1));
    c.out(to_wxyz(interp::nlerp(a, b, c.num("t", t))))
}
