//! Interpolation of numbers, points, angles and orientations, one at a time and in batches.

use crate::check::{out, Call, Code};
use maths3d::euler::Euler;
use maths3d::interpolation as interp;
use maths3d::quaternion::to_wxyz;

use wasm_bindgen::prelude::*;

/// a + t (b − a).
#[wasm_bindgen(js_name = lerp)]
pub fn lerp(a: f64, b: f64, t: f64) -> f64 {
    let c = Call("lerp");
    interp::lerp(c.num("a", a), c.num("b", b), c.num("t", t))
}

/// (1 − t) a + t b for points [x, y, z].
#[wasm_bindgen(js_name = lerpPoint)]
pub fn lerp_point(a: &[f64], b: &[f64], t: f64) -> Vec<f64> {
    let c = Call("lerpPoint");
    let p = interp::lerp_point(c.vec3("a", a), c.vec3("b", b), c.num("t", t));
    out(p.to_array())
}

/// `frames` positions from a to b, at t = i / frames for i = 1..=frames (the start is not
/// repeated): 60 frames for 2 s at 30 FPS. Returns 3·frames numbers.
#[wasm_bindgen(js_name = lerpFrames)]
pub fn lerp_frames(a: &[f64], b: &[f64], frames: f64) -> Vec<f64> {
    let c = Call("lerpFrames");
    let (a, b) = (c.vec3("a", a), c.vec3("b", b));
    let n = c.count("frames", frames, 1, 100_000);
    let mut out = Vec::with_capacity(3 * n as usize);
    for i in 1..=n {
        out.extend(interp::lerp_point(a, b, i as f64 / n as f64).to_array());
    }
    out
}

/// θ₀ + t (θ₁ − θ₀), or with `wrapped` θ₀ + t · wrapPi(θ₁ − θ₀).
#[wasm_bindgen(js_name = lerpAngle)]
pub fn lerp_angle(a0: f64, a1: f64, t: f64, wrapped: bool) -> f64 {
    let c = Call("lerpAngle");
    let (a0, a1, t) = (c.num("θ0", a0), c.num("θ1", a1), c.num("t", t));
    if wrapped {
        interp::lerp_angle_wrapped(a0, a1, t)
    } else {
        interp::lerp_angle_naive(a0, a1, t)
    }
}

/// Euler triples interpolated angle by angle, naive or wrapped.
#[wasm_bindgen(js_name = lerpEuler)]
pub fn lerp_euler(e0: &[f64], e1: &[f64], t: f64, wrapped: bool) -> Vec<f64> {
    let c = Call("lerpEuler");
    let a = c.array::<3>("e0", e0, "[h, p, b]");
    let b = c.array::<3>("e1", e1, "[h, p, b]");
    let (a, b) = (Euler::new(a[0], a[1], a[2]), Euler::new(b[0], b[1], b[2]));
    let t = c.num("t", t);
    let e = if wrapped {
        interp::lerp_euler_wrapped(a, b, t)
    } else {
        interp::lerp_euler_naive(a, b, t)
    };
    out(e.to_array())
}

/// The slerp weights [k₀, k₁] for an arc of angle ω (0 < ω < π) at t.
#[wasm_bindgen(js_name = slerpWeights)]
pub fn slerp_weights(omega: f64, t: f64) -> Vec<f64> {
    let c = Call("slerpWeights");
    let omega = c.num("ω", omega);
    if omega <= 0.0 || omega >= core::f64::consts::PI {
        c.fail("ω", Code::OpenRange, 0.0, core::f64::consts::PI, "");
    }
    let (k0, k1) = interp::slerp_weights(omega, c.num("t", t));
    out([k0, k1])
}

/// Slerp, the short way (unit result; slerp(q, −q, t) = q; t outside [0, 1] extrapolates).
#[wasm_bindgen(js_name = slerp)]
pub fn slerp(q0: &[f64], q1: &[f64], t: f64) -> Vec<f64> {
    let c = Call("slerp");
    let s = interp::slerp(
        c.rotation_quat("q0", q0),
        c.rotation_quat("q1", q1),
        c.num("t", t),
    );
    out(to_wxyz(s))
}

/// Slerp the long way round.
#[wasm_bindgen(js_name = slerpLong)]
pub fn slerp_long(q0: &[f64], q1: &[f64], t: f64) -> Vec<f64> {
    let c = Call("slerpLong");
    let s = interp::slerp_long(
        c.rotation_quat("q0", q0),
        c.rotation_quat("q1", q1),
        c.num("t", t),
    );
    out(to_wxyz(s))
}

/// Normalized lerp, the short way.
#[wasm_bindgen(js_name = nlerp)]
pub fn nlerp(q0: &[f64], q1: &[f64], t: f64) -> Vec<f64> {
    let c = Call("nlerp");
    let s = interp::nlerp(
        c.rotation_quat("q0", q0),
        c.rotation_quat("q1", q1),
        c.num("t", t),
    );
    out(to_wxyz(s))
}
