//! What the widgets need beyond the stable minimum: the algorithms step by step, the drift
//! experiment, batch forms, and reading French numbers.

use crate::check::{Call, Code};
use crate::coords::hp;
use crate::rotations::euler_args;
use glam::DVec3;
use maths3d::drift::{drift, DriftSetup};
use maths3d::euler;
use maths3d::input::{self, AngleUnit, ParseError};
use maths3d::polar::{self, Polar};
use maths3d::spherical;
use maths3d::steps::Step;
use wasm_bindgen::prelude::*;

/// Flattens steps as groups `[rule code, applied (0|1), turns, ...state]`.
fn flatten<T, const N: usize>(steps: &[Step<T>], state: impl Fn(&T) -> [f64; N]) -> Vec<f64> {
    let mut out = vec![0.0; steps.len() * (3 + N)];
    for (s, o) in steps.iter().zip(out.chunks_exact_mut(3 + N)) {
        o[0] = s.rule.code() as f64;
        o[1] = if s.applied { 1.0 } else { 0.0 };
        o[2] = s.rule.turns() as f64;
        o[3..].copy_from_slice(&state(&s.state));
    }
    out
}

/// The polar canonicalization step by step: groups of 5 `[code, applied, turns, r, θ]`.
/// Codes: 1 r = 0, 2 r < 0, 3 θ wrapped.
#[wasm_bindgen(js_name = canonicalPolarSteps)]
pub fn canonical_polar_steps(r: f64, theta: f64) -> Vec<f64> {
    let c = Call("canonicalPolarSteps");
    let steps = polar::canonical_steps(Polar::new(c.num("r", r), c.num("θ", theta)));
    flatten(&steps, |p| [p.r, p.theta])
}

/// The spherical (h, p) canonicalization step by step: groups of 6
/// `[code, applied, turns, r, h, p]`. Codes: 1 r = 0, 2 r < 0, 4 p wrapped into [−90°, 270°),
/// 5 p > 90°, 9 h wrapped, 6 |p| = 90° ⇒ h = 0.
#[wasm_bindgen(js_name = canonicalSphericalHpSteps)]
pub fn canonical_spherical_hp_steps(r: f64, h: f64, p: f64) -> Vec<f64> {
    let s = hp(Call("canonicalSphericalHpSteps"), r, h, p);
    flatten(&spherical::hp_canonical_steps(s), |s| [s.r, s.h, s.p])
}

/// The Euler canonicalization step by step: groups of 6 `[code, applied, turns, h, p, b]`.
/// Codes: 4 p wrapped, 5 |p| > 90°, 7 gimbal lock (bank merged into heading), 8 b wrapped,
/// 9 h wrapped.
#[wasm_bindgen(js_name = canonicalEulerSteps)]
pub fn canonical_euler_steps(h: f64, p: f64, b: f64) -> Vec<f64> {
    let e = euler_args(Call("canonicalEulerSteps"), h, p, b);
    flatten(&euler::canonical_steps(e), |e| [e.h, e.p, e.b])
}

/// The accumulated-drift experiment: `steps` products of a rotation by `angle` about `axis`, as
/// f32 and f64 matrices and quaternions, re-orthonormalized every `renormalizeEvery` steps
/// (0: never). Returns `samples` groups of 9: `[step, ‖MᵀM − I‖ f32, f64, ‖q‖ − 1 f32, f64,
/// angle error (rad) of the matrix f32, f64, of the quaternion f32, f64]`.
#[wasm_bindgen(js_name = driftExperiment)]
pub fn drift_experiment(
    steps: f64,
    samples: f64,
    angle: f64,
    axis: &[f64],
    renormalize_every: f64,
) -> Vec<f64> {
    let c = Call("driftExperiment");
    let steps = c.count("steps", steps, 1, 10_000_000);
    let samples = c.count("samples", samples, 1, 10_000);
    let angle = c.num("angle", angle);
    let axis: DVec3 = c.direction("axis", axis);
    let renormalize_every = c.count("renormalizeEvery", renormalize_every, 0, 10_000_000);
    let curve = drift(DriftSetup {
        steps,
        samples,
        angle,
        axis,
        renormalize_every,
    });
    let mut out = Vec::with_capacity(curve.len() * 9);
    for s in curve {
        out.extend_from_slice(&[
            s.step as f64,
            s.matrix_f32,
            s.matrix_f64,
            s.quat_f32,
            s.quat_f64,
            s.matrix_f32_angle,
            s.matrix_f64_angle,
            s.quat_f32_angle,
            s.quat_f64_angle,
        ]);
    }
    out
}

fn parse_error(c: Call, text: &str, e: ParseError) -> ! {
    let shown: String = text.chars().take(40).collect();
    let mut found = [0u8; 4];
    let found: &str = match e.found {
        Some(ch) => ch.encode_utf8(&mut found),
        None => "",
    };
    c.fail(
        &shown,
        Code::Parse,
        e.kind as u32 as f64,
        (e.position + 1) as f64,
        found,
    )
}

/// Reads a number written the French way: `1,5`, `−2`, `√2/2`, `π/4`, `(1+√3)/2`.
#[wasm_bindgen(js_name = parseNumber)]
pub fn parse_number(text: &str) -> f64 {
    let c = Call("parseNumber");
    input::parse_number(text).unwrap_or_else(|e| parse_error(c, text, e))
}

/// Reads an angle (`45°`, `π/4`, `0,5 rad`) and returns radians; a bare number is in degrees
/// when `defaultDegrees` is true, in radians otherwise.
#[wasm_bindgen(js_name = parseAngle)]
pub fn parse_angle(text: &str, default_degrees: bool) -> f64 {
    let c = Call("parseAngle");
    let unit = if default_degrees {
        AngleUnit::Degrees
    } else {
        AngleUnit::Radians
    };
    input::parse_angle(text, unit).unwrap_or_else(|e| parse_error(c, text, e))
}
