//! What the widgets need beyond the stable minimum: the algorithms step by step, the drift
//! experiment, batch forms, and reading French numbers.

use crate::check::{Arr, Call, Code, Flag, Floats, Num, Res, Text};
use crate::coords::hp;
use crate::rotations::euler_args;
use glam::DVec3;
use maths3d::drift::{drift, DriftSetup};
use maths3d::euler;
use maths3d::input::{self, AngleUnit, ParseError, Shape};
use maths3d::polar::{self, Polar};
use maths3d::spherical;
use maths3d::steps::Step;
use wasm_bindgen::prelude::*;

/// The longest text `parseNumber`, `parseAngle`, `parseList`, `parseQuaternion` and
/// `parseMatrix` read, in characters: far more than any
/// answer, and it bounds the parser's work and depth whatever the text.
const MAX_TEXT: usize = 200;

/// Flattens steps as groups `[rule code, applied (0|1), turns, ...state]`.
fn flatten<T, const N: usize>(
    c: Call,
    steps: &[Step<T>],
    state: impl Fn(&T) -> [f64; N],
) -> Res<Floats> {
    let mut out = c.zeros(steps.len() * (3 + N))?;
    for (s, o) in steps.iter().zip(out.chunks_exact_mut(3 + N)) {
        o[0] = s.rule.code() as f64;
        o[1] = if s.applied { 1.0 } else { 0.0 };
        o[2] = s.rule.turns() as f64;
        o[3..].copy_from_slice(&state(&s.state));
    }
    c.checked(out)
}

/// The polar canonicalization step by step: groups of 5 `[code, applied, turns, r, θ]`.
/// Codes: 1 r = 0, 2 r < 0, 3 θ wrapped.
#[wasm_bindgen(js_name = canonicalPolarSteps)]
pub fn canonical_polar_steps(r: &Num, theta: &Num) -> Res<Floats> {
    let c = Call("canonicalPolarSteps");
    let steps = polar::canonical_steps(Polar::new(c.num("r", r), c.num("θ", theta)));
    flatten(c, &steps, |p| [p.r, p.theta])
}

/// The spherical (h, p) canonicalization step by step: groups of 6
/// `[code, applied, turns, r, h, p]`. Codes: 1 r = 0, 2 r < 0, 4 p wrapped into [−90°, 270°),
/// 5 p > 90°, 9 h wrapped, 6 |p| = 90° ⇒ h = 0.
#[wasm_bindgen(js_name = canonicalSphericalHpSteps)]
pub fn canonical_spherical_hp_steps(r: &Num, h: &Num, p: &Num) -> Res<Floats> {
    let c = Call("canonicalSphericalHpSteps");
    let s = hp(c, r, h, p);
    flatten(c, &spherical::hp_canonical_steps(s), |s| [s.r, s.h, s.p])
}

/// The Euler canonicalization step by step: groups of 6 `[code, applied, turns, h, p, b]`.
/// Codes: 4 p wrapped, 5 |p| > 90°, 7 gimbal lock (bank merged into heading), 8 b wrapped,
/// 9 h wrapped.
#[wasm_bindgen(js_name = canonicalEulerSteps)]
pub fn canonical_euler_steps(h: &Num, p: &Num, b: &Num) -> Res<Floats> {
    let c = Call("canonicalEulerSteps");
    let e = euler_args(c, h, p, b);
    flatten(c, &euler::canonical_steps(e), |e| [e.h, e.p, e.b])
}

/// The accumulated-drift experiment: `steps` products of a rotation by `angle` about `axis`, as
/// f32 and f64 matrices and quaternions, re-orthonormalized every `renormalizeEvery` steps
/// (0: never). Returns `samples` groups of 9: `[step, ‖MᵀM − I‖ f32, f64, ‖q‖ − 1 f32, f64,
/// angle error (rad) of the matrix f32, f64, of the quaternion f32, f64]`.
#[wasm_bindgen(js_name = driftExperiment)]
pub fn drift_experiment(
    steps: &Num,
    samples: &Num,
    angle: &Num,
    axis: &Arr,
    renormalize_every: &Num,
) -> Res<Floats> {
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
    let mut out = c.zeros(curve.len() * 9)?;
    for (s, o) in curve.iter().zip(out.chunks_exact_mut(9)) {
        o.copy_from_slice(&[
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
    c.checked(out)
}

/// The French error for a text that does not read as a number.
fn parse_error(c: Call, text: &str, e: ParseError) -> JsValue {
    let end = text.char_indices().nth(40).map_or(text.len(), |(i, _)| i);
    let shown = text.get(..end).unwrap_or(text);
    let mut found = [0u8; 4];
    let found: &str = match e.found {
        Some(ch) => ch.encode_utf8(&mut found),
        None => "",
    };
    let (kind, position) = (e.kind as u32 as f64, (e.position + 1) as f64);
    c.fail(shown, Code::Parse, kind, position, found)
}

/// Reads a number written the French way: `1,5`, `−2`, `√2/2`, `π/4`, `(1+√3)/2`.
#[wasm_bindgen(js_name = parseNumber)]
pub fn parse_number(text: &Text) -> Res<f64> {
    let c = Call("parseNumber");
    let text = c.text("text", text, MAX_TEXT);
    let x = input::parse_number(&text).map_err(|e| parse_error(c, &text, e))?;
    c.scalar(x)
}

/// Reads an angle (`45°`, `π/4`, `0,5 rad`) and returns radians; a bare number is in degrees
/// when `defaultDegrees` is true, in radians otherwise.
#[wasm_bindgen(js_name = parseAngle)]
pub fn parse_angle(text: &Text, default_degrees: &Flag) -> Res<f64> {
    let c = Call("parseAngle");
    let text = c.text("text", text, MAX_TEXT);
    let unit = if c.flag("defaultDegrees", default_degrees) {
        AngleUnit::Degrees
    } else {
        AngleUnit::Radians
    };
    let x = input::parse_angle(&text, unit).map_err(|e| parse_error(c, &text, e))?;
    c.scalar(x)
}

/// Reads a list, a quaternion or a matrix written the French way (see `maths3d::input`), by
/// `kind`: 0, a list `(1 ; 2,5 ; −3)` whose component i is an angle (returned in radians)
/// when bit i of `angles` is set, a bare number there being in radians; 1, the same with bare
/// numbers in degrees; 2, a quaternion `[w (x y z)]`, `[w ; x ; y ; z]` or
/// `w + xi + yj + zk`, returned [w, x, y, z]; 3, a 3×3 matrix, rows on lines or separated by
/// `|`, returned row-major. One export for the three keeps the wasm small.
#[wasm_bindgen(js_name = parseValues)]
pub fn parse_values(text: &Text, kind: &Num, angles: &Num) -> Res<Floats> {
    let c = Call("parseValues");
    let text = c.text("text", text, MAX_TEXT);
    let (shape, unit) = match c.count("kind", kind, 0, 3) {
        0 => (Shape::List, AngleUnit::Radians),
        1 => (Shape::List, AngleUnit::Degrees),
        2 => (Shape::Quaternion, AngleUnit::Radians),
        _ => (Shape::Matrix, AngleUnit::Radians),
    };
    let angles = c.count("angles", angles, 0, u32::MAX);
    let v =
        input::parse_values(&text, shape, angles, unit).map_err(|e| parse_error(c, &text, e))?;
    c.many(&v)
}
